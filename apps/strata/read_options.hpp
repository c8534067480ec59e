// The input options shared by commands that read meshes.
#pragma once

#include <CLI/CLI.hpp>

#include "io/read_options.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::cli {

/// Adds --subdivision N (how finely quadratic and Lagrange cells are tessellated, 0-4) and --step N /
/// --time T (which time step of a .pvd series or an Exodus file is read; the first by
/// default, as ParaView opens them) to `cmd` (io::ReadOptions).
inline void add_read_options(CLI::App* cmd, io::ReadOptions& o) {
  cmd->add_option("--subdivision", o.subdivision,
                  "Nonlinear subdivision level of quadratic and Lagrange cells, as ParaView's: 0 (their corners), 1 "
                  "(the linear cells between their nodes), up to 4 (each level halves those again)")
      ->check(CLI::Range(0, mesh::kMaxSubdivision))
      ->capture_default_str();
  CLI::Option* step =
      cmd->add_option("--step", o.step, "Time step to read, from 0 (.pvd series, Exodus; default: the first)");
  CLI::Option* time = cmd->add_option("--time", o.time, "Read the time step nearest this time (.pvd, Exodus)");
  step->excludes(time);
}

}  // namespace strata::cli
