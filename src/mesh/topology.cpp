#include "mesh/topology.hpp"

#include <algorithm>
#include <atomic>

#include "core/uninitialized_array.hpp"

namespace strata::mesh {
namespace {

constexpr std::uint32_t kPad = 0xffffffffu;

void check_size(const Mesh& mesh) {
  if (mesh.point_count() >= kPad || mesh.cell_count() >= kPad)
    fail("topology: {} points and {} cells exceed 32-bit ids", mesh.point_count(), mesh.cell_count());
}

// One face (or edge) filed under its smallest point id: the other ids sorted, and where it
// came from.
struct Entry {
  std::array<std::uint32_t, 3> rest;
  std::uint32_t cell;
  std::uint8_t local;
  // Element by element: std::array's operators call memcmp, which dominated the sort.
  bool operator<(const Entry& o) const {
    if (rest[0] != o.rest[0]) return rest[0] < o.rest[0];
    if (rest[1] != o.rest[1]) return rest[1] < o.rest[1];
    if (rest[2] != o.rest[2]) return rest[2] < o.rest[2];
    if (cell != o.cell) return cell < o.cell;
    return local < o.local;
  }
  bool same_key(const Entry& o) const {
    return rest[0] == o.rest[0] && rest[1] == o.rest[1] && rest[2] == o.rest[2];
  }
};

// Sorts a bucket; buckets hold about 20 entries, where insertion sort beats std::sort.
void sort_bucket(Entry* first, Entry* last) {
  if (last - first < 2) return;  // (an empty bucket may be two null pointers)
  if (last - first > 32) return std::sort(first, last);
  for (Entry* i = first + 1; i < last; ++i) {
    const Entry e = *i;
    Entry* j = i;
    for (; j > first && e < *(j - 1); --j) *j = *(j - 1);
    *j = e;
  }
}

// Counting sort of entries into buckets by smallest point id. `emit(source, cell, ids, f)`
// calls f(min_id, Entry) for every face or edge of a cell.
template <class Emit>
void bucket_entries(const Mesh& mesh, Emit emit, std::vector<std::uint32_t>& offsets,
                    UninitializedArray<Entry>& entries) {
  const std::size_t npoints = mesh.point_count();
  std::vector<std::uint32_t> counts(npoints + 1, 0);
  visit_cells(mesh, [&](const auto& source) {
    for_each_chunk(IndexRange{0, source.cell_count()}, [&](std::size_t begin, std::size_t end) {
      CellIds ids;
      for (std::size_t c = begin; c < end; ++c) {
        source.get(c, ids);
        emit(c, ids, [&](std::uint32_t key, const Entry&) {
          std::atomic_ref<std::uint32_t>(counts[key]).fetch_add(1, std::memory_order_relaxed);
        });
      }
    });
  });
  const std::uint32_t total = exclusive_scan(counts);
  offsets = counts;  // bucket starts; counts becomes the fill cursor
  entries = UninitializedArray<Entry>(total);  // the fill below writes every entry
  visit_cells(mesh, [&](const auto& source) {
    for_each_chunk(IndexRange{0, source.cell_count()}, [&](std::size_t begin, std::size_t end) {
      CellIds ids;
      for (std::size_t c = begin; c < end; ++c) {
        source.get(c, ids);
        emit(c, ids, [&](std::uint32_t key, const Entry& e) {
          entries[std::atomic_ref<std::uint32_t>(counts[key]).fetch_add(1, std::memory_order_relaxed)] = e;
        });
      }
    });
  });
  offsets.back() = total;
  // Sort each bucket so that equal keys are adjacent and the order is deterministic.
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    sort_bucket(entries.begin() + offsets[p], entries.begin() + offsets[p + 1]);
  }, 1024);
}

// Sorts up to four ids and files the face under the smallest.
template <class Sink>
void file_face(std::size_t cell, int local, std::array<std::uint32_t, 4> v, int n, Sink& sink) {
  // A sorting network for 2, 3 or 4 ids (std::sort's call overhead showed in profiles).
  auto order = [&v](int i, int j) {
    if (v[j] < v[i]) std::swap(v[i], v[j]);
  };
  if (n == 4) {
    order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  } else if (n == 3) {
    order(0, 1), order(1, 2), order(0, 1);
  } else if (n == 2) {
    order(0, 1);
  }
  Entry e{{n > 1 ? v[1] : kPad, n > 2 ? v[2] : kPad, n > 3 ? v[3] : kPad},
          static_cast<std::uint32_t>(cell),
          static_cast<std::uint8_t>(local)};
  sink(v[0], e);
}

// Files the faces of a cell of the given dimension (the edges of a 2D cell); cells of
// other dimensions have none here.
template <class Sink>
void file_cell_faces(int dimension, std::size_t cell, const CellIds& ids, Sink& sink) {
  const ShapeInfo& info = shape_info(ids.shape);
  if (info.dimension != dimension) return;
  const int n = dimension == 2 ? info.edge_count : info.face_count;
  for (int f = 0; f < n; ++f) {
    const int count = dimension == 2 ? 2 : info.faces[f].count;
    std::array<std::uint32_t, 4> v{};
    for (int k = 0; k < count; ++k)
      v[k] = static_cast<std::uint32_t>(ids.ids[dimension == 2 ? info.edges[f][k] : info.faces[f].vertices[k]]);
    file_face(cell, f, v, count, sink);
  }
}

}  // namespace

std::vector<std::array<std::uint32_t, 2>> unique_edges(const Mesh& mesh) {
  check_size(mesh);
  auto emit = [](std::size_t cell, const CellIds& ids, auto&& sink) {
    const ShapeInfo& info = shape_info(ids.shape);
    for (int e = 0; e < info.edge_count; ++e) {
      std::array<std::uint32_t, 4> v{static_cast<std::uint32_t>(ids.ids[info.edges[e][0]]),
                                     static_cast<std::uint32_t>(ids.ids[info.edges[e][1]]), 0, 0};
      file_face(cell, e, v, 2, sink);
    }
  };
  std::vector<std::uint32_t> offsets;
  UninitializedArray<Entry> entries;
  bucket_entries(mesh, emit, offsets, entries);
  // Count unique edges per point, then write them in point order.
  const std::size_t npoints = mesh.point_count();
  std::vector<std::uint32_t> unique(npoints + 1, 0);
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    std::uint32_t n = 0;
    for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i) n += i == offsets[p] || !entries[i].same_key(entries[i - 1]);
    unique[p] = n;
  }, 1024);
  const std::uint32_t total = exclusive_scan(unique);
  std::vector<std::array<std::uint32_t, 2>> edges(total);
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    std::uint32_t out = unique[p];
    for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i)
      if (i == offsets[p] || !entries[i].same_key(entries[i - 1]))
        edges[out++] = {static_cast<std::uint32_t>(p), entries[i].rest[0]};
  }, 1024);
  return edges;
}

FaceTopology unique_faces(const Mesh& mesh) {
  check_size(mesh);
  const int dimension = mesh.dimension();
  auto emit = [dimension](std::size_t cell, const CellIds& ids, auto&& sink) {
    file_cell_faces(dimension, cell, ids, sink);
  };
  std::vector<std::uint32_t> offsets;
  UninitializedArray<Entry> entries;
  if (dimension >= 2) bucket_entries(mesh, emit, offsets, entries);

  // Runs of equal keys are one face: one entry on the boundary, two inside.
  const std::size_t npoints = dimension >= 2 ? mesh.point_count() : 0;
  std::vector<std::uint32_t> unique(npoints + 1, 0);
  std::atomic<std::uint32_t> shared_by_three{kPad};
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    std::uint32_t n = 0;
    for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i) {
      const bool starts = i == offsets[p] || !entries[i].same_key(entries[i - 1]);
      n += starts;
      if (i >= offsets[p] + 2 && entries[i].same_key(entries[i - 2])) shared_by_three = static_cast<std::uint32_t>(p);
    }
    unique[p] = n;
  }, 1024);
  if (shared_by_three != kPad)
    fail("mesh is not manifold: a face at point {} is shared by more than two cells", shared_by_three.load());
  const std::uint32_t total = exclusive_scan(unique);

  FaceTopology out;
  out.sizes.resize(total);
  out.vertices.resize(total);
  out.cells.resize(total);
  out.local_faces.resize(total);
  visit_cells(mesh, [&](const auto& source) {
    for_each(IndexRange{0, npoints}, [&](std::size_t p) {
      std::uint32_t f = unique[p];
      CellIds ids;
      for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i) {
        if (i > offsets[p] && entries[i].same_key(entries[i - 1])) continue;
        const Entry& first = entries[i];
        const bool pair = i + 1 < offsets[p + 1] && entries[i + 1].same_key(first);
        source.get(first.cell, ids);
        const ShapeInfo& info = shape_info(ids.shape);
        std::array<std::uint32_t, 4> v{kPad, kPad, kPad, kPad};
        int n;
        if (dimension == 2) {
          n = 2;
          for (int k = 0; k < 2; ++k) v[k] = static_cast<std::uint32_t>(ids.ids[info.edges[first.local][k]]);
        } else {
          n = info.faces[first.local].count;
          for (int k = 0; k < n; ++k) v[k] = static_cast<std::uint32_t>(ids.ids[info.faces[first.local].vertices[k]]);
        }
        out.sizes[f] = static_cast<std::uint8_t>(n);
        out.vertices[f] = v;
        out.cells[f] = {first.cell, pair ? entries[i + 1].cell : kNoCell};
        out.local_faces[f] = {first.local, pair ? entries[i + 1].local : std::uint8_t{0xff}};
        ++f;
      }
    }, 1024);
  });
  return out;
}

std::vector<CellFace> exposed_faces(const Mesh& mesh, std::span<const std::uint8_t> keep) {
  check_size(mesh);
  if (!keep.empty() && keep.size() != mesh.cell_count())
    fail("exposed faces: mask of {} entries for {} cells", keep.size(), mesh.cell_count());
  const int dimension = mesh.dimension();
  if (dimension < 2) return {};
  auto emit = [dimension, keep](std::size_t cell, const CellIds& ids, auto&& sink) {
    if (keep.empty() || keep[cell]) file_cell_faces(dimension, cell, ids, sink);
  };
  std::vector<std::uint32_t> offsets;
  UninitializedArray<Entry> entries;
  bucket_entries(mesh, emit, offsets, entries);
  const std::size_t npoints = mesh.point_count();
  // Unmatched entries, counted per point and then written in point order.
  auto single = [&](std::uint32_t i, std::size_t p) {
    return (i == offsets[p] || !entries[i].same_key(entries[i - 1])) &&
           (i + 1 == offsets[p + 1] || !entries[i].same_key(entries[i + 1]));
  };
  std::vector<std::uint32_t> count(npoints + 1, 0);
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    std::uint32_t n = 0;
    for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i) n += single(i, p);
    count[p] = n;
  }, 1024);
  const std::uint32_t total = exclusive_scan(count);
  std::vector<CellFace> out(total);
  for_each(IndexRange{0, npoints}, [&](std::size_t p) {
    std::uint32_t o = count[p];
    for (std::uint32_t i = offsets[p]; i < offsets[p + 1]; ++i)
      if (single(i, p)) out[o++] = {entries[i].cell, entries[i].local};
  }, 1024);
  return out;
}

std::vector<std::uint32_t> boundary_faces(const FaceTopology& faces) {
  std::vector<std::uint32_t> out;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (faces.is_boundary(f)) out.push_back(static_cast<std::uint32_t>(f));
  return out;
}

DualGraph dual_graph(const FaceTopology& faces, std::size_t cell_count) {
  DualGraph graph;
  graph.offsets.assign(cell_count + 1, 0);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces.is_boundary(f)) continue;
    ++graph.offsets[faces.cells[f][0]];
    ++graph.offsets[faces.cells[f][1]];
  }
  const std::uint32_t total = exclusive_scan(graph.offsets);
  graph.offsets.back() = total;
  graph.neighbors.resize(total);
  std::vector<std::uint32_t> cursor(graph.offsets.begin(), graph.offsets.end() - 1);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (faces.is_boundary(f)) continue;
    const auto [a, b] = faces.cells[f];
    graph.neighbors[cursor[a]++] = b;
    graph.neighbors[cursor[b]++] = a;
  }
  return graph;
}

}  // namespace strata::mesh
