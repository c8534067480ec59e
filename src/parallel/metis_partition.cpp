// METIS k-way over the dual graph (builds with STRATA_PARTITIONERS=ON; partition.hpp).
#include <metis.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "mesh/topology.hpp"
#include "parallel/partitioners.hpp"

namespace strata::parallel {
namespace {

// Integer vertex weights for METIS: scaled so that the heaviest cell weighs 1000 (or less
// where the total would overflow idx_t), and rounded up so that no cell with a positive
// cost weighs nothing.
std::vector<idx_t> integer_weights(std::span<const double> weights) {
  const double heaviest = weights.empty() ? 0 : *std::max_element(weights.begin(), weights.end());
  if (!(heaviest > 0)) return {};  // all zero: every cell counts the same
  const double limit = static_cast<double>(std::numeric_limits<idx_t>::max()) / 2 / static_cast<double>(weights.size());
  const double scale = std::min(1000.0, std::max(1.0, std::floor(limit))) / heaviest;
  std::vector<idx_t> out(weights.size());
  for (std::size_t c = 0; c < weights.size(); ++c) out[c] = static_cast<idx_t>(std::ceil(weights[c] * scale));
  return out;
}

}  // namespace

bool metis_available() { return true; }

namespace detail {

Partition metis_partition(const mesh::Mesh& mesh, int parts, std::span<const double> weights, int seed) {
  Partition result;
  result.method = "metis";
  result.parts = parts;
  const std::size_t n = mesh.cell_count();
  result.part.assign(n, 0);
  if (parts == 1 || n == 0) return result;
  if (static_cast<std::size_t>(parts) >= n) {
    // One cell per part and the rest empty: METIS refuses more parts than vertices.
    for (std::size_t c = 0; c < n; ++c) result.part[c] = static_cast<std::int32_t>(c);
  } else {
    const mesh::DualGraph graph = mesh::dual_graph(mesh::unique_faces(mesh), n);
    std::vector<idx_t> xadj(graph.offsets.begin(), graph.offsets.end());
    std::vector<idx_t> adjncy(graph.neighbors.begin(), graph.neighbors.end());
    std::vector<idx_t> vwgt = integer_weights(weights);
    idx_t nvtxs = static_cast<idx_t>(n), ncon = 1, nparts = parts, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_UFACTOR] = 50;  // 1.05: the imbalance target
    options[METIS_OPTION_SEED] = seed;
    options[METIS_OPTION_NUMBERING] = 0;
    std::vector<idx_t> part(n);
    const int status =
        METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.empty() ? nullptr : vwgt.data(), nullptr,
                            nullptr, &nparts, nullptr, nullptr, options, &objval, part.data());
    if (status != METIS_OK)
      fail("partition: METIS_PartGraphKway failed (status {}) for {} parts of {} cells", status, parts, n);
    for (std::size_t c = 0; c < n; ++c) result.part[c] = static_cast<std::int32_t>(part[c]);
    result.edge_cut = graph_edge_cut(graph, result.part);
    return result;
  }
  if (n > 1) result.edge_cut = graph_edge_cut(mesh::dual_graph(mesh::unique_faces(mesh), n), result.part);
  return result;
}

}  // namespace detail
}  // namespace strata::parallel
