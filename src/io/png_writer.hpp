// PNG encoding of RGBA8 images (origin top-left), in memory or to a file.
//
// Frames are written often and read rarely, so the defaults favour speed over size: zlib
// level 1 with its run-length strategy (Z_RLE: matches only at distance 1, no hash chains)
// after the "sub" filter, which together cost a few milliseconds per megapixel and still
// shrink rendered images (large flat areas) several times. On the demo's 1280x1024 frame
// Z_RLE took 26 % less time than zlib's default strategy at level 1 and made a file 10 %
// smaller (13.7 against 18.5 ms, 275 against 305 kB, one core).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace strata::io {

struct PngOptions {
  int level = 1;           ///< zlib level, 0 (store) to 9 (smallest)
  bool sub_filter = true;  ///< the "sub" row filter (else none)
  bool keep_alpha = true;  ///< write RGBA; false writes RGB and drops the alpha channel
  bool run_length = true;  ///< zlib's Z_RLE strategy (else its default, with string matching)
};

/// Encodes width x height RGBA8 pixels, rows top to bottom; throws strata::Error on failure.
std::vector<std::uint8_t> encode_png(const std::uint8_t* rgba, int width, int height, const PngOptions& options = {});

/// Image rows are encoded in bands of this many (the last band of an image may be shorter):
/// each band is filtered and deflated on its own, anywhere — on another thread, on another
/// rank — and the bands join into one image (join_png) whose bytes do not depend on where
/// they were made.
inline constexpr int kPngBandRows = 64;

struct PngBand {
  std::vector<std::uint8_t> deflated;  ///< raw deflate, ending on a flush (the image's last: its end)
  std::uint32_t adler = 1;             ///< Adler-32 of the filtered rows
  std::uint64_t raw_bytes = 0;         ///< filtered bytes the band holds
};

/// The bands of image rows [y0, y1) of an image `height` rows tall; y0 and y1 are multiples
/// of kPngBandRows (or height). `rows` points at row y0 (RGBA8, width pixels a row).
/// In parallel over the bands.
std::vector<PngBand> encode_png_bands(const std::uint8_t* rows, int width, int height, int y0, int y1,
                                      const PngOptions& options = {});

/// The PNG file of all of an image's bands, in row order.
std::vector<std::uint8_t> join_png(const std::vector<PngBand>& bands, int width, int height,
                                   const PngOptions& options = {});

/// Writes the encoded image to `path`; the error names the file.
void write_png(const std::string& path, const std::uint8_t* rgba, int width, int height,
               const PngOptions& options = {});
/// Writes an image encoded already (encode_png, join_png) to `path`; the error names the file.
void write_png_bytes(const std::string& path, const std::vector<std::uint8_t>& png);

}  // namespace strata::io
