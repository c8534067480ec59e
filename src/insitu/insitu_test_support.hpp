// Helpers the in-situ layer's unit tests share.
#pragma once

#include <string>

#include "core/error.hpp"

namespace strata::insitu::testing {

/// The message `f` throws as strata::Error, or "" when it does not throw.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace strata::insitu::testing
