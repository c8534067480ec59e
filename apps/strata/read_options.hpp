// The input options shared by commands that read meshes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "io/read_options.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::cli {

/// Adds `name` (a flag: every set) and `name=A,B` (the sets of these ids or names) to `cmd`.
inline void add_set_option(CLI::App* cmd, const std::string& name, std::optional<std::vector<std::string>>& target,
                           const std::string& help) {
  auto values = std::make_shared<std::vector<std::string>>();  // (CLI11 writes here; `each` keeps it)
  auto all = std::make_shared<bool>(false);
  cmd->add_flag(name + "{*}", *values, help)->delimiter(',')->each([values, all, &target](const std::string& value) {
    if (!target) target.emplace();
    if (*all) return;
    if (value == "*") {
      *all = true;
      target->clear();
      return;
    }
    target->push_back(value);
  });
}

/// Adds --subdivision N (how finely quadratic and Lagrange cells are tessellated, 0-4) and --step N /
/// --time T (which time step of a .pvd series or an Exodus file is read; the first by
/// default, as ParaView opens them) and --node-sets / --side-sets (Exodus' sets as cells of
/// their own) to `cmd` (io::ReadOptions).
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
  add_set_option(cmd, "--node-sets", o.node_sets,
                 "Exodus: read the node sets as vertex cells (--node-sets=ID,NAME,...: those sets only)");
  add_set_option(cmd, "--side-sets", o.side_sets,
                 "Exodus: read the side sets as the faces or edges they name (--side-sets=ID,NAME,...: those only)");
}

}  // namespace strata::cli
