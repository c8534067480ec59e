#include "parallel/partition.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/error.hpp"
#include "mesh/generate.hpp"
#include "mesh/topology.hpp"
#include "parallel/partitioners.hpp"
#include "parallel/shell_partition.hpp"

namespace strata::parallel {
namespace partition_test {

PartitionOptions opts(int parts, PartitionMethod method = PartitionMethod::Auto, std::string weight = {}) {
  PartitionOptions o;
  o.parts = parts;
  o.method = method;
  o.weight_field = std::move(weight);
  return o;
}

// Faces between parts, counted from the topology (independently of the partitioner's own count).
std::int64_t faces_between_parts(const mesh::Mesh& m, const Partition& p) {
  const auto faces = mesh::unique_faces(m);
  std::int64_t cut = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    if (!faces.is_boundary(f)) cut += p.part[faces.cells[f][0]] != p.part[faces.cells[f][1]];
  return cut;
}

std::vector<std::size_t> part_sizes(const Partition& p) {
  std::vector<std::size_t> n(static_cast<std::size_t>(p.parts), 0);
  for (auto q : p.part) ++n[static_cast<std::size_t>(q)];
  return n;
}

mesh::Mesh tet_box(int n) {
  mesh::BoxOptions o;
  o.n = n;
  o.jitter = 0.1;
  return mesh::generate_box(o);
}

TEST(Partition, MetisIsBalancedAndReportsTheEdgeCut) {
  if (!metis_available()) GTEST_SKIP() << "built without METIS (STRATA_PARTITIONERS=OFF)";
  const mesh::Mesh box = tet_box(16);  // 20480 tetrahedra
  ASSERT_EQ(box.cell_count(), 20480u);
  for (int parts = 2; parts <= 5; ++parts) {
    const Partition p = partition_mesh(box, opts(parts));
    EXPECT_EQ(p.method, "metis");
    EXPECT_LE(p.imbalance, 1.05) << parts << " parts";
    EXPECT_GT(p.edge_cut, 0);
    EXPECT_EQ(p.edge_cut, faces_between_parts(box, p));
    for (std::size_t n : part_sizes(p)) EXPECT_GT(n, 0u);
    // Deterministic: the same seed, the same partition.
    EXPECT_EQ(partition_mesh(box, opts(parts)).part, p.part);
  }
}

TEST(Partition, OnePartAndMorePartsThanCells) {
  if (!metis_available()) GTEST_SKIP() << "built without METIS (STRATA_PARTITIONERS=OFF)";
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Hex;
  o.n = 2;
  const mesh::Mesh box = mesh::generate_box(o);  // 8 cells
  const Partition one = partition_mesh(box, opts(1));
  EXPECT_EQ(one.part, std::vector<std::int32_t>(8, 0));
  EXPECT_EQ(one.edge_cut, 0);
  EXPECT_EQ(one.imbalance, 1);
  const Partition many = partition_mesh(box, opts(11));
  const auto sizes = part_sizes(many);
  EXPECT_EQ(std::count(sizes.begin(), sizes.end(), 1u), 8);
  EXPECT_EQ(many.edge_cut, faces_between_parts(box, many));
  EXPECT_NEAR(many.imbalance, 11.0 / 8.0, 1e-12);
}

TEST(Partition, BlocksAreEqualRuns) {
  const mesh::Mesh box = tet_box(4);  // 320 cells
  const Partition p = partition_mesh(box, opts(3, PartitionMethod::Blocks));
  EXPECT_TRUE(std::is_sorted(p.part.begin(), p.part.end()));
  EXPECT_LE(p.imbalance, 107.0 / (320.0 / 3) + 1e-12);
  EXPECT_EQ(p.edge_cut, faces_between_parts(box, p));
}

TEST(Partition, ShellByDiamondsAndSlabs) {
  const mesh::Mesh shell = mesh::generate_shell(4, 4);  // 1280 wedges
  const auto& grid = std::get<mesh::ShellGrid>(shell.geometry());
  for (int parts : {1, 2, 3, 4, 5, 6, 8, 10, 20, 40}) {
    const Partition p = partition_mesh(shell, opts(parts));
    EXPECT_EQ(p.method, "shell");
    const auto sizes = part_sizes(p);
    for (std::size_t n : sizes) EXPECT_GT(n, 0u) << parts;
    EXPECT_LE(p.imbalance, 1.05) << parts;
    // The structural interface count is the true one.
    EXPECT_EQ(p.edge_cut, faces_between_parts(shell, p)) << parts;
    const ShellLayout layout = choose_shell_layout(grid, parts);
    EXPECT_EQ(layout.lateral * layout.radial, parts);
  }
  // Whole diamonds for 2, 5 and 10 lateral parts: one part holds 1280 / 10 cells per diamond.
  const ShellLayout ten = choose_shell_layout(grid, 10);
  EXPECT_EQ(ten.lateral, 10);
  const Partition p10 = partition_mesh(shell, opts(10));
  for (std::size_t c = 0; c < shell.cell_count(); ++c) ASSERT_EQ(p10.part[c], static_cast<std::int32_t>(c / 128));
  // Two parts: the hemispheres (the equator's zigzag is shorter than a whole layer).
  EXPECT_EQ(choose_shell_layout(grid, 2).lateral, 2);
  // A shell with many layers and a small lateral grid prefers radial slabs.
  const mesh::ShellGrid deep(1, 64, 0.5, 1.0);
  EXPECT_EQ(choose_shell_layout(deep, 4).radial, 4);
}

TEST(Partition, WeightsMovePartBoundaries) {
  if (!metis_available()) GTEST_SKIP() << "built without METIS (STRATA_PARTITIONERS=OFF)";
  mesh::Mesh box = tet_box(12);
  // Cells in the lower x half cost ten times as much.
  std::vector<double> cost(box.cell_count());
  mesh::for_each_cell(box, [&](std::size_t c, const mesh::Cell& cell) {
    double x = 0;
    for (int k = 0; k < cell.count; ++k) x += cell.points[k].x / cell.count;
    cost[c] = x < 0.5 ? 10 : 1;
  });
  box.add_field({"cost", mesh::Association::Cell, DataArray::owned(cost)});
  const Partition plain = partition_mesh(box, opts(2));
  const Partition weighted = partition_mesh(box, opts(2, PartitionMethod::Auto, "cost"));
  EXPECT_NE(plain.part, weighted.part);
  EXPECT_LE(weighted.imbalance, 1.05);
  const auto sizes = part_sizes(weighted);
  // The part with the expensive cells has far fewer of them (ideal: 10 : 1 halves -> 12 : 20 of 22 units).
  EXPECT_LT(std::min(sizes[0], sizes[1]), 0.75 * std::max(sizes[0], sizes[1]));
  // Unweighted, the imbalance of the weighted load is poor.
  EXPECT_GT(partition_imbalance(plain.part, cost, 2), 1.3);
}

void expect_error(const mesh::Mesh& m, const PartitionOptions& o, const std::string& text) {
  try {
    partition_mesh(m, o);
    ADD_FAILURE() << "no error, expected: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(Partition, BadOptionsAreRejected) {
  mesh::Mesh box = tet_box(2);
  std::vector<double> w(box.cell_count(), 1.0);
  w[3] = -2;
  box.add_field({"neg", mesh::Association::Cell, DataArray::owned(w)});
  expect_error(box, opts(0), "0 parts (need at least 1)");
  expect_error(box, opts(2, PartitionMethod::Auto, "nope"), "no cell field 'nope' for the weights");
  expect_error(box, opts(2, PartitionMethod::Auto, "gauss"), "'gauss' is not a cell field");
  expect_error(box, opts(2, PartitionMethod::Auto, "neg"), "is -2 at cell 3 (weights must be finite and >= 0)");
  expect_error(box, opts(2, PartitionMethod::Shell), "the shell method needs a shell grid");
  EXPECT_THROW(partition_method_from_name("random"), Error);
}

// Without METIS the metis method refuses, naming itself and the build option, and auto
// takes blocks for an unstructured mesh.
TEST(Partition, MetisRefusesInABuildWithoutIt) {
  if (metis_available()) GTEST_SKIP() << "built with METIS";
  const mesh::Mesh box = tet_box(2);
  expect_error(box, opts(2, PartitionMethod::Metis), "method 'metis' needs METIS");
  expect_error(box, opts(2, PartitionMethod::Metis), "STRATA_PARTITIONERS=OFF");
  EXPECT_EQ(partition_mesh(box, opts(2)).method, "blocks");
}

}  // namespace partition_test
}  // namespace strata::parallel
