// The Exodus II reader against files the Exodus library itself writes here.
#include "io/exodus_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/exodus_blocks.hpp"
#include "io/exodus_variables.hpp"
#include "io/mesh_io.hpp"
#include "mesh/cell_geometry.hpp"

#if STRATA_EXODUS
#include <exodusII.h>
#endif

namespace strata::io {
namespace exodus_reader_test {

using mesh::Association;
using mesh::CellShape;

TEST(ExodusTypes, NamesAndAliasesMapToShapes) {
  EXPECT_EQ(exodus::element_type("HEX8", 8)->shape, CellShape::Hexahedron);
  EXPECT_EQ(exodus::element_type("hex", 8)->shape, CellShape::Hexahedron);
  EXPECT_TRUE(exodus::element_type("HEX20", 20)->quadratic);
  EXPECT_TRUE(exodus::element_type("HEX27", 27)->quadratic);
  EXPECT_EQ(exodus::element_type("TETRA10", 10)->corners, 4);
  EXPECT_EQ(exodus::element_type("tet4", 4)->shape, CellShape::Tetra);
  EXPECT_EQ(exodus::element_type("WEDGE15", 15)->shape, CellShape::Wedge);
  EXPECT_EQ(exodus::element_type("PYRAMID", 5)->shape, CellShape::Pyramid);
  EXPECT_EQ(exodus::element_type("SHELL4", 4)->shape, CellShape::Quad);
  EXPECT_EQ(exodus::element_type("QUAD9", 9)->shape, CellShape::Quad);
  EXPECT_EQ(exodus::element_type("TRI6", 6)->shape, CellShape::Triangle);
  EXPECT_EQ(exodus::element_type("TRIANGLE", 3)->shape, CellShape::Triangle);
  EXPECT_EQ(exodus::element_type("TRUSS2", 2)->shape, CellShape::Line);
  EXPECT_EQ(exodus::element_type("BEAM", 3)->shape, CellShape::Line);
  EXPECT_EQ(exodus::element_type("SPHERE", 1)->shape, CellShape::Vertex);
  EXPECT_EQ(exodus::element_type("circle", 1)->shape, CellShape::Vertex);
  EXPECT_FALSE(exodus::element_type("HEX", 7));      // a node count the shape has no form of
  EXPECT_FALSE(exodus::element_type("NSIDED", 4));   // polygons: not read
  EXPECT_FALSE(exodus::element_type("NFACED", 0));   // polyhedra: not read
  EXPECT_FALSE(exodus::element_type("BOGUS", 4));
}

TEST(ExodusVariables, ComponentsJoinAsParaViewDoes) {
  const auto groups = exodus::group_components({"vel_x", "vel_y", "vel_z", "T", "DISPLX", "DISPLY", "DISPLZ", "ax", "by"}, 3);
  ASSERT_EQ(groups.size(), 5u);
  EXPECT_EQ(groups[0].name, "vel_");  // (VTK's name: the stem, underscore and all)
  EXPECT_EQ(groups[0].variables, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(groups[1].name, "T");
  EXPECT_EQ(groups[2].name, "DISPL");
  EXPECT_EQ(groups[3].name, "ax");  // different stems: two scalars
  EXPECT_EQ(groups[4].name, "by");
  const auto planar = exodus::group_components({"u_X", "u_Y", "p"}, 2);
  ASSERT_EQ(planar.size(), 2u);
  EXPECT_EQ(planar[0].name, "u_");
  EXPECT_EQ(planar[0].variables.size(), 2u);
  // Out of order, or one short of the dimension: scalars.
  EXPECT_EQ(exodus::group_components({"v_y", "v_x", "v_z"}, 3).size(), 3u);
  EXPECT_EQ(exodus::group_components({"v_x", "v_y"}, 3).size(), 2u);
}

#if STRATA_EXODUS

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("strata_exodus_test_" + name)).string();
}

// A small Exodus writer over the library: blocks of one type each, variables, time steps.
struct BlockSpec {
  std::int64_t id;
  std::string type;
  int nodes_per;
  std::vector<int> connectivity;  // 1-based, nodes_per per element
};
struct VariableSpec {
  std::vector<std::string> nodal, element, global;
  std::vector<int> truth;  // blocks x element variables; empty: all present
};

class Writer {
 public:
  Writer(const std::string& path, int dimension, const std::vector<double>& coordinates,
         const std::vector<BlockSpec>& blocks, int node_sets = 0, int side_sets = 0)
      : nodes_(coordinates.size() / static_cast<std::size_t>(dimension)), blocks_(blocks) {
    int cpu = 8, io = 8;
    id_ = ex_create(path.c_str(), EX_CLOBBER, &cpu, &io);
    EXPECT_GE(id_, 0);
    std::size_t elements = 0;
    for (const auto& b : blocks) elements += b.connectivity.size() / static_cast<std::size_t>(b.nodes_per);
    EXPECT_EQ(ex_put_init(id_, "strata test", dimension, static_cast<std::int64_t>(nodes_), static_cast<std::int64_t>(elements),
                          static_cast<std::int64_t>(blocks.size()), node_sets, side_sets),
              0);
    std::vector<std::vector<double>> axes(3, std::vector<double>(nodes_));
    for (std::size_t i = 0; i < nodes_; ++i) {
      for (int d = 0; d < dimension; ++d) axes[d][i] = coordinates[i * dimension + d];
    }
    EXPECT_EQ(ex_put_coord(id_, axes[0].data(), axes[1].data(), axes[2].data()), 0);
    for (const auto& b : blocks) {
      EXPECT_EQ(ex_put_elem_block(id_, b.id, b.type.c_str(), static_cast<std::int64_t>(b.connectivity.size() / b.nodes_per),
                                  b.nodes_per, 0),
                0);
      EXPECT_EQ(ex_put_elem_conn(id_, b.id, b.connectivity.data()), 0);
    }
  }
  ~Writer() { close(); }
  void close() {
    if (id_ >= 0) ex_close(id_);
    id_ = -1;
  }

  void variables(VariableSpec spec) {
    spec_ = std::move(spec);
    put_names("n", spec_.nodal);
    put_names("e", spec_.element);
    put_names("g", spec_.global);
    if (!spec_.element.empty()) {
      std::vector<int> truth = spec_.truth;
      if (truth.empty()) truth.assign(blocks_.size() * spec_.element.size(), 1);
      EXPECT_EQ(ex_put_elem_var_tab(id_, static_cast<int>(blocks_.size()), static_cast<int>(spec_.element.size()),
                                    truth.data()),
                0);
    }
  }
  // Variable v at step s (1-based) is value(v, s, entry).
  void step(int step, double time) {
    EXPECT_EQ(ex_put_time(id_, step, &time), 0);
    for (std::size_t v = 0; v < spec_.nodal.size(); ++v) {
      std::vector<double> values(nodes_);
      for (std::size_t i = 0; i < nodes_; ++i) values[i] = value(v, step, i);
      EXPECT_EQ(ex_put_nodal_var(id_, step, static_cast<int>(v) + 1, static_cast<std::int64_t>(nodes_), values.data()), 0);
    }
    for (std::size_t v = 0; v < spec_.element.size(); ++v) {
      for (std::size_t b = 0; b < blocks_.size(); ++b) {
        if (!spec_.truth.empty() && spec_.truth[b * spec_.element.size() + v] == 0) continue;
        const std::size_t count = blocks_[b].connectivity.size() / blocks_[b].nodes_per;
        std::vector<double> values(count);
        for (std::size_t i = 0; i < count; ++i) values[i] = value(v, step, 100 * blocks_[b].id + i);
        EXPECT_EQ(ex_put_elem_var(id_, step, static_cast<int>(v) + 1, blocks_[b].id, static_cast<std::int64_t>(count),
                                  values.data()),
                  0);
      }
    }
    if (!spec_.global.empty()) {
      std::vector<double> values;
      for (std::size_t v = 0; v < spec_.global.size(); ++v) values.push_back(value(v, step, 0));
      EXPECT_EQ(ex_put_glob_vars(id_, step, static_cast<int>(values.size()), values.data()), 0);
    }
  }
  static double value(std::size_t variable, int step, std::size_t entry) {
    return 1000.0 * step + 100.0 * static_cast<double>(variable) + static_cast<double>(entry);
  }
  int id() const { return id_; }
  // A node set (`extra` empty) or side set (`extra`: the sides), named `name` unless empty.
  void put_set(ex_entity_type type, std::int64_t set_id, const std::string& name, std::vector<int> entries,
               std::vector<int> extra = {}) {
    EXPECT_EQ(ex_put_set_param(id_, type, set_id, static_cast<std::int64_t>(entries.size()), 0), 0);
    EXPECT_EQ(ex_put_set(id_, type, set_id, entries.data(), extra.empty() ? nullptr : extra.data()), 0);
    if (!name.empty()) {
      EXPECT_EQ(ex_put_name(id_, type, set_id, name.c_str()), 0);
    }
  }

 private:
  void put_names(const char* type, const std::vector<std::string>& names) {
    if (names.empty()) return;
    EXPECT_EQ(ex_put_var_param(id_, type, static_cast<int>(names.size())), 0);
    std::vector<char*> pointers;
    for (const auto& n : names) pointers.push_back(const_cast<char*>(n.c_str()));
    EXPECT_EQ(ex_put_var_names(id_, type, static_cast<int>(names.size()), pointers.data()), 0);
  }
  int id_ = -1;
  std::size_t nodes_;
  std::vector<BlockSpec> blocks_;
  VariableSpec spec_;
};

// One hex, one tet, one wedge and one pyramid side by side, each in its own block and in
// Exodus' node order, with its own nodes.
std::vector<double> mixed_coordinates() {
  return {
      0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1,  // hex: nodes 1-8
      2, 0, 0, 3, 0, 0, 2, 1, 0, 2, 0, 1,                                      // tet: 9-12
      4, 0, 0, 5, 0, 0, 4, 1, 0, 4, 0, 1, 5, 0, 1, 4, 1, 1,                    // wedge: 13-18
      6, 0, 0, 7, 0, 0, 7, 1, 0, 6, 1, 0, 6.5, 0.5, 1,                         // pyramid: 19-23
  };
}
std::vector<BlockSpec> mixed_blocks() {
  return {{10, "HEX8", 8, {1, 2, 3, 4, 5, 6, 7, 8}},
          {20, "TETRA", 4, {9, 10, 11, 12}},
          {30, "WEDGE6", 6, {13, 14, 15, 16, 17, 18}},
          {40, "pyramid5", 5, {19, 20, 21, 22, 23}}};
}

std::vector<double> cell_measures(const mesh::Mesh& m) {
  std::vector<double> out;
  mesh::visit_cells(m, [&](const auto& source) {
    mesh::Cell cell;
    for (std::size_t c = 0; c < source.cell_count(); ++c) {
      mesh::load_cell(source, c, cell);
      out.push_back(mesh::cell_measure(cell.shape, std::span<const Vec3d>(cell.points.data(), cell.count)));
    }
  });
  return out;
}

template <class T>
T value_at(const mesh::Field& field, std::size_t tuple, int component = 0) {
  T out{};
  field.data.visit([&](const auto& view) { out = static_cast<T>(view(tuple, component)); });
  return out;
}

ReadOptions at_step(std::size_t step) {
  ReadOptions options;
  options.step = step;
  return options;
}
ReadOptions at_time(double time) {
  ReadOptions options;
  options.time = time;
  return options;
}
VariableSpec nodal_only(std::vector<std::string> names) {
  VariableSpec spec;
  spec.nodal = std::move(names);
  return spec;
}

TEST(ExodusReader, MixedBlocksHaveVtkOrderAndPositiveVolumes) {
  const std::string path = temp_path("mixed.e");
  Writer(path, 3, mixed_coordinates(), mixed_blocks());
  const mesh::Mesh m = read_mesh(path);
  ASSERT_EQ(m.cell_count(), 4u);
  EXPECT_EQ(m.point_count(), 23u);
  const auto counts = m.shape_counts();
  EXPECT_EQ(counts[static_cast<int>(CellShape::Hexahedron)], 1u);
  EXPECT_EQ(counts[static_cast<int>(CellShape::Tetra)], 1u);
  EXPECT_EQ(counts[static_cast<int>(CellShape::Wedge)], 1u);
  EXPECT_EQ(counts[static_cast<int>(CellShape::Pyramid)], 1u);
  const std::vector<double> volumes = cell_measures(m);
  EXPECT_NEAR(volumes[0], 1.0, 1e-12);
  EXPECT_NEAR(volumes[1], 1.0 / 6, 1e-12);
  EXPECT_NEAR(volumes[2], 0.5, 1e-12);
  EXPECT_NEAR(volumes[3], 1.0 / 3, 1e-12);
  const mesh::Field* object = m.fields().find("ObjectId", Association::Cell);
  ASSERT_NE(object, nullptr);
  EXPECT_EQ(value_at<int>(*object, 0), 10);
  EXPECT_EQ(value_at<int>(*object, 3), 40);
  // No id maps in this file, no variables, no time steps.
  EXPECT_EQ(m.fields().find("GlobalNodeId", Association::Point), nullptr);
  EXPECT_EQ(m.fields().size(), 1u);
  EXPECT_TRUE(read_times(path).empty());
  EXPECT_THROW(read_mesh(path, at_step(1)), Error);
  std::filesystem::remove(path);
}

TEST(ExodusReader, ContentIsRecognisedWhateverTheName) {
  const std::string path = temp_path("mixed.dat");
  Writer(path, 3, mixed_coordinates(), mixed_blocks());
  EXPECT_EQ(read_mesh(path).cell_count(), 4u);
  std::filesystem::remove(path);
}

TEST(ExodusReader, PlanarQuadsGetZeroZAndTwoComponentVectors) {
  const std::string path = temp_path("quads.exo");
  {
    Writer w(path, 2, {0, 0, 1, 0, 2, 0, 0, 1, 1, 1, 2, 1}, {{1, "QUAD4", 4, {1, 2, 5, 4, 2, 3, 6, 5}}});
    w.variables(nodal_only({"vel_x", "vel_y", "p"}));
    w.step(1, 0.0);
  }
  const mesh::Mesh m = read_mesh(path);
  EXPECT_EQ(m.cell_count(), 2u);
  EXPECT_EQ(m.bounds().hi.z, 0.0);
  EXPECT_EQ(m.dimension(), 2);
  for (double area : cell_measures(m)) EXPECT_NEAR(area, 1.0, 1e-12);
  const mesh::Field& vel = m.fields().get("vel_");
  EXPECT_EQ(vel.data.components(), 2);
  EXPECT_EQ(value_at<double>(vel, 5, 1), Writer::value(1, 1, 5));
  EXPECT_EQ(m.fields().get("p").data.components(), 1);
  std::filesystem::remove(path);
}

TEST(ExodusReader, QuadraticBlocksAtSubdivisionZeroAreReadAsCornersWithOneWarning) {
  const std::string path = temp_path("hex20.e");
  {
    std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    for (int k = 0; k < 12; ++k) xyz.insert(xyz.end(), {0.5, 0.5, 0.5});  // mid-edge nodes (placement unused)
    std::vector<int> conn(20);
    for (int k = 0; k < 20; ++k) conn[k] = k + 1;
    Writer(path, 3, xyz, {{7, "HEX20", 20, conn}, {8, "HEX20", 20, conn}});
  }
  std::vector<std::string> warnings;
  ReadOptions options;
  options.subdivision = 0;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  const mesh::Mesh m = read_mesh(path, options);
  EXPECT_EQ(m.cell_count(), 2u);
  EXPECT_EQ(m.point_count(), 20u);
  EXPECT_EQ(m.shape_counts()[static_cast<int>(CellShape::Hexahedron)], 2u);
  EXPECT_NEAR(cell_measures(m)[0], 1.0, 1e-12);
  ASSERT_EQ(warnings.size(), 2u);  // one per block
  EXPECT_NE(warnings[0].find("element block 7"), std::string::npos);
  EXPECT_NE(warnings[0].find("straight"), std::string::npos);
  std::filesystem::remove(path);
}

// HEX20 and WEDGE15 in Exodus' node order, straight-sided: each tessellates into 8 cells of
// an eighth of its volume only if the nodes were put in VTK's order first.
TEST(ExodusReader, QuadraticBlocksAreTessellatedInVtkNodeOrder) {
  const std::string path = temp_path("quadratic.e");
  {
    // The unit cube's corners, then Exodus' HEX20 mid-edge nodes: bottom, vertical, top edges.
    std::vector<double> xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1};
    const int hex_edges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 5},
                                  {2, 6}, {3, 7}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
    for (const auto& e : hex_edges)
      for (int d = 0; d < 3; ++d) xyz.push_back(0.5 * (xyz[3 * e[0] + d] + xyz[3 * e[1] + d]));
    // A wedge beside it (x in [1, 2]), Exodus' order: triangle 1 2 3 at z = 0, then 4 5 6.
    const std::vector<double> wedge = {1, 0, 0, 2, 0, 0, 1, 1, 0, 1, 0, 1, 2, 0, 1, 1, 1, 1};
    xyz.insert(xyz.end(), wedge.begin(), wedge.end());
    const int wedge_edges[9][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 4}, {2, 5}, {3, 4}, {4, 5}, {5, 3}};
    for (const auto& e : wedge_edges)
      for (int d = 0; d < 3; ++d) xyz.push_back(0.5 * (wedge[3 * e[0] + d] + wedge[3 * e[1] + d]));
    std::vector<int> hex(20), prism(15);
    for (int k = 0; k < 20; ++k) hex[k] = k + 1;
    for (int k = 0; k < 15; ++k) prism[k] = 21 + k;
    Writer(path, 3, xyz, {{7, "HEX20", 20, hex}, {8, "WEDGE15", 15, prism}});
  }
  std::vector<std::string> warnings;
  ReadOptions options;
  options.warn = [&](const std::string& w) { warnings.push_back(w); };
  const mesh::Mesh m = read_mesh(path, options);
  EXPECT_EQ(m.cell_count(), 16u);
  EXPECT_EQ(m.shape_counts()[static_cast<int>(CellShape::Hexahedron)], 8u);
  EXPECT_EQ(m.shape_counts()[static_cast<int>(CellShape::Wedge)], 8u);
  const std::vector<double> measures = cell_measures(m);
  for (std::size_t c = 0; c < 8; ++c) EXPECT_NEAR(measures[c], 1.0 / 8, 1e-12) << c;
  for (std::size_t c = 8; c < 16; ++c) EXPECT_NEAR(measures[c], 0.5 / 8, 1e-12) << c;  // (positive: VTK order)
  const DataArray& block = m.fields().get("ObjectId").data;
  EXPECT_EQ(block.as_int64(0), 7);
  EXPECT_EQ(block.as_int64(15), 8);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("2 nonlinear or polyhedral cells tessellated into 16 linear cells"), std::string::npos)
      << warnings[0];
  std::filesystem::remove(path);
}

TEST(ExodusReader, VariablesAndTimeSteps) {
  const std::string path = temp_path("steps.e");
  {
    Writer w(path, 3, mixed_coordinates(), mixed_blocks());
    // "stress" is absent from the tet block (the second): NaN there.
    VariableSpec spec = nodal_only({"disp_x", "disp_y", "disp_z", "T"});
    spec.element = {"stress", "velX", "velY", "velZ"};
    spec.global = {"energy"};
    spec.truth = {1, 1, 1, 1, 0, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    w.variables(spec);
    w.step(1, 0.5);
    w.step(2, 1.5);
  }
  EXPECT_EQ(read_times(path), (std::vector<double>{0.5, 1.5}));
  const auto check_step = [&](const mesh::Mesh& m, int step) {
    const mesh::Field& disp = m.fields().get("disp_");
    EXPECT_EQ(disp.association, Association::Point);
    EXPECT_EQ(disp.data.components(), 3);
    EXPECT_EQ(value_at<double>(disp, 4, 2), Writer::value(2, step, 4));
    EXPECT_EQ(value_at<double>(m.fields().get("T"), 22), Writer::value(3, step, 22));
    const mesh::Field* stress = m.fields().find("stress", Association::Cell);
    ASSERT_NE(stress, nullptr);
    EXPECT_EQ(value_at<double>(*stress, 0), Writer::value(0, step, 1000));
    EXPECT_TRUE(std::isnan(value_at<double>(*stress, 1)));
    EXPECT_EQ(value_at<double>(*stress, 3), Writer::value(0, step, 4000));
    const mesh::Field* vel = m.fields().find("vel", Association::Cell);
    ASSERT_NE(vel, nullptr);
    EXPECT_EQ(value_at<double>(*vel, 2, 1), Writer::value(2, step, 3000));
    const mesh::Field* energy = m.fields().find("energy", Association::Global);
    ASSERT_NE(energy, nullptr);
    EXPECT_EQ(value_at<double>(*energy, 0), Writer::value(0, step, 0));
  };
  check_step(read_mesh(path), 1);  // the first step by default
  check_step(read_mesh(path, at_step(1)), 2);
  check_step(read_mesh(path, at_time(1.2)), 2);
  check_step(read_mesh(path, at_time(-7)), 1);
  EXPECT_THROW(read_mesh(path, at_step(2)), Error);
  ReadOptions both = at_step(0);
  both.time = 0.5;
  EXPECT_THROW(read_mesh(path, both), Error);
  std::filesystem::remove(path);
}

TEST(ExodusReader, IdMapsBecomeGlobalIds) {
  const std::string path = temp_path("maps.e");
  {
    Writer w(path, 3, mixed_coordinates(), mixed_blocks());
    std::vector<int> node_map(23), element_map{101, 102, 103, 104};
    for (int i = 0; i < 23; ++i) node_map[i] = 1000 + i;
    EXPECT_EQ(ex_put_node_num_map(w.id(), node_map.data()), 0);
    EXPECT_EQ(ex_put_elem_num_map(w.id(), element_map.data()), 0);
  }
  const mesh::Mesh m = read_mesh(path);
  EXPECT_EQ(value_at<std::int64_t>(m.fields().get("GlobalNodeId"), 22), 1022);
  EXPECT_EQ(value_at<std::int64_t>(*m.fields().find("GlobalElementId", Association::Cell), 2), 103);
  std::filesystem::remove(path);
}

std::string error_of(const std::string& path) {
  try {
    (void)read_mesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ExodusReader, NodeIdsOutOfRangeNameTheBlockAndElement) {
  const std::string path = temp_path("range.e");
  auto blocks = mixed_blocks();
  blocks[2].connectivity[4] = 99;
  Writer(path, 3, mixed_coordinates(), blocks);
  const std::string message = error_of(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("element block 30"), std::string::npos) << message;
  EXPECT_NE(message.find("element 1"), std::string::npos) << message;
  EXPECT_NE(message.find("99"), std::string::npos) << message;
  std::filesystem::remove(path);
}

// mixed_blocks() with a side set on one side of each solid and a node set, as a file.
void write_sets(const std::string& path, std::vector<int> elements, std::vector<int> sides, std::vector<int> nodes) {
  Writer w(path, 3, mixed_coordinates(), mixed_blocks(), 1, 1);
  w.put_set(EX_SIDE_SET, 7, "walls", std::move(elements), std::move(sides));
  w.put_set(EX_NODE_SET, 3, "", std::move(nodes));
  VariableSpec spec;
  spec.element = {"p"};
  w.variables(spec);
  w.step(1, 0.0);
}

ReadOptions with_sets() {
  ReadOptions options;
  options.node_sets.emplace();
  options.side_sets.emplace();
  return options;
}

TEST(ExodusReader, SetsAreListedAndReadAsCellsOnlyWhenAsked) {
  const std::string path = temp_path("sets.e");
  // Hex side 6 (top), tet side 4 (bottom), wedge side 4 (bottom triangle), pyramid side 5 (base).
  write_sets(path, {1, 2, 3, 4}, {6, 4, 4, 5}, {1, 9, 23});
  const std::vector<ExodusSet> sets = read_sets(path);
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0].kind, "node set");
  EXPECT_EQ(sets[0].id, 3);
  EXPECT_EQ(sets[0].entries, 3);
  EXPECT_EQ(sets[1].kind, "side set");
  EXPECT_EQ(sets[1].name, "walls");
  EXPECT_EQ(sets[1].entries, 4);

  EXPECT_EQ(read_mesh(path).cell_count(), 4u);  // off by default, as in ParaView
  EXPECT_EQ(read_mesh(path).fields().find("ObjectType", Association::Cell), nullptr);
  const mesh::Mesh m = read_mesh(path, with_sets());
  ASSERT_EQ(m.cell_count(), 4u + 4u + 3u);
  const auto measures = cell_measures(m);
  const mesh::Field* type = m.fields().find("ObjectType", Association::Cell);
  const mesh::Field* object = m.fields().find("ObjectId", Association::Cell);
  const mesh::Field* p = m.fields().find("p", Association::Cell);
  ASSERT_TRUE(type && object && p);
  const std::vector<double> areas = {1.0, 0.5, 0.5, 1.0};  // the faces, in side set order
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(value_at<int>(*type, c), 1);
    EXPECT_FALSE(std::isnan(value_at<double>(*p, c)));
  }
  for (std::size_t c = 4; c < 8; ++c) {
    EXPECT_EQ(value_at<int>(*type, c), 3);
    EXPECT_EQ(value_at<int>(*object, c), 7);
    EXPECT_NEAR(measures[c], areas[c - 4], 1e-12) << "side cell " << c;
    EXPECT_TRUE(std::isnan(value_at<double>(*p, c)));  // element variables are the elements'
  }
  for (std::size_t c = 8; c < 11; ++c) {
    EXPECT_EQ(value_at<int>(*type, c), 2);
    EXPECT_EQ(value_at<int>(*object, c), 3);
  }
  EXPECT_EQ(m.fields().find("GlobalElementId", Association::Cell), nullptr);  // the map is still the identity

  // By id or name; a name the file lacks is an error that lists what it has.
  ReadOptions only;
  only.side_sets = std::vector<std::string>{"walls"};
  EXPECT_EQ(read_mesh(path, only).cell_count(), 8u);
  only.side_sets = std::vector<std::string>{"8"};
  try {
    (void)read_mesh(path, only);
    ADD_FAILURE() << "no error for a missing side set";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no side set '8' (the file has side set 7 ('walls'))"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(ExodusReader, MalformedSetsNameTheFileTheSetAndTheEntry) {
  const std::string path = temp_path("bad_sets.e");
  const auto message = [&](std::vector<int> elements, std::vector<int> sides, std::vector<int> nodes) {
    write_sets(path, std::move(elements), std::move(sides), std::move(nodes));
    (void)read_mesh(path);  // unread sets do not matter
    try {
      (void)read_mesh(path, with_sets());
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({1, 5}, {1, 1}, {1}),
            path + ": side set 7 ('walls'), entry 2: element 5 is outside 1..4");
  EXPECT_EQ(message({1, 2}, {1, 5}, {1}),
            path + ": side set 7 ('walls'), entry 2: element 2 (element 1 of block 20, TETRA) has no side 5 (its sides "
                   "are 1..4)");
  EXPECT_EQ(message({1}, {0}, {1}),
            path + ": side set 7 ('walls'), entry 1: element 1 (element 1 of block 10, HEX8) has no side 0 (its sides "
                   "are 1..6)");
  EXPECT_EQ(message({1}, {1}, {2, 24}), path + ": node set 3, entry 2: node id 24 is outside 1..23");
  EXPECT_EQ(message({1}, {1}, {-1}), path + ": node set 3, entry 1: node id -1 is outside 1..23");
  std::filesystem::remove(path);
}

TEST(ExodusReader, UnknownTypesNameTheBlockAndType) {
  const std::string path = temp_path("unknown.e");
  auto blocks = mixed_blocks();
  blocks[1].type = "SUPERTET";
  Writer(path, 3, mixed_coordinates(), blocks);
  const std::string message = error_of(path);
  EXPECT_NE(message.find("element block 20"), std::string::npos) << message;
  EXPECT_NE(message.find("SUPERTET"), std::string::npos) << message;
  std::filesystem::remove(path);
}

TEST(ExodusReader, NetCdf4FilesReadAndTheirTruncationIsCaught) {
  const std::string path = temp_path("hdf5.e");
  {
    int cpu = 8, io = 8;
    const int id = ex_create(path.c_str(), EX_CLOBBER | EX_NETCDF4, &cpu, &io);
    ASSERT_GE(id, 0);
    EXPECT_EQ(ex_put_init(id, "hdf5", 3, 4, 1, 1, 0, 0), 0);
    std::vector<double> x{0, 1, 0, 0}, y{0, 0, 1, 0}, z{0, 0, 0, 1};
    EXPECT_EQ(ex_put_coord(id, x.data(), y.data(), z.data()), 0);
    EXPECT_EQ(ex_put_elem_block(id, 3, "TET4", 1, 4, 0), 0);
    std::vector<int> conn{1, 2, 3, 4};
    EXPECT_EQ(ex_put_elem_conn(id, 3, conn.data()), 0);
    ex_close(id);
  }
  EXPECT_TRUE(has_netcdf_signature(path));
  const mesh::Mesh m = read_mesh(path);
  EXPECT_EQ(m.cell_count(), 1u);
  EXPECT_NEAR(cell_measures(m)[0], 1.0 / 6, 1e-12);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  for (std::size_t length : {std::size_t{5}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(length));
    const std::string message = error_of(path);
    EXPECT_NE(message.find("truncated"), std::string::npos) << length << ": " << message;
  }
  std::filesystem::remove(path);
}

TEST(ExodusReader, ZeroSizedDimensionsThrow) {
  const std::string path = temp_path("empty.e");
  {
    int cpu = 8, io = 8;
    const int id = ex_create(path.c_str(), EX_CLOBBER, &cpu, &io);
    ASSERT_GE(id, 0);
    EXPECT_EQ(ex_put_init(id, "no nodes", 3, 0, 0, 0, 0, 0), 0);
    ex_close(id);
  }
  const std::string message = error_of(path);
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find("0 nodes"), std::string::npos) << message;
  std::filesystem::remove(path);
}

TEST(ExodusReader, TruncatedAndCorruptFilesThrow) {
  const std::string path = temp_path("whole.e");
  {
    Writer w(path, 3, mixed_coordinates(), mixed_blocks());
    VariableSpec spec = nodal_only({"T"});
    spec.element = {"s"};
    spec.global = {"g"};
    w.variables(spec);
    w.step(1, 0.0);
    w.step(2, 1.0);
  }
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 200u);
  const std::string cut = temp_path("cut.e");
  int thrown = 0;
  for (std::size_t length : {std::size_t{0}, std::size_t{3}, std::size_t{4}, std::size_t{32}, std::size_t{100},
                             bytes.size() / 3, bytes.size() / 2, bytes.size() - 100, bytes.size() - 8}) {
    std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(length));
    try {
      (void)read_mesh(cut);
    } catch (const Error& e) {
      ++thrown;
      EXPECT_NE(std::string(e.what()).find(cut), std::string::npos) << e.what();
    }
  }
  EXPECT_GE(thrown, 6);  // (a cut inside the last record may still read: netCDF pads)
  // Bytes flipped through the header: each read either succeeds or throws strata::Error.
  for (std::size_t at = 4; at < std::min<std::size_t>(bytes.size(), 600); at += 7) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    std::ofstream(cut, std::ios::binary).write(bad.data(), static_cast<std::streamsize>(bad.size()));
    try {
      (void)read_mesh(cut);
    } catch (const Error&) {
    }
  }
  std::filesystem::remove(cut);
  std::filesystem::remove(path);
}

#else

TEST(ExodusReader, WithoutTheLibraryExodusFilesAreRefusedClearly) {
  try {
    (void)read_mesh("some.e");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("without Exodus support"), std::string::npos);
  }
}

#endif

}  // namespace exodus_reader_test
}  // namespace strata::io
