// The C API's boundary: the thread's last error, the error function, status names, and the
// one place where exceptions become status codes (c_api.hpp says which becomes which).
#include "insitu/c_api.hpp"

#include <exception>
#include <mutex>
#include <new>
#include <string_view>

#include "core/error.hpp"

namespace strata::insitu::c_api {
namespace {

// The message of the thread's latest failure; `last_error_fallback` stands in when even
// storing the message ran out of memory.
thread_local std::string last_error_message;
thread_local const char* last_error_fallback = nullptr;

struct ErrorFunction {
  strata_error_function function = nullptr;
  void* user_data = nullptr;
};
std::mutex error_function_mutex;
ErrorFunction error_function;

void store_last_error(const char* function, std::string_view message) noexcept {
  try {
    last_error_message.assign(function).append(": ").append(message);
    last_error_fallback = nullptr;
  } catch (...) {
    last_error_message.clear();
    last_error_fallback = "out of memory (while storing an error message)";
  }
}

ErrorFunction current_error_function() noexcept {
  try {
    const std::lock_guard lock(error_function_mutex);
    return error_function;
  } catch (...) {  // (std::mutex::lock may throw std::system_error)
    return {};
  }
}

}  // namespace

void clear_last_error() noexcept {
  last_error_message.clear();
  last_error_fallback = nullptr;
}

int fail_with_current_exception(const char* function) noexcept {
  int status = STRATA_ERROR_INTERNAL;
  try {
    throw;
  } catch (const InvalidArgument& e) {
    status = STRATA_ERROR_INVALID_ARGUMENT;
    store_last_error(function, e.what());
  } catch (const StatusError& e) {
    status = e.status();
    store_last_error(function, e.what());
  } catch (const Error& e) {
    status = STRATA_ERROR_INPUT;
    store_last_error(function, e.what());
  } catch (const std::bad_alloc&) {
    status = STRATA_ERROR_OUT_OF_MEMORY;
    store_last_error(function, "out of memory");
  } catch (const std::exception& e) {
    store_last_error(function, e.what());
  } catch (...) {
    store_last_error(function, "unknown exception");
  }
  const ErrorFunction handler = current_error_function();
  if (handler.function != nullptr) {
    try {
      handler.function(handler.user_data, status, strata_last_error());
    } catch (...) {  // a C++ error function that throws anyway: the exception stops here
    }
  }
  return status;
}

// (C linkage: the same functions as the header's, though declared in this namespace.)
extern "C" {

const char* strata_last_error(void) {
  return last_error_fallback != nullptr ? last_error_fallback : last_error_message.c_str();
}

const char* strata_status_string(int status) {
  switch (status) {
    case STRATA_OK:
      return "STRATA_OK";
    case STRATA_ERROR_INVALID_ARGUMENT:
      return "STRATA_ERROR_INVALID_ARGUMENT";
    case STRATA_ERROR_INPUT:
      return "STRATA_ERROR_INPUT";
    case STRATA_ERROR_OUT_OF_MEMORY:
      return "STRATA_ERROR_OUT_OF_MEMORY";
    case STRATA_ERROR_INTERNAL:
      return "STRATA_ERROR_INTERNAL";
    default:
      return "unknown status";
  }
}

void strata_set_error_function(strata_error_function function, void* user_data) {
  try {
    const std::lock_guard lock(error_function_mutex);
    error_function = {function, user_data};
  } catch (...) {  // (std::mutex::lock may throw std::system_error; the old function stays)
  }
}

}  // extern "C"

}  // namespace strata::insitu::c_api
