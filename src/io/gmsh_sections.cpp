#include "io/gmsh_sections.hpp"

#include <array>
#include <cmath>
#include <string_view>

namespace strata::io::gmsh {

using mesh::CellShape;

// Gmsh and VTK agree on every linear shape but the prism: Gmsh's bottom triangle (0, 1, 2)
// turns counter-clockwise seen from the top triangle, while VTK's wedge wants it clockwise
// (its normal pointing away from the top), so the second and third vertices of both
// triangles swap.
std::optional<ElementType> element_type(std::int32_t type) {
  switch (type) {
    case 15:
      return ElementType{CellShape::Vertex, 1, {0}};
    case 1:
      return ElementType{CellShape::Line, 2, {0, 1}};
    case 2:
      return ElementType{CellShape::Triangle, 3, {0, 1, 2}};
    case 3:
      return ElementType{CellShape::Quad, 4, {0, 1, 2, 3}};
    case 4:
      return ElementType{CellShape::Tetra, 4, {0, 1, 2, 3}};
    case 5:
      return ElementType{CellShape::Hexahedron, 8, {0, 1, 2, 3, 4, 5, 6, 7}};
    case 6:
      return ElementType{CellShape::Wedge, 6, {0, 2, 1, 3, 5, 4}};
    case 7:
      return ElementType{CellShape::Pyramid, 5, {0, 1, 2, 3, 4}};
    default:
      return std::nullopt;
  }
}

std::string_view element_type_name(std::int32_t type) {
  switch (type) {
    case 8:
      return "3-node second-order line";
    case 9:
      return "6-node second-order triangle";
    case 10:
      return "9-node second-order quadrangle";
    case 11:
      return "10-node second-order tetrahedron";
    case 12:
      return "27-node second-order hexahedron";
    case 13:
      return "18-node second-order prism";
    case 14:
      return "14-node second-order pyramid";
    case 16:
      return "8-node second-order quadrangle";
    case 17:
      return "20-node second-order hexahedron";
    case 18:
      return "15-node second-order prism";
    case 19:
      return "13-node second-order pyramid";
    default:
      return type > 19 && type < 200 ? "higher-order element" : "unknown element type";
  }
}

ElementType supported_element_type(MshValues& values, std::int32_t type, std::size_t type_pos) {
  const std::optional<ElementType> info = element_type(type);
  if (!info)
    values.error_at(type_pos,
                    "Gmsh element type {} ({}) is not supported: strata reads points, lines, triangles, "
                    "quadrangles, tetrahedra, hexahedra, prisms and pyramids",
                    type, element_type_name(type));
  return *info;
}

namespace {

void skip_ints(MshValues& values, std::uint64_t count, std::string_view what) {
  values.check_count(count, 2, 4, what);
  for (std::uint64_t k = 0; k < count; ++k) values.integer(what);
}

// One point, curve, surface or volume of $Entities.
void read_entity(MshValues& values, int dimension, PhysicalTags& physical) {
  const std::int32_t tag = values.integer("an entity tag");
  for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) values.real("an entity's coordinates");
  const std::uint64_t groups = values.size("an entity's physical tag count");
  values.check_count(groups, 2, 4, "an entity's physical tags");
  for (std::uint64_t k = 0; k < groups; ++k) {
    const std::int32_t group = values.integer("a physical tag");
    if (k == 0) physical[entity_key(dimension, tag)] = group;
  }
  if (dimension > 0) skip_ints(values, values.size("an entity's boundary count"), "an entity's boundary tags");
}

// One entity of $PartitionedEntities: like read_entity, after its parent and partitions.
// Without physical tags of its own it takes its parent's.
void read_partitioned_entity(MshValues& values, int dimension, PhysicalTags& physical) {
  const std::int32_t tag = values.integer("an entity tag");
  const std::int32_t parent_dimension = values.integer("a parent entity's dimension");
  const std::int32_t parent_tag = values.integer("a parent entity's tag");
  skip_ints(values, values.size("an entity's partition count"), "an entity's partitions");
  for (int k = 0; k < (dimension == 0 ? 3 : 6); ++k) values.real("an entity's coordinates");
  const std::uint64_t groups = values.size("an entity's physical tag count");
  values.check_count(groups, 2, 4, "an entity's physical tags");
  for (std::uint64_t k = 0; k < groups; ++k) {
    const std::int32_t group = values.integer("a physical tag");
    if (k == 0) physical[entity_key(dimension, tag)] = group;
  }
  const auto parent = physical.find(entity_key(parent_dimension, parent_tag));
  if (groups == 0 && parent != physical.end() && parent_dimension >= 0 && parent_dimension <= 3)
    physical[entity_key(dimension, tag)] = parent->second;
  if (dimension > 0) skip_ints(values, values.size("an entity's boundary count"), "an entity's boundary tags");
}

void read_node_tags(MshValues& values, std::uint64_t count, std::uint64_t max_tag, Nodes& nodes) {
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::size_t pos = values.position();
    const std::uint64_t tag = values.size("a node tag");
    if (tag < nodes.min_tag || tag > max_tag)
      values.error_at(pos, "node tag {} is outside the range [{}, {}] that $Nodes announced", tag, nodes.min_tag,
                      max_tag);
    const auto index = static_cast<std::int64_t>(nodes.size() + i);
    bool fresh;
    if (!nodes.dense.empty()) {
      fresh = nodes.dense[tag - nodes.min_tag] < 0;
      nodes.dense[tag - nodes.min_tag] = index;
    } else {
      fresh = nodes.sparse.emplace(tag, index).second;
    }
    if (!fresh) values.error_at(pos, "node tag {} appears twice", tag);
  }
}

void read_node_coordinates(MshValues& values, std::uint64_t count, int parametric_count, Nodes& nodes) {
  for (std::uint64_t i = 0; i < count; ++i) {
    for (int c = 0; c < 3; ++c) {
      const std::size_t pos = values.position();
      const double x = values.real("a node coordinate");
      if (!std::isfinite(x)) values.error_at(pos, "node {} has a coordinate that is not finite ({})", nodes.size(), x);
      nodes.coordinates.push_back(x);
    }
    for (int c = 0; c < parametric_count; ++c) values.real("a parametric coordinate");
  }
}

// One entity block of $Elements: a header and `count` elements of one type.
void read_element_block(MshValues& values, const Nodes& nodes, const PhysicalTags& physical, std::uint64_t left,
                        Elements& elements) {
  const std::size_t pos = values.position();
  const std::int32_t dimension = values.integer("an element block's dimension");
  const std::int32_t tag = values.integer("an element block's entity tag");
  const std::size_t type_pos = values.position();
  const std::int32_t type = values.integer("an element type");
  const std::uint64_t count = values.size("an element block's size");
  const ElementType info = supported_element_type(values, type, type_pos);
  if (count > left)
    values.error_at(pos, "an element block of {} elements exceeds the {} $Elements announced", count, left);
  const auto per_element = static_cast<std::uint64_t>(info.nodes + 1);
  values.check_count(count, 2 * per_element, values.size_bytes() * per_element, "an element block");
  const auto group = physical.find(entity_key(dimension, tag));
  const std::int32_t physical_tag = group == physical.end() ? 0 : group->second;
  std::array<std::int64_t, mesh::kMaxCellVertices> gmsh_ids{}, vtk_ids{};
  for (std::uint64_t e = 0; e < count; ++e) {
    const std::uint64_t element_tag = values.size("an element tag");
    for (int k = 0; k < info.nodes; ++k) {
      const std::size_t node_pos = values.position();
      const std::uint64_t node = values.size("an element's node tag");
      gmsh_ids[k] = nodes.index(node);
      if (gmsh_ids[k] < 0)
        values.error_at(node_pos, "element {} refers to node {}, which $Nodes does not define", element_tag, node);
    }
    for (int k = 0; k < info.nodes; ++k) vtk_ids[k] = gmsh_ids[info.order[k]];
    elements.cells.add(info.shape, std::span(vtk_ids.data(), static_cast<std::size_t>(info.nodes)));
    elements.physical.push_back(physical_tag);
    elements.geometrical.push_back(tag);
  }
}

}  // namespace

void read_entities(MshValues& values, PhysicalTags& physical) {
  std::array<std::uint64_t, 4> counts{};
  for (auto& count : counts) {
    count = values.size("an entity count");
    values.check_count(count, 8, 36, "$Entities");
  }
  for (int dimension = 0; dimension < 4; ++dimension) {
    for (std::uint64_t k = 0; k < counts[dimension]; ++k) read_entity(values, dimension, physical);
  }
}

void read_partitioned_entities(MshValues& values, PhysicalTags& physical) {
  values.size("the partition count");
  const std::uint64_t ghosts = values.size("the ghost entity count");
  values.check_count(ghosts, 4, 8, "ghost entities");
  skip_ints(values, 2 * ghosts, "ghost entities");  // (tag, partition) pairs
  std::array<std::uint64_t, 4> counts{};
  for (auto& count : counts) {
    count = values.size("an entity count");
    values.check_count(count, 10, 44, "$PartitionedEntities");
  }
  for (int dimension = 0; dimension < 4; ++dimension)
    for (std::uint64_t k = 0; k < counts[dimension]; ++k) read_partitioned_entity(values, dimension, physical);
}

void read_nodes(MshValues& values, Nodes& nodes) {
  const std::uint64_t blocks = values.size("the block count of $Nodes");
  const std::uint64_t total = values.size("the node count of $Nodes");
  nodes.min_tag = values.size("the smallest node tag");
  const std::uint64_t max_tag = values.size("the largest node tag");
  values.check_count(total, 8, values.size_bytes() + 24, "$Nodes");
  values.check_count(blocks, 8, 12 + values.size_bytes(), "$Nodes blocks");
  if (total > 0 && max_tag < nodes.min_tag)
    values.error("$Nodes: the largest node tag {} is below the smallest {}", max_tag, nodes.min_tag);
  // Tags are usually 1..n; a dense table serves those, a hash map the truly sparse rest.
  if (total > 0 && max_tag - nodes.min_tag < 2 * total + 16) {
    nodes.dense.assign(max_tag - nodes.min_tag + 1, -1);
  } else {
    nodes.sparse.reserve(total);
  }
  nodes.coordinates.reserve(3 * total);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::size_t pos = values.position();
    const std::int32_t dimension = values.integer("a node block's dimension");
    values.integer("a node block's entity tag");
    const std::int32_t parametric = values.integer("a node block's parametric flag");
    const std::uint64_t count = values.size("a node block's size");
    if (dimension < 0 || dimension > 3 || parametric < 0 || parametric > 1)
      values.error_at(pos, "bad node block header (dimension {}, parametric {})", dimension, parametric);
    if (count > total - nodes.size())
      values.error_at(pos, "node blocks hold more than the {} nodes $Nodes announced", total);
    read_node_tags(values, count, max_tag, nodes);
    read_node_coordinates(values, count, parametric ? dimension : 0, nodes);
  }
  if (nodes.size() != total) values.error("$Nodes announced {} nodes but its blocks hold {}", total, nodes.size());
  nodes.read = true;
}

void read_elements(MshValues& values, const Nodes& nodes, const PhysicalTags& physical, Elements& elements) {
  const std::uint64_t blocks = values.size("the block count of $Elements");
  const std::uint64_t total = values.size("the element count of $Elements");
  values.size("the smallest element tag");
  values.size("the largest element tag");
  values.check_count(total, 4, 2 * values.size_bytes(), "$Elements");
  values.check_count(blocks, 8, 12 + values.size_bytes(), "$Elements blocks");
  elements.cells.shapes.reserve(total);
  elements.cells.offsets.reserve(total + 1);
  elements.physical.reserve(total);
  elements.geometrical.reserve(total);
  for (std::uint64_t b = 0; b < blocks; ++b)
    read_element_block(values, nodes, physical, total - elements.cells.size(), elements);
  if (elements.cells.size() != total)
    values.error("$Elements announced {} elements but its blocks hold {}", total, elements.cells.size());
  elements.read = true;
}

}  // namespace strata::io::gmsh
