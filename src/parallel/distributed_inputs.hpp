// DistributedInputs: a scene's input meshes spread over the ranks, and the SceneContext that
// lets render::build_scene run on this rank's cells as if it had the whole mesh.
//
// Each input path is distributed once, on first use:
//   - a .pvtu: every rank reads its own run of pieces and keeps them — the partition the file
//     was written with is reused, as a simulation's is (or, asked to, repartitioned with
//     PT-Scotch and migrated); shared points are matched across ranks to find the seams;
//   - anything else: rank 0 reads the file, partitions it (a shell by its diamonds and radial
//     slabs, other meshes with METIS over the dual graph; weights optional) and scatters the
//     pieces.
// Every piece gains two fields: the point field "GlobalPointIds" (seam_normals.hpp) and the
// cell field "PartitionId" (this rank), so that `--partition PartitionId` shows the
// decomposition. With one rank the input is just read.
#pragma once
#include <map>
#include <memory>
#include <string>

#include "parallel/communicator.hpp"
#include "parallel/distribute.hpp"
#include "parallel/partition.hpp"
#include "render/scene_builder.hpp"

namespace strata::parallel {

struct DistributeOptions {
  PartitionOptions partition{};  ///< parts is set to the rank count
  /// A .pvtu's pieces are repartitioned across the ranks with PT-Scotch (the parallel
  /// partitioner: no rank holds the whole graph) and migrated, instead of kept as written.
  bool repartition = false;
};

/// Seconds spent, on this rank (the maxima over ranks are what the command reports).
struct DistributeTimes {
  double read_s = 0, partition_s = 0, distribute_s = 0;
};

class DistributedInputs {
 public:
  DistributedInputs(const Communicator& comm, DistributeOptions options = {});

  /// This rank's piece of `path` (collective the first time a path is asked for).
  const LocalPiece& piece(const std::string& path);

  /// The context for build_scene: inputs from piece(), reductions and seam normals over
  /// the ranks. Lives as long as this object.
  render::SceneContext context();

  const DistributeTimes& times() const { return times_; }
  /// The partition quality of the last input partitioned here (root's figures).
  const Partition& last_partition() const { return last_partition_; }

 private:
  LocalPiece load(const std::string& path);

  Communicator comm_;
  DistributeOptions options_;
  std::map<std::string, LocalPiece> pieces_;
  DistributeTimes times_;
  Partition last_partition_;
};

}  // namespace strata::parallel
