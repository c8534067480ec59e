// Analytic fields for generated meshes: smooth test fields with known isosurfaces, and a
// mantle-like temperature for the spherical shell.
#pragma once

#include <functional>

#include "core/data_array.hpp"
#include "core/math.hpp"
#include "mesh/mesh.hpp"

namespace strata::mesh {

/// Sum of three Gaussians in the unit cube (centres, widths and amplitudes as in the peer
/// benchmarks' data); range about [0, 1.1].
double gauss_field(const Vec3d& p);

/// Euclidean distance to `center`: its isosurfaces are spheres of known area.
double distance_field(const Vec3d& p, const Vec3d& center = {0.5, 0.5, 0.5});

/// Nondimensional mantle temperature (0 at the surface, 1 at the core-mantle boundary) at `p`
/// in a shell of radii [r_inner, r_outer]: a hot thermal boundary layer at the bottom, a cold
/// one at the top, hot plumes rising from the core-mantle boundary and cold downwelling
/// sheets sinking from the surface.
double mantle_temperature(const Vec3d& p, double r_inner, double r_outer);

/// Evaluates `f` at every point of `mesh` (in parallel) into an owned Float32 array.
DataArray sample_points(const Mesh& mesh, const std::function<double(const Vec3d&)>& f);

}  // namespace strata::mesh
