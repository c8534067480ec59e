// Steering: commands posted from another thread reach the solver at step boundaries, and a
// paused solver waits in poll() until it is resumed, stepped or stopped. (Several ranks:
// tests/insitu/session_ranks.cpp.)
#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>
#include <unistd.h>

#include "insitu/session.hpp"
#include "insitu/steering.hpp"
#include "strata/strata.h"

namespace strata::insitu {
namespace steering_test {

using C = SteeringCommand;

TEST(SteeringState, PauseResumeStepAndStop) {
  RunState s;
  apply_commands(s, {C::Pause}, true);
  EXPECT_TRUE(s.paused);
  // "step" while paused: one step runs, and its end pauses again.
  apply_commands(s, {C::Step}, false);
  EXPECT_FALSE(s.paused);
  apply_commands(s, {}, true);
  EXPECT_TRUE(s.paused);
  apply_commands(s, {C::Resume}, false);
  EXPECT_FALSE(s.paused);
  // "step" while running changes nothing.
  apply_commands(s, {C::Step}, true);
  apply_commands(s, {}, true);
  EXPECT_FALSE(s.paused);
  apply_commands(s, {C::Pause, C::Stop}, true);
  EXPECT_TRUE(s.stop);
  EXPECT_FALSE(s.paused);  // a paused solver leaves its wait loop to stop
  EXPECT_EQ(s.received, (std::vector<C>{C::Pause, C::Stop}));
}

TEST(SteeringQueue, IsBoundedAndRefusesPostsOnceClosed) {
  CommandQueue q;
  for (std::size_t i = 0; i < CommandQueue::kCapacity; ++i) ASSERT_EQ(q.post(C::Pause), CommandQueue::Posted::Queued);
  EXPECT_EQ(q.post(C::Stop), CommandQueue::Posted::Full);
  EXPECT_EQ(q.drain().size(), CommandQueue::kCapacity);
  EXPECT_FALSE(q.wait(0.01));  // empty: the wait times out
  q.close();
  EXPECT_EQ(q.post(C::Stop), CommandQueue::Posted::Closed);
}

/// A 3^3 uniform grid with a field, published every step.
Node small_mesh(std::vector<double>& values, int cycle) {
  Node mesh;
  mesh["state/cycle"].set(std::int64_t{cycle});
  mesh["coordsets/c/type"].set("uniform");
  for (const char* d : {"i", "j", "k"}) mesh["coordsets/c/dims"][d].set(std::int64_t{3});
  mesh["topologies/t/type"].set("uniform");
  mesh["topologies/t/coordset"].set("c");
  mesh["fields/f/association"].set("vertex");
  mesh["fields/f/topology"].set("t");
  mesh["fields/f/values"].set_external(values.data(), values.size());
  return mesh;
}

TEST(SteeringSession, APausedSolverWaitsInPollUntilAnotherThreadResumesIt) {
  SessionOptions o;
  o.default_dir = (std::filesystem::temp_directory_path() / fmt::format("strata_steer_{}", getpid())).string();
  Session session(o);
  std::vector<double> values(27, 1.0);
  const Node no_actions = Node::parse_json("[]");
  ASSERT_TRUE(session.post(C::Pause));
  ASSERT_TRUE(session.publish(small_mesh(values, 1)));
  ASSERT_TRUE(session.execute(no_actions));
  EXPECT_TRUE(session.run_state().paused);
  EXPECT_EQ(session.last_step().commands, std::vector<std::string>{"pause"});

  // The viewer's thread steps the run once, later.
  std::thread viewer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    (void)session.post(C::Step);
  });
  int polls = 0;
  const auto start = std::chrono::steady_clock::now();
  while (session.run_state().paused && polls < 200) {
    ASSERT_TRUE(session.poll(0.05));
    ++polls;
  }
  viewer.join();
  EXPECT_FALSE(session.run_state().paused);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // That one step's end pauses the run again; then stop ends it.
  ASSERT_TRUE(session.publish(small_mesh(values, 2)));
  ASSERT_TRUE(session.execute(no_actions));
  EXPECT_TRUE(session.run_state().paused);
  ASSERT_TRUE(session.post(C::Stop));
  ASSERT_TRUE(session.poll(0));
  EXPECT_TRUE(session.run_state().stop);
  ASSERT_TRUE(session.close());
  const Status late = session.post(C::Resume);
  EXPECT_FALSE(late);
  EXPECT_EQ(late.message, "post: the session is closed");
  std::filesystem::remove_all(o.default_dir);
}

TEST(SteeringSession, CommandsAreReadEvenWhenThePipelineFails) {
  SessionOptions o;
  o.default_dir = (std::filesystem::temp_directory_path() / fmt::format("strata_steer_fail_{}", getpid())).string();
  o.log = [](const std::string&) {};
  Session session(o);
  std::vector<double> values(27, 1.0);
  ASSERT_TRUE(session.publish(small_mesh(values, 1)));
  ASSERT_TRUE(session.post(C::Stop));
  const Status failed = session.execute(Node::parse_json(R"([{"action": "no_such_action"}])"));
  EXPECT_FALSE(failed);
  EXPECT_TRUE(session.run_state().stop);
  std::filesystem::remove_all(o.default_dir);
}

TEST(SteeringCApi, PostPollAndRunState) {
  strata_node* options = strata_node_create();
  const std::string dir = (std::filesystem::temp_directory_path() / fmt::format("strata_steer_c_{}", getpid())).string();
  ASSERT_EQ(strata_node_set_path_char8_str(options, "default_dir", dir.c_str()), STRATA_OK);
  strata_session* session = nullptr;
  ASSERT_EQ(strata_open(&session, options), STRATA_OK) << strata_last_error();
  EXPECT_EQ(strata_post_command(session, "halt"), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_post_command: command: 'halt' is not one of pause, resume, step, stop");
  ASSERT_EQ(strata_post_command(session, "pause"), STRATA_OK);
  ASSERT_EQ(strata_poll(session, 0.0), STRATA_OK) << strata_last_error();
  strata_node* state = strata_node_create();
  ASSERT_EQ(strata_run_state(session, state), STRATA_OK) << strata_last_error();
  std::int64_t paused = 0, stop = 1;
  ASSERT_EQ(strata_node_fetch_path_as_int64(state, "paused", &paused), STRATA_OK);
  ASSERT_EQ(strata_node_fetch_path_as_int64(state, "stop", &stop), STRATA_OK);
  EXPECT_EQ(paused, 1);
  EXPECT_EQ(stop, 0);
  strata_node* commands = strata_node_fetch(state, "commands");
  ASSERT_EQ(strata_node_number_of_children(commands), 1u);
  EXPECT_STREQ(strata_node_fetch_path_as_char8_str(strata_node_child(commands, 0), ""), "pause");
  EXPECT_EQ(strata_node_child(commands, 1), nullptr);
  strata_node_destroy(state);
  EXPECT_EQ(strata_close(session), STRATA_OK);
  strata_node_destroy(options);
  std::filesystem::remove_all(dir);
}

}  // namespace steering_test
}  // namespace strata::insitu
