// Framebuffer: what a render produces and what compositing and encoding consume.
//
// Colour is RGBA8, rows top to bottom (DESIGN.md: origin top-left); depth is one float per
// pixel, window depth in [0, 1] with smaller nearer, and 1 (the far plane) where nothing
// was drawn. Both are plain vectors so that MPI and the encoders can use them directly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace strata::render {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
  std::uint32_t packed() const { return r | g << 8 | b << 16 | static_cast<std::uint32_t>(a) << 24; }
};

/// Parses a CSS colour name ("steelblue", case-insensitive), "#rrggbb", "#rrggbbaa" or
/// "r,g,b" with components in [0, 1] (as ParaView writes them); `what` names the option in
/// the error, which offers the nearest CSS names for a misspelt one.
Rgba8 parse_color(const std::string& text, const std::string& what);

class Framebuffer {
 public:
  Framebuffer() = default;
  /// Throws strata::Error for sizes outside 1..16384.
  Framebuffer(int width, int height);

  /// Changes the size, keeping the memory when it does not change (contents undefined).
  void resize(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width_) * height_; }

  /// Sets every pixel to `background` and every depth to 1.
  void clear(Rgba8 background);

  std::uint8_t* color() { return color_.data(); }
  const std::uint8_t* color() const { return color_.data(); }
  float* depth() { return depth_.data(); }
  const float* depth() const { return depth_.data(); }

  Rgba8 pixel(int x, int y) const;
  float depth_at(int x, int y) const { return depth_[static_cast<std::size_t>(y) * width_ + x]; }
  /// Pixels whose colour differs from `background` (the coverage of the geometry when no
  /// pixel was blended with the background).
  std::size_t count_not(Rgba8 background) const;

  /// The 2x2 box-filtered image, half the size in each direction (supersampling's resolve);
  /// depth keeps the nearest of the four samples.
  Framebuffer downsampled_2x2() const;
  /// The same into `out` (resized), without allocating when its size is already right.
  void downsample_2x2_into(Framebuffer& out) const;

  /// Writes the colour as PNG (fast settings) and the depth as raw little-endian float32,
  /// rows top to bottom.
  void write_png(const std::string& path) const;
  void write_depth(const std::string& path) const;
  /// Writes the colour as raw RGBA8 bytes, rows top to bottom.
  void write_rgba(const std::string& path) const;

 private:
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> color_;
  std::vector<float> depth_;
};

}  // namespace strata::render
