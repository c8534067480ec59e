#include "apps/strata/input_file.hpp"

#include "io/mesh_io.hpp"

namespace strata::cli {

io::ReadOptions InputFile::read_options() const {
  io::ReadOptions options;
  options.step = step;
  options.time = time;
  return options;
}

mesh::Mesh InputFile::read() const { return io::read_mesh(path, read_options()); }

CLI::Option* add_input_file(CLI::App* cmd, InputFile& input, const std::string& name, const std::string& help) {
  CLI::Option* file = cmd->add_option(name, input.path, help)->required();
  CLI::Option* step =
      cmd->add_option("--step", input.step, "Time step to read, from 0 (.pvd series, Exodus; default: the first)");
  CLI::Option* time = cmd->add_option("--time", input.time, "Read the time step nearest this time (.pvd, Exodus)");
  step->excludes(time);
  return file;
}

}  // namespace strata::cli
