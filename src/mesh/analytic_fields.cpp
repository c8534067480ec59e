#include "mesh/analytic_fields.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace strata::mesh {
namespace {

struct Gaussian {
  Vec3d center;
  double sigma, amplitude;
};

constexpr std::array<Gaussian, 3> kGaussians = {{
    {{0.30, 0.35, 0.40}, 0.18, 1.00},
    {{0.70, 0.60, 0.55}, 0.15, 0.80},
    {{0.45, 0.75, 0.25}, 0.12, 0.60},
}};

// Plume axes and downwelling sheets, fixed so that every run draws the same mantle.
struct Plume {
  Vec3d axis;
  double width, strength;
};
struct Sheet {
  Vec3d normal;  // the sheet lies along the great circle perpendicular to this
  Vec3d center;  // the middle of the arc the sheet covers
  double half_length, strength;
};

const std::array<Plume, 6>& plumes() {
  static const std::array<Plume, 6> p = {{
      {normalize(Vec3d{0.8, 0.2, 0.5}), 0.16, 0.35},
      {normalize(Vec3d{-0.6, 0.7, -0.2}), 0.13, 0.30},
      {normalize(Vec3d{0.1, -0.9, 0.3}), 0.15, 0.32},
      {normalize(Vec3d{-0.3, -0.2, -0.9}), 0.18, 0.38},
      {normalize(Vec3d{0.5, 0.6, -0.6}), 0.11, 0.25},
      {normalize(Vec3d{-0.9, -0.3, 0.4}), 0.12, 0.28},
  }};
  return p;
}

const std::array<Sheet, 3>& sheets() {
  static const std::array<Sheet, 3> s = {{
      {normalize(Vec3d{0.2, 0.9, 0.3}), normalize(Vec3d{0.9, -0.1, -0.3}), 0.9, 0.35},
      {normalize(Vec3d{0.7, -0.2, 0.7}), normalize(Vec3d{-0.5, 0.6, 0.4}), 0.7, 0.30},
      {normalize(Vec3d{-0.4, 0.3, 0.85}), normalize(Vec3d{0.3, 0.9, -0.2}), 0.6, 0.28},
  }};
  return s;
}

double smoothstep(double lo, double hi, double x) {
  const double t = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

}  // namespace

double gauss_field(const Vec3d& p) {
  double sum = 0;
  for (const auto& g : kGaussians) {
    const Vec3d d = p - g.center;
    sum += g.amplitude * std::exp(-dot(d, d) / (2 * g.sigma * g.sigma));
  }
  return sum;
}

double distance_field(const Vec3d& p, const Vec3d& center) { return length(p - center); }

double mantle_temperature(const Vec3d& p, double r_inner, double r_outer) {
  const double r = length(p);
  const Vec3d u = r > 0 ? p / r : Vec3d{0, 0, 1};
  const double s = std::clamp((r - r_inner) / (r_outer - r_inner), 0.0, 1.0);  // 0 at the CMB, 1 at the top
  // Well-mixed interior at 0.5 between two thermal boundary layers.
  double t = 0.5 + 0.5 * std::exp(-s / 0.06) - 0.5 * std::exp(-(1 - s) / 0.05);
  // Plumes: hot columns from the CMB, thinning and cooling as they rise, with broader heads.
  for (const auto& plume : plumes()) {
    const double angle = std::acos(std::clamp(dot(u, plume.axis), -1.0, 1.0));
    const double width = plume.width * (1 + 0.8 * smoothstep(0.55, 0.85, s));
    t += plume.strength * std::exp(-(angle * angle) / (width * width)) * (1 - 0.7 * s) * smoothstep(1.0, 0.85, s);
  }
  // Downwellings: cold sheets along great-circle arcs, sinking from the top to mid-mantle.
  for (const auto& sheet : sheets()) {
    const double off_plane = std::asin(std::clamp(dot(u, sheet.normal), -1.0, 1.0));
    const double along = std::acos(std::clamp(dot(u, sheet.center), -1.0, 1.0));
    const double arc = std::exp(-std::pow(along / sheet.half_length, 4));
    t -= sheet.strength * std::exp(-(off_plane * off_plane) / (0.05 * 0.05)) * arc * smoothstep(0.25, 0.8, s);
  }
  // A little large-scale structure so no two plumes look alike.
  t += 0.03 * std::sin(3 * u.x + 1) * std::cos(2 * u.y - 0.5) * std::sin(4 * u.z + 0.3);
  return std::clamp(t, 0.0, 1.0);
}

DataArray sample_points(const Mesh& mesh, const std::function<double(const Vec3d&)>& f) {
  std::vector<float> values(mesh.point_count());
  visit_cells(mesh, [&](const auto& source) {
    for_each(IndexRange{0, values.size()},
             [&](std::size_t i) { values[i] = static_cast<float>(f(source.point(static_cast<std::int64_t>(i)))); });
  });
  return DataArray::owned(std::move(values));
}

}  // namespace strata::mesh
