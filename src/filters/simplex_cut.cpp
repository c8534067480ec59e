#include "filters/simplex_cut.hpp"

#include <algorithm>

#include "filters/tetrahedralize.hpp"
#include "mesh/cell.hpp"

namespace strata::filters {
namespace {

using mesh::CellShape;

// Corner indices of a simplex on the positive side (distance >= 0) and on the negative side.
template <std::size_t N>
struct Sides {
  std::array<int, N> positive{}, negative{};
  int np = 0, nn = 0;
  explicit Sides(const std::array<Corner, N>& c) {
    for (int k = 0; k < static_cast<int>(N); ++k) (c[k].distance >= 0 ? positive[np++] : negative[nn++]) = k;
  }
  std::span<const int> of(bool side) const {
    return side ? std::span<const int>(positive.data(), np) : std::span<const int>(negative.data(), nn);
  }
};

}  // namespace

// Where the plane crosses edge (a, b), one end on each side. A positive end exactly on the
// plane is the crossing itself: reusing it (rather than a new point at the same place)
// keeps planes through mesh points free of slivers, and stays consistent across cells
// because it depends only on that point's distance.
Corner SimplexCutter::crossing(const Corner& a, const Corner& b) {
  const Corner& pos = a.distance >= 0 ? a : b;
  const Corner& neg = a.distance >= 0 ? b : a;
  const Vec3d ref = (a.ref + b.ref) * 0.5;
  if (pos.distance == 0) return {pos.key, 0, ref};
  const PointKey key = cut_key(pos.key, neg.key);
  cuts_.push_back(key);
  return {key, 0, ref};
}

void SimplexCutter::tetrahedron(std::array<Corner, 4> c) {
  static constexpr std::array<Vec3d, 4> kRef = {Vec3d{0, 0, 0}, Vec3d{1, 0, 0}, Vec3d{0, 1, 0}, Vec3d{0, 0, 1}};
  for (int k = 0; k < 4; ++k) c[k].ref = kRef[k];
  const Sides<4> sides(c);
  tetrahedron_side(true, c, sides.of(true), sides.of(false));
  if (keep_negative_) tetrahedron_side(false, c, sides.of(false), sides.of(true));
}

// The part of a tetrahedron on one side: itself, a small tetrahedron at a lone corner, or
// a prism (three corners on this side, or two and two).
void SimplexCutter::tetrahedron_side(bool positive, const std::array<Corner, 4>& c, std::span<const int> s,
                                     std::span<const int> o) {
  if (s.empty()) return;
  if (o.empty()) {
    std::array<Corner, 4> whole = c;
    emit(positive, CellShape::Tetra, whole);
    return;
  }
  if (s.size() == 1) {
    std::array<Corner, 4> t = {c[s[0]], crossing(c[s[0]], c[o[0]]), crossing(c[s[0]], c[o[1]]),
                               crossing(c[s[0]], c[o[2]])};
    emit(positive, CellShape::Tetra, t);
  } else if (s.size() == 3) {
    wedge(positive, {c[s[0]], c[s[1]], c[s[2]], crossing(c[s[0]], c[o[0]]), crossing(c[s[1]], c[o[0]]),
                     crossing(c[s[2]], c[o[0]])});
  } else {
    wedge(positive, {c[s[0]], crossing(c[s[0]], c[o[0]]), crossing(c[s[0]], c[o[1]]), c[s[1]],
                     crossing(c[s[1]], c[o[0]]), crossing(c[s[1]], c[o[1]])});
  }
}

void SimplexCutter::triangle(const std::array<Corner, 3>& c) {
  const Sides<3> sides(c);
  triangle_side(true, c, sides.of(true), sides.of(false));
  if (keep_negative_) triangle_side(false, c, sides.of(false), sides.of(true));
}

// The part of a triangle on one side, wound like the triangle: itself, a small triangle at
// a lone corner, or a quadrilateral.
void SimplexCutter::triangle_side(bool positive, const std::array<Corner, 3>& c, std::span<const int> s,
                                  std::span<const int> o) {
  if (s.empty()) return;
  if (o.empty()) {
    std::array<Corner, 3> whole = c;
    emit(positive, CellShape::Triangle, whole);
    return;
  }
  if (s.size() == 1) {
    const int i = s[0];
    std::array<Corner, 3> t = {c[i], crossing(c[i], c[(i + 1) % 3]), crossing(c[i], c[(i + 2) % 3])};
    emit(positive, CellShape::Triangle, t);
    return;
  }
  const int k = o[0], i = (k + 1) % 3, j = (k + 2) % 3;
  quad(positive, {c[i], c[j], crossing(c[j], c[k]), crossing(c[i], c[k])});
}

void SimplexCutter::line(const std::array<Corner, 2>& c) {
  for (const bool positive : {true, false}) {
    if (!positive && !keep_negative_) break;
    const bool first = (c[0].distance >= 0) == positive, second = (c[1].distance >= 0) == positive;
    if (!first && !second) continue;
    std::array<Corner, 2> l = c;
    if (!first) l[0] = crossing(c[0], c[1]);
    if (!second) l[1] = crossing(c[0], c[1]);
    emit(positive, CellShape::Line, l);
  }
}

// Prism (0,1,2 | 3,4,5) split like any prism, so that a neighbour sharing one of its
// quadrilaterals cuts it along the same diagonal.
void SimplexCutter::wedge(bool positive, const std::array<Corner, 6>& w) {
  mesh::CellIds ids;
  ids.shape = CellShape::Wedge;
  ids.count = 6;
  for (int k = 0; k < 6; ++k) ids.ids[k] = w[k].key;
  Tetrahedra tets;
  tetrahedralize(ids, tets);
  for (int t = 0; t < tets.count; ++t) {
    std::array<Corner, 4> c;
    for (int k = 0; k < 4; ++k) c[k] = w[tets.tets[t][k]];
    emit(positive, CellShape::Tetra, c);
  }
}

// Quadrilateral (0,1,2,3) as two triangles along the diagonal through its smallest key.
void SimplexCutter::quad(bool positive, const std::array<Corner, 4>& q) {
  const int first = std::min(q[1].key, q[3].key) < std::min(q[0].key, q[2].key) ? 1 : 0;
  for (int t = 0; t < 2; ++t) {
    std::array<Corner, 3> tri = {q[first], q[(first + t + 1) % 4], q[(first + t + 2) % 4]};
    emit(positive, CellShape::Triangle, tri);
  }
}

// Appends a piece unless two of its corners are the same point (a piece flattened by a
// corner on the plane). Tetrahedra are oriented in the parent's reference space, where the
// cut points sit at edge midpoints: the sign there is the sign for any cut position, and it
// cannot be fooled by slivers the way real coordinates can.
void SimplexCutter::emit(bool positive, CellShape shape, std::span<Corner> c) {
  for (std::size_t i = 0; i < c.size(); ++i)
    for (std::size_t j = i + 1; j < c.size(); ++j)
      if (c[i].key == c[j].key) return;
  if (shape == CellShape::Tetra && tet_volume(c[0].ref, c[1].ref, c[2].ref, c[3].ref) < 0) std::swap(c[1], c[2]);
  Piece piece;
  piece.parent = parent_;
  piece.shape = shape;
  piece.positive = positive;
  for (std::size_t k = 0; k < c.size(); ++k) piece.keys[k] = c[k].key;
  pieces_.push_back(piece);
}

}  // namespace strata::filters
