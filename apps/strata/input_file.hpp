// The input file a command reads, and which time step of it: --step N (0-based) or
// --time T (the nearest step) for a file of several, a .pvd series or an Exodus file; the
// first step otherwise, as ParaView opens it. Every command declares its input through
// add_input_file, so the options read alike everywhere.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "io/read_options.hpp"
#include "mesh/mesh.hpp"

namespace strata::cli {

struct InputFile {
  std::string path;
  std::optional<std::size_t> step;
  std::optional<double> time;

  io::ReadOptions read_options() const;
  /// Reads the file (io::read_mesh) at the chosen step.
  mesh::Mesh read() const;
};

/// Adds the required positional `name` with `help`, and --step and --time, to `cmd`.
CLI::Option* add_input_file(CLI::App* cmd, InputFile& input, const std::string& name, const std::string& help);

}  // namespace strata::cli
