#include "insitu/session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/keep_memory.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "insitu/action_scenes.hpp"
#include "insitu/actions.hpp"
#include "insitu/blueprint.hpp"
#include "insitu/distributed_render.hpp"
#include "insitu/extracts.hpp"
#include "insitu/sources.hpp"
#include "io/png_writer.hpp"
#include "parallel/distributed_png.hpp"
#include "strata/strata.h"

namespace strata::insitu {
namespace {

/// Triggers may fire actions whose triggers fire actions: this deep at most.
constexpr int kMaxTriggerDepth = 8;

bool option_flag(const Node& n) {
  if (n.is_int64()) {
    if (n.as_int64() == 0 || n.as_int64() == 1) return n.as_int64() == 1;
  } else if (n.is_string()) {
    if (n.as_string() == "true" || n.as_string() == "false") return n.as_string() == "true";
  }
  fail("{}: expected true or false (or 1 or 0), got {}", n.path(), n.is_string() ? n.as_string() : n.to_json(-1));
}

std::string option_string(const Node& n) {
  if (!n.is_string()) fail("{}: expected a string, got {}", n.path(), n.kind_name());
  return n.as_string();
}

int status_of(const std::string& message) {
  return message.find("out of memory") != std::string::npos ? STRATA_ERROR_OUT_OF_MEMORY : STRATA_ERROR_INPUT;
}

}  // namespace

namespace session_detail {

/// A topology's identity, to tell a republished one from a new one: its kind, sizes and the
/// address of its connectivity (a solver that keeps its arrays keeps the address).
/// (Implicit grids, which have no connectivity array, are told apart by their bounds.)
struct TopologyKey {
  std::size_t kind = 0, cells = 0, points = 0;
  const void* connectivity = nullptr;
  std::array<double, 6> bounds{};
  bool operator==(const TopologyKey&) const = default;
  bool same_sizes(const TopologyKey& o) const { return kind == o.kind && cells == o.cells && points == o.points; }
};

TopologyKey key_of(const mesh::Mesh& m) {
  TopologyKey k{m.geometry().index(), m.cell_count(), m.point_count(), nullptr, {}};
  if (const auto* u = std::get_if<mesh::UnstructuredMesh>(&m.geometry())) {
    k.connectivity = u->connectivity().layout().base[0];
  } else if (const auto* g = std::get_if<mesh::StructuredGrid>(&m.geometry())) {
    k.connectivity = g->points().layout().base[0];  // its connectivity is its dims
  } else {
    const Aabb b = m.bounds();
    k.bounds = {b.lo.x, b.lo.y, b.lo.z, b.hi.x, b.hi.y, b.hi.z};
  }
  return k;
}

}  // namespace session_detail

using session_detail::key_of;
using session_detail::TopologyKey;

SessionOptions SessionOptions::from_node(const Node& options) {
  SessionOptions o;
  if (options.is_empty()) return o;
  if (!options.is_object()) fail("options: expected an object, got {}", options.kind_name());
  for (const Node& n : options.children()) {
    const std::string& key = n.name();
    if (key == "mpi_comm") {
      if constexpr (!parallel::kBuiltWithMpi) {
        fail("{}: strata was built without MPI (STRATA_MPI=OFF)", n.path());
      } else {
        if (!n.is_int64())
          fail("{}: expected the Fortran handle of a communicator (MPI_Comm_c2f), got {}", n.path(), n.kind_name());
        o.comm = parallel::native_comm_from_fortran(n.as_int64());
      }
    } else if (key == "actions_file") {
      o.actions_file = option_string(n);
    } else if (key == "default_dir") {
      o.default_dir = option_string(n);
      if (o.default_dir.empty()) fail("{}: an empty folder name", n.path());
    } else if (key == "exceptions") {
      const std::string v = option_string(n);
      if (v != "catch" && v != "forward") fail("{}: '{}' is not \"catch\" or \"forward\"", n.path(), v);
      o.exceptions = v == "catch" ? Exceptions::Catch : Exceptions::Forward;
    } else if (key == "threads") {
      if (!n.is_int64() || n.as_int64() < 0 || n.as_int64() > 1024)
        fail("{}: expected a thread count in 0..1024 (0: the cores this rank may use)", n.path());
      o.threads = static_cast<int>(n.as_int64());
    } else if (key == "static_topology") {
      o.static_topology = option_flag(n);
    } else if (key == "keep_memory") {
      o.keep_memory = option_flag(n);
    } else {
      fail("{}: unknown option (known: mpi_comm, actions_file, default_dir, exceptions, threads, static_topology, keep_memory)",
           n.path());
    }
  }
  return o;
}

struct Session::State {
  SessionOptions options;
  parallel::Communicator comm = parallel::Communicator::single();
  std::unique_ptr<Sources> sources;
  std::unique_ptr<ThreadLimit> threads;
  std::string source;  ///< the topology published last: what plots draw by default
  std::map<std::string, TopologyKey> topologies;
  std::map<std::string, ExtractSeries> series;
  std::map<std::string, render::Renderer> renderers;  ///< per render: its buffers, reused every step
  /// The last execute's renders, by "scene/render": their geometry, for redraw().
  struct Kept {
    ParallelFrame frame;
    std::string renderer;  ///< its key in renderers
    ParallelSpec parallel;
  };
  std::map<std::string, Kept> kept;
  std::int64_t cycle = 0;
  double time = 0;
  bool published = false, closed = false;
  StepReport step;
  CommandQueue commands;  ///< posted from any thread, read at step boundaries
  RunState run_state;

  void read_commands(bool at_step_end);

  void run_actions(const Actions& actions, int depth);
  void render(const PlannedRender& planned);
  void extract(const Actions& actions, const ExtractAction& e);
  bool holds(const TriggerAction& t);
  double reduce(std::string_view field, Reduction reduction);
};

Session::Session(SessionOptions options) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.options = std::move(options);
  s.comm = s.options.comm ? parallel::Communicator::duplicate(*s.options.comm) : parallel::Communicator::single();
  try {
    s.threads = std::make_unique<ThreadLimit>(s.options.threads > 0 ? s.options.threads
                                                                    : parallel::default_thread_count(s.comm));
    s.sources = std::make_unique<Sources>(s.comm);
    if (s.options.keep_memory) keep_freed_memory();
    parallel::collectively(s.comm, [&] {
      if (s.comm.is_root()) std::filesystem::create_directories(s.options.default_dir);
    });
  } catch (...) {
    s.comm.release();
    throw;
  }
}

Session::~Session() { close(); }

const StepReport& Session::last_step() const { return state_->step; }
const mesh::Mesh* Session::source(const std::string& name) const {
  const State& s = *state_;
  if (!s.sources || !s.sources->published(name)) return nullptr;
  return &s.sources->piece(name).mesh;
}
int Session::seam_searches() const { return state_->sources ? state_->sources->seam_searches() : 0; }
int Session::boundary_searches() const { return state_->sources ? state_->sources->face_searches() : 0; }
int Session::step_cache_hits() const { return state_->sources ? state_->sources->step_cache().hits() : 0; }
int Session::step_cache_misses() const { return state_->sources ? state_->sources->step_cache().misses() : 0; }
const SessionOptions& Session::options() const { return state_->options; }
int Session::rank() const { return state_->comm.rank(); }
int Session::size() const { return state_->comm.size(); }

Status Session::run(const char* what, const std::function<void()>& body) {
  State& s = *state_;
  try {
    if (s.closed) fail("the session is closed");
    parallel::collectively(s.comm, body);
    return {};
  } catch (const Error& e) {
    if (s.options.exceptions == SessionOptions::Exceptions::Forward) throw;
    Status status{status_of(e.what()), e.what()};
    if (s.comm.is_root()) {
      const std::string line = fmt::format("strata: {}: {}", what, status.message);
      if (s.options.log)
        s.options.log(line);
      else
        fmt::print(stderr, "{}\n", line);
    }
    return status;
  }
}

Status Session::publish(const Node& mesh) {
  State& s = *state_;
  return run("publish", [&] {
    Stopwatch clock;
    // Converted inside the agreement: a rank whose mesh is wrong stops every rank here.
    // Cells with the identity of the ones published last under this name (kind, sizes and
    // connectivity address) were verified then, and keep what was derived from them; a
    // static topology is taken at its word only while that identity holds.
    Published p = parallel::collectively(s.comm, [&] {
      Published converted = from_blueprint(mesh, {}, false);
      const auto known = s.topologies.find(converted.topology);
      const bool unchanged = known != s.topologies.end() && known->second == key_of(converted.mesh);
      if (!unchanged)
        if (const auto* u = std::get_if<mesh::UnstructuredMesh>(&converted.mesh.geometry()))
          u->verify("topologies/" + converted.topology);
      return converted;
    });
    const TopologyKey key = key_of(p.mesh);
    auto known = s.topologies.find(p.topology);
    const bool same_here = known != s.topologies.end() &&
                           (known->second == key || (s.options.static_topology && known->second.same_sizes(key)));
    const bool same = s.comm.min(same_here ? 1.0 : 0.0) > 0;  // the seams are found by all ranks or none
    s.sources->publish(p.topology, std::move(p.mesh), same);
    s.topologies[p.topology] = key;
    s.source = p.topology;
    s.cycle = p.cycle;
    s.time = p.time;
    s.published = true;
    s.step.publish_s = clock.seconds();
  });
}

Status Session::execute(const Node& actions) {
  State& s = *state_;
  const Status status = run("execute", [&] {
    Stopwatch clock;
    const double publish_s = s.step.publish_s;
    s.step = {};
    s.step.publish_s = publish_s;
    s.step.cycle = s.cycle;
    s.step.time = s.time;
    if (!s.published) fail("execute before the first publish: there is no mesh to draw");
    s.kept.clear();
    const Actions parsed = parallel::collectively(s.comm, [&] {
      if (!actions.is_empty()) return parse_actions(actions);
      if (s.options.actions_file.empty()) fail("no actions given, and no actions_file at open");
      return read_actions_file(s.options.actions_file);
    });
    s.run_actions(parsed, 0);
    s.step.execute_s = clock.seconds();
  });
  // The step boundary: read even when the actions failed, so that a run whose pipeline
  // keeps failing can still be paused and stopped (a closed session has logged its line).
  if (s.closed) return status;
  const Status read = run("execute", [&] { s.read_commands(true); });
  return status ? read : status;
}

Status Session::redraw(const std::string& render_name, const CameraSpec& camera, render::Framebuffer* image) {
  State& s = *state_;
  return run("redraw", [&] {
    auto it = s.kept.find(render_name);
    if (it == s.kept.end()) {
      std::string known;
      for (const auto& [key, kept] : s.kept) known += (known.empty() ? "" : ", ") + key;
      fail("no render '{}' in the last execute (it made: {})", render_name, known.empty() ? "none" : known);
    }
    ParallelFrame& frame = it->second.frame;
    const render::RenderOptions& o = frame.built.options;
    frame.built.camera = place_camera(camera, frame.built.bounds, o.width, o.height);
    ParallelRenderOptions po = parallel_render_options(it->second.parallel);
    po.renderer = &s.renderers[it->second.renderer];
    render_built_frames(s.comm, frame, po);
    if (image && s.comm.is_root()) *image = frame.image;
  });
}

Status Session::close() {
  State& s = *state_;
  if (s.closed) return {};
  s.commands.close();
  s.kept.clear();
  s.sources.reset();
  s.renderers.clear();
  s.threads.reset();
  s.comm.release();
  s.closed = true;
  return {};
}

Status Session::post(SteeringCommand command) {
  switch (state_->commands.post(command)) {
    case CommandQueue::Posted::Closed:
      return {STRATA_ERROR_INPUT, "post: the session is closed"};
    case CommandQueue::Posted::Full:
      return {STRATA_ERROR_INPUT,
              fmt::format("post: {} commands are already waiting for the next step", CommandQueue::kCapacity)};
    default:
      return {};
  }
}

Status Session::poll(double timeout_s) {
  State& s = *state_;
  return run("poll", [&] {
    if (s.comm.is_root()) s.commands.wait(timeout_s);
    s.read_commands(false);
  });
}

const RunState& Session::run_state() const { return state_->run_state; }

void Session::State::read_commands(bool at_step_end) {
  const std::vector<SteeringCommand> mine = commands.drain();
  std::vector<SteeringCommand> all = mine;
  if (comm.size() > 1) {
    // Every rank's commands, in rank order, then the same list on every rank.
    std::vector<std::byte> bytes;
    if (comm.is_root())
      for (const auto& part : comm.gather(parallel::as_bytes_of(mine)))
        bytes.insert(bytes.end(), part.begin(), part.end());
    else
      comm.gather(parallel::as_bytes_of(mine));
    comm.broadcast(bytes);
    all = parallel::from_bytes<SteeringCommand>(bytes);
  }
  apply_commands(run_state, all, at_step_end);
  for (SteeringCommand c : all) step.commands.emplace_back(kSteeringCommandNames.name(c));
}

void Session::State::run_actions(const Actions& actions, int depth) {
  if (actions.reset) series.clear();
  const std::vector<PlannedRender> renders =
      parallel::collectively(comm, [&] { return plan_renders(actions, source, cycle, options.default_dir); });
  for (const PlannedRender& r : renders) render(r);
  for (const ExtractAction& e : actions.extracts) extract(actions, e);
  for (const TriggerAction& t : actions.triggers) {
    if (!holds(t)) continue;
    step.triggers.push_back(t.name);
    if (depth + 1 >= kMaxTriggerDepth) fail("{}: triggers nest more than {} deep", t.path, kMaxTriggerDepth);
    if (t.actions) {
      run_actions(*t.actions, depth + 1);
    } else {
      const Actions file = parallel::collectively(comm, [&] { return read_actions_file(t.actions_file); });
      run_actions(file, depth + 1);
    }
  }
}

void Session::State::render(const PlannedRender& planned) {
  Stopwatch clock;
  ParallelFrame frame;
  try {
    ParallelRenderOptions po = parallel_render_options(planned.spec.parallel);
    po.renderer = &renderers[planned.name];
    frame = render_distributed(*sources, planned.spec, po);
  } catch (const parallel::RemoteError& e) {
    // Agreed already, and the same on every rank: named, but still a RemoteError, so that
    // the enclosing agreement passes it on instead of agreeing a second time.
    throw parallel::RemoteError(e.origin(), fmt::format("{}: {}", planned.name, e.what()));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", planned.name, e.what()));
  }
  // The PNG, encoded by every rank (parallel/distributed_png.hpp) and written by the root.
  std::int64_t size[2] = {comm.is_root() ? frame.image.width() : 0, comm.is_root() ? frame.image.height() : 0};
  comm.allreduce(size, parallel::ReduceOp::Max);
  const std::vector<std::uint8_t> png = parallel::encode_png_distributed(
      comm, comm.is_root() ? frame.image.color() : nullptr, static_cast<int>(size[0]), static_cast<int>(size[1]));
  parallel::collectively(comm, [&] {
    if (!comm.is_root()) return;
    const std::filesystem::path parent = std::filesystem::path(planned.file).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    io::write_png_bytes(planned.file, png);
  });
  if (comm.is_root()) step.images.push_back(planned.file);
  for (auto& w : frame.built.warnings) step.warnings.push_back(fmt::format("{}: {}", planned.name, w));
  step.filter_s += frame.filter_s;
  step.render_s += clock.seconds() - frame.filter_s;
  step.triangles = frame.triangles;
  kept[planned.key] = {std::move(frame), planned.name, planned.spec.parallel};
}

void Session::State::extract(const Actions& actions, const ExtractAction& e) {
  const std::vector<PipelineStep> steps =
      parallel::collectively(comm, [&] { return pipeline_steps(actions, e.pipeline); });
  mesh::Mesh result = apply_pipeline(sources->piece(source).mesh, steps, sources->context(), &step.warnings);
  std::filesystem::path base = e.output_path.empty() ? e.name : e.output_path;
  if (!base.is_absolute()) base = std::filesystem::path(options.default_dir) / base;
  auto it = series.find(e.path);
  if (it == series.end()) it = series.emplace(e.path, ExtractSeries(base.string())).first;
  const std::string file = it->second.write(comm, std::move(result), cycle, time, e.fields);
  if (comm.is_root()) step.extracts.push_back(file);
}

double Session::State::reduce(std::string_view name, Reduction reduction) {
  // This rank's part inside the agreement (the field may be missing on one rank only):
  // {-min, max} and {sum, count}, each reduced over the ranks in one call.
  std::array<double, 2> extremes{-HUGE_VAL, -HUGE_VAL}, totals{0, 0};
  parallel::collectively(comm, [&] {
    const mesh::Mesh& m = sources->piece(source).mesh;
    const mesh::Field* f = m.fields().find(std::string(name));
    if (!f) fail("field('{}'): no such field on the published mesh (present: {})", name, m.fields().describe());
    if (f->data.size() == 0) return;
    const auto [lo, hi] = mesh::value_range(f->data, 0);
    extremes = {-lo, hi};
    if (reduction == Reduction::Avg) {
      for (std::size_t i = 0; i < f->data.size(); ++i) totals[0] += f->data.as_double(i);
      totals[1] = static_cast<double>(f->data.size());
    }
  });
  comm.allreduce(extremes, parallel::ReduceOp::Max);
  switch (reduction) {
    case Reduction::Min:
      return -extremes[0];
    case Reduction::Max:
      return extremes[1];
    default:
      comm.allreduce(totals, parallel::ReduceOp::Sum);
      return totals[1] > 0 ? totals[0] / totals[1] : std::nan("");
  }
}

bool Session::State::holds(const TriggerAction& t) {
  ExpressionContext context;
  context.cycle = cycle;
  context.time = time;
  context.reduce = [this](std::string_view field, Reduction r) { return reduce(field, r); };
  try {
    return t.expression->evaluate(context);
  } catch (const parallel::RemoteError&) {
    throw;
  } catch (const Error& e) {
    // Evaluated alike on every rank (the reductions are global): the error is everyone's.
    throw Error(fmt::format("{}/params/condition: {}", t.path, e.what()));
  }
}

}  // namespace strata::insitu
