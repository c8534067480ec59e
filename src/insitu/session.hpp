// Session: what a solver links to visualize while it runs (seed 000, sections 2 and 4; seed
// 001: TERRA calls the renderer from its time loop).
//
//   strata::insitu::Session session(options);   // once, on every rank of the solver's comm
//   for (step ...) {
//     ... advance the solution ...
//     session.publish(mesh);                     // this rank's part, read in place
//     session.execute(actions);                  // Ascent's action list (actions.hpp)
//   }
//   session.close();                             // before MPI_Finalize
//
// What it keeps from one step to the next: the published sources with their seams
// (sources.hpp; found again only when the topology changes), the renderer and its buffers,
// and the .pvd series of each extract. The pipeline that runs is the one the CLI and scene
// files run (scene_builder.hpp, distributed_render.hpp): actions become SceneSpecs.
//
// MPI belongs to the solver: the Session uses only a duplicate of the communicator it is
// given (none: a job of one rank that never calls MPI), never initialises or finalises MPI
// and never touches MPI_COMM_WORLD.
//
// Errors. Every stage runs inside the ranks' fault agreement (parallel::collectively), so a
// failure on any rank — a missing field, a malformed action, std::bad_alloc in a filter, an
// exception inside compositing — ends that call on every rank with the same message
// ("rank 2: fields/t/values: ..."). With Exceptions::Catch (the default, Ascent's "catch")
// the call returns that as a Status and logs one line on rank 0; with Exceptions::Forward it
// throws strata::Error. Either way the Session stays usable: the next publish or execute
// starts afresh.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "insitu/node.hpp"
#include "insitu/steering.hpp"
#include "mesh/mesh.hpp"
#include "parallel/communicator.hpp"  // NativeComm: MPI_Comm, or a placeholder without MPI

namespace strata::insitu {

struct Actions;
struct CameraSpec;
}  // namespace strata::insitu
namespace strata::render {
class Framebuffer;
}  // namespace strata::render
namespace strata::insitu {

/// What a failed call reports (code 0: success). The codes are the C API's strata_status.
struct Status {
  int code = 0;
  std::string message;
  explicit operator bool() const { return code == 0; }
};

struct SessionOptions {
  enum class Exceptions { Catch, Forward };

  /// The solver's communicator (duplicated); none: serial. A build without MPI
  /// (STRATA_MPI=OFF) refuses one.
  std::optional<parallel::NativeComm> comm;
  std::string actions_file;       ///< actions run by an execute() given none (JSON)
  std::string default_dir = ".";  ///< where images and extracts go (relative names)
  Exceptions exceptions = Exceptions::Catch;
  int threads = 0;               ///< worker threads per rank; 0: the cores this rank may use
  bool static_topology = false;  ///< the cells stay those of the first publish (sizes permitting)
  /// The process keeps the memory strata frees for the next step (core/keep_memory.hpp):
  /// steps stop faulting in fresh pages, but malloc changes for the solver's memory too.
  bool keep_memory = false;
  /// Where the one log line per failure goes (rank 0 only); default: stderr.
  std::function<void(const std::string& line)> log{};

  /// Ascent's option names: mpi_comm (the Fortran handle, MPI_Comm_c2f), actions_file,
  /// default_dir, exceptions ("catch" or "forward"), threads, static_topology and
  /// keep_memory ("true", "false", 1 or 0). Unknown keys and bad values are strata::Error naming the key.
  static SessionOptions from_node(const Node& options);
};

/// What the last execute() did, on this rank (images and extract files: rank 0's names).
struct StepReport {
  std::int64_t cycle = 0;
  double time = 0;
  std::vector<std::string> images;      ///< PNG files written
  std::vector<std::string> extracts;    ///< .pvtu files written
  std::vector<std::string> triggers;    ///< triggers whose condition held
  std::vector<std::string> warnings;    ///< e.g. isovalues outside the field's range
  std::vector<std::string> commands;    ///< steering commands read at this step's end
  double publish_s = 0, execute_s = 0;  ///< this rank's time in the last publish and execute
  double filter_s = 0, render_s = 0;    ///< of execute_s: filters (slowest rank) and frames
  std::size_t triangles = 0;            ///< drawn, over all ranks, in the last scene
};

class Session {
 public:
  /// Opens a session (collective over the communicator given); throws strata::Error for
  /// unusable options whatever the exception policy, since there is no session to keep.
  explicit Session(SessionOptions options);
  ~Session();  ///< closes, if close() was not called
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// Publishes this rank's part of the mesh (Conduit Mesh Blueprint, blueprint.hpp), read
  /// in place until the next publish or close(). The source is named after its topology.
  Status publish(const Node& mesh);
  /// Runs an Ascent action list on the published mesh; an empty node runs the actions of
  /// actions_file (read again at every call, so it can be edited while the solver runs).
  Status execute(const Node& actions);
  /// Draws render `render_name` ("scene/render", e.g. "s1/r1") of the last execute again at
  /// `camera`, from the geometry that execute extracted — no filter runs again: what a viewer
  /// does when the user turns the view. Collective; rank 0 gets the image in `image` (which
  /// may be null), no file is written. A render the last execute did not make fails.
  Status redraw(const std::string& render_name, const CameraSpec& camera, render::Framebuffer* image);
  /// Frees the duplicated communicator and everything kept; further calls fail.
  Status close();

  /// Queues a steering command (steering.hpp) for the next step boundary: the end of an
  /// execute() or a poll(). Not collective; safe from any thread (a viewer's server thread).
  /// Fails when the session is closed or 64 commands are already waiting.
  Status post(SteeringCommand command);
  /// Waits up to `timeout_s` for a command posted on rank 0, then reads every rank's queued
  /// commands, as an execute() does at its end: what a paused solver calls in its wait loop.
  /// Collective.
  Status poll(double timeout_s);
  /// The run's state after the commands read so far, the same on every rank.
  const RunState& run_state() const;

  const StepReport& last_step() const;
  /// This rank's cells of published source `name` (a topology's name) as the pipeline reads
  /// them; null when nothing was published under that name.
  const mesh::Mesh* source(const std::string& name) const;
  /// How many times the seams between ranks were searched for (once per new topology).
  int seam_searches() const;
  /// How many times a source's boundary faces were matched (once per new topology).
  int boundary_searches() const;
  /// What contours and slices of sources kept from an earlier step (their cut cells, the
  /// surfaces objects drew: insitu/step_cache.hpp) and used because the arrays that decided
  /// them kept their contents; and the times such data was looked for in vain.
  int step_cache_hits() const;
  int step_cache_misses() const;
  const SessionOptions& options() const;
  int rank() const;
  int size() const;

 private:
  struct State;
  Status run(const char* what, const std::function<void()>& body);
  std::unique_ptr<State> state_;
};

}  // namespace strata::insitu
