// bench_insitu: what a Session costs a solver per step (bench/insitu runs it on 2 ranks).
//
// The "solver" holds TERRA's shell (mt 32, nr 64: 1.3M wedges) partitioned by diamonds and
// radial slabs, each rank its piece as explicit arrays it owns (interleaved coordinates,
// wedge connectivity, temperature and radius), and publishes them through Blueprint every
// step, changing its temperature in place between steps. One JSON line each, with the
// slowest rank's median seconds over the steps after the first:
//   publish          publish of the static topology (aim: under 1 ms; nothing is copied)
//   execute_idle     execute of actions whose only trigger does not fire (aim: under 1 ms)
//   pipeline_cached  the demo's figure (two isosurfaces, three clipped slices, a clipped
//                    transparent isosurface, a core surface; 1280x1024, seed 001) through
//                    one Session: publish + execute (aim: 100 ms)
//   pipeline_rebuilt the same with a new Session every step: everything found again
//   pipeline_cached_keep_memory  pipeline_cached with the option keep_memory (the process
//                    keeps freed memory for the next step; run last, as it stays so)
//   step_cache       what the cached Session's contours and slices kept (cut cells, whole
//                    surfaces) and used (hits), or looked for in vain (misses), over its steps
// Usage: mpiexec -n 2 bench_insitu [STEPS] [OUT_DIR] [THREADS] [REBUILT]  (THREADS per rank; 0:
// its cores. REBUILT: steps of pipeline_rebuilt, STEPS / 2 by default; 0 skips it. One thread
// makes a profile deterministic: valgrind --tool=callgrind bench_insitu 3 DIR 1 0)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <mpi.h>
#include <nlohmann/json.hpp>

#include "core/timer.hpp"
#include "mesh/generate.hpp"
#include "parallel/distribute.hpp"
#include "parallel/shell_partition.hpp"
#include "strata/strata.hpp"

namespace {

using strata::Node;

/// The solver's own arrays for its piece of the shell.
struct SolverPiece {
  std::vector<double> xyz;  // interleaved
  std::vector<std::int32_t> wedges;
  std::vector<double> temperature, radius, base;
  Node mesh;

  explicit SolverPiece(const strata::mesh::Mesh& piece) {
    const auto& u = std::get<strata::mesh::UnstructuredMesh>(piece.geometry());
    const std::size_t n = piece.point_count();
    xyz.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) xyz[3 * i + c] = u.points().as_double(i, c);
    wedges = u.connectivity().to_vector<std::int32_t>();
    base = piece.fields().get("temperature").data.to_vector<double>();
    radius = piece.fields().get("radius").data.to_vector<double>();
    temperature = base;
    mesh["coordsets/coords/type"].set("explicit");
    const char* axes[3] = {"x", "y", "z"};
    for (int c = 0; c < 3; ++c)
      mesh["coordsets/coords/values"][axes[c]].set_external(xyz.data(), n, c * sizeof(double), 3 * sizeof(double));
    mesh["topologies/mesh/type"].set("unstructured");
    mesh["topologies/mesh/coordset"].set("coords");
    mesh["topologies/mesh/elements/shape"].set("wedge");
    mesh["topologies/mesh/elements/connectivity"].set_external(wedges.data(), wedges.size());
    for (auto* f : {"temperature", "radius"}) {
      mesh[std::string("fields/") + f + "/association"].set("vertex");
      mesh[std::string("fields/") + f + "/topology"].set("mesh");
    }
    mesh["fields/temperature/values"].set_external(temperature.data(), temperature.size());
    mesh["fields/radius/values"].set_external(radius.data(), radius.size());
  }
  /// A step of the "solver": the temperature drifts, in place.
  void step(int cycle) {
    mesh["state/cycle"].set(std::int64_t{cycle});
    for (std::size_t i = 0; i < temperature.size(); ++i)
      temperature[i] = base[i] + 0.02 * std::sin(0.7 * cycle + 13.0 * radius[i]);
  }
};

/// The demo's scene (scripts/demo-scene.json) drawing the published mesh.
std::string figure_actions() {
  const std::string clip3 = R"("clip": {"planes": [[0,0,0,1,0,0],[0,0,0,0,1,0],[0,0,0,0,0,1]], "inside_out": true})";
  const nlohmann::json scene = nlohmann::json::parse(R"({
    "size": [1280, 1024], "background": "#161a24",
    "camera": {"position": [2.5, 1.9, 2.8], "focal_point": [0, 0, 0], "view_up": [0, 1, 0], "view_angle": 30},
    "scalar_bar": {"title": "temperature"},
    "objects": [
      {"input": "mesh", "contour": {"field": "temperature", "values": [0.6]}, "color": [0.86, 0.3, 0.16], )" +
                                                     clip3 + R"(},
      {"input": "mesh", "contour": {"field": "temperature", "values": [0.32]}, "color": [0.35, 0.6, 1.0],
       "opacity": 0.35, )" + clip3 + R"(},
      {"input": "mesh", "contour": {"field": "radius", "values": [0.56]}, "color_by": "temperature",
       "colormap": "cool-warm", "range": [0, 1], )" + clip3 +
                                                     R"(},
      {"input": "mesh", "slice": [[0,0,0,0,0,1]], "clip": {"planes": [[0,0,0,1,0,0],[0,0,0,0,1,0]]},
       "color_by": "temperature", "colormap": "cool-warm", "range": [0, 1]},
      {"input": "mesh", "slice": [[0,0,0,1,0,0]], "clip": {"planes": [[0,0,0,0,1,0],[0,0,0,0,0,1]]},
       "color_by": "temperature", "colormap": "cool-warm", "range": [0, 1]},
      {"input": "mesh", "slice": [[0,0,0,0,1,0]], "clip": {"planes": [[0,0,0,1,0,0],[0,0,0,0,0,1]]},
       "color_by": "temperature", "colormap": "cool-warm", "range": [0, 1]}]})");
  const nlohmann::json actions = nlohmann::json::array(
      {{{"action", "add_scenes"},
        {"scenes",
         {{"figure",
           {{"plots", {{"p1", {{"type", "strata_scene"}, {"params", {{"scene", scene}}}}}}},
            {"renders",
             {{"r1", {{"image_prefix", "figure_%04d"}, {"image_width", 1280}, {"image_height", 1024}}}}}}}}}}});
  return actions.dump();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

double slowest(double s) {
  MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return s;
}

void report(int rank, int ranks, const char* stage, const std::vector<double>& seconds, double aim) {
  const double s = slowest(median(seconds));
  if (rank != 0) return;
  std::printf("%s\n", nlohmann::json{{"bench", "insitu"},
                                     {"stage", stage},
                                     {"ranks", ranks},
                                     {"cells", 20 * 32 * 32 * 64},
                                     {"seconds", s},
                                     {"aim_s", aim},
                                     {"steps", seconds.size()}}
                          .dump()
                          .c_str());
  std::fflush(stdout);
}

void check(const strata::Status& status, const char* what) {
  if (status) return;
  std::fprintf(stderr, "bench_insitu: %s: %s\n", what, status.message.c_str());
  MPI_Abort(MPI_COMM_WORLD, 1);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int steps = argc > 1 ? std::max(2, std::atoi(argv[1])) : 6;
  const std::string dir = argc > 2 ? argv[2] : "build/bench-data/insitu";
  const int threads = argc > 3 ? std::max(0, std::atoi(argv[3])) : 0;
  const int rebuilt_steps = argc > 4 ? std::max(0, std::atoi(argv[4])) : std::max(2, steps / 2);
  {
    // The solver's piece: the shell partitioned as TERRA's ranks hold it.
    const strata::mesh::Mesh shell = strata::mesh::generate_shell(32, 64);
    const auto& grid = std::get<strata::mesh::ShellGrid>(shell.geometry());
    const strata::parallel::Partition partition = strata::parallel::partition_shell(grid, ranks);
    SolverPiece solver(strata::parallel::extract_piece(shell, partition, rank).mesh);

    strata::SessionOptions options;
    options.comm = MPI_COMM_WORLD;
    options.default_dir = dir;
    options.static_topology = true;
    options.threads = threads;
    const Node idle = Node::parse_json(R"([{"action": "add_triggers", "triggers": {"never": {"params": {
        "condition": "cycle() < 0", "actions": [{"action": "add_scenes", "scenes": {"s": {"plots": {"p": {
        "type": "mesh"}}, "renders": {"r": {"image_prefix": "never"}}}}}]}}}}])");
    const Node figure = Node::parse_json(figure_actions());

    std::vector<double> publish, execute_idle, cached, rebuilt, filters, frames;
    int cache_hits = 0, cache_misses = 0;  // of the cached Session's step cache
    {
      strata::Session session(options);
      for (int cycle = 0; cycle <= steps; ++cycle) {
        solver.step(cycle);
        MPI_Barrier(MPI_COMM_WORLD);
        strata::Stopwatch clock;
        check(session.publish(solver.mesh), "publish");
        const double p = clock.seconds();
        clock.restart();
        check(session.execute(idle), "execute (idle)");
        const double e = clock.seconds();
        MPI_Barrier(MPI_COMM_WORLD);
        clock.restart();
        check(session.publish(solver.mesh), "publish");
        check(session.execute(figure), "execute (figure)");
        const double f = clock.seconds();
        if (cycle == 0) continue;  // the first step finds the seams
        publish.push_back(p), execute_idle.push_back(e), cached.push_back(f);
        filters.push_back(session.last_step().filter_s), frames.push_back(session.last_step().render_s);
      }
      cache_hits = session.step_cache_hits(), cache_misses = session.step_cache_misses();
    }
    for (int cycle = 0; cycle < rebuilt_steps; ++cycle) {
      solver.step(cycle);
      MPI_Barrier(MPI_COMM_WORLD);
      strata::Stopwatch clock;
      strata::Session session(options);
      check(session.publish(solver.mesh), "publish");
      check(session.execute(figure), "execute (figure)");
      rebuilt.push_back(clock.seconds());
    }
    report(rank, ranks, "publish", publish, 1e-3);
    report(rank, ranks, "execute_idle", execute_idle, 1e-3);
    report(rank, ranks, "pipeline_cached", cached, 0.1);
    if (!rebuilt.empty()) report(rank, ranks, "pipeline_rebuilt", rebuilt, 0.1);
    // Last, as it changes malloc for the rest of the process: the cached pipeline with the
    // Session option keep_memory (core/keep_memory.hpp).
    std::vector<double> kept_memory;
    {
      strata::SessionOptions keep = options;
      keep.keep_memory = true;
      strata::Session session(keep);
      for (int cycle = 0; cycle <= steps; ++cycle) {
        solver.step(cycle);
        MPI_Barrier(MPI_COMM_WORLD);
        strata::Stopwatch clock;
        check(session.publish(solver.mesh), "publish");
        check(session.execute(figure), "execute (figure)");
        if (cycle > 0) kept_memory.push_back(clock.seconds());
      }
    }
    report(rank, ranks, "pipeline_cached_keep_memory", kept_memory, 0.1);
    report(rank, ranks, "pipeline_cached_filters", filters, 0);  // of pipeline_cached: the filters
    report(rank, ranks, "pipeline_cached_frame", frames, 0);     // and rendering, compositing, PNG
    if (rank == 0)
      std::printf("%s\n", nlohmann::json{{"bench", "insitu"}, {"stage", "step_cache"}, {"hits", cache_hits},
                                         {"misses", cache_misses}, {"steps", steps + 1}}
                             .dump()
                             .c_str());
  }
  MPI_Finalize();
  return 0;
}
