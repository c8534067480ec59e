#include "io/cell_arrays.hpp"

#include <algorithm>
#include <limits>

#include "io/owned_array.hpp"

namespace strata::io {
namespace {

template <class Id>
DataArray narrow(std::vector<std::int64_t>&& wide) {
  if constexpr (std::is_same_v<Id, std::int64_t>) {
    return owned_array(std::move(wide));
  } else {
    std::vector<Id> ids(wide.begin(), wide.end());
    std::vector<std::int64_t>().swap(wide);
    return owned_array(std::move(ids));
  }
}

template <class Id>
mesh::UnstructuredMesh assemble(DataArray points, CellArrays&& cells) {
  const bool single = !cells.shapes.empty() && std::all_of(cells.shapes.begin(), cells.shapes.end(),
                                                           [&](std::uint8_t s) { return s == cells.shapes[0]; });
  if (single) {
    const auto shape = static_cast<mesh::CellShape>(cells.shapes[0]);
    return mesh::UnstructuredMesh(std::move(points), shape, narrow<Id>(std::move(cells.connectivity)));
  }
  DataArray offsets = narrow<Id>(std::move(cells.offsets));
  DataArray connectivity = narrow<Id>(std::move(cells.connectivity));
  return mesh::UnstructuredMesh(std::move(points), owned_array(std::move(cells.shapes)), std::move(offsets),
                                std::move(connectivity));
}

}  // namespace

mesh::UnstructuredMesh make_unstructured(DataArray points, CellArrays&& cells) {
  constexpr auto kMax32 = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  // Ids are below the point count and offsets at most the connectivity's size.
  if (points.size() <= kMax32 && cells.connectivity.size() <= kMax32)
    return assemble<std::int32_t>(std::move(points), std::move(cells));
  return assemble<std::int64_t>(std::move(points), std::move(cells));
}

}  // namespace strata::io
