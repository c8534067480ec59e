// strata slice IN --plane ox,oy,oz,nx,ny,nz [--plane ...] -o OUT.vtp
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/slice.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct SliceCommand {
  FilterIo io;
  std::vector<std::string> planes;
  std::vector<std::string> carry = {"*"};
};

}  // namespace

filters::Plane parse_plane(const std::string& text) {
  const auto v = parse_numbers(text, "--plane");
  if (v.size() != 6) fail("--plane: '{}' needs 6 numbers ox,oy,oz,nx,ny,nz, not {}", text, v.size());
  return filters::Plane{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}}.unit();
}

void add_slice_command(CLI::App& app) {
  auto o = std::make_shared<SliceCommand>();
  CLI::App* cmd = app.add_subcommand("slice", "Cut a mesh by one or several planes, carrying its point and cell fields");
  add_filter_io(cmd, o->io);
  cmd->add_option("--plane", o->planes, "A plane: origin and normal, ox,oy,oz,nx,ny,nz (repeat for more)")
      ->required()
      ->take_all();
  add_carry_option(cmd, o->carry);
  cmd->callback([o] {
    filters::SliceOptions options;
    for (const auto& p : o->planes) options.planes.push_back(parse_plane(p));
    options.carry = carry_names(o->carry);
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::FilterReport report;
    finish_filter(o->io, filters::slice(input, options, &report), report);
  });
}

}  // namespace strata::cli
