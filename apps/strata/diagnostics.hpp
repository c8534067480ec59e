// What the strata program says on stderr besides its errors: warnings ("strata: warning: ...",
// silenced by --quiet) and notes (plain lines, printed only with --verbose). Errors are not
// here: main prints them, one "strata: ..." line each, whatever the verbosity.
#pragma once

#include <cstdio>
#include <string_view>

#include <fmt/format.h>

namespace strata::cli {

enum class Verbosity { Quiet, Normal, Verbose };

/// Set once by the global --quiet / --verbose flags, before any subcommand runs.
inline Verbosity verbosity = Verbosity::Normal;

inline void warning(std::string_view text) {
  if (verbosity != Verbosity::Quiet) fmt::print(stderr, "strata: warning: {}\n", text);
}

inline void note(std::string_view text) {
  if (verbosity == Verbosity::Verbose) fmt::print(stderr, "{}\n", text);
}

}  // namespace strata::cli
