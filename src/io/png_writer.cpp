#include "io/png_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::io {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

// A PNG chunk: length, type, data and the CRC of type and data.
void put_chunk(std::vector<std::uint8_t>& out, const char* type, const std::uint8_t* data, std::size_t size) {
  if (size > 0x7fffffffu) fail("png: a chunk of {} bytes is too large", size);
  put_u32(out, static_cast<std::uint32_t>(size));
  const std::size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  if (size) out.insert(out.end(), data, data + size);
  put_u32(out, static_cast<std::uint32_t>(
                   crc32(0, out.data() + at, static_cast<uInt>(out.size() - at))));  // (chunks stay far below 4 GiB)
}

// One band of rows, filtered ("sub": each byte less the same channel of the pixel to its
// left) and raw-deflated; all but the last band end on a flush, so the bands join into one
// deflate stream. `rgba` points at row y0.
PngBand deflate_band(const std::uint8_t* rgba, int width, int y0, int y1, bool last, const PngOptions& options) {
  const int channels = options.keep_alpha ? 4 : 3;
  const std::size_t w = static_cast<std::size_t>(width), row = 1 + w * static_cast<std::size_t>(channels);
  std::vector<std::uint8_t> raw(row * static_cast<std::size_t>(y1 - y0));
  for (int y = y0; y < y1; ++y) {
    std::uint8_t* out = raw.data() + row * static_cast<std::size_t>(y - y0);
    const std::uint8_t* in = rgba + static_cast<std::size_t>(y - y0) * w * 4;
    out[0] = options.sub_filter ? 1 : 0;
    for (std::size_t x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        const std::uint8_t left = options.sub_filter && x > 0 ? in[(x - 1) * 4 + static_cast<std::size_t>(c)] : 0;
        out[1 + x * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] =
            static_cast<std::uint8_t>(in[x * 4 + static_cast<std::size_t>(c)] - left);
      }
  }
  PngBand band;
  band.raw_bytes = raw.size();
  band.adler = static_cast<std::uint32_t>(adler32(adler32(0, nullptr, 0), raw.data(), static_cast<uInt>(raw.size())));
  z_stream z{};
  const int strategy = options.run_length ? Z_RLE : Z_DEFAULT_STRATEGY;
  if (deflateInit2(&z, options.level, Z_DEFLATED, -15, 8, strategy) != Z_OK) fail("png: out of memory");
  band.deflated.resize(deflateBound(&z, static_cast<uLong>(raw.size())) + 16);
  z.next_in = raw.data();
  z.avail_in = static_cast<uInt>(raw.size());
  z.next_out = band.deflated.data();
  z.avail_out = static_cast<uInt>(band.deflated.size());
  const int status = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  const std::size_t produced = band.deflated.size() - z.avail_out;
  deflateEnd(&z);
  if (status != (last ? Z_STREAM_END : Z_OK) || z.avail_in != 0) fail("png: deflate failed ({})", status);
  band.deflated.resize(produced);
  return band;
}

void check_png(int width, int height, const PngOptions& options) {
  if (width <= 0 || height <= 0) fail("png: image size {}x{} is empty", width, height);
  if (options.level < 0 || options.level > 9) fail("png: zlib level {} is not in 0..9", options.level);
}

}  // namespace

// Bands of rows are filtered and deflated in parallel, and their Adler-32 sums combined: the
// encoding was most of a frame's cost to a solver (libpng deflates on one core).
std::vector<PngBand> encode_png_bands(const std::uint8_t* rows, int width, int height, int y0, int y1,
                                      const PngOptions& options) {
  check_png(width, height, options);
  if (y0 < 0 || y1 > height || y0 > y1 || y0 % kPngBandRows != 0 || (y1 % kPngBandRows != 0 && y1 != height))
    fail("png: rows {}..{} of {} do not start and end on bands of {}", y0, y1, height, kPngBandRows);
  const std::size_t bands = static_cast<std::size_t>((y1 - y0 + kPngBandRows - 1) / kPngBandRows);
  std::vector<PngBand> band(bands);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  for_each_task(bands, [&](std::size_t b) {
    const int first = y0 + static_cast<int>(b) * kPngBandRows, end = std::min(y1, first + kPngBandRows);
    band[b] = deflate_band(rows + static_cast<std::size_t>(first - y0) * row_bytes, width, first, end, end == height,
                           options);
  });
  return band;
}

std::vector<std::uint8_t> join_png(const std::vector<PngBand>& bands, int width, int height,
                                   const PngOptions& options) {
  check_png(width, height, options);
  if (bands.size() != static_cast<std::size_t>((height + kPngBandRows - 1) / kPngBandRows))
    fail("png: {} bands for an image of {} rows", bands.size(), height);
  std::vector<std::uint8_t> idat = {0x78, 0x01};  // zlib header: deflate, 32 KiB window (no preset dictionary)
  uLong adler = adler32(0, nullptr, 0);
  for (const PngBand& b : bands) {
    idat.insert(idat.end(), b.deflated.begin(), b.deflated.end());
    adler = adler32_combine(adler, b.adler, static_cast<z_off_t>(b.raw_bytes));
  }
  put_u32(idat, static_cast<std::uint32_t>(adler));

  std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> header;
  put_u32(header, static_cast<std::uint32_t>(width));
  put_u32(header, static_cast<std::uint32_t>(height));
  header.insert(header.end(), {8, static_cast<std::uint8_t>(options.keep_alpha ? 6 : 2), 0, 0, 0});
  put_chunk(out, "IHDR", header.data(), header.size());
  put_chunk(out, "IDAT", idat.data(), idat.size());
  put_chunk(out, "IEND", nullptr, 0);
  return out;
}

std::vector<std::uint8_t> encode_png(const std::uint8_t* rgba, int width, int height, const PngOptions& options) {
  return join_png(encode_png_bands(rgba, width, height, 0, height, options), width, height, options);
}

void write_png(const std::string& path, const std::uint8_t* rgba, int width, int height, const PngOptions& options) {
  write_png_bytes(path, encode_png(rgba, width, height, options));
}

void write_png_bytes(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
  if (!file) fail("{}: cannot open for writing: {}", path, std::strerror(errno));
  if (std::fwrite(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    fail("{}: write failed: {}", path, std::strerror(errno));
  if (std::fclose(file.release()) != 0) fail("{}: write failed: {}", path, std::strerror(errno));
}

}  // namespace strata::io
