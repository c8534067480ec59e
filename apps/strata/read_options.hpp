// The input options shared by commands that read meshes.
#pragma once

#include <CLI/CLI.hpp>

#include "io/read_options.hpp"

namespace strata::cli {

/// Adds --subdivision N: how finely quadratic cells are tessellated (io::ReadOptions).
inline void add_read_options(CLI::App* cmd, io::ReadOptions& o) {
  cmd->add_option("--subdivision", o.subdivision,
                  "Nonlinear subdivision level of quadratic cells, as ParaView's: 0 (their corners) or 1 (the "
                  "linear cells between their nodes)")
      ->check(CLI::Range(0, 1))
      ->capture_default_str();
}

}  // namespace strata::cli
