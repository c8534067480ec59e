// The C API's boundary (include/strata/strata.h): how an entry point turns C++ into status.
//
// Every entry point runs its body through guard() (or guard_value() when it returns a pointer
// or a value), which is the one place that catches: the fourth error tier of STYLE.md, like
// Embree's RTC_CATCH_BEGIN/END. The exception becomes a status code —
//   c_api::InvalidArgument   STRATA_ERROR_INVALID_ARGUMENT  (a NULL handle, path or value)
//   strata::Error            STRATA_ERROR_INPUT             (bad input; the message names the path)
//   std::bad_alloc           STRATA_ERROR_OUT_OF_MEMORY
//   c_api::StatusError       its own status (a Session call's, agreed by every rank)
//   anything else            STRATA_ERROR_INTERNAL
// — and its message, prefixed with the entry point's name, becomes the thread's last error
// (a thread_local string) before the error function, if one is set, is called. A body that
// returns clears the last error. Nothing is thrown across the C boundary.
//
// A strata_node handle is the insitu::Node itself: node_of() and handle_of() convert.
// The Session's entry points (c_api_session.cpp) use the same guard.
#pragma once

#include <stdexcept>
#include <string>

#include "insitu/node.hpp"
#include "strata/strata.h"

namespace strata::insitu::c_api {

/// A C argument that cannot be used (NULL, or a stride shorter than an element).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A failure that already has its status (a Session's Status): reported with that code.
class StatusError : public std::runtime_error {
 public:
  StatusError(int status, const std::string& message) : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Throws InvalidArgument "'name' is NULL" when `pointer` is null.
inline void require(const void* pointer, const char* name) {
  if (pointer == nullptr) throw InvalidArgument(std::string(name) + " is NULL");
}

/// Sets the thread's last error to "".
void clear_last_error() noexcept;
/// Classifies the exception being handled (call only inside a catch block): stores
/// "<function>: <message>" as the last error, calls the error function, returns the status.
int fail_with_current_exception(const char* function) noexcept;

/// Runs an entry point returning a status: STRATA_OK when `body` returns.
template <class F>
int guard(const char* function, F&& body) noexcept {
  try {
    body();
    clear_last_error();
    return STRATA_OK;
  } catch (...) {
    return fail_with_current_exception(function);
  }
}

/// Runs an entry point returning a value: what `body` returns, or `on_failure`.
template <class T, class F>
T guard_value(const char* function, T on_failure, F&& body) noexcept {
  try {
    T result = body();
    clear_last_error();
    return result;
  } catch (...) {
    fail_with_current_exception(function);
    return on_failure;
  }
}

/// The node a handle is (InvalidArgument when the handle is NULL).
inline Node& node_of(strata_node* handle, const char* name = "node") {
  require(handle, name);
  return *reinterpret_cast<Node*>(handle);
}
inline const Node& node_of(const strata_node* handle, const char* name = "node") {
  require(handle, name);
  return *reinterpret_cast<const Node*>(handle);
}
inline strata_node* handle_of(Node* node) { return reinterpret_cast<strata_node*>(node); }

}  // namespace strata::insitu::c_api
