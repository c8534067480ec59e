#include "io/exodus_sets.hpp"

#include <algorithm>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "io/exodus_blocks.hpp"

namespace strata::io::exodus {
namespace {

using mesh::CellShape;

struct SideTable {
  int count = 0;
  std::array<ElementSide, 6> sides{};
};

constexpr ElementSide tri_face(std::uint8_t a, std::uint8_t b, std::uint8_t c) {
  return {CellShape::Triangle, 3, {a, b, c, 0}};
}
constexpr ElementSide quad_face(std::uint8_t a, std::uint8_t b, std::uint8_t c, std::uint8_t d) {
  return {CellShape::Quad, 4, {a, b, c, d}};
}
constexpr ElementSide side_edge(std::uint8_t a, std::uint8_t b) { return {CellShape::Line, 2, {a, b, 0, 0}}; }

// Exodus' side numbering (exodus_sets.hpp), 0-based nodes.
constexpr SideTable kHexSides{6,
                              {quad_face(0, 1, 5, 4), quad_face(1, 2, 6, 5), quad_face(2, 3, 7, 6),
                               quad_face(0, 4, 7, 3), quad_face(0, 3, 2, 1), quad_face(4, 5, 6, 7)}};
constexpr SideTable kTetraSides{4, {tri_face(0, 1, 3), tri_face(1, 2, 3), tri_face(0, 3, 2), tri_face(0, 2, 1)}};
constexpr SideTable kWedgeSides{5,
                                {quad_face(0, 1, 4, 3), quad_face(1, 2, 5, 4), quad_face(0, 3, 5, 2),
                                 tri_face(0, 2, 1), tri_face(3, 4, 5)}};
constexpr SideTable kPyramidSides{
    5, {tri_face(0, 1, 4), tri_face(1, 2, 4), tri_face(2, 3, 4), tri_face(0, 4, 3), quad_face(0, 3, 2, 1)}};
constexpr SideTable kQuadSides{4, {side_edge(0, 1), side_edge(1, 2), side_edge(2, 3), side_edge(3, 0)}};
constexpr SideTable kTriSides{3, {side_edge(0, 1), side_edge(1, 2), side_edge(2, 0)}};
constexpr SideTable kShellSides{
    6, {quad_face(0, 1, 2, 3), quad_face(0, 3, 2, 1), side_edge(0, 1), side_edge(1, 2), side_edge(2, 3), side_edge(3, 0)}};
constexpr SideTable kTriShellSides{5, {tri_face(0, 1, 2), tri_face(0, 2, 1), side_edge(0, 1), side_edge(1, 2), side_edge(2, 0)}};
constexpr SideTable kBarSides{2, {side_edge(0, 1), side_edge(1, 0)}};
constexpr SideTable kSphereSides{1, {ElementSide{CellShape::Vertex, 1, {0, 0, 0, 0}}}};

const SideTable* side_table(std::string_view type_name, int dimension) {
  const std::string stem = type_stem(type_name);
  // The shape by the block reader's own names (any node count of the type will do).
  std::optional<ElementType> type;
  for (std::int64_t nodes : {1, 2, 3, 4, 5, 6, 8}) {
    if ((type = element_type(stem, nodes))) break;
  }
  if (!type) return nullptr;
  switch (type->shape) {
    case CellShape::Hexahedron:
      return &kHexSides;
    case CellShape::Tetra:
      return &kTetraSides;
    case CellShape::Wedge:
      return &kWedgeSides;
    case CellShape::Pyramid:
      return &kPyramidSides;
    case CellShape::Quad:
      return stem == "SHELL" ? &kShellSides : &kQuadSides;
    case CellShape::Triangle:
      return stem == "TRISHELL" || dimension == 3 ? &kTriShellSides : &kTriSides;
    case CellShape::Line:
      return &kBarSides;
    case CellShape::Vertex:
      return &kSphereSides;
    default:
      return nullptr;
  }
}

}  // namespace

int side_count(std::string_view type_name, int dimension) {
  const SideTable* table = side_table(type_name, dimension);
  return table ? table->count : 0;
}

std::optional<ElementSide> element_side(std::string_view type_name, int dimension, int side) {
  const SideTable* table = side_table(type_name, dimension);
  if (!table || side < 1 || side > table->count) return std::nullopt;
  return table->sides[static_cast<std::size_t>(side - 1)];
}

#if STRATA_EXODUS
namespace {

std::vector<std::string> entity_names(const ExodusFile& file, ex_entity_type type, std::size_t count) {
  std::vector<std::vector<char>> buffers(count, std::vector<char>(static_cast<std::size_t>(file.name_length()) + 1, '\0'));
  std::vector<char*> pointers;
  for (auto& buffer : buffers) pointers.push_back(buffer.data());
  std::vector<std::string> names;
  if (count == 0) return names;
  file.check(ex_get_names(file.id(), type, pointers.data()), fmt::format("reading the {} names", set_kind(type)));
  for (auto& buffer : buffers) {
    std::string name(buffer.data());
    while (!name.empty() && name.back() == ' ') name.pop_back();
    names.push_back(std::move(name));
  }
  return names;
}

void list_sets_of(const ExodusFile& file, ex_entity_type type, std::vector<SetInfo>& out) {
  const std::int64_t count =
      file.inquire(type == EX_NODE_SET ? EX_INQ_NODE_SETS : EX_INQ_SIDE_SETS, type == EX_NODE_SET ? "the number of node sets" : "the number of side sets");
  file.check_count(count, 4, fmt::format("the {} count", set_kind(type)));
  std::vector<std::int64_t> ids(static_cast<std::size_t>(count));
  if (count > 0) file.check(ex_get_ids(file.id(), type, ids.data()), fmt::format("reading the {} ids", set_kind(type)));
  const std::vector<std::string> names = entity_names(file, type, ids.size());
  for (std::size_t s = 0; s < ids.size(); ++s) {
    SetInfo set{type, ids[s], names[s], 0};
    std::int64_t factors = 0;
    file.check(ex_get_set_param(file.id(), type, ids[s], &set.entries, &factors), "reading " + set_label(set));
    if (set.entries < 0) fail("{}: {} declares {} entries", file.path(), set_label(set), set.entries);
    file.check_count(set.entries, 4, set_label(set));
    out.push_back(std::move(set));
  }
}

// The sets of `type` that `selection` asks for (empty: all), in file order.
std::vector<const SetInfo*> select_sets(const ExodusFile& file, const std::vector<SetInfo>& sets, ex_entity_type type,
                                        const std::vector<std::string>& selection) {
  std::vector<const SetInfo*> chosen;
  for (const SetInfo& set : sets) {
    if (set.type != type) continue;
    const bool wanted = selection.empty() || std::any_of(selection.begin(), selection.end(), [&](const std::string& s) {
                          return s == std::to_string(set.id) || (!set.name.empty() && s == set.name);
                        });
    if (wanted) chosen.push_back(&set);
  }
  for (const std::string& s : selection) {
    const bool found = std::any_of(sets.begin(), sets.end(), [&](const SetInfo& set) {
      return set.type == type && (s == std::to_string(set.id) || (!set.name.empty() && s == set.name));
    });
    if (found) continue;
    std::string known;
    for (const SetInfo& set : sets)
      if (set.type == type) known += (known.empty() ? "" : ", ") + set_label(set);
    fail("{}: no {} '{}' (the file has {})", file.path(), set_kind(type), s,
         known.empty() ? fmt::format("no {}s", set_kind(type)) : known);
  }
  return chosen;
}

std::int32_t clamp_id(std::int64_t id) {
  return static_cast<std::int32_t>(
      std::clamp<std::int64_t>(id, std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max()));
}

// Element connectivity, read again per block as side sets need it (the block reader keeps
// only strata's cells, reordered and tessellated).
class BlockConnectivity {
 public:
  BlockConnectivity(const ExodusFile& file, const Blocks& blocks) : file_(file), blocks_(blocks) {}

  /// The block holding 0-based element `element` of the file, or null.
  const Block* block_of(std::int64_t element) const {
    auto it = std::upper_bound(blocks_.blocks.begin(), blocks_.blocks.end(), element,
                               [](std::int64_t e, const Block& b) { return e < b.first_cell; });
    if (it == blocks_.blocks.begin()) return nullptr;
    --it;
    return element < it->first_cell + it->elements ? &*it : nullptr;
  }

  const std::vector<std::int64_t>& nodes(const Block& block) {
    auto [it, fresh] = cache_.try_emplace(block.id);
    if (fresh) {
      it->second.assign(static_cast<std::size_t>(block.elements * block.nodes_per), 0);
      file_.check(ex_get_conn(file_.id(), EX_ELEM_BLOCK, block.id, it->second.data(), nullptr, nullptr),
                  fmt::format("reading the connectivity of element block {}", block.id));
    }
    return it->second;
  }

 private:
  const ExodusFile& file_;
  const Blocks& blocks_;
  std::map<std::int64_t, std::vector<std::int64_t>> cache_;
};

void read_side_set(const ExodusFile& file, const SetInfo& set, BlockConnectivity& connectivity, std::int64_t node_count,
                   int dimension, SetCells& out) {
  const std::string label = set_label(set);
  std::vector<std::int64_t> elements(static_cast<std::size_t>(set.entries)), sides(elements.size());
  if (set.entries > 0) file.check(ex_get_set(file.id(), EX_SIDE_SET, set.id, elements.data(), sides.data()), "reading " + label);
  const std::int64_t element_count = file.inquire(EX_INQ_ELEM, "the number of elements");
  for (std::size_t entry = 0; entry < elements.size(); ++entry) {
    const std::int64_t element = elements[entry];
    const Block* block = element >= 1 && element <= element_count ? connectivity.block_of(element - 1) : nullptr;
    if (!block)
      fail("{}: {}, entry {}: element {} is outside 1..{}{}", file.path(), label, entry + 1, element, element_count,
           element >= 1 && element <= element_count ? " (in no element block strata read)" : "");
    const std::int64_t local = element - 1 - block->first_cell;
    const auto side = element_side(block->type_name, dimension, static_cast<int>(std::clamp<std::int64_t>(sides[entry], -1, 64)));
    if (!side)
      fail("{}: {}, entry {}: element {} (element {} of block {}, {}) has no side {} (its sides are 1..{})", file.path(),
           label, entry + 1, element, local + 1, block->id, block->type_name, sides[entry],
           side_count(block->type_name, dimension));
    const std::int64_t* nodes = connectivity.nodes(*block).data() + local * block->nodes_per;
    std::array<std::int64_t, 4> ids{};
    for (int k = 0; k < side->count; ++k) {
      const std::int64_t node = nodes[side->nodes[static_cast<std::size_t>(k)]];
      if (node < 1 || node > node_count)
        fail("{}: {}, entry {}: element {} names node id {}, outside 1..{}", file.path(), label, entry + 1, element,
             node, node_count);
      ids[static_cast<std::size_t>(k)] = node - 1;
    }
    out.cells.add(side->shape, std::span<const std::int64_t>(ids.data(), static_cast<std::size_t>(side->count)));
    out.object_id.push_back(clamp_id(set.id));
    out.object_type.push_back(EX_SIDE_SET);
  }
}

void read_node_set(const ExodusFile& file, const SetInfo& set, std::int64_t node_count, SetCells& out) {
  std::vector<std::int64_t> nodes(static_cast<std::size_t>(set.entries));
  if (set.entries > 0) file.check(ex_get_set(file.id(), EX_NODE_SET, set.id, nodes.data(), nullptr), "reading " + set_label(set));
  for (std::size_t entry = 0; entry < nodes.size(); ++entry) {
    const std::int64_t node = nodes[entry];
    if (node < 1 || node > node_count)
      fail("{}: {}, entry {}: node id {} is outside 1..{}", file.path(), set_label(set), entry + 1, node, node_count);
    const std::int64_t id = node - 1;
    out.cells.add(CellShape::Vertex, std::span<const std::int64_t>(&id, 1));
    out.object_id.push_back(clamp_id(set.id));
    out.object_type.push_back(EX_NODE_SET);
  }
}

}  // namespace

const char* set_kind(ex_entity_type type) { return type == EX_NODE_SET ? "node set" : "side set"; }

std::string set_label(const SetInfo& set) {
  return set.name.empty() ? fmt::format("{} {}", set_kind(set.type), set.id)
                          : fmt::format("{} {} ('{}')", set_kind(set.type), set.id, set.name);
}

std::vector<SetInfo> list_sets(const ExodusFile& file) {
  std::vector<SetInfo> sets;
  list_sets_of(file, EX_NODE_SET, sets);
  list_sets_of(file, EX_SIDE_SET, sets);
  return sets;
}

SetCells read_sets(const ExodusFile& file, const ReadOptions& options, const Blocks& blocks, std::int64_t node_count,
                   int dimension) {
  SetCells out;
  if (!options.node_sets && !options.side_sets) return out;
  const std::vector<SetInfo> sets = list_sets(file);
  if (options.side_sets) {
    BlockConnectivity connectivity(file, blocks);
    for (const SetInfo* set : select_sets(file, sets, EX_SIDE_SET, *options.side_sets))
      read_side_set(file, *set, connectivity, node_count, dimension, out);
  }
  if (options.node_sets)
    for (const SetInfo* set : select_sets(file, sets, EX_NODE_SET, *options.node_sets)) read_node_set(file, *set, node_count, out);
  return out;
}
#endif

}  // namespace strata::io::exodus
