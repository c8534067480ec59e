#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"

namespace strata::mesh {

Mesh generate_shell(int mt, int nr, double r_inner, double r_outer) {
  Mesh mesh(ShellGrid(mt, nr, r_inner, r_outer));
  mesh.add_field({"temperature", Association::Point, sample_points(mesh, [&](const Vec3d& p) {
                    return mantle_temperature(p, r_inner, r_outer);
                  })});
  // The distance from the centre, so that a radial shell (the core-mantle boundary, say) is
  // one contour away, as TERRA's figures draw it.
  mesh.add_field({"radius", Association::Point, sample_points(mesh, [](const Vec3d& p) { return length(p); })});
  return mesh;
}

}  // namespace strata::mesh
