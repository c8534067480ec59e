#include "io/png_writer.hpp"

#include <cstdio>
#include <cstring>
#include <memory>

#include <png.h>

#include "core/error.hpp"
#include "io/png_errors.hpp"

namespace strata::io {
namespace {

void on_write(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void on_flush(png_structp) {}

}  // namespace

std::vector<std::uint8_t> encode_png(const std::uint8_t* rgba, int width, int height, const PngOptions& options) {
  if (width <= 0 || height <= 0) fail("png: image size {}x{} is empty", width, height);
  if (options.level < 0 || options.level > 9) fail("png: zlib level {} is not in 0..9", options.level);
  std::vector<std::uint8_t> out;
  out.reserve(static_cast<std::size_t>(width) * height / 2 + 1024);
  PngErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, png_error_to_sink, png_ignore_warning);
  if (!png) fail("png: out of memory");
  png_infop info = png_create_info_struct(png);
  // RGB output needs its own rows (libpng's strip-filler transform works on the fly too, but
  // an explicit copy keeps the row pointers const-correct).
  std::vector<std::uint8_t> rgb;
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    fail("png: {}", sink.message);
  }
  if (!info) png_error(png, "out of memory");
  png_set_write_fn(png, &out, on_write, on_flush);
  const bool alpha = options.keep_alpha;
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, options.level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, options.sub_filter ? PNG_FILTER_SUB : PNG_FILTER_NONE);
  const std::size_t w = static_cast<std::size_t>(width);
  if (alpha) {
    for (int y = 0; y < height; ++y) rows[y] = const_cast<png_bytep>(rgba + y * w * 4);
  } else {
    rgb.resize(w * height * 3);
    for (std::size_t i = 0; i < w * height; ++i) std::memcpy(&rgb[i * 3], rgba + i * 4, 3);
    for (int y = 0; y < height; ++y) rows[y] = rgb.data() + y * w * 3;
  }
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

void write_png(const std::string& path, const std::uint8_t* rgba, int width, int height, const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encode_png(rgba, width, height, options);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
  if (!file) fail("{}: cannot open for writing: {}", path, std::strerror(errno));
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    fail("{}: write failed: {}", path, std::strerror(errno));
  if (std::fclose(file.release()) != 0) fail("{}: write failed: {}", path, std::strerror(errno));
}

}  // namespace strata::io
