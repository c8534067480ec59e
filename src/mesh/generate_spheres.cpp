#include <array>
#include <limits>
#include <vector>

#include "mesh/analytic_fields.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/generate.hpp"

namespace strata::mesh {
namespace {

struct Sphere {
  Vec3d center;
  double radius;
};

constexpr std::array<Sphere, 3> kSpheres = {{{{0.3, 0.3, 0.35}, 0.16}, {{0.7, 0.45, 0.6}, 0.2}, {{0.35, 0.72, 0.7}, 0.13}}};

// Signed distance to the nearest sphere surface and the index (1-based) of the sphere
// containing p, or 0.
std::pair<double, int> nearest_sphere(const Vec3d& p) {
  double best = std::numeric_limits<double>::infinity();
  int inside = 0;
  for (int s = 0; s < 3; ++s) {
    const double d = length(p - kSpheres[s].center) - kSpheres[s].radius;
    if (d < best) best = d;
    if (d < 0) inside = s + 1;
  }
  return {best, inside};
}

}  // namespace

Mesh generate_spheres(int n) {
  BoxOptions options;
  options.shape = BoxShape::Tet;
  options.tets_per_hex = 6;
  options.n = n;
  Mesh box = generate_box(options);
  const auto& grid = std::get<UnstructuredMesh>(box.geometry());
  Mesh mesh(grid);
  std::vector<std::int32_t> material(mesh.cell_count());
  for_each_cell(mesh, [&](std::size_t c, const Cell& cell) {
    material[c] = nearest_sphere(cell_centroid(cell.shape, cell.coordinates())).second;
  });
  mesh.add_field({"material", Association::Cell, DataArray::owned(std::move(material))});
  mesh.add_field(
      {"distance", Association::Point, sample_points(mesh, [](const Vec3d& p) { return nearest_sphere(p).first; })});
  return mesh;
}

}  // namespace strata::mesh
