// The C API's session half (include/strata/strata.h): strata_open, strata_publish,
// strata_execute, strata_close over insitu::Session. A strata_session handle is the
// Session itself. Whatever the options' exception policy, nothing is thrown across the C
// boundary: a failed call returns the status every rank agreed on (and, with "catch", the
// Session has logged its one line on rank 0).
#include "insitu/c_api.hpp"
#include "insitu/session.hpp"

namespace strata::insitu::c_api {
namespace {

Session& session_of(strata_session* handle) {
  require(handle, "session");
  return *reinterpret_cast<Session*>(handle);
}

void check(const Status& status) {
  if (!status) throw StatusError(status.code, status.message);
}

}  // namespace

extern "C" {

int strata_open(strata_session** session, const strata_node* options) {
  if (session != nullptr) *session = nullptr;
  return guard("strata_open", [&] {
    require(session, "session");
    static const Node no_options;
    const SessionOptions parsed = SessionOptions::from_node(options ? node_of(options, "options") : no_options);
    *session = reinterpret_cast<strata_session*>(new Session(parsed));
  });
}

int strata_publish(strata_session* session, const strata_node* mesh) {
  return guard("strata_publish", [&] { check(session_of(session).publish(node_of(mesh, "mesh"))); });
}

int strata_execute(strata_session* session, const strata_node* actions) {
  return guard("strata_execute", [&] {
    static const Node none;
    check(session_of(session).execute(actions ? node_of(actions, "actions") : none));
  });
}

int strata_close(strata_session* session) {
  return guard("strata_close", [&] {
    if (session == nullptr) return;
    std::unique_ptr<Session> owned(reinterpret_cast<Session*>(session));
    check(owned->close());
  });
}

int strata_post_command(strata_session* session, const char* command) {
  return guard("strata_post_command", [&] {
    require(command, "command");
    check(session_of(session).post(kSteeringCommandNames.parse(command, "command")));
  });
}

int strata_poll(strata_session* session, double timeout_s) {
  return guard("strata_poll", [&] { check(session_of(session).poll(timeout_s)); });
}

int strata_run_state(strata_session* session, strata_node* state) {
  return guard("strata_run_state", [&] {
    const Session& s = session_of(session);
    Node& out = node_of(state, "state");
    out["paused"].set(std::int64_t{s.run_state().paused});
    out["stop"].set(std::int64_t{s.run_state().stop});
    Node& list = out["commands"];
    list.set_list();
    for (const std::string& c : s.last_step().commands) list.append().set(c);
  });
}

}  // extern "C"

}  // namespace strata::insitu::c_api
