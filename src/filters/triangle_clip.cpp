#include "filters/triangle_clip.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <limits>
#include <type_traits>

#include <tbb/parallel_sort.h>

#include "filters/surface_output.hpp"

namespace strata::filters {
namespace {

constexpr std::size_t kTriangleChunk = 8192;  // triangles per work item; fixed, so the output order is too
constexpr int kMaxClipPlanes = 8;

// A new point on input edge (lo, hi), lo < hi, where plane `plane` crosses it.
struct EdgeCut {
  std::uint32_t lo, hi, plane;
  auto operator<=>(const EdgeCut&) const = default;
};

// A corner of an output triangle: an input point, a cut on an input edge (index into its
// chunk's cuts) or a point inside the parent triangle (index into its chunk's inner points).
struct CornerRef {
  enum Kind : std::uint8_t { Input, Edge, Inner } kind;
  std::uint32_t index;
};

// A point inside a triangle: the weights of the triangle's corners.
struct InnerPoint {
  std::uint32_t triangle;
  std::array<double, 3> w;
};

// A vertex of the polygon being clipped, with its distance to every plane.
struct PolyVertex {
  CornerRef ref;
  std::uint8_t edges;  // bit e: on the triangle's edge e (corners e, e+1 mod 3)
  std::array<double, 3> w;
  std::array<double, kMaxClipPlanes> d;
};
using Polygon = std::vector<PolyVertex>;

struct ChunkOutput {
  std::vector<std::array<CornerRef, 3>> triangles;
  std::vector<std::uint32_t> parent;
  std::vector<EdgeCut> cuts;
  std::vector<InnerPoint> inner;
};

class TriangleClipper {
 public:
  TriangleClipper(std::span<const std::int32_t> conn, const std::vector<std::vector<double>>& distance, bool inside_out)
      : conn_(conn), distance_(distance), planes_(static_cast<int>(distance.size())), inside_out_(inside_out) {}

  void triangle(std::uint32_t t, ChunkOutput& out) {
    const std::int32_t* v = conn_.data() + 3 * static_cast<std::size_t>(t);
    bool whole = true, empty = false;
    std::uint32_t straddled = 0;  // bit k: plane k has corners on both sides
    for (int k = 0; k < planes_; ++k) {
      int positive = 0;
      for (int c = 0; c < 3; ++c) positive += distance_[k][static_cast<std::size_t>(v[c])] >= 0;
      if (positive == 0) empty = true;             // wholly on the negative side of plane k
      if (positive < 3) whole = false;             // not wholly on the positive side of all
      if (positive == 1 || positive == 2) straddled |= 1u << k;
    }
    // Kept: the positive side of every plane; inside out, the negative side of any.
    const bool keep_all = inside_out_ ? empty : whole;
    const bool keep_none = inside_out_ ? whole : empty;
    if (keep_none) return;
    // (Inside out, a triangle kept for lying behind one plane is still cut by the others it
    // straddles, as its neighbours are: see below.)
    if (keep_all && straddled == 0) {
      out.triangles.push_back({CornerRef{CornerRef::Input, static_cast<std::uint32_t>(v[0])},
                               CornerRef{CornerRef::Input, static_cast<std::uint32_t>(v[1])},
                               CornerRef{CornerRef::Input, static_cast<std::uint32_t>(v[2])}});
      out.parent.push_back(t);
      return;
    }
    // Cut by every plane the triangle straddles, keeping both sides as pieces: a piece is
    // inside while it is on the positive side of every plane so far. Inside out, pieces that
    // end up kept are cut too, so that an edge is cut by a plane exactly when its two ends lie
    // on either side of it — which is what the neighbour across the edge does as well.
    pieces_.resize(1);
    inside_.assign(1, 1);
    Polygon& first = pieces_[0];
    first.clear();
    for (int c = 0; c < 3; ++c) {
      PolyVertex p{{CornerRef::Input, static_cast<std::uint32_t>(v[c])},
                   static_cast<std::uint8_t>((1u << c) | (1u << ((c + 2) % 3))),
                   {},
                   {}};
      p.w[static_cast<std::size_t>(c)] = 1;
      for (int k = 0; k < planes_; ++k) p.d[static_cast<std::size_t>(k)] = distance_[k][static_cast<std::size_t>(v[c])];
      first.push_back(p);
    }
    for (int k = 0; k < planes_; ++k) {
      if (!(straddled >> k & 1)) {
        // Wholly on one side: a negative one makes every piece outside (normal mode dropped
        // such triangles above).
        if (distance_[k][static_cast<std::size_t>(v[0])] < 0) std::fill(inside_.begin(), inside_.end(), 0);
        continue;
      }
      const std::size_t count = pieces_.size();
      for (std::size_t i = 0; i < count; ++i) {
        if (!inside_out_ && !inside_[i]) continue;  // dropped already
        split(pieces_[i], k, t, v, out, negative_, positive_);
        pieces_[i].swap(positive_);
        if (inside_out_ && negative_.size() >= 3) {  // (normal mode drops the negative part)
          pieces_.push_back(negative_);
          inside_.push_back(0);
        }
      }
    }
    for (std::size_t i = 0; i < pieces_.size(); ++i)
      if ((inside_[i] != 0) != inside_out_) fan(pieces_[i], t, out);
  }

 private:
  // Splits `poly` by plane k into its negative and positive parts, with the cut points shared.
  void split(const Polygon& poly, int k, std::uint32_t t, const std::int32_t* v, ChunkOutput& out, Polygon& negative,
             Polygon& positive) const {
    negative.clear();
    positive.clear();
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const PolyVertex& a = poly[i];
      const PolyVertex& b = poly[(i + 1) % n];
      const double da = a.d[static_cast<std::size_t>(k)], db = b.d[static_cast<std::size_t>(k)];
      (da >= 0 ? positive : negative).push_back(a);
      if ((da >= 0) == (db >= 0)) continue;
      // A vertex on the plane itself is the cut already: it joins the negative side too.
      if (da == 0 || db == 0) {
        negative.push_back(da == 0 ? a : b);
        continue;
      }
      const PolyVertex cut = crossing(a, b, k, t, v, out);
      negative.push_back(cut);
      positive.push_back(cut);
    }
  }

  PolyVertex crossing(const PolyVertex& a, const PolyVertex& b, int k, std::uint32_t t, const std::int32_t* v,
                      ChunkOutput& out) const {
    PolyVertex p{};
    if (const std::uint8_t common = a.edges & b.edges) {
      // On input edge e: placed from the edge's own endpoints, as its neighbour places it.
      const int e = std::countr_zero(common);
      int c0 = e, c1 = (e + 1) % 3;
      if (v[c0] > v[c1]) std::swap(c0, c1);
      const auto lo = static_cast<std::size_t>(v[c0]), hi = static_cast<std::size_t>(v[c1]);
      const double dlo = distance_[k][lo], dhi = distance_[k][hi];
      const double s = dlo / (dlo - dhi);
      p.ref = {CornerRef::Edge, static_cast<std::uint32_t>(out.cuts.size())};
      out.cuts.push_back({static_cast<std::uint32_t>(lo), static_cast<std::uint32_t>(hi), static_cast<std::uint32_t>(k)});
      p.edges = common;
      p.w[static_cast<std::size_t>(c0)] = 1 - s;
      p.w[static_cast<std::size_t>(c1)] = s;
      for (int j = 0; j < planes_; ++j)
        p.d[static_cast<std::size_t>(j)] = (1 - s) * distance_[j][lo] + s * distance_[j][hi];
    } else {
      const double da = a.d[static_cast<std::size_t>(k)], db = b.d[static_cast<std::size_t>(k)];
      const double s = da / (da - db);
      p.ref = {CornerRef::Inner, static_cast<std::uint32_t>(out.inner.size())};
      p.edges = 0;
      for (int c = 0; c < 3; ++c)
        p.w[static_cast<std::size_t>(c)] = (1 - s) * a.w[static_cast<std::size_t>(c)] + s * b.w[static_cast<std::size_t>(c)];
      for (int j = 0; j < planes_; ++j)
        p.d[static_cast<std::size_t>(j)] = (1 - s) * a.d[static_cast<std::size_t>(j)] + s * b.d[static_cast<std::size_t>(j)];
      out.inner.push_back({t, p.w});
    }
    p.d[static_cast<std::size_t>(k)] = 0;  // on the plane: neither side for a later test of it
    return p;
  }

  static void fan(const Polygon& poly, std::uint32_t t, ChunkOutput& out) {
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
      out.triangles.push_back({poly[0].ref, poly[i].ref, poly[i + 1].ref});
      out.parent.push_back(t);
    }
  }

  std::span<const std::int32_t> conn_;
  const std::vector<std::vector<double>>& distance_;
  int planes_;
  bool inside_out_;
  std::vector<Polygon> pieces_;
  std::vector<std::uint8_t> inside_;  // per piece: on the positive side of every plane so far
  Polygon negative_, positive_;
};

template <class T>
T rounded_to(double v) {
  if constexpr (std::is_integral_v<T>) return static_cast<T>(std::llround(v));
  return static_cast<T>(v);
}

// Where each output point comes from: kept input points, then edge cuts, then inner points.
struct PointSources {
  std::vector<std::int64_t> input;           // input id of each kept input point
  std::vector<EdgeCut> cuts;                 // sorted, unique
  std::vector<InnerPoint> inner;             // in chunk order
  std::vector<double> cut_weight;            // per cut: the weight of its `hi` end
  std::size_t size() const { return input.size() + cuts.size() + inner.size(); }
};

// Calls f(out_index, ids, weights, n) for every output point: a blend of n input points.
template <class F>
void for_each_blend(const PointSources& s, std::span<const std::int32_t> conn, const F& f) {
  const std::size_t ni = s.input.size(), nc = s.cuts.size();
  for_each(IndexRange{0, ni}, [&](std::size_t i) {
    const std::int64_t ids[1] = {s.input[i]};
    const double w[1] = {1};
    f(i, ids, w, 1);
  });
  for_each(IndexRange{0, nc}, [&](std::size_t i) {
    const std::int64_t ids[2] = {s.cuts[i].lo, s.cuts[i].hi};
    const double w[2] = {1 - s.cut_weight[i], s.cut_weight[i]};
    f(ni + i, ids, w, 2);
  });
  for_each(IndexRange{0, s.inner.size()}, [&](std::size_t i) {
    const InnerPoint& p = s.inner[i];
    const std::int32_t* v = conn.data() + 3 * static_cast<std::size_t>(p.triangle);
    const std::int64_t ids[3] = {v[0], v[1], v[2]};
    f(ni + nc + i, ids, p.w.data(), 3);
  });
}

// The point fields' recipe: the blends for_each_blend gives, as a PointBlend.
PointBlend point_blend(const PointSources& s, std::span<const std::int32_t> conn, std::size_t input_points) {
  PointBlend b;
  b.input_points = input_points;
  const std::size_t ni = s.input.size(), nc = s.cuts.size(), n = s.size();
  b.offsets.resize(n + 1);
  for (std::size_t o = 0; o < n; ++o) b.offsets[o + 1] = b.offsets[o] + (o < ni ? 1 : o < ni + nc ? 2 : 3);
  b.ids.resize(b.offsets.back());
  b.weights.resize(b.offsets.back());
  for_each_blend(s, conn, [&](std::size_t o, const std::int64_t* ids, const double* w, int count) {
    for (int k = 0; k < count; ++k) {
      b.ids[b.offsets[o] + k] = static_cast<std::uint32_t>(ids[k]);
      b.weights[b.offsets[o] + k] = w[k];
    }
  });
  return b;
}

mesh::Mesh assemble_clipped(const mesh::Mesh& surface, std::span<const std::int32_t> conn,
                            const std::vector<std::vector<double>>& distance, std::vector<ChunkOutput>& chunks,
                            PointBlend* blend) {
  const std::size_t npoints = surface.point_count();
  PointSources sources;
  // Edge cuts: one point per (edge, plane) over all chunks.
  for (const ChunkOutput& c : chunks) sources.cuts.insert(sources.cuts.end(), c.cuts.begin(), c.cuts.end());
  tbb::parallel_sort(sources.cuts.begin(), sources.cuts.end());
  sources.cuts.erase(std::unique(sources.cuts.begin(), sources.cuts.end()), sources.cuts.end());
  sources.cut_weight.resize(sources.cuts.size());
  for_each(IndexRange{0, sources.cuts.size()}, [&](std::size_t i) {
    const EdgeCut& e = sources.cuts[i];
    const double dlo = distance[e.plane][e.lo], dhi = distance[e.plane][e.hi];
    sources.cut_weight[i] = dlo / (dlo - dhi);
  });
  // Input points that a triangle still uses, renumbered in input order.
  std::vector<std::uint8_t> used(npoints, 0);
  std::size_t total = 0, inner_total = 0;
  for (const ChunkOutput& c : chunks) {
    for (const auto& tri : c.triangles)
      for (const CornerRef& r : tri)
        if (r.kind == CornerRef::Input) used[r.index] = 1;
    total += c.triangles.size();
    inner_total += c.inner.size();
  }
  std::vector<std::int32_t> renumber(npoints, -1);
  for (std::size_t p = 0; p < npoints; ++p)
    if (used[p]) {
      renumber[p] = static_cast<std::int32_t>(sources.input.size());
      sources.input.push_back(static_cast<std::int64_t>(p));
    }
  sources.inner.reserve(inner_total);
  const std::size_t first_cut = sources.input.size(), first_inner = first_cut + sources.cuts.size();
  if (first_inner + inner_total > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    fail("clip: {} output points exceed 32-bit ids", first_inner + inner_total);
  std::vector<std::int32_t> connectivity;
  connectivity.reserve(3 * total);
  std::vector<std::uint32_t> parent;
  parent.reserve(total);
  for (const ChunkOutput& c : chunks) {
    const std::size_t inner_base = sources.inner.size();  // this chunk's inner points follow the earlier ones
    for (const auto& tri : c.triangles)
      for (const CornerRef& r : tri) {
        switch (r.kind) {
          case CornerRef::Input:
            connectivity.push_back(renumber[r.index]);
            break;
          case CornerRef::Edge: {
            const auto at = std::lower_bound(sources.cuts.begin(), sources.cuts.end(), c.cuts[r.index]);
            connectivity.push_back(static_cast<std::int32_t>(first_cut + static_cast<std::size_t>(at - sources.cuts.begin())));
            break;
          }
          case CornerRef::Inner:
            connectivity.push_back(static_cast<std::int32_t>(first_inner + inner_base + r.index));
            break;
        }
      }
    parent.insert(parent.end(), c.parent.begin(), c.parent.end());
    sources.inner.insert(sources.inner.end(), c.inner.begin(), c.inner.end());
  }
  if (blend) *blend = point_blend(sources, conn, npoints);
  // Positions and point fields, blended from the input's.
  std::vector<float> xyz(3 * sources.size());
  mesh::visit_cells(surface, [&](const auto& source) {
    for_each_blend(sources, conn, [&](std::size_t o, const std::int64_t* ids, const double* w, int n) {
      Vec3d sum{};
      for (int k = 0; k < n; ++k) sum += source.point(ids[k]) * w[k];
      xyz[3 * o] = static_cast<float>(sum.x);
      xyz[3 * o + 1] = static_cast<float>(sum.y);
      xyz[3 * o + 2] = static_cast<float>(sum.z);
    });
  });
  mesh::Mesh out(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), mesh::CellShape::Triangle,
                                        DataArray::owned(std::move(connectivity))));
  for (const auto& field : surface.fields().all()) {
    if (field.association != mesh::Association::Point) continue;
    DataArray values = field.data.visit([&](auto view) {
      using T = typename decltype(view)::value_type;
      const int nc = view.components();
      std::vector<T> v(sources.size() * static_cast<std::size_t>(nc));
      for_each_blend(sources, conn, [&](std::size_t o, const std::int64_t* ids, const double* w, int n) {
        for (int c = 0; c < nc; ++c) {
          double sum = 0;
          for (int k = 0; k < n; ++k) sum += w[k] * static_cast<double>(view(static_cast<std::size_t>(ids[k]), c));
          v[o * static_cast<std::size_t>(nc) + static_cast<std::size_t>(c)] =
              n == 1 ? view(static_cast<std::size_t>(ids[0]), c) : rounded_to<T>(sum);
        }
      });
      return DataArray::owned(std::move(v), nc);
    });
    out.add_field({field.name, mesh::Association::Point, values});
  }
  gather_cell_fields(surface, parent, out);
  return out;
}

}  // namespace

bool is_triangle_surface(const mesh::Mesh& surface) {
  const auto* u = std::get_if<mesh::UnstructuredMesh>(&surface.geometry());
  return u && u->single_shape() == mesh::CellShape::Triangle && u->connectivity().dtype() == DType::Int32 &&
         u->connectivity().view<std::int32_t>().contiguous();
}

mesh::Mesh clip_triangles(const mesh::Mesh& surface, const std::vector<Plane>& planes, bool inside_out,
                          PointBlend* blend) {
  if (!is_triangle_surface(surface)) fail("clip: the triangle path was given a mesh of other cells");
  if (planes.empty() || planes.size() > kMaxClipPlanes) fail("clip: {} planes (1 to {})", planes.size(), kMaxClipPlanes);
  const auto& u = std::get<mesh::UnstructuredMesh>(surface.geometry());
  const std::span<const std::int32_t> conn(u.connectivity().view<std::int32_t>().data(), 3 * u.cell_count());
  std::vector<std::vector<double>> distance(planes.size(), std::vector<double>(u.point_count()));
  mesh::visit_cells(surface, [&](const auto& source) {
    for_each(IndexRange{0, u.point_count()}, [&](std::size_t p) {
      const Vec3d x = source.point(static_cast<std::int64_t>(p));
      for (std::size_t k = 0; k < planes.size(); ++k) distance[k][p] = planes[k].distance(x);
    });
  });
  const std::size_t n = u.cell_count(), count = (n + kTriangleChunk - 1) / kTriangleChunk;
  std::vector<ChunkOutput> chunks(count);
  for_each_task(count, [&](std::size_t k) {
    TriangleClipper clipper(conn, distance, inside_out);
    for (std::size_t t = k * kTriangleChunk, end = std::min(n, t + kTriangleChunk); t < end; ++t)
      clipper.triangle(static_cast<std::uint32_t>(t), chunks[k]);
  });
  return assemble_clipped(surface, conn, distance, chunks, blend);
}

}  // namespace strata::filters
