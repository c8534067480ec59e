#include "filters/boundary.hpp"

#include "core/error.hpp"
#include "core/timer.hpp"
#include "filters/surface_output.hpp"
#include "mesh/topology.hpp"

namespace strata::filters {

std::vector<mesh::CellFace> boundary_faces(const mesh::Mesh& input, const BoundaryOptions& options,
                                           std::span<const std::uint8_t> keep) {
  std::vector<mesh::CellFace> faces = mesh::exposed_faces(input, keep);
  if (!options.interior_faces.empty()) {
    const auto interior = options.interior_faces;
    if (interior.size() != input.cell_count())
      fail("boundary: interior-face mask of {} entries for {} cells", interior.size(), input.cell_count());
    std::erase_if(faces, [interior](const mesh::CellFace& f) { return (interior[f.cell] >> f.local) & 1u; });
  }
  return faces;
}

mesh::Mesh boundary(const mesh::Mesh& input, const BoundaryOptions& options, FilterReport* report,
                    std::span<const std::uint8_t> keep) {
  Stopwatch clock;
  std::vector<mesh::CellFace> found;
  if (options.faces.empty()) found = boundary_faces(input, options, keep);
  const std::span<const mesh::CellFace> faces =
      options.faces.empty() ? std::span<const mesh::CellFace>(found) : options.faces;
  for (const mesh::CellFace& f : faces)
    if (f.cell >= input.cell_count()) fail("boundary: a given face of cell {} of {}", f.cell, input.cell_count());
  const bool lines = input.dimension() == 2;
  PointGather points(input.point_count());
  std::vector<std::int32_t> connectivity;
  std::vector<std::uint32_t> owner;  // input cell of each output cell
  connectivity.reserve(faces.size() * 6);
  mesh::visit_cells(input, [&](const auto& source) {
    mesh::CellIds ids;
    for (const mesh::CellFace& face : faces) {
      source.get(face.cell, ids);
      const mesh::ShapeInfo& info = mesh::shape_info(ids.shape);
      if (lines) {
        for (int k = 0; k < 2; ++k) connectivity.push_back(points.add(ids.ids[info.edges[face.local][k]]));
        owner.push_back(face.cell);
        continue;
      }
      const mesh::FaceTable& f = info.faces[face.local];
      std::int64_t v[4];
      for (int k = 0; k < f.count; ++k) v[k] = ids.ids[f.vertices[k]];
      // Triangles (0,1,2) and, for a quad, (0,2,3) after rotating the smallest id to 0.
      int first = 0;
      if (f.count == 4) {
        if (std::min(v[1], v[3]) < std::min(v[0], v[2])) first = 1;
      }
      for (int t = 0; t + 2 < f.count; ++t) {
        connectivity.push_back(points.add(v[first]));
        connectivity.push_back(points.add(v[(first + t + 1) % f.count]));
        connectivity.push_back(points.add(v[(first + t + 2) % f.count]));
        owner.push_back(face.cell);
      }
    }
  });
  mesh::Mesh out(mesh::UnstructuredMesh(gather_points(input, points.order()),
                                        lines ? mesh::CellShape::Line : mesh::CellShape::Triangle,
                                        DataArray::owned(std::move(connectivity))));
  gather_point_fields(input, points.order(), out);
  gather_cell_fields(input, owner, out);
  if (options.normals && !lines) add_vertex_normals(out);
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = input.cell_count();
  }
  return out;
}

}  // namespace strata::filters
