#include "mesh/shell_locator.hpp"

#include <algorithm>
#include <cmath>

namespace strata::mesh {
namespace {

/// Vectors d_k with dot(a u0 + b u1 + c u2, d_k) = (a, b, c)[k].
std::array<Vec3d, 3> dual_basis(const Vec3d& u0, const Vec3d& u1, const Vec3d& u2) {
  const double det = dot(u0, cross(u1, u2));
  return {cross(u1, u2) / det, cross(u2, u0) / det, cross(u0, u1) / det};
}

}  // namespace

ShellLocator::ShellLocator(const ShellGrid& grid) : grid_(grid) {
  const int m = grid.mt();
  for (int d = 0; d < 10; ++d) {
    // The diamond's corners, read back from the grid (lattice corners are icosahedron vertices).
    const Vec3d top = grid.unit_vector(grid.lateral_id(d, 0, 0)), left = grid.unit_vector(grid.lateral_id(d, m, 0));
    const Vec3d right = grid.unit_vector(grid.lateral_id(d, 0, m)), bottom = grid.unit_vector(grid.lateral_id(d, m, m));
    corners_[d] = {top, left, bottom, right};
    faces_[2 * d] = {normalize(top + left + right), dual_basis(top, left, right), d, false};
    faces_[2 * d + 1] = {normalize(bottom + left + right), dual_basis(bottom, left, right), d, true};
  }
}

Vec3d ShellLocator::lattice_unit_vector(int d, int a, int b) const {
  const double i = a, j = b, m = grid_.mt();
  const auto& [top, left, bottom, right] = corners_[d];
  const Vec3d flat = i + j <= m ? top + (left - top) * (i / m) + (right - top) * (j / m)
                                : bottom + (left - bottom) * ((m - j) / m) + (right - bottom) * ((m - i) / m);
  return normalize(flat);
}

ShellLocator::LatticeTriangle ShellLocator::lattice_triangle(const Vec3d& p) const {
  int best = 0;
  double best_dot = -INFINITY;
  for (int f = 0; f < 20; ++f) {
    const double v = dot(faces_[f].normal, p);
    if (v > best_dot) best_dot = v, best = f;
  }
  if (!(best_dot > 0)) return {};
  const Face& face = faces_[best];
  // Barycentrics of the ray's crossing with the flat face: (corner, left, right).
  const double a = dot(p, face.dual[0]), b = dot(p, face.dual[1]), c = dot(p, face.dual[2]);
  const double sum = a + b + c, m = grid_.mt();
  const double bl = b / sum, br = c / sum;
  // Upper face: point = top + (left - top) i/m + (right - top) j/m; lower face:
  // bottom + (left - bottom)(m - j)/m + (right - bottom)(m - i)/m (ShellGrid::unit_vector).
  const double fi = face.lower ? m * (1 - br) : m * bl, fj = face.lower ? m * (1 - bl) : m * br;
  const int last = grid_.mt() - 1;
  const int i = std::clamp(static_cast<int>(std::floor(fi)), 0, last);
  const int j = std::clamp(static_cast<int>(std::floor(fj)), 0, last);
  const bool odd = (fi - i) + (fj - j) > 1;
  const std::int64_t mt = grid_.mt();
  return {face.diamond * 2 * mt * mt + 2 * (static_cast<std::int64_t>(i) * mt + j) + (odd ? 1 : 0), face.diamond, i, j,
          odd};
}

bool ShellLocator::locate(const Vec3d& p, Location& out) const {
  out.cell = -1;
  if (!std::isfinite(p.x + p.y + p.z)) return false;
  const LatticeTriangle lt = lattice_triangle(p);
  const std::int64_t t = lt.id;
  if (t < 0) return false;
  const auto tri = grid_.triangle(t);
  // The corners in ShellGrid::triangle's order, straight from the lattice coordinates.
  const int d = lt.diamond, i = lt.i, j = lt.j;
  const Vec3d u0 = lt.odd ? lattice_unit_vector(d, i + 1, j) : lattice_unit_vector(d, i, j);
  const Vec3d u1 = lt.odd ? lattice_unit_vector(d, i + 1, j + 1) : lattice_unit_vector(d, i + 1, j);
  const Vec3d u2 = lattice_unit_vector(d, i, j + 1);
  const auto dual = dual_basis(u0, u1, u2);
  const double a = dot(p, dual[0]), b = dot(p, dual[1]), c = dot(p, dual[2]);
  const double s = a + b + c;  // the prism radius of p
  const double r0 = grid_.r_inner(), r1 = grid_.r_outer();
  constexpr double kSlack = 1e-12;
  if (!(s >= r0 * (1 - kSlack) && s <= r1 * (1 + kSlack))) return false;
  const int nr = grid_.nr();
  const int layer = std::clamp(static_cast<int>(std::floor((s - r0) / (r1 - r0) * nr)), 0, nr - 1);
  const double lo = grid_.radius(layer), hi = grid_.radius(layer + 1);
  const double zeta = std::clamp((s - lo) / (hi - lo), 0.0, 1.0);
  const double w0 = a / s, w1 = b / s, w2 = c / s;
  out.cell = t * nr + layer;
  out.count = 6;
  // The ids ShellGrid::get gives (triangle listed as 0, 2, 1 at each level), from `tri` at hand.
  const std::int64_t stride = nr + 1;
  out.ids = {tri[0] * stride + layer,
             tri[2] * stride + layer,
             tri[1] * stride + layer,
             tri[0] * stride + layer + 1,
             tri[2] * stride + layer + 1,
             tri[1] * stride + layer + 1,
             0,
             0};
  out.weights = {w0 * (1 - zeta), w2 * (1 - zeta), w1 * (1 - zeta), w0 * zeta, w2 * zeta, w1 * zeta, 0, 0};
  return true;
}

}  // namespace strata::mesh
