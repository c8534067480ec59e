#include "insitu/steering.hpp"

#include <chrono>

namespace strata::insitu {

void apply_commands(RunState& state, const std::vector<SteeringCommand>& commands, bool at_step_end) {
  if (at_step_end && state.pause_after_step) {
    state.paused = true;
    state.pause_after_step = false;
  }
  for (SteeringCommand c : commands) {
    switch (c) {
      case SteeringCommand::Pause:
        state.paused = true;
        state.pause_after_step = false;
        break;
      case SteeringCommand::Resume:
        state.paused = false;
        state.pause_after_step = false;
        break;
      case SteeringCommand::Step:
        // Running already: a step changes nothing. Paused: one step, then paused again.
        if (state.paused) {
          state.paused = false;
          state.pause_after_step = true;
        }
        break;
      case SteeringCommand::Stop:
        state.stop = true;
        state.paused = false;  // so that a paused solver leaves its wait loop
        state.pause_after_step = false;
        break;
    }
  }
  state.received = commands;
}

CommandQueue::Posted CommandQueue::post(SteeringCommand command) {
  {
    std::lock_guard lock(mutex_);
    if (closed_) return Posted::Closed;
    if (queue_.size() >= kCapacity) return Posted::Full;
    queue_.push_back(command);
  }
  posted_.notify_all();
  return Posted::Queued;
}

void CommandQueue::close() {
  std::lock_guard lock(mutex_);
  closed_ = true;
  queue_.clear();
}

std::vector<SteeringCommand> CommandQueue::drain() {
  std::lock_guard lock(mutex_);
  std::vector<SteeringCommand> out(queue_.begin(), queue_.end());
  queue_.clear();
  return out;
}

bool CommandQueue::wait(double timeout_s) {
  std::unique_lock lock(mutex_);
  const auto limit = std::chrono::duration<double>(timeout_s > 0 ? timeout_s : 0.0);
  return posted_.wait_for(lock, limit, [&] { return !queue_.empty(); });
}

}  // namespace strata::insitu
