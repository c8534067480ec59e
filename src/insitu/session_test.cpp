// The Session on one rank, as a solver uses it: publish arrays in place, execute Ascent
// actions, get images, extracts and trigger firings; errors come back as a Status and the
// next call works. (Several ranks: tests/insitu/.)
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.hpp"
#include "insitu/action_scenes.hpp"
#include "insitu/actions.hpp"
#include "insitu/distributed_render.hpp"
#include "insitu/scene_spec.hpp"
#include "insitu/session.hpp"
#include "io/png_reader.hpp"
#include "io/pvtu.hpp"
#include "strata/strata.h"

namespace strata::insitu {
namespace session_test {

namespace fs = std::filesystem;

/// A solver's state: a 9^3 uniform grid and a temperature it owns.
struct Solver {
  static constexpr int n = 9;
  std::vector<double> temperature = std::vector<double>(n * n * n);
  Node mesh;

  Solver() {
    mesh["coordsets/coords/type"].set("uniform");
    for (const char* d : {"i", "j", "k"}) mesh["coordsets/coords/dims"][d].set(std::int64_t{n});
    for (const char* d : {"dx", "dy", "dz"}) mesh["coordsets/coords/spacing"][d].set(1.0 / (n - 1));
    mesh["topologies/mesh/type"].set("uniform");
    mesh["topologies/mesh/coordset"].set("coords");
    mesh["fields/temperature/association"].set("vertex");
    mesh["fields/temperature/topology"].set("mesh");
    mesh["fields/temperature/values"].set_external(temperature.data(), temperature.size());
    step(0);
  }
  /// A warm blob that moves along x with the cycle.
  void step(int cycle) {
    mesh["state/cycle"].set(std::int64_t{cycle});
    mesh["state/time"].set(0.5 * cycle);
    const double cx = 0.3 + 0.1 * cycle;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double x = i / (n - 1.0) - cx, y = j / (n - 1.0) - 0.5, z = k / (n - 1.0) - 0.5;
          temperature[(k * n + j) * n + i] = std::exp(-4 * (x * x + y * y + z * z));
        }
  }
};

/// A file's bytes (empty when it cannot be read).
std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / fmt::format("strata_session_{}_{}", getpid(), counter_++);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  SessionOptions options() {
    SessionOptions o;
    o.default_dir = dir_.string();
    o.log = [this](const std::string& line) { log_.push_back(line); };
    return o;
  }
  static Node actions(const std::string& json) { return Node::parse_json(json); }

  static std::string bytes(const fs::path& p) { return file_bytes(p); }

  fs::path dir_;
  std::vector<std::string> log_;
  static inline int counter_ = 0;
};

constexpr const char* kContourScene = R"([
  {"action": "add_pipelines", "pipelines": {"pl1": {"f1": {"type": "contour",
      "params": {"field": "temperature", "iso_values": [0.5, 0.8]}}}}},
  {"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "pseudocolor",
      "pipeline": "pl1", "field": "temperature"}},
      "renders": {"r1": {"image_prefix": "iso_%04d", "image_width": 64, "image_height": 48}}}}}
])";

TEST_F(SessionTest, PublishReadsTheSolversArraysInPlace) {
  Solver solver;
  Session session(options());
  ASSERT_TRUE(session.publish(solver.mesh));
  const mesh::Mesh* published = session.source("mesh");
  ASSERT_NE(published, nullptr);
  const mesh::Field* t = published->fields().find("temperature");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->data.layout().base[0], reinterpret_cast<const std::byte*>(solver.temperature.data()));
  EXPECT_FALSE(t->data.owns_memory());
}

TEST_F(SessionTest, ExecuteRendersEveryCycleAndSeesTheSolversChanges) {
  Solver solver;
  Session session(options());
  solver.step(3);
  ASSERT_TRUE(session.publish(solver.mesh));
  const Status first = session.execute(actions(kContourScene));
  ASSERT_TRUE(first) << first.message;
  EXPECT_EQ(session.last_step().images, std::vector<std::string>{(dir_ / "iso_0003.png").string()});
  EXPECT_GT(session.last_step().triangles, 0u);
  const io::RgbaImage image = io::read_png((dir_ / "iso_0003.png").string());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);

  // The solver changes its array (same address); the next publish and execute draw the change.
  solver.step(4);
  ASSERT_TRUE(session.publish(solver.mesh));
  ASSERT_TRUE(session.execute(actions(kContourScene)));
  ASSERT_TRUE(fs::exists(dir_ / "iso_0004.png"));
  EXPECT_NE(bytes(dir_ / "iso_0003.png"), bytes(dir_ / "iso_0004.png"));
  EXPECT_TRUE(log_.empty());
}

TEST_F(SessionTest, AStaticTopologyKeepsItsBoundaryFaces) {
  Solver solver;
  SessionOptions o = options();
  o.static_topology = true;
  Session session(o);
  const Node plot = actions(R"([{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "pseudocolor",
      "field": "temperature"}}, "renders": {"r1": {"image_prefix": "box_%d", "image_width": 48, "image_height": 48}}}}}])");
  for (int cycle = 1; cycle <= 3; ++cycle) {
    solver.step(cycle);
    ASSERT_TRUE(session.publish(solver.mesh));
    const Status status = session.execute(plot);
    ASSERT_TRUE(status) << status.message;
  }
  EXPECT_EQ(session.boundary_searches(), 1);
  // The kept faces draw what fresh ones draw.
  Session fresh(options());
  ASSERT_TRUE(fresh.publish(solver.mesh));
  const Node again = actions(R"([{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "pseudocolor",
      "field": "temperature"}}, "renders": {"r1": {"image_prefix": "fresh_%d", "image_width": 48, "image_height": 48}}}}}])");
  ASSERT_TRUE(fresh.execute(again));
  EXPECT_EQ(bytes(dir_ / "box_3.png"), bytes(dir_ / "fresh_3.png"));
  // A new topology (a changed cell count) finds its faces again.
  Solver smaller;
  smaller.mesh["coordsets/coords/dims/k"].set(std::int64_t{5});
  smaller.mesh["fields/temperature/values"].set_external(smaller.temperature.data(), Solver::n * Solver::n * 5);
  ASSERT_TRUE(session.publish(smaller.mesh));
  ASSERT_TRUE(session.execute(plot));
  EXPECT_EQ(session.boundary_searches(), 2);
}

/// The solver with a second field, "height", that it leaves alone between steps.
struct SolverWithHeight : Solver {
  std::vector<double> height = std::vector<double>(n * n * n);
  explicit SolverWithHeight(double (*f)(std::size_t point)) {
    for (std::size_t i = 0; i < height.size(); ++i) height[i] = f(i);
    mesh["fields/height/association"].set("vertex");
    mesh["fields/height/topology"].set("mesh");
    mesh["fields/height/values"].set_external(height.data(), height.size());
  }
};

/// Steps 1 to 3 of `solver` through a Session with a static topology, each executing
/// scene("kept"); then the image of step 3 is that of a fresh Session (which keeps nothing);
/// then the solver changes "height" in place (same address) at step 4: what was kept of
/// its contour is not used, and the image is again a fresh Session's. Returns the session's
/// hits after step 3 and after step 4.
std::pair<int, int> expect_kept_draws_what_a_scan_draws(SolverWithHeight& solver, const SessionOptions& options,
                                                        const std::function<Node(const std::string&)>& scene,
                                                        const fs::path& dir) {
  SessionOptions o = options;
  o.static_topology = true;
  Session session(o);
  const auto fresh_image = [&](const std::string& prefix) {
    Session fresh(options);
    EXPECT_TRUE(fresh.publish(solver.mesh));
    EXPECT_TRUE(fresh.execute(scene(prefix)));
    EXPECT_EQ(fresh.step_cache_hits(), 0);
    return file_bytes(dir / fmt::format("{}_{}.png", prefix, solver.mesh["state/cycle"].as_int64()));
  };
  for (int cycle = 1; cycle <= 3; ++cycle) {
    solver.step(cycle);
    EXPECT_TRUE(session.publish(solver.mesh));
    const Status status = session.execute(scene("kept"));
    EXPECT_TRUE(status) << status.message;
  }
  const int hits = session.step_cache_hits();
  EXPECT_EQ(file_bytes(dir / "kept_3.png"), fresh_image("fresh"));
  EXPECT_NE(file_bytes(dir / "kept_2.png"), file_bytes(dir / "kept_3.png"));  // the temperature moved
  for (double& h : solver.height) h = 1 - h;
  solver.step(4);
  EXPECT_TRUE(session.publish(solver.mesh));
  EXPECT_TRUE(session.execute(scene("kept")));
  EXPECT_EQ(file_bytes(dir / "kept_4.png"), fresh_image("again"));
  return {hits, session.step_cache_hits()};
}

TEST_F(SessionTest, SlicesAndContoursOfUnchangedArraysVisitOnlyTheCellsTheyCrossed) {
  // Ascent pipelines: a slice (decided by the points) and a contour of "height" keep their
  // cut cells from step to step; the temperature's contour does not.
  SolverWithHeight solver([](std::size_t i) { return static_cast<double>(i / (Solver::n * Solver::n)) / (Solver::n - 1); });
  const auto scene = [](const std::string& prefix) {
    return actions(R"([
      {"action": "add_pipelines", "pipelines": {
        "cut": {"f1": {"type": "slice", "params": {"point": {"x": 0.4, "y": 0.5, "z": 0.5}, "normal": {"x": 1, "y": 0.2, "z": 0}}}},
        "level": {"f1": {"type": "contour", "params": {"field": "height", "iso_values": 0.55}}},
        "warm": {"f1": {"type": "contour", "params": {"field": "temperature", "iso_values": 0.7}}}}},
      {"action": "add_scenes", "scenes": {"s1": {"plots": {
        "p1": {"type": "pseudocolor", "pipeline": "cut", "field": "temperature"},
        "p2": {"type": "pseudocolor", "pipeline": "level", "field": "temperature"},
        "p3": {"type": "pseudocolor", "pipeline": "warm", "field": "temperature"}},
        "renders": {"r1": {"image_prefix": ")" + prefix + R"(_%d", "image_width": 64, "image_height": 64,
                           "camera": {"azimuth": 30, "elevation": 25}}}}}}])");
  };
  // Steps 2 and 3: the slice's and the height's cells (4); step 4: the slice's alone.
  EXPECT_EQ(expect_kept_draws_what_a_scan_draws(solver, options(), scene, dir_), std::make_pair(4, 5));
}

TEST_F(SessionTest, ObjectsOfUnchangedArraysAreRecolouredNotExtractedAgain) {
  // A strata scene's clipped slice and clipped contour of "height", coloured by the
  // temperature the solver changes every step: kept whole, recoloured through their blends.
  SolverWithHeight solver([](std::size_t i) { return static_cast<double>(i % Solver::n) / (Solver::n - 1); });
  const auto scene = [](const std::string& prefix) {
    return actions(R"([{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "strata_scene",
      "params": {"scene": {"camera": {"position": [2, 1.5, 2.5], "focal_point": [0.5, 0.5, 0.5]}, "objects": [
        {"input": "mesh", "slice": [[0.5, 0.5, 0.45, 0.1, 0.2, 1]], "clip": {"planes": [[0.6, 0.5, 0.5, 1, 0, 0]]},
         "color_by": "temperature", "range": [0, 1]},
        {"input": "mesh", "contour": {"field": "height", "values": [0.3]}, "color_by": "temperature", "range": [0, 1],
         "clip": {"planes": [[0.5, 0.5, 0.5, 0, 1, 0], [0.5, 0.5, 0.5, 0, 0, 1]], "inside_out": true}}]}}}},
      "renders": {"r1": {"image_prefix": ")" + prefix + R"(_%d", "image_width": 80, "image_height": 64}}}}}])");
  };
  // Steps 2 and 3: both surfaces (4); step 4: the slice's alone.
  EXPECT_EQ(expect_kept_draws_what_a_scan_draws(solver, options(), scene, dir_), std::make_pair(4, 5));
}

TEST_F(SessionTest, RedrawTurnsTheViewWithoutRunningTheFiltersAgain) {
  Solver solver;
  Session session(options());
  ASSERT_TRUE(session.publish(solver.mesh));
  ASSERT_TRUE(session.execute(actions(kContourScene)));
  // The same view as an execute whose render asks for it: the same pixels.
  CameraSpec turned;
  turned.azimuth = 60;
  turned.elevation = 20;
  render::Framebuffer redrawn;
  const Status status = session.redraw("s1/r1", turned, &redrawn);
  ASSERT_TRUE(status) << status.message;
  EXPECT_EQ(session.last_step().images.size(), 1u);  // no file written
  std::string turned_scene = kContourScene;
  turned_scene.replace(turned_scene.find(R"("image_height": 48)"), std::string(R"("image_height": 48)").size(),
                       R"("image_height": 48, "camera": {"azimuth": 60, "elevation": 20})");
  ASSERT_TRUE(session.execute(actions(turned_scene)));
  const io::RgbaImage reference = io::read_png(session.last_step().images.at(0));
  ASSERT_EQ(redrawn.width(), reference.width);
  ASSERT_EQ(redrawn.height(), reference.height);
  int differ = 0;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      const std::uint8_t* r = &reference.rgba[(static_cast<std::size_t>(y) * reference.width + x) * 4];
      const render::Rgba8 p = redrawn.pixel(x, y);
      differ += p.r != r[0] || p.g != r[1] || p.b != r[2];
    }
  EXPECT_EQ(differ, 0);
  EXPECT_FALSE(session.redraw("s1/r9", turned, &redrawn));  // the last execute made no such render
}

TEST_F(SessionTest, AStrataScenePlotBringsItsParallelSettings) {
  const Actions parsed = parse_actions(actions(R"([{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {
      "type": "strata_scene", "params": {"scene": {"objects": [{"input": "mesh"}],
        "parallel": {"mode": "sort-middle", "composite": "radix-k"}}}}},
      "renders": {"r1": {"image_prefix": "x"}}}}}])"));
  const std::vector<PlannedRender> planned = plan_renders(parsed, "mesh", 1, dir_.string());
  ASSERT_EQ(planned.size(), 1u);
  EXPECT_EQ(planned[0].key, "s1/r1");
  EXPECT_EQ(planned[0].spec.parallel.mode, parallel::FrameMode::SortMiddle);
  EXPECT_EQ(planned[0].spec.parallel.composite, parallel::CompositeStrategy::RadixK);
  const ParallelRenderOptions options = parallel_render_options(planned[0].spec.parallel);
  EXPECT_EQ(options.mode, parallel::FrameMode::SortMiddle);
}

TEST_F(SessionTest, ActionsFileIsRunWhenExecuteGetsNone) {
  Solver solver;
  { std::ofstream((dir_ / "actions.json").string()) << kContourScene; }
  SessionOptions o = options();
  o.actions_file = (dir_ / "actions.json").string();
  Session session(o);
  ASSERT_TRUE(session.publish(solver.mesh));
  const Status status = session.execute(Node{});
  ASSERT_TRUE(status) << status.message;
  EXPECT_TRUE(fs::exists(dir_ / "iso_0000.png"));
}

TEST_F(SessionTest, RelayExtractWritesAPvtuPerCycleAndASeries) {
  Solver solver;
  Session session(options());
  const Node extract = actions(R"([
    {"action": "add_pipelines", "pipelines": {"hot": {"f1": {"type": "threshold",
        "params": {"field": "temperature", "min_value": 0.5, "max_value": 1.0}}}}},
    {"action": "add_extracts", "extracts": {"e1": {"type": "relay", "pipeline": "hot",
        "params": {"path": "hot", "protocol": "vtk"}}}}
  ])");
  for (int cycle : {1, 2}) {
    solver.step(cycle);
    ASSERT_TRUE(session.publish(solver.mesh));
    const Status status = session.execute(extract);
    ASSERT_TRUE(status) << status.message;
  }
  const mesh::Mesh hot = io::read_pvtu((dir_ / "hot_000002.pvtu").string());
  EXPECT_GT(hot.cell_count(), 0u);
  EXPECT_LT(hot.cell_count(), 8u * 8 * 8);  // only the warm cells
  EXPECT_NE(hot.fields().find("temperature"), nullptr);
  const std::string pvd = bytes(dir_ / "hot.pvd");
  EXPECT_NE(pvd.find("file=\"hot_000001.pvtu\""), std::string::npos);
  EXPECT_NE(pvd.find("timestep=\"1\" part=\"0\" file=\"hot_000002.pvtu\""), std::string::npos);
}

TEST_F(SessionTest, TriggerRunsItsActionsWhenTheConditionHolds) {
  Solver solver;
  Session session(options());
  const Node triggered = actions(R"([{"action": "add_triggers", "triggers": {"t1": {"params": {
      "condition": "cycle() % 2 == 0 and max(field('temperature')) > 0.9",
      "actions": [{"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "mesh"}},
          "renders": {"r1": {"image_prefix": "mesh_%d", "image_width": 32, "image_height": 32}}}}}]}}}}])");
  for (int cycle : {3, 4}) {
    solver.step(cycle);
    ASSERT_TRUE(session.publish(solver.mesh));
    const Status status = session.execute(triggered);
    ASSERT_TRUE(status) << status.message;
  }
  EXPECT_FALSE(fs::exists(dir_ / "mesh_3.png"));
  EXPECT_TRUE(fs::exists(dir_ / "mesh_4.png"));
  EXPECT_EQ(session.last_step().triggers, std::vector<std::string>{"t1"});
}

TEST_F(SessionTest, AFailureIsAStatusAndOneLogLineAndTheNextCallWorks) {
  Solver solver;
  Session session(options());
  ASSERT_TRUE(session.publish(solver.mesh));
  const Status missing = session.execute(actions(R"([{"action": "add_scenes", "scenes": {"s1": {"plots":
      {"p1": {"type": "pseudocolor", "field": "pressure"}}, "renders": {"r1": {"image_prefix": "p"}}}}}])"));
  EXPECT_EQ(missing.code, STRATA_ERROR_INPUT);
  EXPECT_NE(missing.message.find("pressure"), std::string::npos) << missing.message;
  EXPECT_NE(missing.message.find("temperature"), std::string::npos) << missing.message;  // the fields present
  const Status malformed = session.execute(actions(R"([{"action": "add_scenes", "scenes": 3}])"));
  EXPECT_EQ(malformed.code, STRATA_ERROR_INPUT);
  EXPECT_NE(malformed.message.find("scenes"), std::string::npos) << malformed.message;
  ASSERT_EQ(log_.size(), 2u);
  EXPECT_TRUE(log_[0].starts_with("strata: execute: ")) << log_[0];
  const Status good = session.execute(actions(kContourScene));
  EXPECT_TRUE(good) << good.message;
}

TEST_F(SessionTest, ForwardThrowsInstead) {
  Solver solver;
  SessionOptions o = options();
  o.exceptions = SessionOptions::Exceptions::Forward;
  Session session(o);
  EXPECT_THROW(session.execute(actions(kContourScene)), Error);  // before any publish
  ASSERT_TRUE(session.publish(solver.mesh));
  EXPECT_TRUE(session.execute(actions(kContourScene)));
}

TEST_F(SessionTest, ABadMeshNamesItsPathAndKeepsTheSessionUsable) {
  Solver solver;
  Session session(options());
  Node bad = Node::parse_json(solver.mesh.to_json());
  bad["fields/temperature/values"].set_external(solver.temperature.data(), 10);
  const Status status = session.publish(bad);
  EXPECT_EQ(status.code, STRATA_ERROR_INPUT);
  EXPECT_NE(status.message.find("fields/temperature/values"), std::string::npos) << status.message;
  EXPECT_TRUE(session.publish(solver.mesh));
}

TEST_F(SessionTest, OptionsUseAscentsNamesAndRefuseOthers) {
  const SessionOptions o = SessionOptions::from_node(Node::parse_json(
      R"({"default_dir": "out", "exceptions": "forward", "threads": 2, "static_topology": true,
          "keep_memory": "true", "actions_file": "a.json"})"));
  EXPECT_EQ(o.default_dir, "out");
  EXPECT_EQ(o.exceptions, SessionOptions::Exceptions::Forward);
  EXPECT_EQ(o.threads, 2);
  EXPECT_TRUE(o.static_topology);
  EXPECT_TRUE(o.keep_memory);
  EXPECT_FALSE(SessionOptions{}.keep_memory);  // the solver's malloc is left alone unless asked
  EXPECT_EQ(o.actions_file, "a.json");
  EXPECT_FALSE(o.comm.has_value());
  try {
    SessionOptions::from_node(Node::parse_json(R"({"default_dri": "out"})"));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("default_dri: unknown option"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SessionOptions::from_node(Node::parse_json(R"({"exceptions": "ignore"})")), Error);
  EXPECT_THROW(SessionOptions::from_node(Node::parse_json(R"({"threads": -1})")), Error);
}

TEST_F(SessionTest, AClosedSessionRefusesCalls) {
  Solver solver;
  Session session(options());
  ASSERT_TRUE(session.close());
  EXPECT_FALSE(session.publish(solver.mesh));
  const Status executed = session.execute(actions(kContourScene));
  EXPECT_FALSE(executed);
  EXPECT_EQ(executed.message, "the session is closed");
  EXPECT_EQ(log_.size(), 2u);  // one line per failed call
  EXPECT_TRUE(session.close());  // closing twice is harmless
}

}  // namespace session_test
}  // namespace strata::insitu
