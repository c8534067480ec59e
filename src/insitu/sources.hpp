// Sources: the named meshes a scene draws, each as this rank's cells, and the SceneContext
// that lets build_scene run on them as if it had the whole mesh.
//
// Two kinds of source, one registry, so that the CLI, scene files and a Session run the
// same pipeline:
//   - published: a solver's mesh (blueprint.hpp), already partitioned the solver's way and
//     read in place. Its seams with the other ranks are found by matching points by exact
//     coordinates (parallel::identify_in_place), once per topology: a publish that keeps
//     the topology keeps them;
//   - a file, named by its path, distributed on first use:
//       - a .pvtu: every rank reads its own run of pieces and keeps them — the partition the
//         file was written with is reused, as a simulation's is (or, asked to, repartitioned
//         with PT-Scotch and migrated); shared points are matched across ranks;
//       - anything else: rank 0 reads the file, partitions it (a shell by its diamonds and
//         radial slabs, other meshes with METIS over the dual graph; weights optional) and
//         scatters the pieces.
// On more than one rank every piece gains two fields: the point field "GlobalPointIds"
// (seam_normals.hpp) and the cell field "PartitionId" (this rank), so that
// `--partition PartitionId` shows the decomposition. With one rank a file is just read and a
// published mesh used as it is.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "insitu/scene_builder.hpp"
#include "io/read_options.hpp"
#include "parallel/communicator.hpp"
#include "parallel/distribute.hpp"
#include "parallel/partition.hpp"

namespace strata::insitu {

struct DistributeOptions {
  parallel::PartitionOptions partition{};  ///< parts is set to the rank count
  /// A .pvtu's pieces are repartitioned across the ranks with PT-Scotch (the parallel
  /// partitioner: no rank holds the whole graph) and migrated, instead of kept as written.
  bool repartition = false;
  /// Which time step of a file of several (a .pvd series, Exodus) is read.
  io::ReadOptions read{};
};

/// Seconds spent, on this rank (the maxima over ranks are what the command reports).
struct DistributeTimes {
  double read_s = 0, partition_s = 0, distribute_s = 0, seams_s = 0;
};

class Sources {
 public:
  Sources(const parallel::Communicator& comm, DistributeOptions options = {});

  /// Makes `mesh` (this rank's cells, viewed in place) the source `name`, replacing what
  /// was published under that name. `same_topology`: the cells and their connectivity are
  /// those of the previous publish of `name` (only point positions and fields may differ),
  /// so the seams found then still hold. Collective when there is more than one rank.
  void publish(const std::string& name, mesh::Mesh mesh, bool same_topology);
  /// Whether `name` was published (a file is not, until piece() reads it).
  bool published(const std::string& name) const { return published_.count(name) > 0; }
  /// How many times the seams of published sources were found (not kept), for tests.
  int seam_searches() const { return seam_searches_; }

  /// Gives `volume` (this rank's part of a volume a pipeline made from `source`) seams of its
  /// own, matched by coordinates as a published mesh's are, and labels it with the
  /// "GlobalPointIds" field; returns the name piece() then knows it by, until
  /// forget_derived(). Collective.
  std::string adopt(mesh::Mesh& volume, const std::string& source);
  /// Drops the volumes adopt() made (render_distributed calls it before each scene).
  void forget_derived() { derived_.clear(); }
  /// The faces of the boundary of source `name` (published or a file), found once for as
  /// long as its cells stay the same; empty for a volume adopt() made.
  std::span<const mesh::CellFace> boundary_faces(const std::string& name);
  /// How many times boundary faces were found (not kept), for tests.
  int face_searches() const { return face_searches_; }
  /// What the contours and slices of sources keep across publishes (cells, surfaces).
  const StepCache& step_cache() const { return step_cache_; }

  /// This rank's piece of `name`: a published source, else the file of that name
  /// (collective the first time a file is asked for).
  const parallel::LocalPiece& piece(const std::string& name);

  /// The context for build_scene: sources from piece(), reductions and seam normals over
  /// the ranks. Lives as long as this object.
  SceneContext context();

  const parallel::Communicator& communicator() const { return comm_; }
  const DistributeTimes& times() const { return times_; }
  /// The partition quality of the last file partitioned here (root's figures).
  const parallel::Partition& last_partition() const { return last_partition_; }

 private:
  parallel::LocalPiece load(const std::string& path);

  /// What a published source keeps from one publish to the next.
  struct Published {
    parallel::LocalPiece piece;
    DataArray global_ids, partition_ids;  ///< the labels, made once per topology
  };

  parallel::Communicator comm_;
  DistributeOptions options_;
  std::map<std::string, parallel::LocalPiece> files_;
  std::map<std::string, Published> published_;
  std::map<std::string, parallel::LocalPiece> derived_;       ///< adopt()'s, by the names it gave
  std::map<std::string, std::vector<mesh::CellFace>> faces_;  ///< boundary_faces(), per source
  int face_searches_ = 0;
  StepCache step_cache_;
  DistributeTimes times_;
  parallel::Partition last_partition_;
  int seam_searches_ = 0;
};

}  // namespace strata::insitu
