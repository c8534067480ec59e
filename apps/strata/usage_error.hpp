// A CLI11 parse error as the one line docs/cli.md promises: "strata: ..." (exit code 2), naming
// the command it happened in and, for a misspelt command or option, the nearest one.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace strata::cli {

/// The line (without "strata: ") that says what was wrong with the command line `app` parsed.
std::string usage_error(const CLI::App& app, const CLI::Error& error);

}  // namespace strata::cli
