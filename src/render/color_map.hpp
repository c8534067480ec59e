// Color maps (transfer functions): piecewise-linear colour and opacity over a scalar range.
//
// A map is a list of control points over normalised positions t in [0, 1] (ParaView keeps
// its maps the same way and rescales them to the data range), plus the range [lo, hi] it
// is applied over. Rendering looks scalars up per pixel in a Lut of a few thousand entries,
// which costs a multiply and a load, so colour bands stay sharp however large the triangles.
// Colours are interpolated in linear RGB between control points (ParaView's "RGB" space);
// the built-ins are sampled densely enough that this matches their published look.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace strata::render {

struct ColorPoint {
  double t;            ///< position in [0, 1] (normalised scalar)
  double r, g, b;      ///< in [0, 1]
  double opacity = 1;  ///< in [0, 1]
};

class ColorMap {
 public:
  ColorMap() = default;
  /// Control points with increasing t (sorted here); at least one. Throws strata::Error
  /// for values outside [0, 1] or non-finite ones.
  ColorMap(std::string name, std::vector<ColorPoint> points);

  /// A built-in map: "viridis", "cool-warm" (Moreland's), "turbo", "grayscale" (or "gray"),
  /// "blue-to-red" (ParaView's "Blue to Red Rainbow", HSV hue 240 to 0), "jet",
  /// "rainbow-uniform", "black-body", "inferno", "plasma", "rainbow-desaturated", "x-ray",
  /// "blue-orange"; or any of them by ParaView's preset name ("Cool to Warm", "Viridis
  /// (matplotlib)", "Black-Body Radiation", ...). Names match case-insensitively. Throws
  /// strata::Error naming the nearest names for an unknown one.
  static ColorMap builtin(std::string_view name);
  /// Canonical names of the built-ins.
  static std::vector<std::string> builtin_names();
  /// Every name builtin() accepts (canonical names and ParaView's).
  static std::vector<std::string> accepted_names();
  /// The first map in a ParaView color-map JSON export (`[{"Name": …, "RGBPoints": [x, r, g,
  /// b, …]}]`, optionally with "Points" [x, opacity, mid, sharpness, …] for opacity), or
  /// the one called `name` when given. RGBPoints are rescaled from their own x range to
  /// [0, 1]. Errors name the file and the key.
  static ColorMap from_paraview_json(std::string_view text, const std::string& what, std::string_view name = "");
  static ColorMap load_paraview_json(const std::string& path, std::string_view name = "");
  /// A built-in name, or a path ending in .json to load.
  static ColorMap from_name_or_file(const std::string& spec);

  const std::string& name() const { return name_; }
  const std::vector<ColorPoint>& points() const { return points_; }

  /// The colour at normalised position t (clamped to [0, 1]).
  ColorPoint at(double t) const;

 private:
  std::string name_;
  std::vector<ColorPoint> points_;
};

/// A sampled map over a scalar range: lookup(s) is a few instructions.
class ColorLut {
 public:
  static constexpr int kSize = 2048;

  ColorLut() = default;
  /// Samples `map` over [lo, hi]; an empty or inverted range is widened around lo.
  ColorLut(const ColorMap& map, double lo, double hi);

  /// RGBA8 packed as r | g << 8 | b << 16 | a << 24 (little-endian RGBA bytes).
  std::uint32_t lookup(float s) const {
    float u = (s - lo_) * scale_;
    // NaN compares false everywhere and lands on the NaN colour.
    if (!(u >= 0)) return u < 0 ? table_[0] : nan_color_;
    if (u > kSize - 1) u = kSize - 1;
    return table_[static_cast<int>(u)];
  }
  float lo() const { return lo_; }
  float hi() const { return hi_; }

 private:
  std::array<std::uint32_t, kSize> table_{};
  float lo_ = 0, hi_ = 1, scale_ = kSize - 1;
  std::uint32_t nan_color_ = 0xff808080u;  // mid gray, opaque
};

/// Packs a colour in [0, 1] to RGBA8 (r | g << 8 | b << 16 | a << 24), rounding.
std::uint32_t pack_rgba(double r, double g, double b, double a = 1);

}  // namespace strata::render
