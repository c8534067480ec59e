// Building filter outputs: gathering a subset of the input's points (renumbered) with their
// point fields, and copying cell fields to output cells.
#pragma once

#include <cstdint>
#include <vector>

#include "mesh/mesh.hpp"

namespace strata::filters {

/// Picks out input points by id, renumbering them densely in order of first use.
class PointGather {
 public:
  explicit PointGather(std::size_t input_points) : map_(input_points, -1) {}
  /// The output id of input point `id`, adding it on first use.
  std::int32_t add(std::int64_t id) {
    std::int32_t& slot = map_[static_cast<std::size_t>(id)];
    if (slot < 0) {
      slot = static_cast<std::int32_t>(order_.size());
      order_.push_back(id);
    }
    return slot;
  }
  const std::vector<std::int64_t>& order() const { return order_; }

 private:
  std::vector<std::int32_t> map_;
  std::vector<std::int64_t> order_;
};

/// Float32 coordinates of the gathered points.
DataArray gather_points(const mesh::Mesh& input, const std::vector<std::int64_t>& ids);

/// Copies every point field of `input` at `ids` (same element type and components).
void gather_point_fields(const mesh::Mesh& input, const std::vector<std::int64_t>& ids, mesh::Mesh& output);

/// Copies every cell field of `input` with output cell i taking input cell cells[i].
void gather_cell_fields(const mesh::Mesh& input, const std::vector<std::uint32_t>& cells, mesh::Mesh& output);

/// Copies tuples `ids` of any array into a new owned array of the same type.
DataArray gather_tuples(const DataArray& array, std::span<const std::int64_t> ids);

/// Per vertex, the sum of its triangles' normals weighted by area (not normalised).
std::vector<Vec3d> vertex_normal_sums(const mesh::Mesh& surface);

/// Area-weighted vertex normals of a triangle mesh, as the Float32 point field "Normals".
void add_vertex_normals(mesh::Mesh& surface);

}  // namespace strata::filters
