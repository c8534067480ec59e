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

bool add_poly_cell(PolySection section, std::span<const std::int64_t> v, std::size_t cell, CellArrays& out,
                   std::vector<std::size_t>& origin) {
  const std::size_t n = v.size();
  auto add = [&](mesh::CellShape shape, std::initializer_list<std::int64_t> ids) {
    out.add(shape, std::span<const std::int64_t>(ids.begin(), ids.size()));
    origin.push_back(cell);
  };
  switch (section) {
    case PolySection::Verts:
      if (n < 1) return false;
      for (std::int64_t id : v) add(mesh::CellShape::Vertex, {id});
      return true;
    case PolySection::Lines:
      if (n < 2) return false;
      for (std::size_t i = 0; i + 1 < n; ++i) add(mesh::CellShape::Line, {v[i], v[i + 1]});
      return true;
    case PolySection::Polys:
      if (n < 3) return false;
      if (n == 4) {
        add(mesh::CellShape::Quad, {v[0], v[1], v[2], v[3]});
        return true;
      }
      for (std::size_t i = 1; i + 1 < n; ++i) add(mesh::CellShape::Triangle, {v[0], v[i], v[i + 1]});
      return true;
    default:
      if (n < 3) return false;
      for (std::size_t i = 0; i + 2 < n; ++i)
        i % 2 == 0 ? add(mesh::CellShape::Triangle, {v[i], v[i + 1], v[i + 2]})
                   : add(mesh::CellShape::Triangle, {v[i + 1], v[i], v[i + 2]});
      return true;
  }
}


}  // namespace strata::io
