#include "render/framebuffer.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fmt/ranges.h>

#include "core/error.hpp"
#include "core/nearest_names.hpp"
#include "core/parallel.hpp"
#include "io/png_writer.hpp"
#include "render/named_colors.hpp"

namespace strata::render {

Rgba8 parse_color(const std::string& text, const std::string& what) {
  auto bad = [&]() -> Rgba8 {
    fail("{}: '{}' is not a colour (use a CSS name such as steelblue, #rrggbb, or r,g,b with components in 0..1)", what,
         text);
  };
  // A CSS name: letters only.
  if (!text.empty() && std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isalpha(c); })) {
    if (const auto c = css_color(text)) return *c;
    const std::vector<std::string> near = nearest_names(text, css_color_names());
    if (near.empty()) fail("{}: '{}' is not a CSS colour name (or use #rrggbb, or r,g,b in 0..1)", what, text);
    fail("{}: '{}' is not a CSS colour name; did you mean '{}'?", what, text, fmt::join(near, "', '"));
  }
  if (!text.empty() && text[0] == '#') {
    if (text.size() != 7 && text.size() != 9) return bad();
    std::uint8_t c[4] = {0, 0, 0, 255};
    for (std::size_t i = 0; i < (text.size() - 1) / 2; ++i) {
      unsigned value = 0;
      const char* first = text.data() + 1 + 2 * i;
      const auto [end, ec] = std::from_chars(first, first + 2, value, 16);
      if (ec != std::errc() || end != first + 2) return bad();
      c[i] = static_cast<std::uint8_t>(value);
    }
    return {c[0], c[1], c[2], c[3]};
  }
  double v[4] = {0, 0, 0, 1};
  int n = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    if (n == 4) return bad();
    const char* first = text.data() + start;
    const char* last = text.data() + comma;
    const auto [end, ec] = std::from_chars(first, last, v[n]);
    if (first == last || ec != std::errc() || end != last || !(v[n] >= 0 && v[n] <= 1)) return bad();
    ++n;
    start = comma + 1;
  }
  if (n < 3) return bad();
  auto q = [](double x) { return static_cast<std::uint8_t>(std::lround(x * 255)); };
  return {q(v[0]), q(v[1]), q(v[2]), q(v[3])};
}

Framebuffer::Framebuffer(int width, int height) { resize(width, height); }

void Framebuffer::resize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    fail("image size {}x{} is not within 1x1 .. 16384x16384", width, height);
  width_ = width;
  height_ = height;
  color_.resize(pixel_count() * 4);
  depth_.resize(pixel_count());
}

void Framebuffer::clear(Rgba8 background) {
  const std::uint32_t packed = background.packed();
  for_each_chunk(
      IndexRange{0, pixel_count()},
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) std::memcpy(&color_[i * 4], &packed, 4);
        std::fill(depth_.begin() + begin, depth_.begin() + end, 1.0f);
      },
      1 << 16);
}

Rgba8 Framebuffer::pixel(int x, int y) const {
  const std::uint8_t* p = &color_[(static_cast<std::size_t>(y) * width_ + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

std::size_t Framebuffer::count_not(Rgba8 background) const {
  std::size_t n = 0;
  const std::uint32_t packed = background.packed();
  for (std::size_t i = 0; i < pixel_count(); ++i) {
    std::uint32_t v;
    std::memcpy(&v, &color_[i * 4], 4);
    n += v != packed;
  }
  return n;
}

Framebuffer Framebuffer::downsampled_2x2() const {
  Framebuffer out;
  downsample_2x2_into(out);
  return out;
}

void Framebuffer::downsample_2x2_into(Framebuffer& out) const {
  out.resize(std::max(1, width_ / 2), std::max(1, height_ / 2));
  for_each(
      IndexRange{0, static_cast<std::size_t>(out.height_)},
      [&](std::size_t y) {
        for (int x = 0; x < out.width_; ++x) {
          const std::size_t o = static_cast<std::size_t>(y) * out.width_ + x;
          unsigned sum[4] = {0, 0, 0, 0};
          float nearest = 1;
          for (int s = 0; s < 4; ++s) {
            const std::size_t i = (2 * y + (s >> 1)) * static_cast<std::size_t>(width_) + 2 * x + (s & 1);
            for (int c = 0; c < 4; ++c) sum[c] += color_[i * 4 + c];
            nearest = std::min(nearest, depth_[i]);
          }
          for (int c = 0; c < 4; ++c) out.color_[o * 4 + c] = static_cast<std::uint8_t>((sum[c] + 2) / 4);
          out.depth_[o] = nearest;
        }
      },
      8);
}

void Framebuffer::write_png(const std::string& path) const { io::write_png(path, color_.data(), width_, height_); }

namespace {
// Writes `bytes` bytes as they are: the raw dumps tests compare.
void write_raw(const std::string& path, const void* data, std::size_t bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "wb"), std::fclose);
  if (!file) fail("{}: cannot open for writing: {}", path, std::strerror(errno));
  if (bytes > 0 && std::fwrite(data, 1, bytes, file.get()) != bytes) fail("{}: write failed: {}", path, std::strerror(errno));
  if (std::fclose(file.release()) != 0) fail("{}: write failed: {}", path, std::strerror(errno));
}
}  // namespace

void Framebuffer::write_depth(const std::string& path) const {
  write_raw(path, depth_.data(), depth_.size() * sizeof(float));
}

void Framebuffer::write_rgba(const std::string& path) const { write_raw(path, color_.data(), color_.size()); }

}  // namespace strata::render
