#include "filters/clip.hpp"

#include <tbb/parallel_sort.h>

#include "core/timer.hpp"
#include "filters/boundary.hpp"
#include "filters/cell_subset.hpp"
#include "filters/plane_split.hpp"
#include "filters/surface_output.hpp"
#include "filters/triangle_clip.hpp"
#include "mesh/cell_geometry.hpp"

namespace strata::filters {
namespace {

std::vector<Plane> unit_planes(const ClipOptions& options) {
  if (options.planes.empty()) fail("clip: no planes given");
  std::vector<Plane> planes;
  for (const Plane& plane : options.planes) planes.push_back(plane.unit());
  return planes;
}

// Element mode: a cell is kept when its centroid is on the kept side.
std::vector<std::uint8_t> element_mask(const mesh::Mesh& input, const std::vector<Plane>& planes, bool inside_out) {
  std::vector<std::uint8_t> keep(input.cell_count());
  mesh::for_each_cell(input, [&](std::size_t c, const mesh::Cell& cell) {
    const Vec3d centre = mesh::cell_centroid(cell.shape, cell.coordinates());
    bool inside = true;
    for (const Plane& plane : planes) inside = inside && plane.distance(centre) >= 0;
    keep[c] = inside != inside_out;
  });
  return keep;
}

// Exact mode: the input cut by each plane in turn (both sides kept when inside out, since
// the complement is a union), with the input's cell fields on the pieces. `keep` is empty
// when every cell is kept.
struct ExactCells {
  mesh::Mesh cells;
  std::vector<std::uint8_t> keep;
};

ExactCells exact_cells(const mesh::Mesh& input, const std::vector<Plane>& planes, bool inside_out) {
  PlaneSplit split = split_by_plane(input, {}, {}, planes[0], inside_out);
  for (std::size_t i = 1; i < planes.size(); ++i)
    split = split_by_plane(split.cells, split.origin, split.inside, planes[i], inside_out);
  gather_cell_fields(input, split.origin, split.cells);
  ExactCells out{std::move(split.cells), {}};
  if (inside_out) {
    out.keep.resize(split.inside.size());
    for_each(IndexRange{0, out.keep.size()}, [&](std::size_t c) { out.keep[c] = split.inside[c] ? 0 : 1; });
  }
  return out;
}

// Removes pairs of triangles on the same three points. They appear where a whole cell meets
// a cut one: its quadrilateral face and the cut cell's two triangles there are all exposed,
// and the quadrilateral's triangles (same diagonal) coincide with them, facing the other way.
mesh::Mesh drop_coincident_triangles(mesh::Mesh surface) {
  const auto conn = std::get<mesh::UnstructuredMesh>(surface.geometry()).connectivity().view<std::int32_t>();
  const std::size_t n = surface.cell_count();
  struct Face {
    std::array<std::int32_t, 3> v;
    std::uint32_t triangle;
  };
  std::vector<Face> faces(n);
  for_each(IndexRange{0, n}, [&](std::size_t t) {
    std::array<std::int32_t, 3> v = {conn(3 * t), conn(3 * t + 1), conn(3 * t + 2)};
    std::sort(v.begin(), v.end());
    faces[t] = {v, static_cast<std::uint32_t>(t)};
  });
  tbb::parallel_sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.v < b.v; });
  std::vector<std::uint8_t> keep(n, 1);
  std::size_t dropped = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (faces[i].v != faces[i - 1].v) continue;
    keep[faces[i].triangle] = keep[faces[i - 1].triangle] = 0;
    ++dropped;
  }
  return dropped ? extract_cells(surface, keep) : surface;
}

mesh::Mesh exact_surface(const mesh::Mesh& input, const std::vector<Plane>& planes, const ClipOptions& options) {
  const ExactCells split = exact_cells(input, planes, options.inside_out);
  mesh::Mesh surface = drop_coincident_triangles(boundary(split.cells, {.normals = false}, nullptr, split.keep));
  if (options.normals) add_vertex_normals(surface);
  return surface;
}

void finish(FilterReport* report, const Stopwatch& clock, const mesh::Mesh& input) {
  if (!report) return;
  report->seconds = clock.seconds();
  report->cells_visited = input.cell_count();
}

}  // namespace

mesh::Mesh clip_cells(const mesh::Mesh& input, const ClipOptions& options, FilterReport* report) {
  Stopwatch clock;
  const std::vector<Plane> planes = unit_planes(options);
  mesh::Mesh out;
  if (options.mode == ClipOptions::Element) {
    out = extract_cells(input, element_mask(input, planes, options.inside_out));
  } else if (is_triangle_surface(input) && planes.size() <= 8) {
    // The surfaces a scene clips every frame.
    PointBlend blend;
    out = clip_triangles(input, planes, options.inside_out, options.report_blend && report ? &blend : nullptr);
    if (options.report_blend && report) report->blend = std::move(blend);
  } else {
    const ExactCells split = exact_cells(input, planes, options.inside_out);
    out = extract_cells(split.cells, split.keep);
  }
  finish(report, clock, input);
  return out;
}

mesh::Mesh clip(const mesh::Mesh& input, const ClipOptions& options, FilterReport* report) {
  Stopwatch clock;
  const std::vector<Plane> planes = unit_planes(options);
  mesh::Mesh out;
  if (input.dimension() < 3) {
    out = clip_cells(input, options, report);
    if (options.normals) add_vertex_normals(out);
  } else if (options.mode == ClipOptions::Element) {
    out = boundary(input, {.normals = options.normals}, nullptr, element_mask(input, planes, options.inside_out));
  } else {
    out = exact_surface(input, planes, options);
  }
  finish(report, clock, input);
  return out;
}

}  // namespace strata::filters
