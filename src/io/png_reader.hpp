// PNG decoding to RGBA8, for golden-image tests and for images users hand in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace strata::io {

struct RgbaImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, rows top to bottom
};

/// Decodes any PNG (gray, palette, RGB, with or without alpha, 8 or 16 bits) to RGBA8.
/// Throws strata::Error naming `what` (a file name) when the data is not a valid PNG.
RgbaImage decode_png(const std::uint8_t* data, std::size_t size, const std::string& what = "<memory>");

/// Reads and decodes a PNG file.
RgbaImage read_png(const std::string& path);

}  // namespace strata::io
