#include "parallel/scotch_partition.hpp"

#include <cstdio>
// ptscotch.h needs stdio's FILE and mpi.h before it and includes scotch.h itself.
#include <ptscotch.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "mesh/topology.hpp"
#include "parallel/distribute_interface.hpp"
#include "parallel/partitioners.hpp"

namespace strata::parallel {
namespace {

// Scotch objects freed on every path out.
struct Strategy {
  SCOTCH_Strat strat;
  Strategy() { SCOTCH_stratInit(&strat); }
  ~Strategy() { SCOTCH_stratExit(&strat); }
};

void check(int status, const char* what) {
  if (status != 0) fail("partition: {} failed (Scotch status {})", what, status);
}

}  // namespace

bool scotch_available() { return true; }

Partition partition_distributed(const Communicator& comm, const LocalPiece& piece, const PartitionOptions& options) {
  // Local checks first, agreed, so that no rank is left waiting in a collective below.
  const std::vector<double> weights = collectively(comm, [&] {
    if (options.parts < 1) fail("partition: {} parts (need at least 1)", options.parts);
    return cell_weights(piece.mesh, options.weight_field);
  });
  {
    const int p = comm.size();
    const std::size_t n = piece.mesh.cell_count();
    Stopwatch clock;
    // Global vertex numbers: each rank's cells after the lower ranks'.
    std::vector<std::int64_t> counts(static_cast<std::size_t>(p), 0);
    counts[static_cast<std::size_t>(comm.rank())] = static_cast<std::int64_t>(n);
    comm.allreduce(counts, ReduceOp::Sum);
    std::vector<std::int64_t> first(static_cast<std::size_t>(p) + 1, 0);
    std::partial_sum(counts.begin(), counts.end(), first.begin() + 1);
    const std::int64_t mine = first[static_cast<std::size_t>(comm.rank())];
    if (first.back() >= std::numeric_limits<SCOTCH_Num>::max())
      fail("partition: {} cells exceed Scotch's ids", first.back());
    // Rows: local neighbours, then the other ranks' cells across shared faces.
    const mesh::DualGraph local = n ? mesh::dual_graph(mesh::unique_faces(piece.mesh), n) : mesh::DualGraph{{0}, {}};
    const std::vector<SharedFace> shared = match_shared_faces(comm, piece);
    std::vector<std::vector<SCOTCH_Num>> remote(n);
    for (const SharedFace& f : shared)
      remote[f.cell].push_back(
          static_cast<SCOTCH_Num>(first[static_cast<std::size_t>(f.partner_rank)] + f.partner_cell));
    std::vector<SCOTCH_Num> vert(n + 1, 0), edges;
    for (std::size_t c = 0; c < n; ++c) {
      for (std::uint32_t k = local.offsets[c]; k < local.offsets[c + 1]; ++k)
        edges.push_back(static_cast<SCOTCH_Num>(mine + local.neighbors[k]));
      edges.insert(edges.end(), remote[c].begin(), remote[c].end());
      vert[c + 1] = static_cast<SCOTCH_Num>(edges.size());
    }
    std::vector<SCOTCH_Num> velo;
    if (!weights.empty()) {
      // Integer weights: the heaviest cell (over all ranks) weighs 1000.
      const double heaviest = comm.max(weights.empty() ? 0.0 : *std::max_element(weights.begin(), weights.end()));
      if (heaviest > 0)
        for (double w : weights) velo.push_back(static_cast<SCOTCH_Num>(std::ceil(w * 1000 / heaviest)));
    }
    const bool weighted = comm.max(static_cast<std::int64_t>(velo.empty() ? 0 : 1)) != 0;
    if (weighted && velo.empty()) velo.assign(n, 0);
    // Scotch reads no argument past a row's end; an empty rank still passes valid pointers.
    edges.reserve(1), velo.reserve(1);
    std::vector<SCOTCH_Num> part(std::max<std::size_t>(n, 1), 0);
    Strategy strategy;
    SCOTCH_randomSeed(options.seed);
    SCOTCH_randomReset();
    if (options.parts > 1 && first.back() > 0) {
      if (p == 1) {
        SCOTCH_Graph graph;
        check(SCOTCH_graphInit(&graph), "SCOTCH_graphInit");
        const int built = SCOTCH_graphBuild(&graph, 0, static_cast<SCOTCH_Num>(n), vert.data(), nullptr,
                                            weighted ? velo.data() : nullptr, nullptr,
                                            static_cast<SCOTCH_Num>(edges.size()), edges.data(), nullptr);
        int status = built;
        if (built == 0) {
          SCOTCH_stratGraphMapBuild(&strategy.strat, SCOTCH_STRATBALANCE, options.parts, 0.05);
          status = SCOTCH_graphPart(&graph, options.parts, &strategy.strat, part.data());
        }
        SCOTCH_graphExit(&graph);
        check(status, built ? "SCOTCH_graphBuild" : "SCOTCH_graphPart");
      } else {
        // PT-Scotch's folding threads call MPI; a solver that initialised MPI with less than
        // MPI_THREAD_MULTIPLE would crash inside MPI (seen as a SEGV in Open MPI's ob1).
        int level = MPI_THREAD_SINGLE;
        MPI_Query_thread(&level);
        comm.agree(level >= MPI_THREAD_MULTIPLE ? std::string()
                                                 : std::string("partition: PT-Scotch needs MPI initialised with "
                                                               "MPI_THREAD_MULTIPLE (MPI_Init_thread); use the "
                                                               "metis or blocks method otherwise"));
        SCOTCH_Dgraph graph;
        check(SCOTCH_dgraphInit(&graph, comm.handle()), "SCOTCH_dgraphInit");
        const auto edge_count = static_cast<SCOTCH_Num>(edges.size());
        int status = SCOTCH_dgraphBuild(&graph, 0, static_cast<SCOTCH_Num>(n), static_cast<SCOTCH_Num>(n), vert.data(),
                                        nullptr, weighted ? velo.data() : nullptr, nullptr, edge_count, edge_count,
                                        edges.data(), nullptr, nullptr);
        // Every rank must reach the partitioner together: agree on the build first.
        const bool built = comm.max(static_cast<std::int64_t>(status != 0)) == 0;
        if (built) {
          // Through a context that makes PT-Scotch deterministic: its folding threads race
          // otherwise, and the same cells got other partitions from one run to the next.
          SCOTCH_Context context;
          SCOTCH_contextInit(&context);
          SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMDETERMINISTIC, 1);
          SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMRANDOMFIXEDSEED, 1);
          SCOTCH_contextRandomSeed(&context, options.seed);
          SCOTCH_Dgraph bound;
          status = SCOTCH_dgraphInit(&bound, comm.handle());
          if (status == 0) status = SCOTCH_contextBindDgraph(&context, &graph, &bound);
          SCOTCH_stratDgraphMapBuild(&strategy.strat, SCOTCH_STRATBALANCE, options.parts, options.parts, 0.05);
          if (status == 0) status = SCOTCH_dgraphPart(&bound, options.parts, &strategy.strat, part.data());
          SCOTCH_dgraphExit(&bound);
          SCOTCH_contextExit(&context);
        }
        SCOTCH_dgraphExit(&graph);
        comm.agree(built && status == 0
                       ? std::string()
                       : fmt::format("partition: {} failed", built ? "SCOTCH_dgraphPart" : "SCOTCH_dgraphBuild"));
      }
    }
    Partition result;
    result.method = "scotch";
    result.parts = options.parts;
    result.part.assign(part.begin(), part.begin() + static_cast<std::ptrdiff_t>(n));
    result.seconds = comm.max(clock.seconds());
    // Edge cut: local faces once, shared faces from both sides (halved), the partner's part
    // learnt in one exchange.
    std::int64_t cut2 = 0;
    for (std::size_t c = 0; c < n; ++c)
      for (std::uint32_t k = local.offsets[c]; k < local.offsets[c + 1]; ++k)
        cut2 += result.part[c] != result.part[local.neighbors[k]];
    std::vector<std::vector<std::int64_t>> tell(static_cast<std::size_t>(p));
    for (const SharedFace& f : shared) {
      tell[static_cast<std::size_t>(f.partner_rank)].push_back(f.partner_cell);
      tell[static_cast<std::size_t>(f.partner_rank)].push_back(result.part[f.cell]);
    }
    if (p > 1) {
      std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
      for (int r = 0; r < p; ++r) {
        const auto s = as_bytes_of(tell[static_cast<std::size_t>(r)]);
        out[static_cast<std::size_t>(r)].assign(s.begin(), s.end());
      }
      for (const auto& bytes : comm.alltoall(out)) {
        const auto v = from_bytes<std::int64_t>(bytes);
        for (std::size_t i = 0; i + 1 < v.size(); i += 2)
          cut2 += result.part[static_cast<std::size_t>(v[i])] != v[i + 1];
      }
    }
    result.edge_cut = comm.sum(cut2) / 2;
    std::vector<double> load(static_cast<std::size_t>(options.parts), 0);
    for (std::size_t c = 0; c < n; ++c)
      load[static_cast<std::size_t>(result.part[c])] += weights.empty() ? 1.0 : weights[c];
    comm.allreduce(load, ReduceOp::Sum);
    const double total = std::accumulate(load.begin(), load.end(), 0.0);
    result.imbalance = total > 0 ? *std::max_element(load.begin(), load.end()) / (total / options.parts) : 1;
    return result;
  }
}

}  // namespace strata::parallel
