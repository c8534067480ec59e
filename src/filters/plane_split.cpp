#include "filters/plane_split.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <tbb/parallel_sort.h>

#include "filters/cell_subset.hpp"
#include "filters/simplex_cut.hpp"
#include "filters/tetrahedralize.hpp"

namespace strata::filters {
namespace {

using mesh::CellIds;
using mesh::CellShape;

enum : std::uint8_t { kPositive = 1, kNegative = 2, kCut = 3 };
constexpr std::size_t kCutChunk = 4096;  // cut cells per work item; fixed so the output order is too
constexpr std::size_t kMaxPoints = 0x3fffffff;

// Centres of the cut hexahedra (the only cells whose tetrahedra need one), numbered in
// cut-list order; they become points right after the input's.
struct Centres {
  std::vector<std::int32_t> of_cut;  // per cut cell: its centre, or -1
  std::vector<std::uint32_t> cell;
  std::vector<std::array<std::uint32_t, 8>> corners;  // the hexahedron's point ids
  std::vector<Vec3d> position;
  std::vector<double> distance;
};

// A new point on the edge (a, b) of the output's own point ids: (1 - t) a + t b.
struct Lerp {
  std::uint32_t a, b;
  double t;
};

template <class Source>
class Splitter {
 public:
  Splitter(const Source& source, const Plane& plane, bool keep_negative)
      : source_(source), plane_(plane), keep_negative_(keep_negative), npoints_(source.point_count()) {}

  PlaneSplit run(const mesh::Mesh& input, std::span<const std::uint32_t> origin, std::span<const std::uint8_t> inside);

 private:
  void measure() {
    distance_.resize(npoints_);
    for_each(IndexRange{0, npoints_},
             [&](std::size_t p) { distance_[p] = plane_.distance(source_.point(static_cast<std::int64_t>(p))); });
    cls_.resize(source_.cell_count());
    for_each(IndexRange{0, cls_.size()}, [&](std::size_t c) {
      CellIds ids;
      source_.get(c, ids);
      bool pos = false, neg = false;
      for (int k = 0; k < ids.count; ++k) (distance_[static_cast<std::size_t>(ids.ids[k])] >= 0 ? pos : neg) = true;
      cls_[c] = pos && neg ? kCut : (pos ? kPositive : kNegative);
    });
    cut_ = select_indices(cls_.size(), [&](std::size_t c) { return cls_[c] == kCut; });
  }

  void make_centres() {
    const auto hexes =
        select_indices(cut_.size(), [&](std::size_t j) { return source_.shape(cut_[j]) == CellShape::Hexahedron; });
    centres_.of_cut.assign(cut_.size(), -1);
    centres_.cell.resize(hexes.size());
    centres_.corners.resize(hexes.size());
    centres_.position.resize(hexes.size());
    centres_.distance.resize(hexes.size());
    for_each(IndexRange{0, hexes.size()}, [&](std::size_t i) {
      centres_.of_cut[hexes[i]] = static_cast<std::int32_t>(i);
      centres_.cell[i] = cut_[hexes[i]];
      CellIds ids;
      source_.get(cut_[hexes[i]], ids);
      Vec3d sum{};
      for (int k = 0; k < ids.count; ++k) {
        centres_.corners[i][static_cast<std::size_t>(k)] = static_cast<std::uint32_t>(ids.ids[k]);
        sum += source_.point(ids.ids[k]);
      }
      centres_.position[i] = sum / static_cast<double>(ids.count);
      centres_.distance[i] = plane_.distance(centres_.position[i]);
    });
  }

  // Cuts one cell into its pieces.
  void split_cell(std::size_t j, SimplexCutter& cutter) const {
    const std::uint32_t cell = cut_[j];
    CellIds ids;
    source_.get(cell, ids);
    cutter.set_parent(cell);
    std::array<Corner, 9> corner;
    std::array<Vec3d, 9> p;
    for (int k = 0; k < ids.count; ++k) {
      corner[k] = {ids.ids[k], distance_[static_cast<std::size_t>(ids.ids[k])], {}};
      p[k] = source_.point(ids.ids[k]);
    }
    if (const std::int32_t centre = centres_.of_cut[j]; centre >= 0) {
      corner[kCellCenter] = {
          static_cast<PointKey>(npoints_ + static_cast<std::size_t>(centre)), centres_.distance[centre], {}};
      p[kCellCenter] = centres_.position[centre];
    }
    switch (mesh::shape_info(ids.shape).dimension) {
      case 3: {
        Tetrahedra tets;
        tetrahedralize(ids, tets);
        for (int t = 0; t < tets.count; ++t) {
          const auto& v = tets.tets[t];
          std::array<Corner, 4> c = {corner[v[0]], corner[v[1]], corner[v[2]], corner[v[3]]};
          if (tet_volume(p[v[0]], p[v[1]], p[v[2]], p[v[3]]) < 0) std::swap(c[1], c[2]);
          cutter.tetrahedron(c);
        }
        return;
      }
      case 2:
        if (ids.count == 3) {
          cutter.triangle({corner[0], corner[1], corner[2]});
        } else {  // the diagonal through the smallest id, as boundary() splits quadrilaterals
          const int f = std::min(ids.ids[1], ids.ids[3]) < std::min(ids.ids[0], ids.ids[2]) ? 1 : 0;
          cutter.triangle({corner[f], corner[f + 1], corner[(f + 2) % 4]});
          cutter.triangle({corner[f], corner[(f + 2) % 4], corner[(f + 3) % 4]});
        }
        return;
      case 1:
        cutter.line({corner[0], corner[1]});
        return;
      default:
        return;  // a vertex is never cut
    }
  }

  // Pieces of all cut cells in cut-list order, and the sorted, unique keys of the cut points.
  void make_pieces() {
    const std::size_t chunks = (cut_.size() + kCutChunk - 1) / kCutChunk;
    std::vector<std::vector<Piece>> parts(chunks);
    std::vector<std::vector<PointKey>> cut_parts(chunks);
    for_each_task(chunks, [&](std::size_t k) {
      SimplexCutter cutter(parts[k], cut_parts[k], keep_negative_);
      for (std::size_t j = k * kCutChunk, end = std::min(cut_.size(), j + kCutChunk); j < end; ++j) split_cell(j, cutter);
    });
    concatenate(parts, pieces_);
    concatenate(cut_parts, cut_keys_);
    tbb::parallel_sort(cut_keys_.begin(), cut_keys_.end());
    cut_keys_.erase(std::unique(cut_keys_.begin(), cut_keys_.end()), cut_keys_.end());
  }

  template <class T>
  static void concatenate(const std::vector<std::vector<T>>& parts, std::vector<T>& out) {
    std::size_t total = 0;
    for (const auto& part : parts) total += part.size();
    out.reserve(total);
    for (const auto& part : parts) out.insert(out.end(), part.begin(), part.end());
  }

  std::int32_t point_id(PointKey key) const {
    if (!is_cut(key)) return static_cast<std::int32_t>(key);
    const auto at = std::lower_bound(cut_keys_.begin(), cut_keys_.end(), key) - cut_keys_.begin();
    return static_cast<std::int32_t>(npoints_ + centres_.cell.size() + static_cast<std::size_t>(at));
  }

  double distance_of(std::size_t id) const { return id < npoints_ ? distance_[id] : centres_.distance[id - npoints_]; }

  mesh::Mesh make_cells(const std::vector<std::uint32_t>& whole);
  DataArray make_points();

  const Source& source_;
  Plane plane_;
  bool keep_negative_;
  std::size_t npoints_;
  std::vector<double> distance_;
  std::vector<std::uint8_t> cls_;
  std::vector<std::uint32_t> cut_;
  Centres centres_;
  std::vector<Piece> pieces_;
  std::vector<PointKey> cut_keys_;
  std::vector<Lerp> lerps_;
};

// Whole cells first (in input order), then the pieces.
template <class Source>
mesh::Mesh Splitter<Source>::make_cells(const std::vector<std::uint32_t>& whole) {
  const std::size_t nw = whole.size(), n = nw + pieces_.size();
  std::vector<std::uint8_t> shapes(n);
  std::vector<std::int64_t> offsets(n + 1, 0);
  for_each(IndexRange{0, n}, [&](std::size_t i) {
    const CellShape shape = i < nw ? source_.shape(whole[i]) : pieces_[i - nw].shape;
    shapes[i] = static_cast<std::uint8_t>(shape);
    offsets[i] = mesh::vertex_count(shape);
  });
  const std::int64_t total = exclusive_scan(offsets);
  offsets.back() = total;
  if (total > std::numeric_limits<std::int32_t>::max()) fail("clip: {} cell vertices exceed 32-bit ids", total);
  std::vector<std::int32_t> connectivity(static_cast<std::size_t>(total));
  for_each(IndexRange{0, n}, [&](std::size_t i) {
    std::int32_t* out = connectivity.data() + offsets[i];
    if (i < nw) {
      CellIds ids;
      source_.get(whole[i], ids);
      for (int k = 0; k < ids.count; ++k) out[k] = static_cast<std::int32_t>(ids.ids[k]);
      return;
    }
    const Piece& piece = pieces_[i - nw];
    for (int k = 0; k < mesh::vertex_count(piece.shape); ++k) out[k] = point_id(piece.keys[k]);
  });
  return mesh::Mesh(mesh::UnstructuredMesh(make_points(), DataArray::owned(std::move(shapes)),
                                           DataArray::owned(std::vector<std::int32_t>(offsets.begin(), offsets.end())),
                                           DataArray::owned(std::move(connectivity))));
}

// Input points, then centres, then cut points (each interpolated along its edge).
template <class Source>
DataArray Splitter<Source>::make_points() {
  const std::size_t first_cut = npoints_ + centres_.cell.size(), n = first_cut + cut_keys_.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    fail("clip: {} output points exceed 32-bit ids", n);
  std::vector<double> xyz(3 * n);
  auto put = [&](std::size_t i, const Vec3d& p) {
    xyz[3 * i] = p.x;
    xyz[3 * i + 1] = p.y;
    xyz[3 * i + 2] = p.z;
  };
  auto at = [&](std::size_t i) { return Vec3d{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]}; };
  for_each(IndexRange{0, npoints_}, [&](std::size_t p) { put(p, source_.point(static_cast<std::int64_t>(p))); });
  for_each(IndexRange{0, centres_.cell.size()}, [&](std::size_t i) { put(npoints_ + i, centres_.position[i]); });
  lerps_.resize(cut_keys_.size());
  for_each(IndexRange{0, cut_keys_.size()}, [&](std::size_t i) {
    // The canonical order (a < b) makes the position a function of the key alone.
    const auto a = static_cast<std::size_t>(cut_first(cut_keys_[i])),
               b = static_cast<std::size_t>(cut_second(cut_keys_[i]));
    const double da = distance_of(a), db = distance_of(b);
    const double t = da / (da - db);
    lerps_[i] = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b), t};
    put(first_cut + i, at(a) + (at(b) - at(a)) * t);
  });
  return DataArray::owned(std::move(xyz), 3);
}

template <class T>
T from_double(double v) {
  if constexpr (std::is_integral_v<T>) return static_cast<T>(std::llround(v));
  return static_cast<T>(v);
}

// Point fields: copied at input points, averaged at centres, interpolated at cut points.
// It needs no cell source (the centres keep their corners), so it is compiled once per
// element type rather than once per element type and kind of mesh.
void interpolate_fields(const mesh::Mesh& input, std::size_t npoints, const Centres& centres,
                        const std::vector<Lerp>& lerps, mesh::Mesh& out) {
  const std::size_t first_cut = npoints + centres.cell.size(), n = first_cut + lerps.size();
  for (const auto& field : input.fields().all()) {
    if (field.association != mesh::Association::Point) continue;
    DataArray values = field.data.visit([&](auto view) {
      using T = typename decltype(view)::value_type;
      const int nc = view.components();
      std::vector<T> v(n * static_cast<std::size_t>(nc));
      for_each(IndexRange{0, npoints}, [&](std::size_t p) {
        for (int c = 0; c < nc; ++c) v[p * nc + c] = view(p, c);
      });
      for_each(IndexRange{0, centres.cell.size()}, [&](std::size_t i) {
        for (int c = 0; c < nc; ++c) {
          double sum = 0;
          for (const std::uint32_t corner : centres.corners[i]) sum += static_cast<double>(view(corner, c));
          v[(npoints + i) * nc + c] = from_double<T>(sum / 8);
        }
      });
      for_each(IndexRange{0, lerps.size()}, [&](std::size_t i) {
        const Lerp& l = lerps[i];
        for (int c = 0; c < nc; ++c) {
          const double a = static_cast<double>(v[l.a * nc + c]), b = static_cast<double>(v[l.b * nc + c]);
          v[(first_cut + i) * nc + c] = from_double<T>(a + (b - a) * l.t);
        }
      });
      return DataArray::owned(std::move(v), nc);
    });
    out.add_field({field.name, mesh::Association::Point, values});
  }
}

template <class Source>
PlaneSplit Splitter<Source>::run(const mesh::Mesh& input, std::span<const std::uint32_t> origin,
                                 std::span<const std::uint8_t> inside) {
  measure();
  make_centres();
  make_pieces();
  const std::vector<std::uint32_t> whole = select_indices(
      cls_.size(), [&](std::size_t c) { return cls_[c] == kPositive || (keep_negative_ && cls_[c] == kNegative); });
  PlaneSplit out;
  out.cells = make_cells(whole);
  interpolate_fields(input, npoints_, centres_, lerps_, out.cells);
  const std::size_t nw = whole.size(), n = nw + pieces_.size();
  out.origin.resize(n);
  out.inside.resize(n);
  for_each(IndexRange{0, n}, [&](std::size_t i) {
    const std::uint32_t parent = i < nw ? whole[i] : pieces_[i - nw].parent;
    const bool positive = i < nw ? cls_[parent] == kPositive : pieces_[i - nw].positive;
    out.origin[i] = origin.empty() ? parent : origin[parent];
    out.inside[i] = (inside.empty() || inside[parent]) && positive;
  });
  return out;
}

}  // namespace

PlaneSplit split_by_plane(const mesh::Mesh& input, std::span<const std::uint32_t> origin,
                          std::span<const std::uint8_t> inside, const Plane& plane, bool keep_negative) {
  if (!origin.empty() && origin.size() != input.cell_count())
    fail("clip: {} origins for {} cells", origin.size(), input.cell_count());
  if (!inside.empty() && inside.size() != input.cell_count())
    fail("clip: {} flags for {} cells", inside.size(), input.cell_count());
  if (input.point_count() + input.cell_count() > kMaxPoints)
    fail("clip: {} points and {} cells exceed 32-bit ids", input.point_count(), input.cell_count());
  const Plane unit = plane.unit();
  return mesh::visit_cells(input, [&](const auto& source) {
    Splitter<std::decay_t<decltype(source)>> splitter(source, unit, keep_negative);
    return splitter.run(input, origin, inside);
  });
}

}  // namespace strata::filters
