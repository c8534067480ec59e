// Partitioning a mesh's cells into parts, one per rank (seed 000, section 4).
//
// Unstructured meshes: the dual graph (cells adjacent through faces, mesh/topology) goes to
// METIS k-way with optional vertex weights (a cell field of per-cell cost), a fixed seed and
// a 1.05 imbalance target. The icosahedral shell: partitioned by its own structure, diamonds
// times radial slabs as TERRA decomposes it, without building any graph
// (shell_partition.hpp). Blocks: equal runs of cell ids, the trivial baseline (and what a
// reader hands out before a parallel repartition).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "mesh/mesh.hpp"

namespace strata::parallel {

enum class PartitionMethod { Auto, Metis, Shell, Blocks };  ///< Auto: Shell for shell grids, else Metis
inline constexpr NameTable<PartitionMethod, 4> kPartitionMethodNames{{{{PartitionMethod::Auto, "auto"},
                                                                       {PartitionMethod::Metis, "metis"},
                                                                       {PartitionMethod::Shell, "shell"},
                                                                       {PartitionMethod::Blocks, "blocks"}}}};

/// "auto", "metis", "shell", "blocks" (for the command line).
PartitionMethod partition_method_from_name(std::string_view name);
std::string_view partition_method_name(PartitionMethod method);

struct PartitionOptions {
  int parts = 1;
  PartitionMethod method = PartitionMethod::Auto;
  std::string weight_field;  ///< optional cell field of vertex weights (cell cost), >= 0
  int seed = 1;              ///< METIS's random seed: the same seed gives the same partition
};

struct Partition {
  std::vector<std::int32_t> part;  ///< per cell, in [0, parts)
  int parts = 1;
  std::int64_t edge_cut = 0;  ///< faces between cells of different parts
  double imbalance = 1;       ///< heaviest part's weight over the mean part weight
  double seconds = 0;         ///< time to partition (not counting validation)
  std::string method;         ///< "metis", "shell", "blocks", "scotch"
};

/// Throws strata::Error for parts < 1, a method that does not fit the mesh (Shell on a
/// mesh that is not a shell grid), or a weight field that is missing, not a cell field,
/// not one component, or negative or not finite somewhere. Parts may exceed the cell
/// count (some parts are then empty) and parts == 1 costs nothing.
Partition partition_mesh(const mesh::Mesh& mesh, const PartitionOptions& options);

/// The shell a mesh is: its ShellGrid geometry, or — for explicit wedges read from a .vtu
/// that strata wrote from a shell — the FieldData "ShellGrid" (mt, nr, r_inner, r_outer),
/// when the point and cell counts agree with it. The shell method partitions by it.
std::optional<mesh::ShellGrid> shell_structure(const mesh::Mesh& mesh);

/// The per-cell weights of options.weight_field, checked as partition_mesh does; empty
/// when no weight field is named.
std::vector<double> cell_weights(const mesh::Mesh& mesh, const std::string& weight_field);

/// Heaviest part over the mean part (weights empty: one per cell), over `parts` parts.
double partition_imbalance(std::span<const std::int32_t> part, std::span<const double> weights, int parts);

}  // namespace strata::parallel
