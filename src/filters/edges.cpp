#include "filters/edges.hpp"

#include <atomic>
#include <cmath>
#include <numbers>

#include <tbb/parallel_sort.h>

#include "core/timer.hpp"
#include "filters/cell_subset.hpp"
#include "filters/surface_output.hpp"
#include "mesh/topology.hpp"

namespace strata::filters {
namespace {

using Edge = std::array<std::uint32_t, 2>;

// The surface's polygons: their point ids in winding order, and their unit normals.
struct Polygons {
  std::vector<std::array<std::uint32_t, 4>> ids;
  std::vector<std::uint8_t> sizes;
  std::vector<Vec3d> normals;
};

Polygons surface_polygons(const mesh::Mesh& input) {
  if (input.point_count() >= 0xffffffffu) fail("edges: {} points exceed 32-bit ids", input.point_count());
  Polygons out;
  mesh::visit_cells(input, [&](const auto& source) {
    auto add = [&](std::size_t i, const mesh::CellIds& cell, const std::uint8_t* local, int n) {
      Vec3d normal{};  // Newell's: robust for quadrilaterals that are not quite planar
      for (int k = 0; k < n; ++k) {
        out.ids[i][k] = static_cast<std::uint32_t>(cell.ids[local[k]]);
        normal += cross(source.point(cell.ids[local[k]]), source.point(cell.ids[local[(k + 1) % n]]));
      }
      out.sizes[i] = static_cast<std::uint8_t>(n);
      out.normals[i] = normalize(normal);
    };
    auto resize = [&](std::size_t n) {
      out.ids.resize(n);
      out.sizes.resize(n);
      out.normals.resize(n);
    };
    if (input.dimension() == 3) {
      const std::vector<mesh::CellFace> faces = mesh::exposed_faces(input);
      resize(faces.size());
      for_each(IndexRange{0, faces.size()}, [&](std::size_t i) {
        mesh::CellIds cell;
        source.get(faces[i].cell, cell);
        const mesh::FaceTable& face = mesh::shape_info(cell.shape).faces[faces[i].local];
        add(i, cell, face.vertices.data(), face.count);
      });
      return;
    }
    static constexpr std::uint8_t kIdentity[4] = {0, 1, 2, 3};
    const auto cells = select_indices(source.cell_count(),
                                      [&](std::size_t c) { return mesh::shape_info(source.shape(c)).dimension == 2; });
    resize(cells.size());
    for_each(IndexRange{0, cells.size()}, [&](std::size_t i) {
      mesh::CellIds cell;
      source.get(cells[i], cell);
      add(i, cell, kIdentity, cell.count);
    });
  });
  return out;
}

// Edges of the surface that the mode selects, sorted.
std::vector<Edge> surface_edges(const mesh::Mesh& input, const EdgesOptions& options) {
  const Polygons polygons = surface_polygons(input);
  struct Entry {
    Edge edge;
    std::uint32_t polygon;
  };
  std::vector<std::uint32_t> start(polygons.sizes.begin(), polygons.sizes.end());
  std::vector<Entry> entries(exclusive_scan(start));
  for_each(IndexRange{0, start.size()}, [&](std::size_t p) {
    const int n = polygons.sizes[p];
    for (int k = 0; k < n; ++k) {
      const std::uint32_t a = polygons.ids[p][k], b = polygons.ids[p][(k + 1) % n];
      entries[start[p] + k] = {{std::min(a, b), std::max(a, b)}, static_cast<std::uint32_t>(p)};
    }
  });
  tbb::parallel_sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.edge != y.edge ? x.edge < y.edge : x.polygon < y.polygon;
  });
  // Runs of equal edges: one run per surface edge, one entry per polygon around it.
  const auto runs =
      select_indices(entries.size(), [&](std::size_t i) { return i == 0 || entries[i].edge != entries[i - 1].edge; });
  const bool volume = input.dimension() == 3;
  const double cos_angle = std::cos(options.feature_angle * std::numbers::pi / 180);
  const auto kept = select_indices(runs.size(), [&](std::size_t r) {
    const std::size_t size = (r + 1 < runs.size() ? runs[r + 1] : entries.size()) - runs[r];
    if (options.mode == EdgesOptions::Boundary) return volume || size == 1;
    if (size != 2) return true;  // the border, or a non-manifold edge
    return dot(polygons.normals[entries[runs[r]].polygon], polygons.normals[entries[runs[r] + 1].polygon]) < cos_angle;
  });
  std::vector<Edge> out(kept.size());
  for_each(IndexRange{0, kept.size()}, [&](std::size_t i) { out[i] = entries[runs[kept[i]]].edge; });
  return out;
}

// Line cells for the edges, over the points they use.
mesh::Mesh lines(const mesh::Mesh& input, const std::vector<Edge>& edges) {
  std::vector<std::uint8_t> used(input.point_count(), 0);
  for_each(IndexRange{0, edges.size()}, [&](std::size_t e) {
    for (std::uint32_t p : edges[e]) std::atomic_ref<std::uint8_t>(used[p]).store(1, std::memory_order_relaxed);
  });
  const PointSubset points = compact_points(used);
  std::vector<std::int32_t> connectivity(2 * edges.size());
  for_each(IndexRange{0, edges.size()}, [&](std::size_t e) {
    connectivity[2 * e] = points.renumber[edges[e][0]];
    connectivity[2 * e + 1] = points.renumber[edges[e][1]];
  });
  mesh::Mesh out(mesh::UnstructuredMesh(gather_points(input, points.ids), mesh::CellShape::Line,
                                        DataArray::owned(std::move(connectivity))));
  gather_point_fields(input, points.ids, out);
  const double length = mesh::visit_cells(input, [&](const auto& source) {
    return reduce(
        IndexRange{0, edges.size()}, 0.0,
        [&](std::size_t begin, std::size_t end) {
          double sum = 0;
          for (std::size_t e = begin; e < end; ++e)
            sum += strata::length(source.point(edges[e][1]) - source.point(edges[e][0]));
          return sum;
        },
        std::plus<double>());
  });
  out.add_field({"length", mesh::Association::Global, DataArray::owned(std::vector<double>{length})});
  return out;
}

}  // namespace

mesh::Mesh edges(const mesh::Mesh& input, const EdgesOptions& options, FilterReport* report) {
  if (!(options.feature_angle >= 0 && options.feature_angle <= 180))
    fail("edges: feature angle {} (must be 0 to 180 degrees)", options.feature_angle);
  Stopwatch clock;
  const bool surface = options.mode != EdgesOptions::All && input.dimension() >= 2;
  mesh::Mesh out = lines(input, surface ? surface_edges(input, options) : mesh::unique_edges(input));
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
