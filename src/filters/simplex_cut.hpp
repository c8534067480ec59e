// Cutting one tetrahedron, triangle or line by a plane into the simplices on either side
// (the case tables of the exact clip, see plane_split.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::filters {

/// A point of the split mesh: an input point or cell centre (its id, below 2^31), or the
/// new point on the edge between two of them (kCutKey | a << 31 | b, a < b). Keys sort like
/// the ids the points end up with, which is what the smallest-id diagonal rule needs.
using PointKey = std::int64_t;
inline constexpr PointKey kCutKey = PointKey{1} << 62;
inline PointKey cut_key(PointKey a, PointKey b) {
  if (a > b) std::swap(a, b);
  return kCutKey | a << 31 | b;
}
inline bool is_cut(PointKey key) { return key >= kCutKey; }
inline PointKey cut_first(PointKey key) { return (key >> 31) & 0x7fffffff; }
inline PointKey cut_second(PointKey key) { return key & 0x7fffffff; }

/// A corner of a simplex: its key, its signed distance to the plane (>= 0 is the positive
/// side) and, for tetrahedra, its place in the parent's reference tetrahedron.
struct Corner {
  PointKey key = 0;
  double distance = 0;
  Vec3d ref{};
};

/// One output simplex, in the orientation of its parent.
struct Piece {
  std::array<PointKey, 4> keys{};
  std::uint32_t parent = 0;  ///< the input cell it comes from
  mesh::CellShape shape = mesh::CellShape::Tetra;
  bool positive = true;
};

class SimplexCutter {
 public:
  /// Pieces are appended to `pieces`, and the keys of the cut points they use to `cuts`
  /// (with repeats). Negative-side pieces are made only when `keep_negative`.
  SimplexCutter(std::vector<Piece>& pieces, std::vector<PointKey>& cuts, bool keep_negative)
      : pieces_(pieces), cuts_(cuts), keep_negative_(keep_negative) {}

  void set_parent(std::uint32_t cell) { parent_ = cell; }
  /// A positively oriented tetrahedron (its refs are set here).
  void tetrahedron(std::array<Corner, 4> c);
  void triangle(const std::array<Corner, 3>& c);
  void line(const std::array<Corner, 2>& c);

 private:
  Corner crossing(const Corner& a, const Corner& b);
  void tetrahedron_side(bool positive, const std::array<Corner, 4>& c, std::span<const int> side,
                        std::span<const int> other);
  void triangle_side(bool positive, const std::array<Corner, 3>& c, std::span<const int> side,
                     std::span<const int> other);
  void wedge(bool positive, const std::array<Corner, 6>& w);
  void quad(bool positive, const std::array<Corner, 4>& q);
  void emit(bool positive, mesh::CellShape shape, std::span<Corner> c);

  std::vector<Piece>& pieces_;
  std::vector<PointKey>& cuts_;
  bool keep_negative_;
  std::uint32_t parent_ = 0;
};

}  // namespace strata::filters
