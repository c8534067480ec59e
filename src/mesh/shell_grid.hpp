// ShellGrid: TERRA's icosahedral spherical shell, with all connectivity computed from indices.
//
// The icosahedron's 20 faces pair into 10 diamonds (5 around the north pole, 5 around the
// south pole). Each diamond is an (mt+1) x (mt+1) lattice of points (i, j): i runs from the
// diamond's top corner towards its left corner, j towards its right corner; points are
// placed by linear interpolation on the flat icosahedral faces and projected to the sphere.
// Neighbouring diamonds share their edge points, so a spherical layer has 10 mt^2 + 2 unique
// points: diamond d owns the points i in [0, mt), j in [1, mt] (id d mt^2 + i mt + j - 1),
// and the two poles come last. There are nr + 1 layers of radii evenly spaced from r_inner
// to r_outer; point ids run radially fastest: id = lateral * (nr + 1) + layer.
//
// Each lattice square (i, j) splits into two triangles along the diagonal parallel to the
// diamond's own icosahedral edge, giving 20 mt^2 triangles per layer; extruded between two
// radii they become triangular prisms (VTK wedges), 20 mt^2 nr cells, again radially fastest:
// cell = triangle * nr + layer. Nothing but a few numbers is stored.
#pragma once

#include <array>

#include "mesh/cell.hpp"

namespace strata::mesh {

class ShellGrid {
 public:
  ShellGrid() = default;
  /// mt >= 1 lateral intervals per diamond edge, nr >= 1 radial layers, 0 < r_inner < r_outer.
  ShellGrid(int mt, int nr, double r_inner, double r_outer);

  int mt() const { return mt_; }
  int nr() const { return nr_; }
  double r_inner() const { return r_inner_; }
  double r_outer() const { return r_outer_; }

  std::int64_t lateral_point_count() const { return 10 * mt2_ + 2; }
  std::int64_t lateral_triangle_count() const { return 20 * mt2_; }
  std::size_t point_count() const { return static_cast<std::size_t>(lateral_point_count() * (nr_ + 1)); }
  std::size_t cell_count() const { return static_cast<std::size_t>(lateral_triangle_count() * nr_); }

  double radius(int layer) const { return r_inner_ + (r_outer_ - r_inner_) * layer / nr_; }

  /// Lateral id of lattice point (i, j) of diamond d, for any i, j in [0, mt].
  std::int64_t lateral_id(int diamond, int i, int j) const;
  /// Unit vector of a lateral point.
  Vec3d unit_vector(std::int64_t lateral) const;
  /// The three lateral points of lateral triangle t, counter-clockwise seen from outside.
  std::array<std::int64_t, 3> triangle(std::int64_t t) const;

  CellShape shape(std::size_t) const { return CellShape::Wedge; }

  void get(std::size_t cell, CellIds& out) const {
    const auto c = static_cast<std::int64_t>(cell);
    const std::int64_t layer = c % nr_;
    const auto tri = triangle(c / nr_);
    const std::int64_t stride = nr_ + 1;
    // VTK wedges want the bottom triangle's normal pointing away from the top one, so the
    // inner triangle is listed clockwise seen from outside.
    out.shape = CellShape::Wedge;
    out.count = 6;
    out.ids = {tri[0] * stride + layer,     tri[2] * stride + layer,     tri[1] * stride + layer,
               tri[0] * stride + layer + 1, tri[2] * stride + layer + 1, tri[1] * stride + layer + 1};
  }

  Vec3d point(std::int64_t id) const {
    const std::int64_t stride = nr_ + 1;
    return unit_vector(id / stride) * radius(static_cast<int>(id % stride));
  }

  template <class F>
  decltype(auto) visit_cells(F&& f) const {
    return f(*this);
  }

 private:
  int mt_ = 1, nr_ = 1;
  std::int64_t mt2_ = 1;
  double r_inner_ = 0.55, r_outer_ = 1.0;
  std::array<Vec3d, 12> corners_{};  // icosahedron vertices: N, S, U0..U4, L0..L4
};

}  // namespace strata::mesh
