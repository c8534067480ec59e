// Font: TrueType text for annotations (scalar bar labels, axis names), through FreeType.
//
// A Font is one face at one pixel size. Glyphs are rasterized once into 8-bit coverage
// (FreeType's anti-aliased renderer) and cached; strings are laid out by advances alone
// (no kerning, no shaping), which is all that short numeric labels and titles need. Text
// is an overlay: draw() alpha-blends the glyphs' coverage into the framebuffer, so only the
// pixels a glyph covers change. FreeType stays inside font.cpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "render/framebuffer.hpp"

namespace strata::render {

/// DejaVu Sans from the Debian package fonts-dejavu-core.
inline constexpr const char* kDefaultFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

/// One rasterized glyph: coverage rows top to bottom, placed relative to the pen position
/// on the baseline (left: right of the pen, top: above the baseline).
struct Glyph {
  int width = 0, height = 0;
  int left = 0, top = 0;
  int advance = 0;  ///< pixels to the next pen position
  std::vector<std::uint8_t> coverage;  ///< width * height, 0 (empty) .. 255 (covered)
};

class Font {
 public:
  /// Loads `path` at `pixel_size` pixels per em (4..512). A missing file or one FreeType
  /// cannot read is a strata::Error naming the path (and the package for the default).
  explicit Font(int pixel_size, const std::string& path = kDefaultFontPath);
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  int pixel_size() const { return pixel_size_; }
  /// Pixels above and below the baseline that the face's letters reach (positive both).
  int ascent() const { return ascent_; }
  int descent() const { return descent_; }

  /// The glyph of a code point, rasterized on first use (a missing one is the face's
  /// ".notdef" box).
  const Glyph& glyph(char32_t code);
  /// The width of `text` (UTF-8; invalid bytes read as U+FFFD) in pixels: the sum of the
  /// advances.
  int measure(std::string_view text);
  /// Draws `text` with its pen starting at x on the baseline y, blending `color` by the
  /// coverage (times the colour's alpha); pixels outside the framebuffer are skipped.
  void draw(Framebuffer& target, std::string_view text, int x, int baseline, Rgba8 color);

 private:
  struct Face;
  std::unique_ptr<Face> face_;
  int pixel_size_ = 0, ascent_ = 0, descent_ = 0;
};

/// The code points of UTF-8 `text`; malformed sequences become U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view text);

}  // namespace strata::render
