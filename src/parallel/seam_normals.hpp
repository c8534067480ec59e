// Seam normals: the vertex normals of a surface extracted on a partitioned mesh, made the
// ones the whole mesh gives.
//
// A vertex normal is the normalised sum of contributions from the surface's triangles
// around the vertex (boundary: face normals weighted by area; contour: the gradients of the
// cells that cut the vertex's edge). A vertex on a partition seam has its triangles on two
// or more ranks, each of which sums only its own, so shading there would show the seam.
// Each rank sends its partial sums for seam vertices, keyed by global point ids, to a home
// rank (a hash of the key); the home adds them in rank order and returns the totals. Only
// seam vertices travel: those on points that the partition marks as shared.
#pragma once
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "mesh/mesh.hpp"
#include "parallel/communicator.hpp"

namespace strata::parallel {

/// Where a surface came from, which decides how its seam vertices are found.
enum class SurfaceOrigin { Boundary, Contour };

/// The point field that carries each local point's global id through the filters.
inline constexpr const char* kGlobalPointIds = "GlobalPointIds";

/// What a rank knows of its input's seams: per local point, its global id and whether
/// another rank's cells use it too.
struct SeamPoints {
  const std::vector<std::int64_t>* global_points = nullptr;
  const std::vector<std::uint8_t>* interface_points = nullptr;
};

/// Finishes the "Normals" of `surface` across ranks (collective: every rank calls it for the
/// same surfaces in the same order). Boundary surfaces must carry kGlobalPointIds (copied from
/// the input); contours must come with seam keys (filters::ContourOptions::seam_keys). The
/// helper fields are removed afterwards.
void finish_seam_normals(const Communicator& comm, mesh::Mesh& surface, SurfaceOrigin origin,
                         const SeamPoints& seams);

}  // namespace strata::parallel
