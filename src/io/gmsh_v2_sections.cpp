#include "io/gmsh_v2_sections.hpp"

#include <algorithm>
#include <cmath>

namespace strata::io::gmsh {
namespace {

// One element after its type and tag count: its tags (physical group, elementary entity,
// then partitions, which strata does not need) and its nodes.
void read_element_v2(MshValues& values, const Nodes& nodes, std::int32_t type, std::int32_t tag_count,
                     std::int32_t element_tag, std::size_t type_pos, Elements& elements) {
  const ElementType info = supported_element_type(values, type, type_pos);
  std::int32_t physical = 0, geometrical = 0;
  for (std::int32_t k = 0; k < tag_count; ++k) {
    const std::int32_t tag = values.integer("an element's tag");
    if (k == 0) physical = tag;
    if (k == 1) geometrical = tag;
  }
  std::array<std::int64_t, mesh::kMaxCellVertices> gmsh_ids{}, vtk_ids{};
  for (int k = 0; k < info.nodes; ++k) {
    const std::size_t node_pos = values.position();
    const std::int32_t node = values.integer("an element's node tag");
    gmsh_ids[static_cast<std::size_t>(k)] = node > 0 ? nodes.index(static_cast<std::uint64_t>(node)) : -1;
    if (gmsh_ids[static_cast<std::size_t>(k)] < 0)
      values.error_at(node_pos, "element {} refers to node {}, which $Nodes does not define", element_tag, node);
  }
  for (int k = 0; k < info.nodes; ++k)
    vtk_ids[static_cast<std::size_t>(k)] = gmsh_ids[info.order[static_cast<std::size_t>(k)]];
  elements.cells.add(info.shape, std::span(vtk_ids.data(), static_cast<std::size_t>(info.nodes)));
  elements.physical.push_back(physical);
  elements.geometrical.push_back(geometrical);
}

std::int32_t tag_count_at(MshValues& values) {
  const std::size_t pos = values.position();
  const std::int32_t tags = values.integer("an element's tag count");
  if (tags < 0 || tags > 1000) values.error_at(pos, "an element claims {} tags", tags);
  return tags;
}

}  // namespace

void read_nodes_v2(MshValues& values, Nodes& nodes) {
  const std::uint64_t count = values.begin_counted("the node count of $Nodes");
  values.check_count(count, 8, 28, "$Nodes");  // "t x y z" at least; binary: an int and three doubles
  std::vector<std::uint64_t> tags(count);
  std::vector<std::size_t> tag_pos(count);
  nodes.coordinates.reserve(3 * count);
  for (std::uint64_t i = 0; i < count; ++i) {
    tag_pos[i] = values.position();
    const std::int32_t tag = values.integer("a node tag");
    if (tag <= 0) values.error_at(tag_pos[i], "node tag {} is not positive", tag);
    tags[i] = static_cast<std::uint64_t>(tag);
    for (int c = 0; c < 3; ++c) {
      const std::size_t pos = values.position();
      const double x = values.real("a node coordinate");
      if (!std::isfinite(x)) values.error_at(pos, "node {} has a coordinate that is not finite ({})", tag, x);
      nodes.coordinates.push_back(x);
    }
  }
  // Tags are usually 1..n; a dense table serves those, a hash map the truly sparse rest.
  const auto [lo, hi] = std::minmax_element(tags.begin(), tags.end());
  nodes.min_tag = count ? *lo : 0;
  if (count > 0 && *hi - *lo < 2 * count + 16)
    nodes.dense.assign(*hi - *lo + 1, -1);
  else
    nodes.sparse.reserve(count);
  for (std::uint64_t i = 0; i < count; ++i) {
    const auto index = static_cast<std::int64_t>(i);
    const bool fresh = nodes.dense.empty() ? nodes.sparse.emplace(tags[i], index).second
                                           : std::exchange(nodes.dense[tags[i] - nodes.min_tag], index) < 0;
    if (!fresh) values.error_at(tag_pos[i], "node tag {} appears twice", tags[i]);
  }
  nodes.read = true;
}

void read_elements_v2(MshValues& values, const Nodes& nodes, Elements& elements) {
  const std::uint64_t total = values.begin_counted("the element count of $Elements");
  values.check_count(total, 8, 16, "$Elements");  // "t y n x" at least; binary: id and one node
  elements.cells.shapes.reserve(total);
  elements.cells.offsets.reserve(total + 1);
  if (!values.binary()) {
    for (std::uint64_t e = 0; e < total; ++e) {
      const std::int32_t tag = values.integer("an element tag");
      const std::size_t type_pos = values.position();
      const std::int32_t type = values.integer("an element type");
      read_element_v2(values, nodes, type, tag_count_at(values), tag, type_pos, elements);
    }
  } else {
    // Blocks: a header (type, how many, tag count) and the elements of that type.
    while (elements.cells.size() < total) {
      const std::size_t type_pos = values.position();
      const std::int32_t type = values.integer("an element block's type");
      const std::size_t count_pos = values.position();
      const std::int32_t count = values.integer("an element block's size");
      const std::int32_t tags = tag_count_at(values);
      if (count <= 0 || static_cast<std::uint64_t>(count) > total - elements.cells.size())
        values.error_at(count_pos, "an element block of {} elements (of the {} $Elements announced, {} read)", count,
                        total, elements.cells.size());
      for (std::int32_t e = 0; e < count; ++e)
        read_element_v2(values, nodes, type, tags, values.integer("an element tag"), type_pos, elements);
    }
  }
  elements.read = true;
}

}  // namespace strata::io::gmsh
