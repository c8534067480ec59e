#include "filters/iso_surface.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <concepts>
#include <type_traits>

#include "filters/marching_tets.hpp"
#include "filters/surface_output.hpp"
#include "filters/tetrahedralize.hpp"

namespace strata::filters {
namespace {

using mesh::CellIds;
using mesh::CellShape;

constexpr std::size_t kChunk = 16384;  // cells per work item; fixed so output order is too

// A triangle before vertex merging: corner i lies on the edge (a[i], b[i]) with a < b, in
// extended point ids (ids >= point_count stand for the centre of cell id - point_count).
// `cell` is the input cell it was cut from (for cell fields).
struct RawTriangle {
  std::array<std::uint32_t, 3> a, b;
  std::uint32_t value;
  Vec3f gradient;
  std::uint32_t cell = 0;
};

// Gradient of the linear interpolant on a tetrahedron; zero for a flat one.
Vec3d tet_gradient(const Vec3d* p, const double* s) {
  const Vec3d e1 = p[1] - p[0], e2 = p[2] - p[0], e3 = p[3] - p[0];
  const Vec3d c23 = cross(e2, e3), c31 = cross(e3, e1), c12 = cross(e1, e2);
  const double det = dot(e1, c23);
  if (std::abs(det) < 1e-300) return {};
  return (c23 * (s[1] - s[0]) + c31 * (s[2] - s[0]) + c12 * (s[3] - s[0])) / det;
}

// Scalars per point as a contiguous array of float or double.
template <class S>
struct ScalarArray {
  const S* values;
  S operator[](std::int64_t id) const { return values[id]; }
};

template <class Source, class S>
class TriangleGenerator {
 public:
  TriangleGenerator(const Source& source, ScalarArray<S> scalars, std::span<const double> values)
      : source_(source),
        scalars_(scalars),
        values_(values),
        npoints_(static_cast<std::uint32_t>(source.point_count())) {}

  void cell(std::size_t c, std::vector<RawTriangle>& out) const {
    CellIds ids;
    source_.get(c, ids);
    if (ids.shape == CellShape::Tetra) {
      double s[4];
      for (int k = 0; k < 4; ++k) s[k] = scalars_[ids.ids[k]];
      const double lo = std::min({s[0], s[1], s[2], s[3]}), hi = std::max({s[0], s[1], s[2], s[3]});
      if (!any_value_in(lo, hi)) return;
      std::uint32_t e[4];
      Vec3d p[4];
      for (int k = 0; k < 4; ++k) {
        e[k] = static_cast<std::uint32_t>(ids.ids[k]);
        p[k] = source_.point(ids.ids[k]);
      }
      tet(e, p, s, out);
      return;
    }
    if (mesh::shape_info(ids.shape).dimension != 3) return;
    general_cell(c, ids, out);
  }

 private:
  bool any_value_in(double lo, double hi) const {
    for (double v : values_)
      if (lo <= v && v < hi) return true;
    return false;
  }

  void general_cell(std::size_t c, const CellIds& ids, std::vector<RawTriangle>& out) const {
    double s[9];
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < ids.count; ++k) {
      s[k] = scalars_[ids.ids[k]];
      lo = std::min(lo, s[k]);
      hi = std::max(hi, s[k]);
    }
    if (!any_value_in(lo, hi)) return;
    Vec3d p[9];
    std::uint32_t e[9];
    Vec3d center{};
    double center_scalar = 0;
    for (int k = 0; k < ids.count; ++k) {
      p[k] = source_.point(ids.ids[k]);
      e[k] = static_cast<std::uint32_t>(ids.ids[k]);
      center += p[k];
      center_scalar += s[k];
    }
    p[kCellCenter] = center / static_cast<double>(ids.count);
    s[kCellCenter] = center_scalar / ids.count;
    e[kCellCenter] = npoints_ + static_cast<std::uint32_t>(c);
    Tetrahedra tets;
    tetrahedralize(ids, tets);
    for (int t = 0; t < tets.count; ++t) {
      std::uint32_t te[4];
      Vec3d tp[4];
      double ts[4];
      for (int k = 0; k < 4; ++k) {
        const int local = tets.tets[t][k];
        te[k] = e[local];
        tp[k] = p[local];
        ts[k] = s[local];
      }
      tet(te, tp, ts, out);
    }
  }

  void tet(const std::uint32_t* e, const Vec3d* p, const double* s, std::vector<RawTriangle>& out) const {
    Vec3d gradient{};
    bool have_gradient = false;
    for (std::size_t v = 0; v < values_.size(); ++v) {
      const double value = values_[v];
      const int index = (s[0] > value) | (s[1] > value) << 1 | (s[2] > value) << 2 | (s[3] > value) << 3;
      const TetCase& tc = kTetCases[index];
      if (tc.count == 0) continue;
      if (!have_gradient) {
        gradient = tet_gradient(p, s);
        have_gradient = true;
      }
      std::array<std::uint32_t, 4> a, b;
      std::array<Vec3d, 4> q;
      for (int j = 0; j < tc.count; ++j) {
        int i0 = kTetEdges[tc.edges[j]][0], i1 = kTetEdges[tc.edges[j]][1];
        if (e[i0] > e[i1]) std::swap(i0, i1);
        a[j] = e[i0];
        b[j] = e[i1];
        const double t = (value - s[i0]) / (s[i1] - s[i0]);
        q[j] = p[i0] + (p[i1] - p[i0]) * t;
      }
      emit(a, b, q, 0, 1, 2, v, gradient, out);
      if (tc.count == 4) emit(a, b, q, 0, 2, 3, v, gradient, out);
    }
  }

  // Appends triangle (i, j, k) of the crossed edges, wound so its normal follows the gradient.
  static void emit(const std::array<std::uint32_t, 4>& a, const std::array<std::uint32_t, 4>& b,
                   const std::array<Vec3d, 4>& q, int i, int j, int k, std::size_t value, const Vec3d& gradient,
                   std::vector<RawTriangle>& out) {
    if (dot(cross(q[j] - q[i], q[k] - q[i]), gradient) < 0) std::swap(j, k);
    out.push_back({{a[i], a[j], a[k]}, {b[i], b[j], b[k]}, static_cast<std::uint32_t>(value), Vec3f(gradient)});
  }

  const Source& source_;
  ScalarArray<S> scalars_;
  std::span<const double> values_;
  std::uint32_t npoints_;
};

// Triangles of all selected cells, concatenated in chunk order.
template <class Source, class S>
std::vector<RawTriangle> generate_triangles(const Source& source, ScalarArray<S> scalars, const IsoOptions& options,
                                            std::size_t& visited) {
  visited = 0;
  if (options.values.empty()) return {};
  const TriangleGenerator<Source, S> generator(source, scalars, options.values);
  const std::size_t n = options.use_cell_list ? options.cells.size() : source.cell_count();
  visited = n;
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<std::vector<RawTriangle>> parts(chunks);
  // Cells of one 3D shape with packed ids (tetrahedra, the shell's wedges, hexahedra) are
  // first tested against the range of all values right from the connectivity: most cells
  // of a scan lie off every surface and cost only this.
  const std::int32_t* packed = nullptr;
  int per_cell = 0;
  if constexpr (requires {
                  { source.packed_ids() } -> std::same_as<const std::int32_t*>;
                })
    if (!options.use_cell_list && n > 0 && mesh::shape_info(source.shape(0)).dimension == 3) {
      packed = source.packed_ids();  // (null unless every cell has shape(0))
      per_cell = mesh::vertex_count(source.shape(0));
    }
  const auto [lowest, highest] = std::minmax_element(options.values.begin(), options.values.end());
  const S low = static_cast<S>(*lowest), high = static_cast<S>(*highest);
  for_each_task(chunks, [&](std::size_t chunk) {
    const std::size_t begin = chunk * kChunk, end = std::min(n, begin + kChunk);
    auto& out = parts[chunk];
    auto cut = [&](std::size_t cell) {
      const std::size_t first = out.size();
      generator.cell(cell, out);
      for (std::size_t t = first; t < out.size(); ++t) out[t].cell = static_cast<std::uint32_t>(cell);
    };
    if (packed) {
      auto scan = [&]<int N>(std::integral_constant<int, N>) {
        for (std::size_t i = begin; i < end; ++i) {
          const std::int32_t* t = packed + N * i;
          S lo = scalars[t[0]], hi = lo;
          for (int k = 1; k < N; ++k) {
            const S v = scalars[t[k]];
            lo = std::min(lo, v), hi = std::max(hi, v);
          }
          if (hi < low || lo > high) continue;  // conservative: the exact test follows in cell()
          cut(i);
        }
      };
      switch (per_cell) {
        case 4:
          return scan(std::integral_constant<int, 4>{});
        case 5:
          return scan(std::integral_constant<int, 5>{});
        case 6:
          return scan(std::integral_constant<int, 6>{});
        case 8:
          return scan(std::integral_constant<int, 8>{});
        default:
          break;
      }
    }
    for (std::size_t i = begin; i < end; ++i) cut(options.use_cell_list ? options.cells[i] : i);
  });
  std::size_t total = 0;
  for (const auto& p : parts) total += p.size();
  std::vector<RawTriangle> all;
  all.reserve(total);
  for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

// The cells the triangles came from, each once: chunks are concatenated in order and each
// visits its cells ascending, so the triangles' cells never decrease.
std::vector<std::uint32_t> cut_cells(const std::vector<RawTriangle>& tris) {
  std::vector<std::uint32_t> cells;
  for (const RawTriangle& t : tris)
    if (cells.empty() || cells.back() != t.cell) cells.push_back(t.cell);
  return cells;
}

// A merged output vertex: on edge (a, b) for values[value].
struct VertexKey {
  std::uint32_t a, b, value;
};

// Merges corners on the same edge and value. Each corner's (a, b, value) is packed into one
// 64-bit key, the keys are radix-sorted with their corners, and each run of equal keys is one
// vertex: proportional to the corners, where a bucket per point id was proportional to the
// id space (points plus cell centres, 15 times the corners of a typical contour). Vertices
// come out ordered by (a, b, value), as before. Keys wider than 64 bits (more than 2^31
// points with many isovalues) fall back to a comparison sort of the same order.
void merge_vertices(const std::vector<RawTriangle>& tris, std::size_t id_space, std::size_t value_count,
                    std::vector<VertexKey>& vertices, std::vector<std::int32_t>& corner_vertex) {
  const std::size_t corners = tris.size() * 3;
  const int id_bits = std::bit_width(id_space > 0 ? id_space - 1 : 0);
  const int value_bits = std::bit_width(value_count > 0 ? value_count - 1 : 0);
  const int key_bits = 2 * id_bits + value_bits;
  struct Entry {
    std::uint64_t key;
    std::uint32_t corner;
  };
  std::vector<Entry> entries(corners), scratch(corners);
  for_each(IndexRange{0, tris.size()}, [&](std::size_t i) {
    const RawTriangle& t = tris[i];
    for (int j = 0; j < 3; ++j) {
      const std::uint64_t key = key_bits <= 64 ? (std::uint64_t{t.a[j]} << (id_bits + value_bits)) |
                                                     (std::uint64_t{t.b[j]} << value_bits) | t.value
                                               : 0;
      entries[3 * i + j] = {key, static_cast<std::uint32_t>(3 * i + j)};
    }
  });
  auto triple = [&](const Entry& e) {
    const RawTriangle& t = tris[e.corner / 3];
    const int j = static_cast<int>(e.corner % 3);
    return std::array<std::uint32_t, 3>{t.a[j], t.b[j], t.value};
  };
  if (key_bits <= 64) {
    // Least significant digit first, 14 bits a pass (three passes for a million points),
    // over fixed chunks in parallel: stable, so equal keys keep their corner order.
    constexpr int kDigit = 14;
    constexpr std::size_t kBuckets = std::size_t{1} << kDigit, kChunks = 16;
    const std::size_t chunk = (corners + kChunks - 1) / kChunks;
    std::vector<std::uint32_t> count(kChunks * kBuckets);
    for (int shift = 0; shift < key_bits; shift += kDigit) {
      auto digit = [&](const Entry& e) { return static_cast<std::size_t>((e.key >> shift) & (kBuckets - 1)); };
      std::fill(count.begin(), count.end(), 0u);
      for_each_task(kChunks, [&](std::size_t k) {
        std::uint32_t* c = count.data() + k * kBuckets;
        for (std::size_t i = k * chunk, end = std::min(corners, i + chunk); i < end; ++i) ++c[digit(entries[i])];
      });
      // Where each chunk's run of each digit starts: digit-major, then chunk order.
      std::uint32_t at = 0;
      for (std::size_t d = 0; d < kBuckets; ++d)
        for (std::size_t k = 0; k < kChunks; ++k) {
          const std::uint32_t n = count[k * kBuckets + d];
          count[k * kBuckets + d] = at;
          at += n;
        }
      for_each_task(kChunks, [&](std::size_t k) {
        std::uint32_t* c = count.data() + k * kBuckets;
        for (std::size_t i = k * chunk, end = std::min(corners, i + chunk); i < end; ++i)
          scratch[c[digit(entries[i])]++] = entries[i];
      });
      entries.swap(scratch);
    }
  } else {
    std::stable_sort(entries.begin(), entries.end(),
                     [&](const Entry& x, const Entry& y) { return triple(x) < triple(y); });
  }
  corner_vertex.resize(corners);
  vertices.clear();
  vertices.reserve(corners / 5);
  for (std::size_t i = 0; i < corners; ++i) {
    const bool same = i > 0 && (key_bits <= 64 ? entries[i].key == entries[i - 1].key
                                               : triple(entries[i]) == triple(entries[i - 1]));
    if (!same) {
      const auto [a, b, value] = triple(entries[i]);
      vertices.push_back({a, b, value});
    }
    corner_vertex[entries[i].corner] = static_cast<std::int32_t>(vertices.size() - 1);
  }
}

// Interpolation data for one merged vertex: endpoints a, b (extended ids) and the weight t.
struct Interpolant {
  std::uint32_t a, b;
  double t;
};

template <class Source>
class PointResolver {
 public:
  explicit PointResolver(const Source& source) : source_(source), npoints_(source.point_count()) {}

  // Calls f(id, weight) for the real points an extended id averages (itself, or a cell's vertices).
  template <class F>
  void expand(std::uint32_t ext, double weight, F&& f) const {
    if (ext < npoints_) {
      f(static_cast<std::int64_t>(ext), weight);
      return;
    }
    CellIds ids;
    source_.get(ext - npoints_, ids);
    for (int k = 0; k < ids.count; ++k) f(ids.ids[k], weight / ids.count);
  }

  template <class F>
  void blend(const Interpolant& in, F&& f) const {
    expand(in.a, 1 - in.t, f);
    expand(in.b, in.t, f);
  }

  const Source& source() const { return source_; }

 private:
  const Source& source_;
  std::size_t npoints_;
};

// The carried fields' recipe (PointBlend): the terms resolver.blend() sums, in its order.
template <class Source>
PointBlend point_blend(const PointResolver<Source>& resolver, const std::vector<Interpolant>& interp) {
  PointBlend b;
  b.input_points = resolver.source().point_count();
  std::vector<std::uint32_t> terms(interp.size());
  for_each(IndexRange{0, interp.size()}, [&](std::size_t v) {
    resolver.blend(interp[v], [&](std::int64_t, double) { ++terms[v]; });
  });
  b.offsets.resize(interp.size() + 1);
  for (std::size_t v = 0; v < interp.size(); ++v) b.offsets[v + 1] = b.offsets[v] + terms[v];
  b.ids.resize(b.offsets.back());
  b.weights.resize(b.offsets.back());
  for_each(IndexRange{0, interp.size()}, [&](std::size_t v) {
    std::uint32_t k = b.offsets[v];
    resolver.blend(interp[v], [&](std::int64_t id, double w) {
      b.ids[k] = static_cast<std::uint32_t>(id);
      b.weights[k++] = w;
    });
  });
  return b;
}

template <class Source, class S>
mesh::Mesh assemble(const Source& source, ScalarArray<S> scalars, const IsoOptions& options,
                    const std::vector<RawTriangle>& tris, bool centers, PointBlend* blend) {
  const std::size_t id_space = source.point_count() + (centers ? source.cell_count() : 0);
  std::vector<VertexKey> keys;
  std::vector<std::int32_t> connectivity;
  merge_vertices(tris, id_space, options.values.size(), keys, connectivity);
  const std::size_t nv = keys.size();
  const PointResolver<Source> resolver(source);

  // Interpolation weights and positions.
  std::vector<Interpolant> interp(nv);
  std::vector<float> xyz(3 * nv);
  for_each(IndexRange{0, nv}, [&](std::size_t v) {
    const VertexKey& k = keys[v];
    double sa = 0, sb = 0;
    resolver.expand(k.a, 1.0, [&](std::int64_t id, double w) { sa += w * scalars[id]; });
    resolver.expand(k.b, 1.0, [&](std::int64_t id, double w) { sb += w * scalars[id]; });
    const double t = (options.values[k.value] - sa) / (sb - sa);
    interp[v] = {k.a, k.b, t};
    Vec3d p{};
    resolver.blend(interp[v], [&](std::int64_t id, double w) { p += source.point(id) * w; });
    xyz[3 * v] = static_cast<float>(p.x);
    xyz[3 * v + 1] = static_cast<float>(p.y);
    xyz[3 * v + 2] = static_cast<float>(p.z);
  });

  mesh::Mesh out(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), CellShape::Triangle,
                                        DataArray::owned(std::move(connectivity))));
  if (blend) *blend = point_blend(resolver, interp);
  for (const mesh::Field* field : options.carry) {
    const int nc = field->data.components();
    std::vector<float> values(nv * static_cast<std::size_t>(nc));
    field->data.visit([&](auto view) {
      for_each(IndexRange{0, nv}, [&](std::size_t v) {
        for (int c = 0; c < nc; ++c) {
          double sum = 0;
          resolver.blend(interp[v], [&](std::int64_t id, double w) { sum += w * static_cast<double>(view(id, c)); });
          values[v * nc + c] = static_cast<float>(sum);
        }
      });
    });
    out.add_field({field->name, mesh::Association::Point, DataArray::owned(std::move(values), nc)});
  }
  if (!options.carry_cells.empty()) {
    std::vector<std::int64_t> cells(tris.size());
    for_each(IndexRange{0, tris.size()}, [&](std::size_t t) { cells[t] = tris[t].cell; });
    for (const mesh::Field* field : options.carry_cells)
      out.add_field({field->name, mesh::Association::Cell, gather_tuples(field->data, cells)});
  }
  if (options.normals) {
    // Area-independent average of the generating cells' gradients, then normalised.
    std::vector<Vec3d> sum(nv);
    const auto& conn = std::get<mesh::UnstructuredMesh>(out.geometry()).connectivity().view<std::int32_t>();
    for (std::size_t i = 0; i < tris.size(); ++i)
      for (int j = 0; j < 3; ++j) sum[conn(3 * i + j)] += Vec3d(tris[i].gradient);
    std::vector<float> normals(3 * nv);
    if (options.seam_keys) {
      std::vector<double> sums(3 * nv);
      std::vector<std::int64_t> ends(3 * nv);
      for_each(IndexRange{0, nv}, [&](std::size_t v) {
        for (int c = 0; c < 3; ++c) sums[3 * v + c] = sum[v][c];
        ends[3 * v] = keys[v].a;
        ends[3 * v + 1] = keys[v].b;
        ends[3 * v + 2] = keys[v].value;
      });
      out.add_field({"NormalSums", mesh::Association::Point, DataArray::owned(std::move(sums), 3)});
      out.add_field({"EdgeEnds", mesh::Association::Point, DataArray::owned(std::move(ends), 3)});
    }
    for_each(IndexRange{0, nv}, [&](std::size_t v) {
      const Vec3d n = normalize(sum[v]);
      normals[3 * v] = static_cast<float>(n.x);
      normals[3 * v + 1] = static_cast<float>(n.y);
      normals[3 * v + 2] = static_cast<float>(n.z);
    });
    out.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(normals), 3)});
  }
  return out;
}

bool needs_centers(const mesh::Mesh& input) {
  const auto counts = input.shape_counts();
  return counts[static_cast<int>(CellShape::Hexahedron)] > 0;
}

/// The signed distance of every point to `plane`, straight from contiguous Float32 or
/// Float64 coordinates; false (nothing done) for other point layouts.
bool plane_distances(const mesh::Mesh& input, const Plane& plane, std::vector<double>& out) {
  const auto* m = std::get_if<mesh::UnstructuredMesh>(&input.geometry());
  if (!m) return false;
  const DataArray& points = m->points();
  const Vec3d o = plane.origin, n = plane.normal;
  auto fill = [&](const auto* xyz) {
    out.resize(points.size());
    for_each_chunk(IndexRange{0, out.size()}, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const auto* p = xyz + 3 * i;
        // Same operations and order as Plane::distance, so the result is bit-identical.
        out[i] = (p[0] - o.x) * n.x + (p[1] - o.y) * n.y + (p[2] - o.z) * n.z;
      }
    });
    return true;
  };
  if (points.dtype() == DType::Float32 && points.view<float>().contiguous()) return fill(points.view<float>().data());
  if (points.dtype() == DType::Float64 && points.view<double>().contiguous()) return fill(points.view<double>().data());
  return false;
}

}  // namespace

mesh::Mesh extract_iso_surface(const mesh::Mesh& input, const IsoScalars& scalars, const IsoOptions& options,
                               IsoStats* stats) {
  const bool centers = needs_centers(input);
  if (input.point_count() + (centers ? input.cell_count() : 0) >= 0xffffffffull)
    fail("iso-surface: {} points and {} cells exceed 32-bit ids", input.point_count(), input.cell_count());
  // Scalars as one contiguous float or double array: the field itself when it already is
  // one (zero copy), else converted or evaluated once per point.
  std::vector<double> converted;
  const float* as_float = nullptr;
  const double* as_double = nullptr;
  if (scalars.field) {
    const DataArray& f = *scalars.field;
    if (f.components() == 1 && f.dtype() == DType::Float32 && f.view<float>().contiguous())
      as_float = f.view<float>().data();
    else if (f.components() == 1 && f.dtype() == DType::Float64 && f.view<double>().contiguous())
      as_double = f.view<double>().data();
    else {
      converted.resize(f.size());
      f.visit([&](auto view) {
        for_each(IndexRange{0, f.size()},
                 [&](std::size_t i) { converted[i] = static_cast<double>(view(i, scalars.component)); });
      });
    }
  } else if (scalars.plane && plane_distances(input, *scalars.plane, converted)) {
  } else {
    converted.resize(input.point_count());
    mesh::visit_cells(input, [&](const auto& source) {
      for_each(IndexRange{0, converted.size()},
               [&](std::size_t i) { converted[i] = scalars.function(source.point(static_cast<std::int64_t>(i))); });
    });
  }
  if (!as_float && !as_double) as_double = converted.data();

  return mesh::visit_cells(input, [&](const auto& source) {
    std::size_t visited = 0;
    auto run = [&](auto array) {
      const auto tris = generate_triangles(source, array, options, visited);
      if (stats) {
        stats->cells_visited = visited;
        stats->triangles = tris.size();
        if (options.report_cut_cells) stats->cut_cells = cut_cells(tris);
      }
      return assemble(source, array, options, tris, centers,
                      stats && options.report_blend ? &stats->blend : nullptr);
    };
    return as_float ? run(ScalarArray<float>{as_float}) : run(ScalarArray<double>{as_double});
  });
}

}  // namespace strata::filters
