// Subcommands of the strata program. Each registers itself on the CLI11 app; its callback
// does the work and throws strata::Error on bad input (main turns that into exit code 2).
#pragma once

#include <CLI/CLI.hpp>

namespace strata::cli {

void add_info_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_convert_command(CLI::App& app);

}  // namespace strata::cli
