// Distributed filters against the serial ones: scatter a mesh over the job's ranks, run each
// filter on every rank's piece, sum over the ranks and compare with the whole mesh on one.
#include "parallel/distribute.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "filters/boundary.hpp"
#include "filters/clip.hpp"
#include "filters/contour.hpp"
#include "filters/measure.hpp"
#include "filters/quality.hpp"
#include "filters/slice.hpp"
#include "filters/threshold.hpp"
#include "mesh/generate.hpp"
#include "mesh/topology.hpp"
#include "parallel/distribute_interface.hpp"
#include "parallel/migrate.hpp"
#include "parallel/piece_codec.hpp"
#include "parallel/partitioners.hpp"
#include "parallel/scotch_partition.hpp"

namespace strata::parallel {
namespace distribute_test {

PartitionOptions opts(int parts, PartitionMethod method = PartitionMethod::Auto, std::string weight = {}) {
  PartitionOptions o;
  o.parts = parts;
  o.method = method;
  o.weight_field = std::move(weight);
  return o;
}

filters::QualityOptions quality_options(const std::string& metric) {
  filters::QualityOptions o;
  o.metrics = {metric};
  return o;
}

using mesh::Mesh;

struct Case {
  const char* name;
  Mesh (*make)();
  const char* field;  // a point field to contour and threshold
};

Mesh tet_box() {
  mesh::BoxOptions o;
  o.n = 8;
  o.jitter = 0.15;
  return mesh::generate_box(o);
}
Mesh hex_box() {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Hex;
  o.n = 7;
  o.jitter = 0.1;
  return mesh::generate_box(o);
}
Mesh mixed_box() {
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Mixed;
  o.n = 6;
  return mesh::generate_box(o);
}
Mesh shell() { return mesh::generate_shell(4, 4); }

// What the tests compare: counts exactly, measures to 1e-9 relative.
struct Totals {
  std::int64_t boundary_triangles = 0, contour_triangles = 0, slice_triangles = 0, clip_cells = 0, threshold_cells = 0;
  double boundary_area = 0, contour_area = 0, slice_area = 0, clip_volume = 0, threshold_volume = 0;
};

double volume_of(const Mesh& cells) {
  if (cells.cell_count() == 0) return 0;
  const auto q = filters::quality(cells, quality_options("volume"));
  const auto& v = q.mesh.fields().get("volume").data;
  double sum = 0;
  for (std::size_t c = 0; c < v.size(); ++c) sum += v.as_double(c);
  return sum;
}

// The filters on one mesh (the whole one, or a piece with its interface faces).
Totals run_filters(const Mesh& m, const char* field, std::pair<double, double> range, const Aabb& box,
                   std::span<const std::uint8_t> interior = {}) {
  Totals t;
  filters::BoundaryOptions bo;
  bo.interior_faces = interior;
  const Mesh b = filters::boundary(m, bo);
  t.boundary_triangles = static_cast<std::int64_t>(b.cell_count());
  t.boundary_area = filters::surface_area(b);
  const double mid = 0.5 * (range.first + range.second);
  filters::ContourOptions co;
  co.field = field;
  co.values = {mid, range.first + 0.3 * (range.second - range.first)};
  const Mesh c = filters::contour(m, co);
  t.contour_triangles = static_cast<std::int64_t>(c.cell_count());
  t.contour_area = filters::surface_area(c);
  const Vec3d centre = (box.lo + box.hi) * 0.5;
  filters::SliceOptions so;
  so.planes = {filters::Plane{centre, {0.3, 1.0, 0.2}}, filters::Plane{centre + Vec3d{0.01, 0, 0}, {1, 0, 0}}};
  const Mesh s = filters::slice(m, so);
  t.slice_triangles = static_cast<std::int64_t>(s.cell_count());
  t.slice_area = filters::surface_area(s);
  filters::ClipOptions clo;
  clo.planes = {filters::Plane{centre, {1.0, 0.4, -0.3}}};
  const Mesh cl = filters::clip_cells(m, clo);
  t.clip_cells = static_cast<std::int64_t>(cl.cell_count());
  t.clip_volume = volume_of(cl);
  filters::ThresholdOptions to;
  to.field = field;
  to.lo = mid;
  to.criterion = filters::ThresholdOptions::CellAverage;
  const Mesh th = filters::threshold_cells(m, to);
  t.threshold_cells = static_cast<std::int64_t>(th.cell_count());
  t.threshold_volume = volume_of(th);
  return t;
}

Totals sum_over_ranks(const Communicator& comm, const Totals& t) {
  std::vector<std::int64_t> n{t.boundary_triangles, t.contour_triangles, t.slice_triangles, t.clip_cells,
                              t.threshold_cells};
  std::vector<double> x{t.boundary_area, t.contour_area, t.slice_area, t.clip_volume, t.threshold_volume};
  comm.allreduce(n, ReduceOp::Sum);
  comm.allreduce(x, ReduceOp::Sum);
  return {n[0], n[1], n[2], n[3], n[4], x[0], x[1], x[2], x[3], x[4]};
}

void expect_close(double serial, double parallel, const char* what) {
  EXPECT_NEAR(parallel, serial, 1e-9 * std::max(1.0, std::abs(serial))) << what;
}

// `numbered_alike`: the pieces number their points in the serial mesh's order. Otherwise
// only what does not depend on the numbering is compared: contours and slices of cells
// with quadrilateral faces resolve their ambiguous faces by point id.
void expect_same(const Totals& s, const Totals& p, bool numbered_alike = true) {
  EXPECT_EQ(p.boundary_triangles, s.boundary_triangles);
  if (numbered_alike) {
    EXPECT_EQ(p.contour_triangles, s.contour_triangles);
    EXPECT_EQ(p.slice_triangles, s.slice_triangles);
    expect_close(s.contour_area, p.contour_area, "contour area");
    expect_close(s.slice_area, p.slice_area, "slice area");
  }
  EXPECT_EQ(p.clip_cells, s.clip_cells);
  EXPECT_EQ(p.threshold_cells, s.threshold_cells);
  expect_close(s.boundary_area, p.boundary_area, "boundary area");
  expect_close(s.clip_volume, p.clip_volume, "clip volume");
  expect_close(s.threshold_volume, p.threshold_volume, "threshold volume");
  EXPECT_GT(s.contour_triangles, 0);
  EXPECT_GT(s.slice_triangles, 0);
  EXPECT_GT(s.clip_cells, 0);
  EXPECT_GT(s.threshold_cells, 0);
}

// Every rank's values of a quality metric, gathered on the root.
std::vector<double> gather_metric(const Communicator& comm, const Mesh& m, const std::string& metric) {
  std::vector<double> mine;
  if (m.cell_count() > 0) {
    const auto q = filters::quality(m, quality_options(metric));
    mine = q.mesh.fields().get(metric).data.to_vector<double>();
  }
  std::vector<double> all;
  for (const auto& bytes : comm.gather(as_bytes_of(mine))) {
    const auto v = from_bytes<double>(bytes);
    all.insert(all.end(), v.begin(), v.end());
  }
  return all;
}

// Structural facts of a scattered piece: every cell on exactly one rank, ascending ids, and
// interface bits that the other side has too.
void check_piece(const Communicator& comm, const Mesh& global, const LocalPiece& piece) {
  EXPECT_TRUE(std::is_sorted(piece.global_points.begin(), piece.global_points.end()));
  EXPECT_TRUE(std::adjacent_find(piece.global_points.begin(), piece.global_points.end()) == piece.global_points.end());
  EXPECT_TRUE(std::is_sorted(piece.global_cells.begin(), piece.global_cells.end()));
  EXPECT_EQ(piece.global_cells.size(), piece.mesh.cell_count());
  EXPECT_EQ(piece.global_points.size(), piece.mesh.point_count());
  EXPECT_EQ(piece.interface_faces.size(), piece.mesh.cell_count());
  EXPECT_EQ(piece.interface_points.size(), piece.mesh.point_count());
  const auto gathered = comm.gather(as_bytes_of(piece.global_cells));
  if (comm.is_root()) {
    std::vector<std::int64_t> all;
    for (const auto& bytes : gathered) {
      const auto v = from_bytes<std::int64_t>(bytes);
      all.insert(all.end(), v.begin(), v.end());
    }
    std::sort(all.begin(), all.end());
    std::vector<std::int64_t> expected(global.cell_count());
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_EQ(all, expected);
  }
  // The bits found by matching faces across ranks are the bits the partition gave, and the
  // total over all ranks is even (each shared face is marked on both sides).
  LocalPiece copy = piece;
  find_interfaces(comm, copy);
  EXPECT_EQ(copy.interface_points, piece.interface_points);
  EXPECT_EQ(copy.interface_faces, piece.interface_faces);
  std::int64_t bits = 0;
  for (auto b : piece.interface_faces) bits += std::popcount(b);
  EXPECT_EQ(comm.sum(bits) % 2, 0);
  if (comm.size() == 1) {
    EXPECT_EQ(bits, 0);
  }
  // A piece survives the message codec.
  const LocalPiece back = decode_piece(encode_piece(piece));
  EXPECT_EQ(back.global_points, piece.global_points);
  EXPECT_EQ(back.mesh.cell_count(), piece.mesh.cell_count());
  EXPECT_EQ(back.mesh.fields().size(), piece.mesh.fields().size());
}

class DistributeFilters : public ::testing::TestWithParam<Case> {};

TEST_P(DistributeFilters, MatchTheSerialResults) {
  const auto comm = Communicator::world();
  const Case& k = GetParam();
  const Mesh global = k.make();
  const auto range = mesh::value_range(global.fields().get(k.field).data, 0);
  const Aabb box = global.bounds();
  const Totals serial = run_filters(global, k.field, range, box);

  Partition partition;
  if (comm.is_root()) partition = partition_mesh(global, opts(comm.size()));
  const LocalPiece piece =
      scatter_mesh(comm, comm.is_root() ? &global : nullptr, comm.is_root() ? &partition : nullptr);
  check_piece(comm, global, piece);
  const Totals parallel = sum_over_ranks(comm, run_filters(piece.mesh, k.field, range, box, piece.interface_faces));
  expect_same(serial, parallel);

  // Without the interface mask the partition's faces would show (more area) on two or more ranks.
  const Totals unmasked = sum_over_ranks(comm, run_filters(piece.mesh, k.field, range, box));
  if (comm.size() > 1) {
    EXPECT_GT(unmasked.boundary_triangles, serial.boundary_triangles);
  }

  // The quality histogram of all pieces' cells is the serial one.
  for (const std::string metric : {"aspect_ratio", "scaled_jacobian"}) {
    const auto values = gather_metric(comm, piece.mesh, metric);
    if (!comm.is_root()) continue;
    const auto q = filters::quality(global, quality_options(metric));
    const auto whole = q.mesh.fields().get(metric).data.to_vector<double>();
    ASSERT_EQ(values.size(), whole.size());
    const auto a = filters::histogram(values, 20), b = filters::histogram(whole, 20);
    EXPECT_EQ(a.counts, b.counts) << metric;
    EXPECT_EQ(a.lo, b.lo);
    EXPECT_EQ(a.hi, b.hi);
  }
}

INSTANTIATE_TEST_SUITE_P(Meshes, DistributeFilters,
                         ::testing::Values(Case{"tets", tet_box, "gauss"}, Case{"hexes", hex_box, "gauss"},
                                           Case{"mixed", mixed_box, "distance"}, Case{"shell", shell, "temperature"}),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(Distribute, MoreRanksThanCells) {
  const auto comm = Communicator::world();
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Hex;
  o.n = 1;  // one cell: every rank but one is empty
  const Mesh global = mesh::generate_box(o);
  Partition partition;
  if (comm.is_root()) partition = partition_mesh(global, opts(comm.size()));
  const LocalPiece piece =
      scatter_mesh(comm, comm.is_root() ? &global : nullptr, comm.is_root() ? &partition : nullptr);
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(piece.mesh.cell_count())), 1);
  EXPECT_NE(piece.mesh.fields().find("gauss"), nullptr);  // empty pieces carry the fields too
  const auto range = mesh::value_range(global.fields().get("gauss").data, 0);
  filters::BoundaryOptions bo;
  bo.interior_faces = piece.interface_faces;
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(filters::boundary(piece.mesh, bo).cell_count())), 12);
  filters::ContourOptions co;
  co.field = "gauss";
  co.values = {0.5 * (range.first + range.second)};
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(filters::contour(piece.mesh, co).cell_count())),
            static_cast<std::int64_t>(filters::contour(global, co).cell_count()));
  check_piece(comm, global, piece);
}

TEST(Distribute, ScatterRejectsAPartitionForOtherRankCounts) {
  const auto comm = Communicator::world();
  const Mesh global = tet_box();
  Partition partition;
  if (comm.is_root()) partition = partition_mesh(global, opts(comm.size() + 1));
  try {
    scatter_mesh(comm, comm.is_root() ? &global : nullptr, comm.is_root() ? &partition : nullptr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fmt::format("{} parts for {} ranks", comm.size() + 1, comm.size())),
              std::string::npos)
        << e.what();
  }
}

// A simulation's own partition is kept: each rank takes a block of cells of the whole mesh
// (with duplicated interface points, as a .pvtu piece has them) and adopts it.
TEST(Distribute, AdoptLocalCellsKeepsThePartition) {
  const auto comm = Communicator::world();
  for (Mesh (*make)() : {tet_box, shell}) {
    const Mesh global = make();
    SCOPED_TRACE(global.kind_name());
    const Partition blocks = partition_mesh(global, opts(comm.size(), PartitionMethod::Blocks));
    const LocalPiece reference = extract_piece(global, blocks, comm.rank());
    const LocalPiece adopted = adopt_local_cells(comm, reference.mesh);
    EXPECT_EQ(adopted.mesh.cell_count(), reference.mesh.cell_count());
    EXPECT_EQ(adopted.global_cells, reference.global_cells);  // blocks: rank order is cell order
    EXPECT_EQ(adopted.interface_faces, reference.interface_faces);
    EXPECT_TRUE(std::is_sorted(adopted.global_points.begin(), adopted.global_points.end()));
    // The same points, in another global numbering (by owning rank): compare as multisets.
    EXPECT_EQ(adopted.mesh.point_count(), reference.mesh.point_count());
    EXPECT_EQ(std::count(adopted.interface_points.begin(), adopted.interface_points.end(), 1),
              std::count(reference.interface_points.begin(), reference.interface_points.end(), 1));
    // The same global point count as the whole mesh: the largest id + 1.
    const std::int64_t top = adopted.global_points.empty() ? -1 : adopted.global_points.back();
    EXPECT_EQ(comm.max(top) + 1, static_cast<std::int64_t>(global.point_count()));
    const auto range = mesh::value_range(global.fields().get(global.fields().all()[0].name).data, 0);
    const char* field = global.fields().all()[0].name.c_str();
    const Totals serial = run_filters(global, field, range, global.bounds());
    // Tetrahedra contour alike whatever the numbering; the shell's wedges are numbered anew
    // (by owning rank), so their contours and slices may resolve ambiguous faces otherwise.
    const bool simplices = global.kind_name() != "shell";
    expect_same(serial,
                sum_over_ranks(comm, run_filters(adopted.mesh, field, range, global.bounds(), adopted.interface_faces)),
                simplices);
  }
}

// PT-Scotch on a distributed mesh, then migration to its partition: the filters still match.
TEST(Distribute, ScotchRepartitionAndMigrate) {
  if (!scotch_available()) GTEST_SKIP() << "built without PT-Scotch (STRATA_PARTITIONERS=OFF or STRATA_MPI=OFF)";
  const auto comm = Communicator::world();
  for (Mesh (*make)() : {tet_box, hex_box}) {
    const Mesh global = make();
    Partition blocks;
    if (comm.is_root()) blocks = partition_mesh(global, opts(comm.size(), PartitionMethod::Blocks));
    const LocalPiece first = scatter_mesh(comm, comm.is_root() ? &global : nullptr, comm.is_root() ? &blocks : nullptr);
    const Partition scotch = partition_distributed(comm, first, opts(comm.size()));
    EXPECT_EQ(scotch.method, "scotch");
    EXPECT_EQ(scotch.part.size(), first.mesh.cell_count());
    EXPECT_LE(scotch.imbalance, 1.06);
    // The reported edge cut is the true one: count it on the root from every cell's part.
    std::vector<std::int64_t> pairs;
    for (std::size_t c = 0; c < scotch.part.size(); ++c)
      pairs.push_back(first.global_cells[c]), pairs.push_back(scotch.part[c]);
    const auto gathered = comm.gather(as_bytes_of(pairs));
    if (comm.is_root()) {
      std::vector<std::int32_t> part(global.cell_count(), -1);
      for (const auto& bytes : gathered) {
        const auto v = from_bytes<std::int64_t>(bytes);
        for (std::size_t i = 0; i + 1 < v.size(); i += 2)
          part[static_cast<std::size_t>(v[i])] = static_cast<std::int32_t>(v[i + 1]);
      }
      const auto faces = mesh::unique_faces(global);
      std::int64_t cut = 0;
      for (std::size_t f = 0; f < faces.size(); ++f)
        if (!faces.is_boundary(f)) cut += part[faces.cells[f][0]] != part[faces.cells[f][1]];
      EXPECT_EQ(scotch.edge_cut, cut);
      EXPECT_EQ(comm.size() == 1, cut == 0);
    }
    const LocalPiece moved = migrate(comm, first, scotch);
    check_piece(comm, global, moved);
    // Every rank holds what the partition sent it.
    std::vector<std::int64_t> per_part(static_cast<std::size_t>(comm.size()), 0);
    for (std::int32_t q : scotch.part) ++per_part[static_cast<std::size_t>(q)];
    comm.allreduce(per_part, ReduceOp::Sum);
    EXPECT_EQ(static_cast<std::int64_t>(moved.mesh.cell_count()), per_part[static_cast<std::size_t>(comm.rank())]);
    const auto range = mesh::value_range(global.fields().get("gauss").data, 0);
    const Totals serial = run_filters(global, "gauss", range, global.bounds());
    expect_same(serial,
                sum_over_ranks(comm, run_filters(moved.mesh, "gauss", range, global.bounds(), moved.interface_faces)));
  }
}

// Ranks without cells take part in adoption, PT-Scotch and migration.
TEST(Distribute, EmptyRanksAdoptRepartitionAndMigrate) {
  if (!scotch_available()) GTEST_SKIP() << "built without PT-Scotch (STRATA_PARTITIONERS=OFF or STRATA_MPI=OFF)";
  const auto comm = Communicator::world();
  mesh::BoxOptions o;
  o.shape = mesh::BoxShape::Hex;
  o.n = 2;  // 8 cells, all on rank 0 to start with
  const Mesh global = mesh::generate_box(o);
  Partition all_on_root;
  all_on_root.parts = comm.size();
  all_on_root.part.assign(global.cell_count(), 0);
  const LocalPiece start = extract_piece(global, all_on_root, comm.rank());
  const LocalPiece adopted = adopt_local_cells(comm, start.mesh);
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(adopted.mesh.cell_count())), 8);
  const Partition scotch = partition_distributed(comm, adopted, opts(comm.size()));
  EXPECT_EQ(scotch.part.size(), adopted.mesh.cell_count());
  const LocalPiece moved = migrate(comm, adopted, scotch);
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(moved.mesh.cell_count())), 8);
  EXPECT_NE(moved.mesh.fields().find("gauss"), nullptr);
  filters::BoundaryOptions bo;
  bo.interior_faces = moved.interface_faces;
  EXPECT_EQ(comm.sum(static_cast<std::int64_t>(filters::boundary(moved.mesh, bo).cell_count())),
            static_cast<std::int64_t>(filters::boundary(global).cell_count()));
}

// A weight field missing on one (non-root) rank fails the parallel partition on every rank.
TEST(Distribute, ScotchErrorOnOneRankReachesAll) {
  if (!scotch_available()) GTEST_SKIP() << "built without PT-Scotch (STRATA_PARTITIONERS=OFF or STRATA_MPI=OFF)";
  const auto comm = Communicator::world();
  const Mesh global = tet_box();
  const Partition blocks = partition_mesh(global, opts(comm.size(), PartitionMethod::Blocks));
  LocalPiece piece = extract_piece(global, blocks, comm.rank());
  const int faulty = comm.size() - 1;
  if (comm.rank() != faulty) {
    piece.mesh.add_field(
        {"cost", mesh::Association::Cell, DataArray::owned(std::vector<double>(piece.mesh.cell_count(), 1.0))});
  }
  try {
    partition_distributed(comm, piece, opts(comm.size(), PartitionMethod::Auto, "cost"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no cell field 'cost' for the weights"), std::string::npos) << e.what();
  }
  EXPECT_EQ(comm.sum(std::int64_t{1}), comm.size());
}

}  // namespace distribute_test
}  // namespace strata::parallel
