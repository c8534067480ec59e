// strata boundary IN -o OUT.vtp: the faces that belong to exactly one cell.
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/boundary.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {

void add_boundary_command(CLI::App& app) {
  auto o = std::make_shared<FilterIo>();
  CLI::App* cmd = app.add_subcommand("boundary", "The boundary surface: faces used by exactly one cell, outward");
  add_filter_io(cmd, *o);
  cmd->callback([o] {
    const mesh::Mesh input = io::read_mesh(o->input, o->read);
    filters::FilterReport report;
    finish_filter(*o, filters::boundary(input, {}, &report), report);
  });
}

}  // namespace strata::cli
