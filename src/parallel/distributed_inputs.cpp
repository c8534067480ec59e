#include "parallel/distributed_inputs.hpp"

#include "core/timer.hpp"
#include "io/mesh_io.hpp"
#include "io/pvtu.hpp"
#include "parallel/migrate.hpp"
#include "parallel/scotch_partition.hpp"
#include "parallel/seam_normals.hpp"

namespace strata::parallel {
namespace {

bool is_pvtu(const std::string& path) { return path.size() > 5 && path.compare(path.size() - 5, 5, ".pvtu") == 0; }

/// The ids every piece carries through the filters, and the rank that owns its cells.
/// (A "PartitionId" the input already has — a .pvtu that `strata partition` wrote — is kept.)
void label(LocalPiece& piece, int rank) {
  piece.mesh.add_field({kGlobalPointIds, mesh::Association::Point, DataArray::owned(piece.global_points)});
  if (!piece.mesh.fields().find("PartitionId", mesh::Association::Cell))
    piece.mesh.add_field({"PartitionId", mesh::Association::Cell,
                          DataArray::owned(std::vector<std::int32_t>(piece.mesh.cell_count(), rank))});
}

}  // namespace

DistributedInputs::DistributedInputs(const Communicator& comm, DistributeOptions options)
    : comm_(comm), options_(std::move(options)) {}

const LocalPiece& DistributedInputs::piece(const std::string& path) {
  auto it = pieces_.find(path);
  if (it == pieces_.end()) it = pieces_.emplace(path, load(path)).first;
  return it->second;
}

LocalPiece DistributedInputs::load(const std::string& path) {
  Stopwatch clock;
  const int p = comm_.size(), rank = comm_.rank();
  if (p == 1 && !is_pvtu(path)) {
    LocalPiece whole;
    whole.mesh = io::read_mesh(path);
    times_.read_s += clock.seconds();
    return whole;
  }
  LocalPiece piece;
  if (is_pvtu(path)) {
    // Each rank its own pieces, read in parallel; the file's partition is kept. (On one
    // rank too: the points the pieces share are merged, so no seam shows.)
    mesh::Mesh local = collectively(comm_, [&] {
      const io::PvtuIndex index = io::read_pvtu_index(path);
      const std::size_t n = index.pieces.size();
      return io::read_pvtu_pieces(index, n * rank / p, n * (rank + 1) / p);
    });
    times_.read_s += clock.seconds();
    clock.restart();
    piece = adopt_local_cells(comm_, std::move(local));
    times_.distribute_s += clock.seconds();
    if (options_.repartition && p > 1) {
      clock.restart();
      PartitionOptions po = options_.partition;
      po.parts = p;
      last_partition_ = partition_distributed(comm_, piece, po);
      times_.partition_s += clock.seconds();
      clock.restart();
      piece = migrate(comm_, piece, last_partition_);
      times_.distribute_s += clock.seconds();
    }
  } else {
    // Rank 0 reads and partitions; a failure there reaches every rank before the scatter.
    mesh::Mesh whole;
    Partition partition;
    collectively(comm_, [&] {
      if (!comm_.is_root()) return;
      whole = io::read_mesh(path);
      times_.read_s += clock.seconds();
      clock.restart();
      PartitionOptions po = options_.partition;
      po.parts = p;
      partition = partition_mesh(whole, po);
      times_.partition_s += clock.seconds();
    });
    last_partition_ = partition;
    clock.restart();
    piece = scatter_mesh(comm_, comm_.is_root() ? &whole : nullptr, comm_.is_root() ? &partition : nullptr);
    times_.distribute_s += clock.seconds();
  }
  label(piece, rank);
  return piece;
}

render::SceneContext DistributedInputs::context() {
  render::SceneContext c;
  c.read_input = [this](const std::string& path) { return piece(path).mesh; };  // shares the arrays
  if (comm_.size() == 1) return c;
  c.min_max = [this](std::span<double> lo, std::span<double> hi) {
    comm_.agree("");  // a rank that failed earlier in build_scene meets the others here
    for (double& v : lo) v = -v;  // one reduction: max of -lo and of hi
    std::vector<double> both(lo.begin(), lo.end());
    both.insert(both.end(), hi.begin(), hi.end());
    comm_.allreduce(both, ReduceOp::Max);
    for (std::size_t i = 0; i < lo.size(); ++i) lo[i] = -both[i];
    for (std::size_t i = 0; i < hi.size(); ++i) hi[i] = both[lo.size() + i];
  };
  c.finish_surface = [this](mesh::Mesh& surface, render::SurfaceOrigin origin, const std::string& path) {
    comm_.agree("");
    const LocalPiece& local = piece(path);
    finish_seam_normals(comm_, surface, origin, {&local.global_points, &local.interface_points});
  };
  c.interior_faces = [this](const std::string& path) -> std::span<const std::uint8_t> {
    return piece(path).interface_faces;
  };
  return c;
}

}  // namespace strata::parallel
