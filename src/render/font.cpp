#include "render/font.hpp"

#include <algorithm>
#include <filesystem>
#include <unordered_map>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "core/error.hpp"
#include "render/overlay.hpp"

namespace strata::render {

struct Font::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::string path;
  std::unordered_map<char32_t, Glyph> cache;

  ~Face() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

std::string missing_hint(const std::string& path) {
  return path == kDefaultFontPath ? " (install the Debian package fonts-dejavu-core)" : "";
}

}  // namespace

Font::Font(int pixel_size, const std::string& path) : face_(std::make_unique<Face>()), pixel_size_(pixel_size) {
  if (pixel_size < 4 || pixel_size > 512) fail("font {}: pixel size {} is not in 4..512", path, pixel_size);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("font {}: no such file{}", path, missing_hint(path));
  face_->path = path;
  if (FT_Init_FreeType(&face_->library) != 0) fail("font {}: FreeType failed to initialise", path);
  if (const FT_Error e = FT_New_Face(face_->library, path.c_str(), 0, &face_->face); e != 0)
    fail("font {}: FreeType cannot read it (error {}){}", path, e, missing_hint(path));
  if (FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(pixel_size)) != 0)
    fail("font {}: cannot be scaled to {} pixels", path, pixel_size);
  // 26.6 fixed point; descender is negative in FreeType's convention.
  ascent_ = static_cast<int>((face_->face->size->metrics.ascender + 63) >> 6);
  descent_ = static_cast<int>((-face_->face->size->metrics.descender + 63) >> 6);
}

Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

const Glyph& Font::glyph(char32_t code) {
  auto found = face_->cache.find(code);
  if (found != face_->cache.end()) return found->second;
  FT_Face face = face_->face;
  const FT_UInt index = FT_Get_Char_Index(face, code);
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER) != 0 && FT_Load_Glyph(face, 0, FT_LOAD_RENDER) != 0)
    fail("font {}: cannot render U+{:04X}", face_->path, static_cast<std::uint32_t>(code));
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  Glyph g;
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
  if (bitmap.pixel_mode == FT_PIXEL_MODE_GRAY && bitmap.buffer) {
    g.width = static_cast<int>(bitmap.width);
    g.height = static_cast<int>(bitmap.rows);
    g.coverage.resize(static_cast<std::size_t>(g.width) * g.height);
    // The pitch may be negative (bottom-up rows); address each row through it.
    for (int y = 0; y < g.height; ++y) {
      const unsigned char* row = bitmap.buffer + static_cast<std::ptrdiff_t>(y) * bitmap.pitch;
      std::copy(row, row + g.width, g.coverage.begin() + static_cast<std::ptrdiff_t>(y) * g.width);
    }
  }
  return face_->cache.emplace(code, std::move(g)).first->second;
}

int Font::measure(std::string_view text) {
  int width = 0;
  for (char32_t c : decode_utf8(text)) width += glyph(c).advance;
  return width;
}

void Font::draw(Framebuffer& target, std::string_view text, int x, int baseline, Rgba8 color) {
  for (char32_t c : decode_utf8(text)) {
    const Glyph& g = glyph(c);
    for (int y = 0; y < g.height; ++y)
      for (int i = 0; i < g.width; ++i) {
        const int coverage = g.coverage[static_cast<std::size_t>(y) * g.width + i];
        if (coverage > 0) blend_pixel(target, x + g.left + i, baseline - g.top + y, color, coverage);
      }
    x += g.advance;
  }
}

std::vector<char32_t> decode_utf8(std::string_view text) {
  std::vector<char32_t> out;
  out.reserve(text.size());
  constexpr char32_t kReplacement = 0xFFFD;
  for (std::size_t i = 0; i < text.size();) {
    const auto b = static_cast<unsigned char>(text[i]);
    const int extra = b < 0x80 ? 0 : (b >> 5) == 0x6 ? 1 : (b >> 4) == 0xE ? 2 : (b >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + extra >= text.size()) {
      out.push_back(kReplacement);
      ++i;
      continue;
    }
    char32_t c = extra == 0 ? b : b & (0x3F >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      ok &= (next & 0xC0) == 0x80;
      c = (c << 6) | (next & 0x3F);
    }
    // Overlong forms, surrogates and values past U+10FFFF are malformed too.
    static constexpr char32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    ok &= c >= kMin[extra] && c <= 0x10FFFF && !(c >= 0xD800 && c <= 0xDFFF);
    out.push_back(ok ? c : kReplacement);
    i += ok ? extra + 1 : 1;
  }
  return out;
}

}  // namespace strata::render
