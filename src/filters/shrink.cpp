#include "filters/shrink.hpp"

#include <algorithm>
#include <limits>

#include "core/timer.hpp"
#include "filters/surface_output.hpp"
#include "mesh/cell_geometry.hpp"

namespace strata::filters {
namespace {

using mesh::CellShape;

// What one input cell becomes.
struct Output {
  int points = 0, cells = 0, ids = 0;
};

Output output_of(CellShape shape) {
  const mesh::ShapeInfo& info = mesh::shape_info(shape);
  Output out{info.vertex_count, 0, 0};
  switch (info.dimension) {
    case 3:
      for (int f = 0; f < info.face_count; ++f) out.cells += info.faces[f].count - 2;
      out.ids = 3 * out.cells;
      break;
    case 2:
      out.cells = info.vertex_count - 2, out.ids = 3 * out.cells;
      break;
    default:
      out.cells = 1, out.ids = info.vertex_count;
      break;  // a line or a vertex
  }
  return out;
}

// Writes polygon (local vertices `v`) as triangles of output points base + local, starting
// at the smallest input id so that quadrilaterals split like boundary()'s.
int write_polygon(const mesh::CellIds& ids, const std::uint8_t* v, int n, std::int32_t base, std::int32_t* out) {
  int first = 0;
  if (n == 4 && std::min(ids.ids[v[1]], ids.ids[v[3]]) < std::min(ids.ids[v[0]], ids.ids[v[2]])) first = 1;
  for (int t = 0; t + 2 < n; ++t) {
    out[3 * t] = base + v[first];
    out[3 * t + 1] = base + v[(first + t + 1) % n];
    out[3 * t + 2] = base + v[(first + t + 2) % n];
  }
  return 3 * (n - 2);
}

// The output cells of one input cell; returns how many ids were written.
int write_cells(const mesh::CellIds& ids, std::int32_t base, std::int32_t* out) {
  const mesh::ShapeInfo& info = mesh::shape_info(ids.shape);
  if (info.dimension == 3) {
    int written = 0;
    for (int f = 0; f < info.face_count; ++f)
      written += write_polygon(ids, info.faces[f].vertices.data(), info.faces[f].count, base, out + written);
    return written;
  }
  static constexpr std::uint8_t kIdentity[4] = {0, 1, 2, 3};
  if (info.dimension == 2) return write_polygon(ids, kIdentity, ids.count, base, out);
  for (int k = 0; k < ids.count; ++k) out[k] = base + k;
  return ids.count;
}

template <class T>
T check_total(T total, const char* what) {
  if (total > std::numeric_limits<std::int32_t>::max()) fail("shrink: {} output {} exceed 32-bit ids", total, what);
  return total;
}

// Where each input cell's output starts: offsets of its points, cells and ids.
struct Layout {
  std::vector<std::int64_t> points, cells, ids;
  bool triangles_only = true;  // no lines or vertices: one shape, no offsets needed
};

Layout count(const mesh::Mesh& input) {
  const std::size_t n = input.cell_count();
  Layout l{std::vector<std::int64_t>(n + 1), std::vector<std::int64_t>(n + 1), std::vector<std::int64_t>(n + 1)};
  mesh::visit_cells(input, [&](const auto& source) {
    for_each(IndexRange{0, n}, [&](std::size_t c) {
      const Output o = output_of(source.shape(c));
      l.points[c] = o.points, l.cells[c] = o.cells, l.ids[c] = o.ids;
    });
  });
  l.points[n] = check_total(exclusive_scan(l.points), "points");
  l.cells[n] = check_total(exclusive_scan(l.cells), "cells");
  l.ids[n] = check_total(exclusive_scan(l.ids), "ids");
  const auto shapes = input.shape_counts();
  l.triangles_only = shapes[static_cast<int>(CellShape::Vertex)] + shapes[static_cast<int>(CellShape::Line)] == 0;
  return l;
}

bool has_fields(const mesh::Mesh& input, mesh::Association association) {
  const auto& all = input.fields().all();
  return std::any_of(all.begin(), all.end(), [&](const mesh::Field& f) { return f.association == association; });
}

}  // namespace

mesh::Mesh shrink(const mesh::Mesh& input, const ShrinkOptions& options, FilterReport* report) {
  if (!(options.factor > 0 && options.factor <= 1)) fail("shrink: factor {} (must be in (0, 1])", options.factor);
  Stopwatch clock;
  const Layout l = count(input);
  const auto npoints = static_cast<std::size_t>(l.points.back()), ncells = static_cast<std::size_t>(l.cells.back());
  std::vector<float> xyz(3 * npoints);
  std::vector<std::int32_t> connectivity(static_cast<std::size_t>(l.ids.back()));
  // Where copies come from: only kept when there are fields to copy.
  std::vector<std::int64_t> source_point(has_fields(input, mesh::Association::Point) ? npoints : 0);
  std::vector<std::uint32_t> owner(has_fields(input, mesh::Association::Cell) ? ncells : 0);
  std::vector<std::uint8_t> shapes(l.triangles_only ? 0 : ncells);
  std::vector<std::int32_t> offsets(l.triangles_only ? 0 : ncells + 1);
  const double f = options.factor;
  mesh::for_each_cell(input, [&](std::size_t c, const mesh::Cell& cell) {
    const Vec3d centre = mesh::cell_centroid(cell.shape, cell.coordinates());
    const auto base = static_cast<std::size_t>(l.points[c]);
    for (int k = 0; k < cell.count; ++k) {
      const Vec3d p = centre + (cell.points[k] - centre) * f;
      xyz[3 * (base + k)] = static_cast<float>(p.x);
      xyz[3 * (base + k) + 1] = static_cast<float>(p.y);
      xyz[3 * (base + k) + 2] = static_cast<float>(p.z);
      if (!source_point.empty()) source_point[base + k] = cell.ids[k];
    }
    write_cells(cell, static_cast<std::int32_t>(base), connectivity.data() + l.ids[c]);
    const CellShape shape = mesh::shape_info(cell.shape).dimension >= 2 ? CellShape::Triangle : cell.shape;
    for (auto o = static_cast<std::size_t>(l.cells[c]); o < static_cast<std::size_t>(l.cells[c + 1]); ++o) {
      if (!owner.empty()) owner[o] = static_cast<std::uint32_t>(c);
      if (l.triangles_only) continue;
      shapes[o] = static_cast<std::uint8_t>(shape);
      offsets[o] =
          static_cast<std::int32_t>(l.ids[c] + static_cast<std::int64_t>(o - l.cells[c]) * mesh::vertex_count(shape));
    }
  });
  if (!l.triangles_only) offsets.back() = static_cast<std::int32_t>(l.ids.back());

  DataArray xyz_array = DataArray::owned(std::move(xyz), 3);
  DataArray conn = DataArray::owned(std::move(connectivity));
  mesh::Mesh out = l.triangles_only ? mesh::Mesh(mesh::UnstructuredMesh(xyz_array, CellShape::Triangle, conn))
                                    : mesh::Mesh(mesh::UnstructuredMesh(xyz_array, DataArray::owned(std::move(shapes)),
                                                                        DataArray::owned(std::move(offsets)), conn));
  if (!source_point.empty()) gather_point_fields(input, source_point, out);
  if (!owner.empty()) gather_cell_fields(input, owner, out);
  if (options.normals) add_vertex_normals(out);
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
