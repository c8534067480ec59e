// strata convert IN OUT: between the mesh formats strata reads and writes.
#include "apps/strata/commands.hpp"
#include "apps/strata/write_options.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  WriteOptions write;
};

}  // namespace

void add_convert_command(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd = app.add_subcommand("convert", "Convert a mesh between formats (.vtu/.vtk/.msh to .vtu/.vtp)");
  cmd->add_option("input", o->input, "Input mesh (.vtu, .vtk, .msh)")->required();
  cmd->add_option("output", o->output, "Output mesh (.vtu, .vtp)")->required();
  add_write_options(cmd, o->write);
  cmd->callback([o] { io::write_mesh(io::read_mesh(o->input), o->output, o->write.resolve()); });
}

}  // namespace strata::cli
