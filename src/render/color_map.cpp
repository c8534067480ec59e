#include "render/color_map.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/nearest_names.hpp"
#include "io/file_buffer.hpp"
#include "render/color_map_presets.hpp"

namespace strata::render {
namespace {

struct Rgb8 {
  double t;
  int r, g, b;
};

std::vector<ColorPoint> from_rgb8(std::initializer_list<Rgb8> list) {
  std::vector<ColorPoint> out;
  for (const auto& p : list) out.push_back({p.t, p.r / 255.0, p.g / 255.0, p.b / 255.0, 1});
  return out;
}

// Matplotlib's viridis at 17 evenly spaced positions.
std::vector<ColorPoint> viridis() {
  return from_rgb8({{0.0, 68, 1, 84},
                    {0.0625, 72, 24, 106},
                    {0.125, 71, 45, 123},
                    {0.1875, 66, 64, 134},
                    {0.25, 59, 82, 139},
                    {0.3125, 51, 99, 141},
                    {0.375, 44, 114, 142},
                    {0.4375, 38, 130, 142},
                    {0.5, 33, 145, 140},
                    {0.5625, 31, 160, 136},
                    {0.625, 40, 174, 128},
                    {0.6875, 63, 188, 115},
                    {0.75, 94, 201, 98},
                    {0.8125, 132, 212, 75},
                    {0.875, 173, 220, 48},
                    {0.9375, 216, 226, 25},
                    {1.0, 253, 231, 37}});
}

// Moreland's cool-warm diverging map, sampled at 33 positions (his table), so that linear
// RGB interpolation between them stays within a unit of the Msh-space original.
std::vector<ColorPoint> cool_warm() {
  return from_rgb8({{0.0, 59, 76, 192},     {0.03125, 68, 90, 204},   {0.0625, 77, 104, 215},  {0.09375, 87, 117, 225},
                    {0.125, 98, 130, 234},  {0.15625, 108, 142, 241}, {0.1875, 119, 154, 247}, {0.21875, 130, 165, 251},
                    {0.25, 141, 176, 254},  {0.28125, 152, 185, 255}, {0.3125, 163, 194, 255}, {0.34375, 174, 201, 253},
                    {0.375, 184, 208, 249}, {0.40625, 194, 213, 244}, {0.4375, 204, 217, 238}, {0.46875, 213, 219, 230},
                    {0.5, 221, 221, 221},   {0.53125, 229, 216, 209}, {0.5625, 236, 211, 197}, {0.59375, 241, 204, 185},
                    {0.625, 245, 196, 173}, {0.65625, 247, 187, 160}, {0.6875, 247, 177, 148}, {0.71875, 247, 166, 135},
                    {0.75, 244, 154, 123},  {0.78125, 241, 141, 111}, {0.8125, 236, 127, 99},  {0.84375, 229, 112, 88},
                    {0.875, 222, 96, 77},   {0.90625, 213, 80, 66},   {0.9375, 203, 62, 56},   {0.96875, 192, 40, 47},
                    {1.0, 180, 4, 38}});
}

// Google's turbo, from its published degree-5 polynomial fit, sampled at 33 positions.
std::vector<ColorPoint> turbo() {
  auto poly = [](double x, const double(&c)[6]) {
    return std::clamp(c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5])))), 0.0, 1.0);
  };
  static constexpr double kr[6] = {0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943};
  static constexpr double kg[6] = {0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604};
  static constexpr double kb[6] = {0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973};
  std::vector<ColorPoint> out;
  for (int i = 0; i <= 32; ++i) {
    const double x = i / 32.0;
    out.push_back({x, poly(x, kr), poly(x, kg), poly(x, kb), 1});
  }
  return out;
}

// ParaView's "Blue to Red Rainbow": hue from 240 to 0 degrees at full saturation and value.
std::vector<ColorPoint> blue_to_red() {
  return from_rgb8({{0.0, 0, 0, 255},
                    {0.125, 0, 128, 255},
                    {0.25, 0, 255, 255},
                    {0.375, 0, 255, 128},
                    {0.5, 0, 255, 0},
                    {0.625, 128, 255, 0},
                    {0.75, 255, 255, 0},
                    {0.875, 255, 128, 0},
                    {1.0, 255, 0, 0}});
}

double number_at(const nlohmann::json& list, std::size_t i, const std::string& what, const std::string& key) {
  const auto& v = list[i];
  if (!v.is_number()) fail("{}: {}[{}] is not a number", what, key, i);
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail("{}: {}[{}] is not finite", what, key, i);
  return x;
}

}  // namespace

ColorMap::ColorMap(std::string name, std::vector<ColorPoint> points)
    : name_(std::move(name)), points_(std::move(points)) {
  if (points_.empty()) fail("color map '{}' has no control points", name_);
  for (const auto& p : points_)
    for (double v : {p.t, p.r, p.g, p.b, p.opacity})
      if (!(v >= 0 && v <= 1)) fail("color map '{}': control point value {} is not in [0, 1]", name_, v);
  std::stable_sort(points_.begin(), points_.end(), [](const auto& a, const auto& b) { return a.t < b.t; });
}

namespace {

/// A built-in map's canonical name and how to make it; the names that reach it (strata's,
/// ParaView's preset names, older ParaView's "(matplotlib)" ones) are matched case-insensitively.
struct BuiltinMap {
  const char* name;
  std::vector<const char*> aliases;
  std::vector<ColorPoint> (*points)();
};

std::vector<ColorPoint> grayscale() { return {{0, 0, 0, 0, 1}, {1, 1, 1, 1, 1}}; }

template <PresetMap M>
std::vector<ColorPoint> preset() {
  return paraview_preset_points(M);
}

const std::vector<BuiltinMap>& builtin_maps() {
  static const std::vector<BuiltinMap> maps = {
      {"viridis", {"Viridis (matplotlib)", "Viridis"}, viridis},
      {"cool-warm", {"coolwarm", "Cool to Warm"}, cool_warm},
      {"turbo", {"Turbo"}, turbo},
      {"grayscale", {"gray", "grey", "Grayscale", "Greyscale"}, grayscale},
      {"blue-to-red", {"rainbow", "Blue to Red Rainbow"}, blue_to_red},
      {"jet", {"Jet"}, preset<PresetMap::Jet>},
      {"rainbow-uniform", {"Rainbow Uniform"}, preset<PresetMap::RainbowUniform>},
      {"black-body", {"Black-Body Radiation", "Black Body Radiation"}, preset<PresetMap::BlackBody>},
      {"inferno", {"Inferno (matplotlib)", "Inferno"}, preset<PresetMap::Inferno>},
      {"plasma", {"Plasma (matplotlib)", "Plasma"}, preset<PresetMap::Plasma>},
      {"rainbow-desaturated", {"Rainbow Desaturated"}, preset<PresetMap::RainbowDesaturated>},
      {"x-ray", {"X Ray"}, preset<PresetMap::XRay>},
      {"blue-orange", {"Blue Orange (divergent)"}, preset<PresetMap::BlueOrange>},
  };
  return maps;
}

bool same_name(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](unsigned char x, unsigned char y) {
           return std::tolower(x) == std::tolower(y);
         });
}

}  // namespace

std::vector<std::string> ColorMap::builtin_names() {
  std::vector<std::string> names;
  for (const BuiltinMap& m : builtin_maps()) names.emplace_back(m.name);
  return names;
}

std::vector<std::string> ColorMap::accepted_names() {
  std::vector<std::string> names;
  for (const BuiltinMap& m : builtin_maps()) {
    names.emplace_back(m.name);
    for (const char* a : m.aliases) names.emplace_back(a);
  }
  return names;
}

ColorMap ColorMap::builtin(std::string_view name) {
  for (const BuiltinMap& m : builtin_maps()) {
    bool match = same_name(name, m.name);
    for (const char* a : m.aliases) match |= same_name(name, a);
    if (match) return {m.name, m.points()};
  }
  const std::vector<std::string> near = nearest_names(name, accepted_names());
  if (!near.empty())
    fail("unknown color map '{}'; did you mean {}? (built-ins: {}; ParaView's preset names; or a ParaView .json file)",
         name, fmt::format("'{}'", fmt::join(near, "', '")), fmt::join(builtin_names(), ", "));
  fail("unknown color map '{}' (built-ins: {}; ParaView's preset names; or a ParaView .json file)", name,
       fmt::join(builtin_names(), ", "));
}

ColorMap ColorMap::from_paraview_json(std::string_view text, const std::string& what, std::string_view name) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    fail("{}: not valid JSON: {}", what, e.what());
  }
  // ParaView exports a list of maps; a single object is accepted too.
  if (doc.is_object()) doc = nlohmann::json::array({doc});
  if (!doc.is_array() || doc.empty())
    fail("{}: expected a list of color maps ([{{\"Name\": ..., \"RGBPoints\": [...]}}])", what);
  const nlohmann::json* chosen = nullptr;
  std::vector<std::string> names;
  for (const auto& entry : doc) {
    if (!entry.is_object()) fail("{}: every color map must be a JSON object", what);
    const std::string entry_name =
        entry.contains("Name") && entry["Name"].is_string() ? entry["Name"].get<std::string>() : "";
    names.push_back(entry_name);
    if (!chosen && (name.empty() || entry_name == name)) chosen = &entry;
  }
  if (!chosen) fail("{}: no color map named '{}' (present: {})", what, name, fmt::join(names, ", "));
  const auto& map = *chosen;
  const std::string label = map.contains("Name") && map["Name"].is_string() ? map["Name"].get<std::string>() : what;
  if (!map.contains("RGBPoints")) fail("{}: color map '{}' has no \"RGBPoints\"", what, label);
  const auto& rgb = map["RGBPoints"];
  if (!rgb.is_array() || rgb.empty() || rgb.size() % 4 != 0)
    fail("{}: \"RGBPoints\" of '{}' must be a list of x, r, g, b quadruples (it has {} numbers)", what, label,
         rgb.is_array() ? rgb.size() : 0);
  std::vector<ColorPoint> points;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < rgb.size(); i += 4) {
    ColorPoint p{number_at(rgb, i, what, "RGBPoints"), number_at(rgb, i + 1, what, "RGBPoints"),
                 number_at(rgb, i + 2, what, "RGBPoints"), number_at(rgb, i + 3, what, "RGBPoints"), 1};
    for (double c : {p.r, p.g, p.b})
      if (c < 0 || c > 1) fail("{}: RGBPoints[{}] colour component {} is not in [0, 1]", what, i, c);
    if (!points.empty() && p.t < points.back().t)
      fail("{}: RGBPoints[{}]: x values must not decrease ({} after {})", what, i, p.t, points.back().t);
    lo = std::min(lo, p.t);
    hi = std::max(hi, p.t);
    points.push_back(p);
  }
  const double span = hi > lo ? hi - lo : 1;
  for (auto& p : points) p.t = (p.t - lo) / span;
  // Opacity ("Points": x, opacity, midpoint, sharpness) is sampled at the colour points.
  if (map.contains("Points") && map["Points"].is_array() && map["Points"].size() >= 4) {
    const auto& o = map["Points"];
    if (o.size() % 4 != 0)
      fail("{}: \"Points\" of '{}' must be x, opacity, midpoint, sharpness quadruples", what, label);
    std::vector<std::pair<double, double>> opacity;
    for (std::size_t i = 0; i < o.size(); i += 4)
      opacity.emplace_back((number_at(o, i, what, "Points") - lo) / span,
                           std::clamp(number_at(o, i + 1, what, "Points"), 0.0, 1.0));
    for (auto& p : points) {
      auto it =
          std::lower_bound(opacity.begin(), opacity.end(), p.t, [](const auto& a, double t) { return a.first < t; });
      if (it == opacity.begin())
        p.opacity = it->second;
      else if (it == opacity.end())
        p.opacity = opacity.back().second;
      else {
        const auto& a = *(it - 1);
        const double f = it->first > a.first ? (p.t - a.first) / (it->first - a.first) : 0;
        p.opacity = a.second + f * (it->second - a.second);
      }
    }
  }
  return {label, std::move(points)};
}

ColorMap ColorMap::load_paraview_json(const std::string& path, std::string_view name) {
  const auto file = io::FileBuffer::read(path);
  return from_paraview_json(file->text(), path, name);
}

ColorMap ColorMap::from_name_or_file(const std::string& spec) {
  if (spec.size() > 5 && spec.ends_with(".json")) return load_paraview_json(spec);
  return builtin(spec);
}

ColorPoint ColorMap::at(double t) const {
  if (points_.empty()) return {t, 1, 1, 1, 1};
  if (!(t > points_.front().t)) return points_.front();
  if (t >= points_.back().t) return points_.back();
  auto it = std::upper_bound(points_.begin(), points_.end(), t, [](double v, const auto& p) { return v < p.t; });
  const ColorPoint& a = *(it - 1);
  const ColorPoint& b = *it;
  const double f = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0;
  return {t, a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b),
          a.opacity + f * (b.opacity - a.opacity)};
}

std::uint32_t pack_rgba(double r, double g, double b, double a) {
  auto q = [](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)); };
  return q(r) | q(g) << 8 | q(b) << 16 | q(a) << 24;
}

ColorLut::ColorLut(const ColorMap& map, double lo, double hi) {
  if (!std::isfinite(lo)) lo = 0;
  if (!std::isfinite(hi) || !(hi > lo)) hi = lo + (lo != 0 ? std::abs(lo) * 1e-6 : 1e-6);
  lo_ = static_cast<float>(lo);
  hi_ = static_cast<float>(hi);
  // Entry i holds the colour at the centre of its bin, so bands are centred on their values.
  for (int i = 0; i < kSize; ++i) {
    const ColorPoint c = map.at((i + 0.5) / kSize);
    table_[i] = pack_rgba(c.r, c.g, c.b, c.opacity);
  }
  // Endpoints exactly: lo maps to the first control point, hi to the last.
  const ColorPoint first = map.at(0), last = map.at(1);
  table_[0] = pack_rgba(first.r, first.g, first.b, first.opacity);
  table_[kSize - 1] = pack_rgba(last.r, last.g, last.b, last.opacity);
  scale_ = static_cast<float>(kSize / (hi - lo));
}

}  // namespace strata::render
