#include "mesh/point_locator.hpp"

#include <cmath>

#include "core/error.hpp"
#include "mesh/cell_bins.hpp"
#include "mesh/shell_locator.hpp"

namespace strata::mesh {
namespace {

/// The cell index along one axis and the fraction within it; false outside [0, cells].
/// A point on an interior grid plane goes to the cell above it (half-open cells), one on the
/// far boundary to the last cell. `slack` (in cells) admits rounding just outside the grid.
inline bool axis_cell(double p, double origin, double spacing, std::int64_t cells, std::int64_t& index,
                      double& fraction) {
  constexpr double kSlack = 1e-9;
  const double u = (p - origin) / spacing;
  if (!(u >= -kSlack && u <= static_cast<double>(cells) + kSlack)) return false;  // also NaN
  index = std::clamp(static_cast<std::int64_t>(std::floor(u)), std::int64_t{0}, cells - 1);
  fraction = std::clamp(u - static_cast<double>(index), 0.0, 1.0);
  return true;
}

}  // namespace

bool locate_in_uniform(const UniformGrid& grid, const Vec3d& p, Location& out) {
  out.cell = -1;
  const auto& dims = grid.dims();
  const Vec3d &o = grid.origin(), &h = grid.spacing();
  std::int64_t i, j, k;
  double r, s, t;
  if (!axis_cell(p.x, o.x, h.x, dims[0] - 1, i, r) || !axis_cell(p.y, o.y, h.y, dims[1] - 1, j, s) ||
      !axis_cell(p.z, o.z, h.z, dims[2] - 1, k, t))
    return false;
  out.cell = i + (dims[0] - 1) * (j + (dims[1] - 1) * k);
  CellIds ids;
  grid.get(static_cast<std::size_t>(out.cell), ids);
  out.count = 8;
  out.ids = ids.ids;
  out.weights = {(1 - r) * (1 - s) * (1 - t), r * (1 - s) * (1 - t), r * s * (1 - t), (1 - r) * s * (1 - t),
                 (1 - r) * (1 - s) * t,       r * (1 - s) * t,       r * s * t,       (1 - r) * s * t};
  return true;
}

PointLocator::PointLocator(const Mesh& mesh) : geometry_(mesh.geometry()), bounds_(mesh.bounds()) {
  if (const auto* shell = std::get_if<ShellGrid>(&geometry_)) {
    shell_ = std::make_unique<ShellLocator>(*shell);
  } else if (const auto* u = std::get_if<UnstructuredMesh>(&geometry_)) {
    if (mesh.dimension() != 3) fail("point locator: the mesh has no 3D cells (dimension {})", mesh.dimension());
    bins_ = std::make_unique<CellBins>(*u);
  } else if (const auto* s = std::get_if<StructuredGrid>(&geometry_)) {
    // A curvilinear grid's cells are binned like any explicit cells: made explicit once.
    if (mesh.dimension() != 3) fail("point locator: the mesh has no 3D cells (dimension {})", mesh.dimension());
    bins_ = std::make_unique<CellBins>(explicit_cells(*s));
  }
}

PointLocator::~PointLocator() = default;
PointLocator::PointLocator(PointLocator&&) noexcept = default;
PointLocator& PointLocator::operator=(PointLocator&&) noexcept = default;

bool PointLocator::locate(const Vec3d& p, Location& out) const {
  if (shell_) return shell_->locate(p, out);
  if (bins_) return bins_->locate(p, out);
  return locate_in_uniform(std::get<UniformGrid>(geometry_), p, out);
}

}  // namespace strata::mesh
