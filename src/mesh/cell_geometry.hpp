// Geometry of one cell from its vertex coordinates: measure, centroid, interpolation.
#pragma once

#include <span>

#include "core/math.hpp"
#include "mesh/cell_shape.hpp"

namespace strata::mesh {

/// Length (1D), area (2D) or signed volume (3D) of a cell. Volumes are exact for cells whose
/// faces are planar or bilinear (each face is fanned around its centroid); a positive volume
/// means the vertices follow VTK's ordering.
double cell_measure(CellShape shape, std::span<const Vec3d> points);

/// Average of the vertices.
Vec3d cell_centroid(CellShape shape, std::span<const Vec3d> points);

/// Interpolation weights (shape functions) at parametric coordinates `pcoords`; writes
/// vertex_count(shape) weights that sum to one.
void interpolation_weights(CellShape shape, const Vec3d& pcoords, std::span<double> weights);

/// The point at parametric coordinates `pcoords`.
Vec3d parametric_to_world(CellShape shape, std::span<const Vec3d> points, const Vec3d& pcoords);

/// Parametric coordinates of the cell's centre (where the weights are all equal for
/// symmetric shapes).
Vec3d parametric_center(CellShape shape);

}  // namespace strata::mesh
