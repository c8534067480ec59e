// The sections of a Gmsh MSH 4.1 file that make a mesh: $Entities and $PartitionedEntities
// (which physical groups each entity belongs to), $Nodes and $Elements, in ASCII or binary
// (see gmsh_values.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/cell_arrays.hpp"
#include "io/gmsh_values.hpp"

namespace strata::io::gmsh {

/// A Gmsh element type strata reads (the same codes in MSH 2 and 4): its shape and where
/// each VTK vertex comes from (vtk[k] = gmsh[order[k]]).
struct ElementType {
  mesh::CellShape shape;
  int nodes;
  std::array<std::uint8_t, 8> order;
};
/// The linear types (points, lines, triangles, quadrangles, tetrahedra, hexahedra, prisms,
/// pyramids); nullopt for the others.
std::optional<ElementType> element_type(std::int32_t type);
/// What a type strata does not read is ("10-node second-order tetrahedron"), for messages.
std::string_view element_type_name(std::int32_t type);
/// The type `type` read at `type_pos`; an error there naming it when strata does not read it.
ElementType supported_element_type(MshValues& values, std::int32_t type, std::size_t type_pos);

/// An entity's key: its dimension (0 to 3) and its tag.
inline std::uint64_t entity_key(int dimension, std::int32_t tag) {
  return (static_cast<std::uint64_t>(dimension) << 32) | static_cast<std::uint32_t>(tag);
}

/// The first physical tag of each entity that belongs to a physical group.
using PhysicalTags = std::unordered_map<std::uint64_t, std::int32_t>;

/// The nodes: coordinates in file order and the map from (possibly sparse) tags to indices.
struct Nodes {
  std::vector<double> coordinates;  ///< x, y, z per node
  std::uint64_t min_tag = 0;
  std::vector<std::int64_t> dense;                         ///< index of tag min_tag + k, or -1 (when tags are compact)
  std::unordered_map<std::uint64_t, std::int64_t> sparse;  ///< tag -> index otherwise
  bool read = false;

  std::size_t size() const { return coordinates.size() / 3; }
  /// The index of node `tag`, or -1 when $Nodes has no such node.
  std::int64_t index(std::uint64_t tag) const {
    if (!dense.empty() || sparse.empty()) {
      if (tag < min_tag || tag - min_tag >= dense.size()) return -1;
      return dense[tag - min_tag];
    }
    const auto it = sparse.find(tag);
    return it == sparse.end() ? -1 : it->second;
  }
};

/// The elements as cells, with the entity each came from.
struct Elements {
  CellArrays cells;
  std::vector<std::int32_t> physical;     ///< first physical tag of the element's entity, 0 if none
  std::vector<std::int32_t> geometrical;  ///< the entity's tag
  bool read = false;
};

/// Each reads its section's body, from the line after the section's name to before $End.
void read_entities(MshValues& values, PhysicalTags& physical);
/// The entities of a partitioned mesh, which its elements refer to (ghost entities skipped).
void read_partitioned_entities(MshValues& values, PhysicalTags& physical);
void read_nodes(MshValues& values, Nodes& nodes);
void read_elements(MshValues& values, const Nodes& nodes, const PhysicalTags& physical, Elements& elements);

}  // namespace strata::io::gmsh
