#include "io/piece_weld.hpp"

#include <bit>
#include <cstdint>
#include <limits>
#include <vector>

#include "io/array_ops.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

// Points by their coordinates: an open-addressing table of point ids (linear probing),
// compared through the points themselves, so that it costs 4 bytes a slot.
template <class Real>
class PointTable {
 public:
  PointTable(ArrayView<Real> points, std::size_t capacity)
      : points_(points), slots_(std::bit_ceil(2 * capacity + 2), kEmpty), mask_(slots_.size() - 1) {}

  /// The id of a point in the table with the coordinates of point `id`, or -1.
  std::int64_t find(std::size_t id) const {
    for (std::size_t s = hash(id) & mask_;; s = (s + 1) & mask_) {
      if (slots_[s] == kEmpty) return -1;
      if (same(slots_[s], id)) return slots_[s];
    }
  }
  /// Adds point `id` unless a point with its coordinates is there.
  void insert(std::size_t id) {
    for (std::size_t s = hash(id) & mask_;; s = (s + 1) & mask_) {
      if (slots_[s] == kEmpty) {
        slots_[s] = static_cast<std::uint32_t>(id);
        return;
      }
      if (same(slots_[s], id)) return;
    }
  }

 private:
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  using Bits = std::conditional_t<sizeof(Real) == 4, std::uint32_t, std::uint64_t>;

  // + 0 turns -0 into +0, so that the two zeros, which compare equal, hash alike.
  static Bits bits(Real x) { return std::bit_cast<Bits>(static_cast<Real>(x + Real(0))); }
  std::size_t hash(std::size_t id) const {
    std::uint64_t h = 0;
    for (int c = 0; c < 3; ++c) h = (h ^ bits(points_(id, c))) * 0x9e3779b97f4a7c15ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
  bool same(std::size_t a, std::size_t b) const {
    return points_(a, 0) == points_(b, 0) && points_(a, 1) == points_(b, 1) && points_(a, 2) == points_(b, 2);
  }

  ArrayView<Real> points_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_;
};

// remap[i]: the new id of old point i; kept: the old id of each new point.
struct Weld {
  std::vector<std::int64_t> remap;
  std::vector<std::size_t> kept;
};

template <class Real>
Weld weld_points(ArrayView<Real> points, std::span<const std::size_t> starts) {
  Weld weld;
  weld.remap.resize(points.size());
  weld.kept.reserve(points.size());
  PointTable<Real> table(points, points.size());
  for (std::size_t p = 0; p + 1 < starts.size(); ++p) {
    // Looked up among the earlier pieces only: a piece's own points go in after it.
    for (std::size_t i = starts[p]; i < starts[p + 1]; ++i) {
      const std::int64_t twin = table.find(i);
      if (twin >= 0) {
        weld.remap[i] = weld.remap[static_cast<std::size_t>(twin)];
      } else {
        weld.remap[i] = static_cast<std::int64_t>(weld.kept.size());
        weld.kept.push_back(i);
      }
    }
    for (std::size_t i = starts[p]; i < starts[p + 1]; ++i)
      if (weld.kept[static_cast<std::size_t>(weld.remap[i])] == i) table.insert(i);
  }
  return weld;
}

// The connectivity with every id replaced by remap[id], in the same id type.
DataArray remapped(const DataArray& connectivity, const std::vector<std::int64_t>& remap) {
  return connectivity.visit([&](auto view) {
    using Id = typename decltype(view)::value_type;
    std::vector<Id> out(view.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<Id>(remap[static_cast<std::size_t>(view(i))]);
    return owned_array(std::move(out), 1);
  });
}

}  // namespace

mesh::Mesh weld_piece_points(mesh::Mesh joined, std::span<const std::size_t> starts) {
  const auto* cells = std::get_if<mesh::UnstructuredMesh>(&joined.geometry());
  if (!cells || starts.size() < 3) return joined;  // one piece: nothing to share
  if (cells->point_count() >= std::numeric_limits<std::uint32_t>::max()) return joined;
  const Weld weld = cells->points().dtype() == DType::Float32
                        ? weld_points(cells->points().view<float>(), starts)
                        : weld_points(cells->points().view<double>(), starts);
  if (weld.kept.size() == cells->point_count()) return joined;

  DataArray points = gather_tuples(cells->points(), weld.kept);
  DataArray connectivity = remapped(cells->connectivity(), weld.remap);
  mesh::Mesh out(cells->single_shape()
                     ? mesh::UnstructuredMesh(std::move(points), *cells->single_shape(), std::move(connectivity))
                     : mesh::UnstructuredMesh(std::move(points), cells->shapes(), cells->offsets(),
                                              std::move(connectivity)));
  for (const mesh::Field& field : joined.fields().all()) {
    if (field.association == mesh::Association::Point)
      out.add_field({field.name, field.association, gather_tuples(field.data, weld.kept)});
    else
      out.add_field(field);
  }
  return out;
}

}  // namespace strata::io
