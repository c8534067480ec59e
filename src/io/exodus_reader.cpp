#include "io/exodus_reader.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>

#include "core/error.hpp"

#if STRATA_EXODUS
#include "io/cell_tessellation.hpp"
#include "io/exodus_blocks.hpp"
#include "io/exodus_file.hpp"
#include "io/exodus_sets.hpp"
#include "io/exodus_variables.hpp"
#include "io/owned_array.hpp"
#endif

namespace strata::io {

bool is_exodus_extension(const std::string& extension) {
  for (const char* known : {".e", ".ex2", ".exo", ".g", ".gen"}) {
    if (extension == known) return true;
  }
  return false;
}

bool has_netcdf_signature(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<char, 8> head{};
  if (!in.read(head.data(), head.size())) return false;
  if (std::memcmp(head.data(), "CDF", 3) == 0) return head[3] == 1 || head[3] == 2 || head[3] == 5;
  return std::memcmp(head.data(), "\x89HDF\r\n\x1a\n", 8) == 0;
}

#if STRATA_EXODUS
namespace exodus {
namespace {

// The 1-based step that `options` asks for, among `times`.
int select_step(const std::string& path, const std::vector<double>& times, const ReadOptions& options) {
  const std::size_t index = select_time_step(path, times, options);
  return times.empty() ? 0 : static_cast<int>(index) + 1;
}

std::vector<double> read_times(const ExodusFile& file) {
  const std::int64_t count = file.inquire(EX_INQ_TIME, "the number of time steps");
  file.check_count(count, 4, "the time step list");
  std::vector<double> times(static_cast<std::size_t>(count));
  if (count > 0) file.check(ex_get_all_times(file.id(), times.data()), "reading the time values");
  return times;
}

// An id map (node or element) as a field, unless it is the identity the library reports
// for a file without one.
void add_id_map(const ExodusFile& file, ex_entity_type type, std::int64_t count, const std::vector<std::int64_t>* order,
                const char* name, mesh::Association association, mesh::Mesh& mesh) {
  std::vector<std::int64_t> map(static_cast<std::size_t>(count));
  file.check(ex_get_id_map(file.id(), type, map.data()), std::string("reading the ") + name + " map");
  std::vector<std::int64_t> values;
  if (order) {  // element maps follow the file's element order; the mesh may skip empty blocks
    for (std::int64_t index : *order) values.push_back(index < count ? map[static_cast<std::size_t>(index)] : -1);
  } else {
    values = std::move(map);
  }
  // (Cells past the file's elements are node and side set cells: -1, and no part of the map.)
  bool identity = true;
  std::size_t mapped = 0;
  for (std::size_t i = 0; identity && i < values.size(); ++i) {
    if (order && (*order)[i] >= count) continue;
    identity = values[i] == static_cast<std::int64_t>(i) + 1;
    ++mapped;
  }
  if (identity && mapped == static_cast<std::size_t>(count)) return;
  mesh.add_field(mesh::Field{name, association, owned_array(std::move(values))});
}

}  // namespace
}  // namespace exodus

bool exodus_supported() { return true; }

std::vector<double> exodus_times(const std::string& path) {
  const exodus::ExodusFile file(path);
  return exodus::read_times(file);
}

mesh::Mesh read_exodus(const std::string& path, const ReadOptions& options) {
  const exodus::ExodusFile file(path);
  std::array<char, MAX_LINE_LENGTH + 1> title{};
  std::int64_t dimension = 0, nodes = 0, elements = 0, block_count = 0, node_sets = 0, side_sets = 0;
  file.check(ex_get_init(file.id(), title.data(), &dimension, &nodes, &elements, &block_count, &node_sets, &side_sets),
             "reading the header");
  if (dimension < 1 || dimension > 3) fail("{}: the header gives {} spatial dimensions (1, 2 or 3)", path, dimension);
  if (nodes <= 0) fail("{}: the header gives {} nodes: nothing to read", path, nodes);
  if (elements < 0 || block_count < 0) fail("{}: the header gives {} elements in {} blocks", path, elements, block_count);
  file.check_count(nodes * dimension, 4, "the coordinates");
  file.check_count(elements, 4, "the element count");  // (each element stores at least one node id)
  const std::vector<double> times = exodus::read_times(file);
  const int step = exodus::select_step(path, times, options);

  // Coordinates, one array per axis in the file: interleaved, z = 0 (and y) where absent.
  std::array<std::vector<double>, 3> axes;
  for (std::int64_t d = 0; d < 3; ++d) axes[static_cast<std::size_t>(d)].assign(static_cast<std::size_t>(nodes), 0.0);
  file.check(ex_get_coord(file.id(), axes[0].data(), dimension > 1 ? axes[1].data() : nullptr,
                          dimension > 2 ? axes[2].data() : nullptr),
             "reading the coordinates");
  std::vector<double> points(static_cast<std::size_t>(nodes) * 3);
  for (std::size_t i = 0; i < static_cast<std::size_t>(nodes); ++i) {
    for (std::size_t d = 0; d < 3; ++d) {
      const double value = axes[d][i];
      if (!std::isfinite(value)) fail("{}: node {} has a coordinate that is not finite ({})", path, i + 1, value);
      points[i * 3 + d] = value;
    }
  }

  exodus::Blocks blocks = exodus::read_blocks(file, nodes, options.subdivision);
  for (const std::string& warning : blocks.warnings) report_warning(options, warning);
  // Which element of the file each cell is (for the element id map): blocks in file order,
  // empty ones contribute nothing, so the order is the identity unless a count disagrees.
  std::vector<std::int64_t> element_order;
  element_order.reserve(blocks.cells.size());
  {
    std::int64_t file_index = 0;
    for (const exodus::Block& block : blocks.blocks) {
      for (std::int64_t e = 0; e < block.elements; ++e) element_order.push_back(file_index + e);
      file_index += block.elements;
    }
  }
  // Node and side sets, when asked for: cells after the blocks', their set's id as ObjectId.
  const bool with_sets = options.node_sets || options.side_sets;
  std::vector<std::int32_t> object_type;
  if (with_sets) {
    const exodus::SetCells sets = exodus::read_sets(file, options, blocks, nodes, static_cast<int>(dimension));
    object_type.assign(blocks.cells.size(), EX_ELEM_BLOCK);
    object_type.insert(object_type.end(), sets.object_type.begin(), sets.object_type.end());
    for (std::size_t c = 0; c < sets.cells.size(); ++c) {
      const auto first = static_cast<std::size_t>(sets.cells.offsets[c]);
      const auto last = static_cast<std::size_t>(sets.cells.offsets[c + 1]);
      blocks.cells.add_vtk(sets.cells.shapes[c],
                           std::span<const std::int64_t>(sets.cells.connectivity.data() + first, last - first));
      element_order.push_back(elements);  // (past the elements: no id in the element map)
    }
    blocks.object_id.insert(blocks.object_id.end(), sets.object_id.begin(), sets.object_id.end());
  }
  const DataArray coordinates = owned_array(std::move(points), 3);
  // Quadratic blocks: the variables are read onto the elements' corner cells (one per
  // element, as the file counts them), then every element is tessellated with its fields.
  std::optional<CellArrays> quadratic;
  if (has_nonlinear_cells(blocks.cells.shapes)) quadratic = blocks.cells;
  mesh::UnstructuredMesh geometry = quadratic
                                        ? tessellate_cells(coordinates, std::move(blocks.cells), {}, {}, 0, path).cells
                                        : make_unstructured(coordinates, std::move(blocks.cells));
  mesh::Mesh mesh(std::move(geometry));
  mesh.add_field(mesh::Field{"ObjectId", mesh::Association::Cell, owned_array(std::move(blocks.object_id))});
  if (with_sets)
    mesh.add_field(mesh::Field{"ObjectType", mesh::Association::Cell, owned_array(std::move(object_type))});
  exodus::add_id_map(file, EX_NODE_MAP, nodes, nullptr, "GlobalNodeId", mesh::Association::Point, mesh);
  if (elements > 0)
    exodus::add_id_map(file, EX_ELEM_MAP, elements, &element_order, "GlobalElementId", mesh::Association::Cell, mesh);
  if (step > 0) exodus::read_variables(file, step, blocks, nodes, static_cast<int>(dimension), mesh);
  if (!quadratic) return mesh;
  Tessellation linear =
      tessellate_cells(coordinates, std::move(*quadratic), {}, mesh.fields().all(), options.subdivision, path);
  mesh::Mesh tessellated(std::move(linear.cells));
  for (auto& field : linear.fields) tessellated.add_field(std::move(field));
  for (const auto& array : mesh.fields().set_aside()) tessellated.fields().set_aside(array);
  report_warning(options, tessellation_warning(path, linear.split_cells, linear.linear_cells, options.subdivision));
  return tessellated;
}

std::vector<ExodusSet> exodus_sets(const std::string& path) {
  const exodus::ExodusFile file(path);
  std::vector<ExodusSet> out;
  for (const exodus::SetInfo& set : exodus::list_sets(file))
    out.push_back(ExodusSet{exodus::set_kind(set.type), set.id, set.name, set.entries});
  return out;
}

#else

bool exodus_supported() { return false; }

namespace {
[[noreturn]] void no_exodus(const std::string& path) {
  fail("{}: this is an Exodus II file, but strata was built without Exodus support (install libexodusii-dev "
       "and configure again with -DSTRATA_EXODUS=ON)",
       path);
}
}  // namespace

std::vector<double> exodus_times(const std::string& path) { no_exodus(path); }
std::vector<ExodusSet> exodus_sets(const std::string& path) { no_exodus(path); }
mesh::Mesh read_exodus(const std::string& path, const ReadOptions&) { no_exodus(path); }

#endif

}  // namespace strata::io
