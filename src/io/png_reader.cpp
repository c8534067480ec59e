#include "io/png_reader.hpp"

#include <cstdio>
#include <cstring>

#include <png.h>

#include "core/error.hpp"
#include "io/file_buffer.hpp"
#include "io/png_errors.hpp"

namespace strata::io {
namespace {

struct ReadState {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t pos = 0;
};

void on_read(png_structp png, png_bytep out, png_size_t length) {
  auto* state = static_cast<ReadState*>(png_get_io_ptr(png));
  if (length > state->size - state->pos) png_error(png, "truncated data");
  std::memcpy(out, state->data + state->pos, length);
  state->pos += length;
}

}  // namespace

RgbaImage decode_png(const std::uint8_t* data, std::size_t size, const std::string& what) {
  if (size < 8 || png_sig_cmp(data, 0, 8) != 0) fail("{}: not a PNG file (bad signature)", what);
  ReadState state{data, size};
  PngErrorSink sink;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, png_error_to_sink, png_ignore_warning);
  if (!png) fail("png: out of memory");
  png_infop info = png_create_info_struct(png);
  RgbaImage image;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    fail("{}: invalid PNG: {}", what, sink.message);
  }
  if (!info) png_error(png, "out of memory");
  png_set_read_fn(png, &state, on_read);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
  if (width > 1u << 15 || height > 1u << 15) png_error(png, "image larger than 32768 pixels on a side");
  // Normalise every colour type and depth to 8-bit RGBA.
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  if (png_get_rowbytes(png, info) != width * 4) png_error(png, "unexpected row size after conversion");
  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
  rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) rows[y] = image.rgba.data() + static_cast<std::size_t>(y) * width * 4;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

RgbaImage read_png(const std::string& path) {
  const auto file = FileBuffer::read(path);
  return decode_png(reinterpret_cast<const std::uint8_t*>(file->bytes().data()), file->size(), path);
}

}  // namespace strata::io
