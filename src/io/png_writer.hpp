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

/// Writes the encoded image to `path`; the error names the file.
void write_png(const std::string& path, const std::uint8_t* rgba, int width, int height,
               const PngOptions& options = {});

}  // namespace strata::io
