#include "parallel/partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "mesh/topology.hpp"
#include "parallel/partitioners.hpp"
#include "parallel/shell_partition.hpp"

namespace strata::parallel {
namespace detail {

std::int64_t graph_edge_cut(const mesh::DualGraph& graph, std::span<const std::int32_t> part) {
  std::int64_t cut = 0;
  for (std::size_t c = 0; c + 1 < graph.offsets.size(); ++c)
    for (std::uint32_t k = graph.offsets[c]; k < graph.offsets[c + 1]; ++k) cut += part[c] != part[graph.neighbors[k]];
  return cut / 2;
}

}  // namespace detail
namespace {

using detail::graph_edge_cut;

Partition block_partition(const mesh::Mesh& mesh, int parts) {
  Partition result;
  result.method = "blocks";
  result.parts = parts;
  const std::size_t n = mesh.cell_count();
  result.part.resize(n);
  for (std::size_t c = 0; c < n; ++c)
    result.part[c] = static_cast<std::int32_t>(static_cast<double>(c) * parts / static_cast<double>(n));
  if (parts > 1 && n > 1) result.edge_cut = graph_edge_cut(mesh::dual_graph(mesh::unique_faces(mesh), n), result.part);
  return result;
}

}  // namespace

PartitionMethod partition_method_from_name(std::string_view name) {
  return kPartitionMethodNames.parse(name, "partition: method");
}

std::string_view partition_method_name(PartitionMethod method) { return kPartitionMethodNames.name(method); }

std::vector<double> cell_weights(const mesh::Mesh& mesh, const std::string& weight_field) {
  if (weight_field.empty()) return {};
  const mesh::Field* field = mesh.fields().find(weight_field, mesh::Association::Cell);
  if (!field) {
    if (mesh.fields().find(weight_field))
      fail("partition: weight field '{}' is not a cell field (weights are per cell)", weight_field);
    fail("partition: no cell field '{}' for the weights (fields: {})", weight_field,
         mesh.fields().empty() ? std::string("none") : mesh.fields().describe());
  }
  if (field->data.components() != 1)
    fail("partition: weight field '{}' has {} components (need 1)", weight_field, field->data.components());
  std::vector<double> weights = field->data.to_vector<double>();
  for (std::size_t c = 0; c < weights.size(); ++c)
    if (!(weights[c] >= 0) || !std::isfinite(weights[c]))
      fail("partition: weight field '{}' is {} at cell {} (weights must be finite and >= 0)", weight_field, weights[c],
           c);
  return weights;
}

double partition_imbalance(std::span<const std::int32_t> part, std::span<const double> weights, int parts) {
  std::vector<double> load(static_cast<std::size_t>(parts), 0);
  double total = 0;
  for (std::size_t c = 0; c < part.size(); ++c) {
    const double w = weights.empty() ? 1.0 : weights[c];
    load[static_cast<std::size_t>(part[c])] += w;
    total += w;
  }
  if (!(total > 0)) return 1;
  return *std::max_element(load.begin(), load.end()) / (total / parts);
}

std::optional<mesh::ShellGrid> shell_structure(const mesh::Mesh& mesh) {
  if (const auto* shell = std::get_if<mesh::ShellGrid>(&mesh.geometry())) return *shell;
  const mesh::Field* f = mesh.fields().find("ShellGrid", mesh::Association::Global);
  if (!f || f->data.size() * static_cast<std::size_t>(f->data.components()) != 4) return std::nullopt;
  const std::vector<double> v = f->data.to_vector<double>();
  if (v[0] < 1 || v[1] < 1 || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[0] > 1e5 || v[1] > 1e5 ||
      !(v[2] > 0 && v[2] < v[3]))
    return std::nullopt;
  const mesh::ShellGrid grid(static_cast<int>(v[0]), static_cast<int>(v[1]), v[2], v[3]);
  // The marker is trusted only when the counts agree (the file was not cut or edited since).
  if (grid.cell_count() != mesh.cell_count() || grid.point_count() != mesh.point_count()) return std::nullopt;
  return grid;
}

Partition partition_mesh(const mesh::Mesh& mesh, const PartitionOptions& options) {
  if (options.parts < 1) fail("partition: {} parts (need at least 1)", options.parts);
  const std::vector<double> weights = cell_weights(mesh, options.weight_field);
  const std::optional<mesh::ShellGrid> structure = shell_structure(mesh);
  const mesh::ShellGrid* shell = structure ? &*structure : nullptr;
  PartitionMethod method = options.method;
  if (method == PartitionMethod::Auto)
    method = shell ? PartitionMethod::Shell : metis_available() ? PartitionMethod::Metis : PartitionMethod::Blocks;
  if (method == PartitionMethod::Shell && !shell)
    fail("partition: the shell method needs a shell grid, not an {} mesh", mesh.kind_name());
  Stopwatch clock;
  Partition result;
  switch (method) {
    case PartitionMethod::Shell:
      result = partition_shell(*shell, options.parts);
      break;
    case PartitionMethod::Blocks:
      result = block_partition(mesh, options.parts);
      break;
    default:
      result = detail::metis_partition(mesh, options.parts, weights, options.seed);
      break;
  }
  result.seconds = clock.seconds();
  result.imbalance = partition_imbalance(result.part, weights, result.parts);
  return result;
}

}  // namespace strata::parallel
