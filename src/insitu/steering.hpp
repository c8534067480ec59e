// Steering: commands to a running simulation (pause, resume, single step, stop), posted from
// any thread — a viewer's server thread, a signal handler's helper, the solver itself — and
// read by the Session at step boundaries only, so that the solver is never interrupted
// mid-step (seed 000, second scenario: the user watches a run and aborts it when it diverges).
//
//   session.execute(actions);                  // reads the commands posted since the last step
//   while (session.run_state().paused && !session.run_state().stop)
//     session.poll(0.1);                       // waits for a command; the view stays live
//   if (session.run_state().stop) break;       // end the run cleanly, outputs written
//
// Every rank may post; the Session gathers all ranks' commands (in rank order) and applies
// them on every rank, so all ranks agree on the state after each boundary.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "core/name_table.hpp"

namespace strata::insitu {

enum class SteeringCommand : std::uint8_t { Pause, Resume, Step, Stop };
inline constexpr NameTable<SteeringCommand, 4> kSteeringCommandNames{{{{SteeringCommand::Pause, "pause"},
                                                                        {SteeringCommand::Resume, "resume"},
                                                                        {SteeringCommand::Step, "step"},
                                                                        {SteeringCommand::Stop, "stop"}}}};

/// What the commands read so far leave the run to do.
struct RunState {
  bool paused = false;
  bool stop = false;                      ///< end the run (it stays so)
  bool pause_after_step = false;          ///< a "step" while paused: run one step, then pause
  std::vector<SteeringCommand> received;  ///< the commands read at the last boundary
};

/// Applies the commands read at one step boundary, in order. A step boundary that ends a
/// single step ("step" while paused) pauses again first, then applies what was posted.
void apply_commands(RunState& state, const std::vector<SteeringCommand>& commands, bool at_step_end);

/// A bounded, thread-safe queue of commands waiting for the next step boundary.
class CommandQueue {
 public:
  static constexpr std::size_t kCapacity = 64;

  enum class Posted { Queued, Full, Closed };
  /// Full: kCapacity commands are already waiting (this one is dropped); Closed: after close().
  Posted post(SteeringCommand command);
  /// Refuses every later post (the session closed), from whatever thread posts.
  void close();
  /// Everything posted so far, in order, and the queue emptied.
  std::vector<SteeringCommand> drain();
  /// Waits until a command is queued or `timeout_s` passed; true when one is queued.
  bool wait(double timeout_s);

 private:
  std::mutex mutex_;
  std::condition_variable posted_;
  std::deque<SteeringCommand> queue_;
  bool closed_ = false;
};

}  // namespace strata::insitu
