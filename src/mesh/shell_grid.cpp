#include "mesh/shell_grid.hpp"

#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace strata::mesh {
namespace {

enum Corner { North = 0, South = 1, Upper0 = 2, Lower0 = 7 };

// Corners of diamond d as (top, left, bottom, right).
std::array<int, 4> diamond_corners(int d) {
  if (d < 5) return {North, Upper0 + d, Lower0 + d, Upper0 + (d + 1) % 5};
  const int k = d - 5;
  return {Upper0 + (k + 1) % 5, Lower0 + k, South, Lower0 + (k + 1) % 5};
}

}  // namespace

ShellGrid::ShellGrid(int mt, int nr, double r_inner, double r_outer)
    : mt_(mt), nr_(nr), mt2_(static_cast<std::int64_t>(mt) * mt), r_inner_(r_inner), r_outer_(r_outer) {
  if (mt < 1 || mt > 4096) fail("shell grid: mt = {} (must be 1 to 4096)", mt);
  if (nr < 1 || nr > 65536) fail("shell grid: nr = {} (must be 1 to 65536)", nr);
  if (!(r_inner > 0 && r_inner < r_outer)) fail("shell grid: radii {} and {} (need 0 < inner < outer)", r_inner, r_outer);
  const double latitude = std::atan(0.5);
  corners_[North] = {0, 0, 1};
  corners_[South] = {0, 0, -1};
  for (int k = 0; k < 5; ++k) {
    const double upper = 2 * std::numbers::pi * k / 5;
    const double lower = upper + std::numbers::pi / 5;
    corners_[Upper0 + k] = {std::cos(latitude) * std::cos(upper), std::cos(latitude) * std::sin(upper),
                            std::sin(latitude)};
    corners_[Lower0 + k] = {std::cos(latitude) * std::cos(lower), std::cos(latitude) * std::sin(lower),
                            -std::sin(latitude)};
  }
}

std::int64_t ShellGrid::lateral_id(int d, int i, int j) const {
  // Points on an edge a diamond does not own are renamed to the owning neighbour's
  // coordinates; at most three renamings reach an owner (see the header for the rule).
  for (;;) {
    if (d < 5) {
      if (i == 0 && j == 0) return 10 * mt2_;  // north pole
      if (j == 0) {                             // top-left edge: northern neighbour to the west
        d = (d + 4) % 5;
        j = i;
        i = 0;
        continue;
      }
      if (i == mt_) {  // bottom-left edge: southern diamond to the west
        d = 5 + (d + 4) % 5;
        i = 0;
        continue;
      }
    } else {
      if (i == mt_ && j == mt_) return 10 * mt2_ + 1;  // south pole
      if (j == 0) {                                     // top-left edge: northern diamond above
        d -= 5;
        j = mt_;
        continue;
      }
      if (i == mt_) {  // bottom-left edge: southern neighbour to the west
        d = 5 + (d - 5 + 4) % 5;
        i = j;
        j = mt_;
        continue;
      }
    }
    return d * mt2_ + static_cast<std::int64_t>(i) * mt_ + (j - 1);
  }
}

Vec3d ShellGrid::unit_vector(std::int64_t lateral) const {
  if (lateral == 10 * mt2_) return corners_[North];
  if (lateral == 10 * mt2_ + 1) return corners_[South];
  const int d = static_cast<int>(lateral / mt2_);
  const std::int64_t rest = lateral % mt2_;
  const double i = static_cast<double>(rest / mt_), j = static_cast<double>(rest % mt_ + 1), m = mt_;
  const auto c = diamond_corners(d);
  const Vec3d &top = corners_[c[0]], &left = corners_[c[1]], &bottom = corners_[c[2]], &right = corners_[c[3]];
  // Linear on the diamond's two flat icosahedral triangles, which meet along i + j = mt.
  const Vec3d flat = i + j <= m ? top + (left - top) * (i / m) + (right - top) * (j / m)
                                : bottom + (left - bottom) * ((m - j) / m) + (right - bottom) * ((m - i) / m);
  return normalize(flat);
}

std::array<std::int64_t, 3> ShellGrid::triangle(std::int64_t t) const {
  const int d = static_cast<int>(t / (2 * mt2_));
  const std::int64_t rest = t % (2 * mt2_);
  const std::int64_t square = rest / 2;
  const int i = static_cast<int>(square / mt_), j = static_cast<int>(square % mt_);
  if (rest % 2 == 0) return {lateral_id(d, i, j), lateral_id(d, i + 1, j), lateral_id(d, i, j + 1)};
  return {lateral_id(d, i + 1, j), lateral_id(d, i + 1, j + 1), lateral_id(d, i, j + 1)};
}

}  // namespace strata::mesh
