// The Session on several ranks, as a solver runs it under mpiexec (tests/insitu/CMakeLists.txt
// runs this at 2 and 3 ranks):
//   - the image of the published pieces is the image of the whole mesh from one rank;
//   - a static topology's seams are found once;
//   - every failure — a field missing on one rank, a malformed action, out of memory in a
//     filter on one rank, an exception inside compositing on one rank — returns the same
//     non-zero status and message on every rank within a bounded time, and the next execute
//     works: the "solver" keeps stepping;
//   - steering: a pause posted on the last rank pauses every rank at the step's end, the
//     ranks wait in poll() until rank 0's viewer thread resumes them, and a stop ends the run.
// The program exits non-zero (after printing why) on the first broken promise; alarm()
// bounds the whole run, so a hang fails the test too.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <mpi.h>

#include "insitu/scene_spec.hpp"
#include "io/png_reader.hpp"
#include "render/framebuffer.hpp"
#include "strata/strata.hpp"

namespace {

int rank = 0, ranks = 1;
int failures = 0;

void expect(bool ok, const std::string& what) {
  if (ok) return;
  std::fprintf(stderr, "rank %d: FAILED: %s\n", rank, what.c_str());
  ++failures;
}

/// Every rank's string, compared on all ranks: true when they are all the same.
bool same_everywhere(const std::string& s) {
  const int n = static_cast<int>(s.size());
  std::vector<int> sizes(static_cast<std::size_t>(ranks));
  MPI_Allgather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(ranks), 0);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + sizes[r - 1];
  std::string all(static_cast<std::size_t>(offsets.back() + sizes.back()), '\0');
  MPI_Allgatherv(s.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD);
  for (int r = 0; r < ranks; ++r)
    if (all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(sizes[r])) != s) return false;
  return true;
}

/// A 17^3-point box of which each rank owns a slab of cells in z (uniform coordsets whose
/// planes between ranks coincide exactly), with a temperature the "solver" owns.
struct Slab {
  static constexpr int n = 17;
  int k0 = 0, k1 = n - 1;  // this piece's cell layers
  std::vector<double> temperature;
  strata::Node mesh;

  Slab(int piece, int pieces, const char* field = "temperature") {
    k0 = (n - 1) * piece / pieces;
    k1 = (n - 1) * (piece + 1) / pieces;
    const double h = 1.0 / (n - 1);
    mesh["coordsets/coords/type"].set("uniform");
    mesh["coordsets/coords/dims/i"].set(std::int64_t{n});
    mesh["coordsets/coords/dims/j"].set(std::int64_t{n});
    mesh["coordsets/coords/dims/k"].set(std::int64_t{k1 - k0 + 1});
    mesh["coordsets/coords/origin/z"].set(k0 * h);
    for (const char* d : {"dx", "dy", "dz"}) mesh["coordsets/coords/spacing"][d].set(h);
    mesh["topologies/mesh/type"].set("uniform");
    mesh["topologies/mesh/coordset"].set("coords");
    temperature.resize(static_cast<std::size_t>(n * n * (k1 - k0 + 1)));
    const std::string f = std::string("fields/") + field;
    mesh[f + "/association"].set("vertex");
    mesh[f + "/topology"].set("mesh");
    mesh[f + "/values"].set_external(temperature.data(), temperature.size());
    step(0);
  }
  void step(int cycle) {
    mesh["state/cycle"].set(std::int64_t{cycle});
    mesh["state/time"].set(0.1 * cycle);
    const double h = 1.0 / (n - 1), cx = 0.35 + 0.05 * cycle;
    std::size_t at = 0;
    for (int k = k0; k <= k1; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double x = i * h - cx, y = j * h - 0.5, z = k * h - 0.45;
          temperature[at++] = std::exp(-5 * (x * x + y * y + z * z));
        }
  }
};

std::string actions_json(const std::string& prefix, const std::string& field = "temperature") {
  // The box cut open below the isosurfaces' centre, so that they show.
  return R"([{"action": "add_pipelines", "pipelines": {"iso": {"f1": {"type": "contour",
      "params": {"field": ")" +
         field + R"(", "iso_values": [0.4, 0.7]}}},
      "cut": {"f1": {"type": "clip", "params": {"plane": {"point": {"x": 0.5, "y": 0.5, "z": 0.4},
        "normal": {"x": 0, "y": 0, "z": 1}}}}}}},
    {"action": "add_scenes", "scenes": {"s1": {"plots": {
      "box": {"type": "pseudocolor", "pipeline": "cut", "field": ")" +
         field + R"("},
      "iso": {"type": "pseudocolor", "pipeline": "iso", "field": ")" +
         field + R"("}},
      "renders": {"r1": {"image_prefix": ")" +
         prefix + R"(_%04d", "image_width": 160, "image_height": 120,
        "camera": {"azimuth": 30, "elevation": 20}}}}}}])";
}

/// A clipped slice and a contour of the static field "height", coloured by the temperature:
/// what the step cache keeps whole and recolours (insitu/step_cache.hpp).
std::string kept_scene_json(const std::string& prefix) {
  return R"([{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "strata_scene",
    "params": {"scene": {"camera": {"position": [2.2, 1.6, 2.4], "focal_point": [0.5, 0.5, 0.5]}, "objects": [
      {"input": "mesh", "slice": [[0.5, 0.5, 0.55, 0, 0.3, 1]], "clip": {"planes": [[0.4, 0.5, 0.5, 1, 0, 0]]},
       "color_by": "temperature", "range": [0, 1]},
      {"input": "mesh", "contour": {"field": "height", "values": [0.5]}, "color_by": "temperature", "range": [0, 1]}]}}}},
    "renders": {"r1": {"image_prefix": ")" + prefix + R"(_%04d", "image_width": 160, "image_height": 120}}}}}])";
}

/// The slab with a "height" field (0.3 + 0.4 y), raised by `raise` at the points above the
/// layer `above` (so that a change made on one rank's cells alone leaves the shared points be).
struct HeightSlab : Slab {
  std::vector<double> height;
  HeightSlab(int piece, int pieces) : Slab(piece, pieces) {
    height.resize(temperature.size());
    mesh["fields/height/association"].set("vertex");
    mesh["fields/height/topology"].set("mesh");
    mesh["fields/height/values"].set_external(height.data(), height.size());
    raise(0, n);
  }
  void raise(double by, int above) {
    std::size_t at = 0;
    for (int k = k0; k <= k1; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) height[at++] = 0.3 + 0.4 * j / (n - 1.0) + (k > above ? by : 0);
  }
};

/// Pixels differing by more than 2 levels in a channel. (At most 0.5% may: a pixel centre on
/// an edge between two ranks' triangles may go either way, as golden_support.hpp explains.)
int differing_pixels(const std::string& a, const std::string& b) {
  const strata::io::RgbaImage x = strata::io::read_png(a), y = strata::io::read_png(b);
  if (x.width != y.width || x.height != y.height) return x.width * x.height + 1;
  int count = 0;
  for (std::size_t p = 0; p < x.rgba.size(); p += 4) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(x.rgba[p + c] - y.rgba[p + c]));
    count += worst > 2;
  }
  return count;
}

/// One failing execute (with the fault `fault` injected on rank `victim`, if given): every
/// rank gets the same non-zero status and message containing `needle`; then a good execute
/// works.
void expect_agreed_failure(strata::Session& session, const strata::Node& actions, int code, const std::string& needle,
                           const strata::Node& good, const std::string& what, const char* fault = nullptr,
                           int victim = 0) {
  if (fault && rank == victim) setenv("STRATA_INJECT_FAULT", fault, 1);
  const strata::Status bad = session.execute(actions);
  if (fault && rank == victim) unsetenv("STRATA_INJECT_FAULT");
  expect(bad.code == code, what + ": status " + std::to_string(bad.code) + " (" + bad.message + ")");
  expect(bad.message.find(needle) != std::string::npos,
         what + ": message '" + bad.message + "' lacks '" + needle + "'");
  expect(same_everywhere(std::to_string(bad.code) + bad.message), what + ": ranks disagree: " + bad.message);
  const strata::Status next = session.execute(good);
  expect(static_cast<bool>(next), what + ": the next execute failed: " + next.message);
}

}  // namespace

int main(int argc, char** argv) {
  alarm(120);  // no hang may outlive the test
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::string dir = argc > 1 ? argv[1] : "session_ranks_out";
  if (rank == 0) std::filesystem::create_directories(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  {
    Slab slab(rank, ranks);
    strata::SessionOptions options;
    options.comm = MPI_COMM_WORLD;
    options.default_dir = dir;
    options.static_topology = true;
    options.log = [](const std::string&) {};  // the test reads the statuses instead
    strata::Session session(options);
    const strata::Node good = strata::Node::parse_json(actions_json("ranks"));

    // The solver steps; the topology is static, so its seams are found once.
    for (int cycle = 1; cycle <= 3; ++cycle) {
      slab.step(cycle);
      const strata::Status published = session.publish(slab.mesh);
      expect(static_cast<bool>(published), "publish: " + published.message);
      const strata::Status executed = session.execute(good);
      expect(static_cast<bool>(executed), "execute: " + executed.message);
    }
    expect(session.seam_searches() == (ranks > 1 ? 1 : 0),
           "seams searched " + std::to_string(session.seam_searches()) + " times for a static topology");

    // The last frame drawn again from the kept geometry (a viewer's redraw): every rank
    // composites anew, rank 0 gets the same pixels as the file.
    {
      strata::insitu::CameraSpec camera;
      camera.azimuth = 30;
      camera.elevation = 20;
      strata::render::Framebuffer image;
      const strata::Status redrawn = session.redraw("s1/r1", camera, &image);
      expect(static_cast<bool>(redrawn), "redraw: " + redrawn.message);
      if (rank == 0) {
        image.write_png(dir + "/redrawn_0003.png");
        expect(differing_pixels(dir + "/ranks_0003.png", dir + "/redrawn_0003.png") == 0,
               "the redrawn frame differs from the executed one");
      }
    }

    // The same frame from the whole mesh on rank 0 alone (a serial session, no MPI).
    if (rank == 0) {
      Slab whole(0, 1);
      whole.step(3);
      strata::SessionOptions serial;
      serial.default_dir = dir;
      strata::Session reference(serial);
      expect(static_cast<bool>(reference.publish(whole.mesh)), "reference publish");
      const strata::Status r = reference.execute(strata::Node::parse_json(actions_json("whole")));
      expect(static_cast<bool>(r), "reference execute: " + r.message);
      const int differ = differing_pixels(dir + "/ranks_0003.png", dir + "/whole_0003.png");
      std::printf("%d of %d pixels differ by more than 2 levels from the one-rank image\n", differ, 160 * 120);
      expect(differ <= 160 * 120 / 200, std::to_string(differ) + " pixels differ from the one-rank image");
    }

    // Surfaces kept from step to step and recoloured: the same image as a serial session's
    // of the whole mesh; then the last rank alone finds its "height" changed, so no rank
    // may use what it kept (one rank finishing normals across seams while another does not
    // would hang them), and the frame shows the change.
    {
      HeightSlab piece(rank, ranks);
      strata::Session kept(options);
      const strata::Node scene = strata::Node::parse_json(kept_scene_json("kept"));
      for (int cycle = 1; cycle <= 4; ++cycle) {
        piece.step(cycle);
        const int above = ranks > 1 ? (Slab::n - 1) * (ranks - 1) / ranks + 1 : 10;
        if (cycle == 4 && rank == ranks - 1) piece.raise(0.1, above);
        expect(static_cast<bool>(kept.publish(piece.mesh)), "kept: publish");
        const strata::Status executed = kept.execute(scene);
        expect(static_cast<bool>(executed), "kept: execute: " + executed.message);
        if (rank != 0) continue;
        if (cycle != 3 && cycle != 4) continue;
        HeightSlab whole(0, 1);
        whole.step(cycle);
        if (cycle == 4) whole.raise(0.1, above);
        strata::SessionOptions serial;
        serial.default_dir = dir;
        strata::Session reference(serial);
        expect(static_cast<bool>(reference.publish(whole.mesh)), "kept: reference publish");
        expect(static_cast<bool>(reference.execute(strata::Node::parse_json(kept_scene_json("kept_whole")))),
               "kept: reference execute");
        const std::string name = "_000" + std::to_string(cycle) + ".png";
        const int differ = differing_pixels(dir + "/kept" + name, dir + "/kept_whole" + name);
        expect(differ <= 160 * 120 / 200, "kept: step " + std::to_string(cycle) + ": " + std::to_string(differ) +
                                              " pixels differ from the one-rank image");
      }
      // Steps 2 and 3 recoloured both surfaces on every rank (4 hits); step 4 only the slice
      // (1), though the ranks whose "height" stayed found their contour (1) and its cells (1).
      expect(kept.step_cache_hits() == (rank == ranks - 1 ? 5 : 7),
             "kept: " + std::to_string(kept.step_cache_hits()) + " step-cache hits");
    }

    // A field missing on the last rank only: that rank's error, everywhere.
    {
      Slab odd(rank, ranks, rank == ranks - 1 ? "heat" : "temperature");
      expect(static_cast<bool>(session.publish(odd.mesh)), "publish of the odd mesh");
      const strata::Status bad = session.execute(good);
      expect(bad.code == STRATA_ERROR_INPUT, "missing field: status " + std::to_string(bad.code));
      if (ranks > 1)
        expect(bad.message.find("rank " + std::to_string(ranks - 1)) != std::string::npos,
               "missing field: '" + bad.message + "' does not name the rank");
      expect(bad.message.find("temperature") != std::string::npos, "missing field: " + bad.message);
      if (rank == 0) std::printf("missing field: %s\n", bad.message.c_str());
      expect(same_everywhere(bad.message), "missing field: ranks disagree: " + bad.message);
      expect(static_cast<bool>(session.publish(slab.mesh)), "publish after the odd mesh");
      expect(static_cast<bool>(session.execute(good)), "execute after the missing field");
    }

    // A malformed action.
    expect_agreed_failure(session, strata::Node::parse_json(R"([{"action": "add_scenes", "scenes": {"s": {"plots":
        {"p": {"type": "pseudocolour"}}}}}])"),
                          STRATA_ERROR_INPUT, "pseudocolour", good, "malformed action");

    // Out of memory inside a filter on rank 1 (or 0 alone), then an exception in the
    // middle of compositing there.
    const int victim = ranks > 1 ? 1 : 0;
    expect_agreed_failure(session, good, STRATA_ERROR_OUT_OF_MEMORY, "out of memory", good, "bad_alloc in a filter",
                          "filter", victim);
    if (ranks > 1)
      expect_agreed_failure(session, good, STRATA_ERROR_INPUT, "rank 1: injected fault at composite", good,
                            "exception inside compositing", "composite", victim);
    // The solver is still stepping.
    slab.step(4);
    expect(static_cast<bool>(session.publish(slab.mesh)), "publish at the end");
    expect(static_cast<bool>(session.execute(good)), "execute at the end");

    // Steering: the last rank pauses the run; rank 0's "viewer" resumes it from a thread of
    // its own while every rank waits in poll(); then the last rank stops it.
    if (rank == ranks - 1) expect(static_cast<bool>(session.post(strata::SteeringCommand::Pause)), "post pause");
    expect(static_cast<bool>(session.execute(good)), "execute with a pause posted");
    expect(session.run_state().paused, "not paused after the pause command");
    std::thread viewer;
    if (rank == 0)
      viewer = std::thread([&] {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        (void)session.post(strata::SteeringCommand::Resume);
      });
    int polls = 0;
    while (session.run_state().paused && polls < 100) {
      expect(static_cast<bool>(session.poll(0.05)), "poll");
      ++polls;
    }
    if (viewer.joinable()) viewer.join();
    expect(!session.run_state().paused, "still paused after the viewer's resume");
    expect(same_everywhere(std::to_string(polls)), "the ranks polled a different number of times");
    if (rank == ranks - 1) expect(static_cast<bool>(session.post(strata::SteeringCommand::Stop)), "post stop");
    expect(static_cast<bool>(session.execute(good)), "execute with a stop posted");
    expect(session.run_state().stop, "not stopped after the stop command");
    expect(static_cast<bool>(session.close()), "close");
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (rank == 0) std::printf("session_ranks on %d ranks: %s\n", ranks, total == 0 ? "ok" : "FAILED");
  MPI_Finalize();  // the solver's to call: the Session left MPI as it found it
  return total == 0 ? 0 : 1;
}
