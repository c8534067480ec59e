// The strata command-line program: one subcommand per capability.
#include <cstdio>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/strata/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"strata: in-situ parallel visualization of large simulation grids"};
  app.set_version_flag("--version", std::string(STRATA_VERSION));
  app.require_subcommand(1);
  strata::cli::add_info_command(app);
  strata::cli::add_generate_command(app);
  strata::cli::add_convert_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const strata::Error& e) {
    fmt::print(stderr, "strata: {}\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "strata: out of memory\n");
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "strata: {}\n", e.what());
    return 2;
  }
  return 0;
}
