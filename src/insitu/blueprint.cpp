#include "insitu/blueprint.hpp"

#include <array>
#include <limits>
#include <optional>

namespace strata::insitu {
namespace {

using mesh::CellShape;

// --- Reading the tree, with messages that name the path ---------------------------------

std::string path_of(const Node& parent, std::string_view name) {
  const std::string parent_path = parent.path();
  return parent_path.empty() ? std::string(name) : parent_path + "/" + std::string(name);
}

const Node& require(const Node& parent, std::string_view name) {
  const Node* node = parent.find(name);
  if (node == nullptr || node->is_empty()) fail("{}: missing", path_of(parent, name));
  return *node;
}

const Node& require_array(const Node& parent, std::string_view name) {
  const Node& node = require(parent, name);
  if (!node.is_array()) fail("{}: expected an array, got {}", node.path(), node.kind_name());
  return node;
}

const Node& require_object(const Node& parent, std::string_view name) {
  const Node& node = require(parent, name);
  if (!node.is_object() || node.child_count() == 0)
    fail("{}: expected an object with children, got {}", node.path(), node.kind_name());
  return node;
}

int require_int(const Node& parent, std::string_view name) {
  const Node& node = require(parent, name);
  const std::int64_t value = node.as_int64();
  if (value < std::numeric_limits<int>::min() || value > std::numeric_limits<int>::max())
    fail("{}: {} is out of range", node.path(), value);
  return static_cast<int>(value);
}

double optional_double(const Node& parent, std::string_view name, double fallback) {
  const Node* node = parent.find(name);
  return node == nullptr || node->is_empty() ? fallback : node->as_double();
}

// Runs `make` (a constructor that checks its arguments) and puts `path` before its message.
template <class F>
auto at_path(const std::string& path, F&& make) {
  try {
    return make();
  } catch (const Error& e) {
    fail("{}: {}", path, e.message());
  }
}

// --- Names ----------------------------------------------------------------------------

struct BlueprintShape {
  std::string_view name;
  CellShape shape;
};

constexpr std::array<BlueprintShape, 8> kBlueprintShapes = {{{"point", CellShape::Vertex},
                                                             {"line", CellShape::Line},
                                                             {"tri", CellShape::Triangle},
                                                             {"quad", CellShape::Quad},
                                                             {"tet", CellShape::Tetra},
                                                             {"hex", CellShape::Hexahedron},
                                                             {"wedge", CellShape::Wedge},
                                                             {"pyramid", CellShape::Pyramid}}};

constexpr std::string_view kKnownShapes = "point, line, tri, quad, tet, hex, wedge, pyramid, mixed";

// The strata shape of a Blueprint shape name; throws naming `where` for any other name.
CellShape shape_named(std::string_view name, const std::string& where) {
  for (const auto& entry : kBlueprintShapes)
    if (entry.name == name) return entry.shape;
  if (name == "polygonal" || name == "polyhedral")
    fail("{}: shape '{}' is not supported yet (known: {})", where, name, kKnownShapes);
  fail("{}: unknown shape '{}' (known: {})", where, name, kKnownShapes);
}

std::string_view blueprint_shape_name(CellShape shape) {
  for (const auto& entry : kBlueprintShapes)
    if (entry.shape == shape) return entry.name;
  return "cell";
}

// --- Arrays ---------------------------------------------------------------------------

// Joins one-component arrays as the components of one array without copying, when they
// share element type, count and stride; nullopt otherwise. The result keeps alive whatever
// memory the parts keep alive.
std::optional<DataArray> join_components(const std::vector<DataArray>& parts) {
  const DataArray& first = parts.front();
  for (const DataArray& part : parts)
    if (part.dtype() != first.dtype() || part.size() != first.size() || part.layout().stride != first.layout().stride)
      return std::nullopt;
  RawLayout layout = first.layout();
  layout.components = static_cast<int>(parts.size());
  for (std::size_t c = 0; c < parts.size(); ++c) layout.base[c] = parts[c].layout().base[0];
  std::shared_ptr<const void> keep_alive;
  for (const DataArray& part : parts)
    if (part.owns_memory()) {
      keep_alive = std::make_shared<const std::vector<DataArray>>(parts);
      break;
    }
  return dispatch_dtype(first.dtype(),
                        [&](auto tag) { return DataArray(ArrayView<decltype(tag)>::from_layout(layout), keep_alive); });
}

// The parts as one packed, owned Float64 array of parts.size() components.
DataArray copy_components(const std::vector<DataArray>& parts) {
  const std::size_t n = parts.front().size(), nc = parts.size();
  std::vector<double> out(n * nc);
  for (std::size_t c = 0; c < nc; ++c)
    parts[c].visit([&](auto view) {
      for (std::size_t i = 0; i < n; ++i) out[i * nc + c] = static_cast<double>(view(i));
    });
  return DataArray::owned(std::move(out), static_cast<int>(nc));
}

// An array of zeros laid out like `like` (same element type, count and stride), so that it
// can stand in as a missing component of a view that shares that stride.
DataArray zeros_like(const DataArray& like) {
  const auto stride = static_cast<std::size_t>(like.layout().stride);
  const std::size_t bytes = like.empty() ? 0 : (like.size() - 1) * stride + dtype_size(like.dtype());
  auto buffer = std::make_shared<const std::vector<std::byte>>(bytes);  // (value-initialized: zeros)
  return dispatch_dtype(like.dtype(), [&](auto tag) {
    using T = decltype(tag);
    const auto view = ArrayView<T>::strided(reinterpret_cast<const T*>(buffer->data()), like.size(), 1,
                                            static_cast<std::ptrdiff_t>(stride));
    return DataArray(view, buffer);
  });
}

// The arrays of `values`: itself when it is an array, or its children (components) when it
// is an object of arrays, which must all have the same count.
std::vector<DataArray> component_arrays(const Node& values) {
  if (values.is_array()) return {values.to_data_array()};
  if (!values.is_object() || values.child_count() == 0)
    fail("{}: expected an array, or one array per component, got {}", values.path(), values.kind_name());
  if (values.child_count() > static_cast<std::size_t>(kMaxComponents))
    fail("{}: {} components (at most {})", values.path(), values.child_count(), kMaxComponents);
  std::vector<DataArray> parts;
  const Node* first = nullptr;
  for (const Node& component : values.children()) {
    if (!component.is_array()) fail("{}: expected an array, got {}", component.path(), component.kind_name());
    if (first == nullptr) first = &component;
    if (component.array_size() != first->array_size())
      fail("{}: {} values, but {} has {}", component.path(), component.array_size(), first->name(),
           first->array_size());
    parts.push_back(component.to_data_array());
  }
  return parts;
}

// The components joined in place, or copied (noted in `copies`) when they cannot be.
DataArray joined_or_copied(const std::vector<DataArray>& parts, const std::string& where,
                           std::vector<std::string>& copies) {
  if (parts.size() == 1) return parts.front();
  if (auto joined = join_components(parts)) return *joined;
  copies.push_back(fmt::format("{}: components differ in type or stride; copied to Float64", where));
  return copy_components(parts);
}

bool is_id_type(DType type) { return type == DType::Int32 || type == DType::Int64; }

const Node& require_ids(const Node& parent, std::string_view name) {
  const Node& node = require_array(parent, name);
  if (!dtype_is_integer(node.dtype())) fail("{}: expected integers, got {}", node.path(), dtype_name(node.dtype()));
  return node;
}

// --- Coordinates ----------------------------------------------------------------------

const Node& coordset_of(const Node& root, const Node& topology) {
  const Node& name = require(topology, "coordset");
  const Node* coordsets = root.find("coordsets");
  const Node* coordset = coordsets != nullptr ? coordsets->find(name.as_string()) : nullptr;
  if (coordset == nullptr || !coordset->is_object()) fail("{}: no coordset '{}'", name.path(), name.as_string());
  return *coordset;
}

// An explicit coordset's points as one 3-component Float32 or Float64 array.
DataArray explicit_points(const Node& coordset, std::vector<std::string>& copies) {
  const Node& values = require_object(coordset, "values");
  const Node& x = require_array(values, "x");
  const Node& y = require_array(values, "y");
  const Node* z = values.find("z");
  if (z != nullptr && !z->is_array()) fail("{}: expected an array, got {}", z->path(), z->kind_name());
  for (const Node* axis : {&y, z})
    if (axis != nullptr && axis->array_size() != x.array_size())
      fail("{}: {} values, but x has {}", axis->path(), axis->array_size(), x.array_size());

  std::vector<DataArray> parts = {x.to_data_array(), y.to_data_array()};
  const bool real = parts[0].dtype() == DType::Float32 || parts[0].dtype() == DType::Float64;
  if (z != nullptr) {
    parts.push_back(z->to_data_array());
  } else if (real && parts[0].dtype() == parts[1].dtype() && parts[0].layout().stride == parts[1].layout().stride) {
    copies.push_back(fmt::format("{}/z: missing (2D); an array of zeros stands in, x and y are viewed", values.path()));
    parts.push_back(zeros_like(parts[0]));
  } else {
    parts.push_back(DataArray::owned(std::vector<double>(x.array_size(), 0.0)));  // (all copied below)
  }
  if (real)
    if (auto joined = join_components(parts)) return *joined;
  copies.push_back(fmt::format("{}: x, y{} {}; copied to Float64", values.path(), z ? ", z" : "",
                               real ? "differ in type or stride" : "are integers"));
  return copy_components(parts);
}

// A uniform coordset as a grid; a 2D one (no dims/k) as the k = 0 layer of a grid two
// points deep (`planar`), which checks dims and spacing the same way.
struct UniformCoordset {
  mesh::UniformGrid grid;
  bool planar = false;
};

UniformCoordset uniform_coordset(const Node& coordset) {
  const Node& dims = require_object(coordset, "dims");
  const bool planar = !dims.has("k");
  const std::array<std::int64_t, 3> n = {require(dims, "i").as_int64(), require(dims, "j").as_int64(),
                                         planar ? 2 : require(dims, "k").as_int64()};
  const Node* origin = coordset.find("origin");
  const Node* spacing = coordset.find("spacing");
  const Vec3d o = origin == nullptr ? Vec3d{0, 0, 0}
                                    : Vec3d{optional_double(*origin, "x", 0), optional_double(*origin, "y", 0),
                                            optional_double(*origin, "z", 0)};
  const Vec3d d = spacing == nullptr ? Vec3d{1, 1, 1}
                                     : Vec3d{optional_double(*spacing, "dx", 1), optional_double(*spacing, "dy", 1),
                                             optional_double(*spacing, "dz", 1)};
  return {at_path(coordset.path(), [&] { return mesh::UniformGrid(o, d, n); }), planar};
}

// The k = 0 layer of `grid` as explicit quads (strata's uniform grids are 3D): points and
// connectivity generated in Blueprint's order, i fastest.
mesh::Mesh planar_quads(const mesh::UniformGrid& grid, const std::string& where, std::vector<std::string>& copies) {
  const std::int64_t nx = grid.dims()[0], ny = grid.dims()[1];
  std::vector<double> xyz;
  xyz.reserve(static_cast<std::size_t>(3 * nx * ny));
  for (std::int64_t id = 0; id < nx * ny; ++id) {
    const Vec3d p = grid.point(id);
    xyz.insert(xyz.end(), {p.x, p.y, p.z});
  }
  std::vector<std::int64_t> quads;
  quads.reserve(static_cast<std::size_t>(4 * (nx - 1) * (ny - 1)));
  for (std::int64_t j = 0; j + 1 < ny; ++j)
    for (std::int64_t i = 0; i + 1 < nx; ++i) {
      const std::int64_t p = i + nx * j;
      quads.insert(quads.end(), {p, p + 1, p + 1 + nx, p + nx});
    }
  copies.push_back(fmt::format("{}: a 2D uniform grid becomes explicit quads ({} points and {} cells generated)", where,
                               nx * ny, (nx - 1) * (ny - 1)));
  return mesh::Mesh(
      mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), CellShape::Quad, DataArray::owned(std::move(quads))));
}

// --- Topologies -----------------------------------------------------------------------

// shape_map: Blueprint shape name -> the solver's id for it.
struct ShapeIds {
  std::vector<std::pair<std::int64_t, CellShape>> entries;
  std::optional<CellShape> find(std::int64_t id) const {
    for (const auto& [key, shape] : entries)
      if (key == id) return shape;
    return std::nullopt;
  }
};

mesh::UnstructuredMesh mixed_cells(const Node& elements, DataArray points, const DataArray& connectivity,
                                   std::vector<std::string>& copies) {
  ShapeIds ids;
  for (const Node& entry : require_object(elements, "shape_map").children())
    ids.entries.emplace_back(entry.as_int64(), shape_named(entry.name(), entry.path()));

  const Node& shapes = require_ids(elements, "shapes");
  const Node& sizes = require_ids(elements, "sizes");
  const Node* offsets = elements.find("offsets");
  const std::size_t n = shapes.array_size();
  if (sizes.array_size() != n) fail("{}: {} values for {} elements", sizes.path(), sizes.array_size(), n);
  if (offsets != nullptr) {
    if (!offsets->is_array()) fail("{}: expected an array, got {}", offsets->path(), offsets->kind_name());
    if (!dtype_is_integer(offsets->dtype()))
      fail("{}: expected integers, got {}", offsets->path(), dtype_name(offsets->dtype()));
    if (offsets->array_size() != n) fail("{}: {} values for {} elements", offsets->path(), offsets->array_size(), n);
  }

  // strata's cell types are VTK's codes, one byte each: translate the solver's ids.
  std::vector<std::uint8_t> codes(n);
  shapes.to_data_array().visit([&](auto view) {
    for (std::size_t i = 0; i < n; ++i) {
      const auto id = static_cast<std::int64_t>(view(i));
      const auto shape = ids.find(id);
      if (!shape) fail("{}: element {} has shape id {}, which shape_map does not name", shapes.path(), i, id);
      codes[i] = static_cast<std::uint8_t>(*shape);
    }
  });
  copies.push_back(fmt::format("{}: translated to VTK cell codes (1 byte per element)", shapes.path()));

  // strata keeps cell_count + 1 offsets in the connectivity's id type.
  std::vector<std::int64_t> starts(n + 1, 0);
  const DataArray size_array = sizes.to_data_array();
  size_array.visit([&](auto view) {
    for (std::size_t i = 0; i < n; ++i) starts[i + 1] = starts[i] + static_cast<std::int64_t>(view(i));
  });
  if (offsets != nullptr)
    offsets->to_data_array().visit([&](auto view) {
      for (std::size_t i = 0; i < n; ++i)
        if (static_cast<std::int64_t>(view(i)) != starts[i])
          fail("{}: element {} starts at {}, but the sizes before it put it at {} (offsets must be packed)",
               offsets->path(), i, static_cast<std::int64_t>(view(i)), starts[i]);
    });
  copies.push_back(fmt::format("{}: {} offsets derived from {}", path_of(elements, "offsets"), n + 1,
                               offsets != nullptr ? "offsets and sizes" : "sizes"));
  DataArray offset_array;
  if (connectivity.dtype() == DType::Int32) {
    std::vector<std::int32_t> narrow(starts.begin(), starts.end());
    offset_array = DataArray::owned(std::move(narrow));
  } else {
    offset_array = DataArray::owned(std::move(starts));
  }
  return mesh::UnstructuredMesh(std::move(points), DataArray::owned(std::move(codes)), std::move(offset_array),
                                connectivity);
}

mesh::Mesh unstructured_topology(const Node& root, const Node& topology, std::vector<std::string>& copies,
                                 bool verify_cells) {
  const Node& coordset = coordset_of(root, topology);
  const std::string& coordset_type = require(coordset, "type").as_string();
  if (coordset_type != "explicit")
    fail("{}: an unstructured topology needs an explicit coordset; '{}' is {}", path_of(topology, "coordset"),
         coordset.name(), coordset_type);
  DataArray points = explicit_points(coordset, copies);

  const Node& elements = require_object(topology, "elements");
  const Node& shape = require(elements, "shape");
  const Node& connectivity = require_ids(elements, "connectivity");
  if (!is_id_type(connectivity.dtype()))
    fail("{}: ids must be int32 or int64, not {}", connectivity.path(), dtype_name(connectivity.dtype()));
  const DataArray ids = connectivity.to_data_array();

  mesh::UnstructuredMesh cells;
  if (shape.as_string() == "mixed") {
    cells = mixed_cells(elements, points, ids, copies);
  } else {
    const CellShape single = shape_named(shape.as_string(), shape.path());
    const std::size_t n = static_cast<std::size_t>(mesh::vertex_count(single));
    if (ids.size() % n != 0)
      fail("{}: {} ids are not a whole number of {}-vertex {}s", connectivity.path(), ids.size(), n,
           blueprint_shape_name(single));
    cells = mesh::UnstructuredMesh(points, single, ids);
  }
  // Every id against the point count (and, for mixed, every size against its shape).
  if (verify_cells) cells.verify(topology.path());
  return mesh::Mesh(std::move(cells));
}

mesh::Mesh uniform_topology(const Node& root, const Node& topology, std::vector<std::string>& copies) {
  const Node& coordset = coordset_of(root, topology);
  const std::string& coordset_type = require(coordset, "type").as_string();
  if (coordset_type != "uniform")
    fail("{}: a uniform topology needs a uniform coordset; '{}' is {}", path_of(topology, "coordset"), coordset.name(),
         coordset_type);
  const UniformCoordset uniform = uniform_coordset(coordset);
  if (uniform.planar) return planar_quads(uniform.grid, coordset.path(), copies);
  return mesh::Mesh(uniform.grid);
}

mesh::Mesh shell_topology(const Node& topology) {
  const int mt = require_int(topology, "mt"), nr = require_int(topology, "nr");
  const double r_inner = require(topology, "r_inner").as_double();
  const double r_outer = require(topology, "r_outer").as_double();
  return mesh::Mesh(at_path(topology.path(), [&] { return mesh::ShellGrid(mt, nr, r_inner, r_outer); }));
}

const Node& chosen_topology(const Node& root, std::string_view name) {
  const Node& topologies = require_object(root, "topologies");
  if (name.empty()) return *topologies.children().begin();
  const Node* topology = topologies.find(name);
  if (topology == nullptr || topology->name() != name) {
    std::string known;
    for (const Node& t : topologies.children()) known += (known.empty() ? "" : ", ") + t.name();
    fail("topologies: no topology '{}' (have: {})", name, known);
  }
  return *topology;
}

// --- Fields ---------------------------------------------------------------------------

void add_fields(const Node& root, const Node& topology, mesh::Mesh& target, std::vector<std::string>& copies) {
  const Node* fields = root.find("fields");
  if (fields == nullptr || fields->is_empty()) return;
  if (!fields->is_object()) fail("fields: expected an object, got {}", fields->kind_name());
  const Node& topologies = require(root, "topologies");
  for (const Node& field : fields->children()) {
    const Node& on = require(field, "topology");
    if (!topologies.has(on.as_string())) fail("{}: no topology '{}'", on.path(), on.as_string());
    if (on.as_string() != topology.name()) continue;  // a field of another mesh

    const Node& association = require(field, "association");
    mesh::Association where = mesh::Association::Point;
    std::size_t expected = 0;
    std::string_view noun;
    if (association.as_string() == "vertex") {
      where = mesh::Association::Point;
      expected = target.point_count();
      noun = "vertices";
    } else if (association.as_string() == "element") {
      where = mesh::Association::Cell;
      expected = target.cell_count();
      noun = "elements";
    } else {
      fail("{}: unknown association '{}' (known: vertex, element)", association.path(), association.as_string());
    }

    const Node& values = require(field, "values");
    DataArray data = joined_or_copied(component_arrays(values), values.path(), copies);
    if (data.size() != expected) fail("{}: {} values for {} {}", values.path(), data.size(), expected, noun);
    target.add_field({field.name(), where, std::move(data)});
  }
}

}  // namespace

Published from_blueprint(const Node& root, std::string_view topology_name, bool verify_cells) {
  Published out;
  if (const Node* state = root.find("state"); state != nullptr && !state->is_empty()) {
    out.cycle = state->has("cycle") ? require(*state, "cycle").as_int64() : 0;
    out.time = optional_double(*state, "time", 0.0);
  }
  const Node& topology = chosen_topology(root, topology_name);
  out.topology = topology.name();
  const std::string& type = require(topology, "type").as_string();
  if (type == "unstructured") {
    out.mesh = unstructured_topology(root, topology, out.copies, verify_cells);
  } else if (type == "uniform") {
    out.mesh = uniform_topology(root, topology, out.copies);
  } else if (type == "icosahedral_shell") {
    out.mesh = shell_topology(topology);
  } else {
    fail("{}: unknown topology type '{}' (known: unstructured, uniform, icosahedral_shell)", path_of(topology, "type"),
         type);
  }
  add_fields(root, topology, out.mesh, out.copies);
  return out;
}

bool verify_blueprint(const Node& root, std::string& report, std::string_view topology) {
  try {
    const Published published = from_blueprint(root, topology);
    const mesh::Mesh& m = published.mesh;
    const std::size_t copies = published.copies.size();
    report = fmt::format(
        "topology '{}': {} mesh, {} points, {} cells, {} fields, {}", published.topology, m.kind_name(),
        m.point_count(), m.cell_count(), m.fields().size(),
        copies == 0 ? std::string("zero copy") : fmt::format("{} cop{}", copies, copies == 1 ? "y" : "ies"));
    return true;
  } catch (const Error& e) {
    report = e.what();
    return false;
  }
}

}  // namespace strata::insitu
