// The strata command-line program: one subcommand per capability.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/diagnostics.hpp"
#include "apps/strata/usage_error.hpp"
#include "core/error.hpp"
#include "core/parallel.hpp"
#include "parallel/communicator.hpp"

namespace {

/// Under mpiexec the ranks on one machine share its cores: each gets the cores it is bound
/// to, or its share (parallel::default_thread_count).
std::unique_ptr<strata::ThreadLimit> share_of_cores() {
  const int threads = strata::parallel::default_thread_count(strata::parallel::Communicator::world());
  if (threads >= static_cast<int>(std::thread::hardware_concurrency())) return nullptr;
  return std::make_unique<strata::ThreadLimit>(threads);
}

}  // namespace

int main(int argc, char** argv) {
  // MPI when launched by mpiexec (then every rank runs this same program); nothing otherwise.
  // (A build without MPI refuses to run as one of several ranks.)
  std::optional<strata::parallel::MpiSession> mpi;
  try {
    mpi.emplace(&argc, &argv);
  } catch (const strata::Error& e) {
    fmt::print(stderr, "strata: {}\n", e.what());
    return 2;
  }
  CLI::App app{"strata: in-situ parallel visualization of large simulation grids"};
  app.set_version_flag("--version", std::string(STRATA_VERSION));
  app.require_subcommand(1);
  // Worker threads (default: all cores). The limit must outlive the subcommand callbacks,
  // which run at the end of parse(); option callbacks run before them.
  std::unique_ptr<strata::ThreadLimit> thread_limit = share_of_cores();
  app.add_option_function<int>(
         "--threads",
         [&](int threads) {
           thread_limit.reset();  // limits nest (the smallest wins): drop the default first
           thread_limit = std::make_unique<strata::ThreadLimit>(threads);
         },
         "Worker threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  CLI::Option* verbose = app.add_flag_callback(
      "--verbose", [] { strata::cli::verbosity = strata::cli::Verbosity::Verbose; },
      "Also print notes (what a distributed render chose, and why)");
  app.add_flag_callback(
         "--quiet", [] { strata::cli::verbosity = strata::cli::Verbosity::Quiet; },
         "Print errors only: no warnings, no notes")
      ->excludes(verbose);
  // The global options may also follow the subcommand (`strata info f.vtu --threads 1`).
  app.fallthrough();
  strata::cli::add_info_command(app);
  strata::cli::add_generate_command(app);
  strata::cli::add_convert_command(app);
  strata::cli::add_contour_command(app);
  strata::cli::add_slice_command(app);
  strata::cli::add_boundary_command(app);
  strata::cli::add_clip_command(app);
  strata::cli::add_threshold_command(app);
  strata::cli::add_shrink_command(app);
  strata::cli::add_edges_command(app);
  strata::cli::add_quality_command(app);
  strata::cli::add_render_command(app);
  strata::cli::add_partition_command(app);
  strata::cli::add_derive_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help and --version: on stdout
    // Every usage error: one line and exit code 2, as docs/cli.md promises.
    fmt::print(stderr, "strata: {}\n", strata::cli::usage_error(app, e));
    return 2;
  } catch (const strata::Error& e) {
    // Under mpiexec an error agreed by the ranks (parallel::RemoteError) reaches every one of
    // them: each says it and exits non-zero.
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
