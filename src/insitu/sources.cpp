#include "insitu/sources.hpp"

#include "core/timer.hpp"
#include "filters/boundary.hpp"
#include "io/mesh_io.hpp"
#include "io/pvtu.hpp"
#include "parallel/migrate.hpp"
#include "parallel/scotch_partition.hpp"
#include "parallel/seam_normals.hpp"

namespace strata::insitu {
namespace {

using parallel::kGlobalPointIds;
using parallel::LocalPiece;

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

Sources::Sources(const parallel::Communicator& comm, DistributeOptions options)
    : comm_(comm), options_(std::move(options)) {}

void Sources::publish(const std::string& name, mesh::Mesh mesh, bool same_topology) {
  auto it = published_.find(name);
  const bool keep = same_topology && it != published_.end() &&
                    it->second.piece.mesh.cell_count() == mesh.cell_count() &&
                    it->second.piece.mesh.point_count() == mesh.point_count();
  if (!keep) faces_.erase(name);  // new cells: their boundary is found again
  step_cache_.published(name, keep);
  if (comm_.size() == 1) {
    // No seams to find: the mesh is the source as it is.
    published_[name].piece.mesh = std::move(mesh);
    return;
  }
  if (keep) {
    Published& kept = it->second;
    mesh.add_field({kGlobalPointIds, mesh::Association::Point, kept.global_ids});
    if (!mesh.fields().find("PartitionId", mesh::Association::Cell))
      mesh.add_field({"PartitionId", mesh::Association::Cell, kept.partition_ids});
    kept.piece.mesh = std::move(mesh);
    return;
  }
  Stopwatch clock;
  Published fresh;
  fresh.piece = parallel::collectively(comm_, [&] { return parallel::identify_in_place(comm_, std::move(mesh)); });
  fresh.global_ids = DataArray::owned(fresh.piece.global_points);
  fresh.partition_ids = DataArray::owned(std::vector<std::int32_t>(fresh.piece.mesh.cell_count(), comm_.rank()));
  fresh.piece.mesh.add_field({kGlobalPointIds, mesh::Association::Point, fresh.global_ids});
  if (!fresh.piece.mesh.fields().find("PartitionId", mesh::Association::Cell))
    fresh.piece.mesh.add_field({"PartitionId", mesh::Association::Cell, fresh.partition_ids});
  published_[name] = std::move(fresh);
  ++seam_searches_;
  times_.seams_s += clock.seconds();
}

std::string Sources::adopt(mesh::Mesh& volume, const std::string& source) {
  const std::string name = fmt::format("{} (pipeline {})", source, derived_.size() + 1);
  Stopwatch clock;
  LocalPiece piece = parallel::collectively(comm_, [&] { return parallel::identify_in_place(comm_, volume); });
  piece.mesh.add_field({kGlobalPointIds, mesh::Association::Point, DataArray::owned(piece.global_points)});
  volume = piece.mesh;  // shares the arrays, with the ids the seam normals need
  derived_[name] = std::move(piece);
  times_.seams_s += clock.seconds();
  return name;
}

std::span<const mesh::CellFace> Sources::boundary_faces(const std::string& name) {
  if (derived_.count(name)) return {};
  auto it = faces_.find(name);
  if (it == faces_.end()) {
    const LocalPiece& p = piece(name);
    filters::BoundaryOptions options;
    options.interior_faces = p.interface_faces;
    it = faces_.emplace(name, filters::boundary_faces(p.mesh, options)).first;
    ++face_searches_;
  }
  return it->second;
}

const LocalPiece& Sources::piece(const std::string& name) {
  if (auto p = published_.find(name); p != published_.end()) return p->second.piece;
  if (auto d = derived_.find(name); d != derived_.end()) return d->second;
  auto it = files_.find(name);
  if (it == files_.end()) it = files_.emplace(name, load(name)).first;
  return it->second;
}

LocalPiece Sources::load(const std::string& path) {
  Stopwatch clock;
  const int p = comm_.size(), rank = comm_.rank();
  if (p == 1 && !is_pvtu(path)) {
    LocalPiece whole;
    whole.mesh = io::read_mesh(path, options_.read);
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
      parallel::PartitionOptions po = options_.partition;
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
    parallel::Partition partition;
    collectively(comm_, [&] {
      if (!comm_.is_root()) return;
      whole = io::read_mesh(path, options_.read);
      times_.read_s += clock.seconds();
      clock.restart();
      parallel::PartitionOptions po = options_.partition;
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

SceneContext Sources::context() {
  SceneContext c;
  c.source = [this](const std::string& name) { return piece(name).mesh; };  // shares the arrays
  c.boundary_faces = [this](const std::string& name) { return boundary_faces(name); };
  // (Not for the volumes adopt() made: they are made anew each scene, under reused names.)
  c.known_cut_cells = [this](const SurfaceKey& key) -> const CutCells* {
    return derived_.count(key.source) ? nullptr : step_cache_.find_cells(key, piece(key.source).mesh);
  };
  c.remember_cut_cells = [this](const SurfaceKey& key, CutCells cells) {
    if (!derived_.count(key.source)) step_cache_.remember_cells(key, piece(key.source).mesh, std::move(cells));
  };
  c.known_surface = [this](const SurfaceKey& key) -> const KeptSurface* {
    return derived_.count(key.source) ? nullptr : step_cache_.find_surface(key, piece(key.source).mesh);
  };
  c.remember_surface = [this](const SurfaceKey& key, KeptSurface surface) {
    if (!derived_.count(key.source)) step_cache_.remember_surface(key, piece(key.source).mesh, std::move(surface));
  };
  if (comm_.size() == 1) return c;
  c.min_max = [this](std::span<double> lo, std::span<double> hi) {
    comm_.agree("");              // a rank that failed earlier in build_scene meets the others here
    for (double& v : lo) v = -v;  // one reduction: max of -lo and of hi
    std::vector<double> both(lo.begin(), lo.end());
    both.insert(both.end(), hi.begin(), hi.end());
    comm_.allreduce(both, parallel::ReduceOp::Max);
    for (std::size_t i = 0; i < lo.size(); ++i) lo[i] = -both[i];
    for (std::size_t i = 0; i < hi.size(); ++i) hi[i] = both[lo.size() + i];
  };
  c.finish_surface = [this](mesh::Mesh& surface, SurfaceOrigin origin, const std::string& path) {
    comm_.agree("");
    const LocalPiece& local = piece(path);
    finish_seam_normals(comm_, surface, origin, {&local.global_points, &local.interface_points});
  };
  c.interior_faces = [this](const std::string& path) -> std::span<const std::uint8_t> {
    return piece(path).interface_faces;
  };
  c.adopt_volume = [this](mesh::Mesh& volume, const std::string& path) {
    comm_.agree("");
    return adopt(volume, path);
  };
  return c;
}

}  // namespace strata::insitu
