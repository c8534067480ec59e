// strata clip IN --plane ox,oy,oz,nx,ny,nz [...] [--mode exact|element] [--inside-out] [--cells] -o OUT
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/clip.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct ClipCommand {
  FilterIo io;
  std::vector<std::string> planes;
  std::string mode = "exact";
  bool inside_out = false, cells = false;
};

}  // namespace

void add_clip_command(CLI::App& app) {
  auto o = std::make_shared<ClipCommand>();
  CLI::App* cmd = app.add_subcommand("clip", "Keep the part of a mesh on the normal side of every plane");
  add_filter_io(cmd, o->io);
  cmd->add_option("--plane", o->planes, "A plane: origin and normal, ox,oy,oz,nx,ny,nz (repeat for more)")
      ->required()
      ->take_all();
  cmd->add_option("--mode", o->mode, "exact: cut cells; element: keep whole cells by centroid")
      ->check(CLI::IsMember({"exact", "element"}))
      ->capture_default_str();
  cmd->add_flag("--inside-out", o->inside_out, "Keep the other side");
  cmd->add_flag("--cells", o->cells, "Output the kept cells (.vtu) instead of their surface");
  cmd->callback([o] {
    filters::ClipOptions options;
    for (const auto& p : o->planes) options.planes.push_back(parse_plane(p));
    options.mode = o->mode == "element" ? filters::ClipOptions::Element : filters::ClipOptions::Exact;
    options.inside_out = o->inside_out;
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::FilterReport report;
    const mesh::Mesh out = o->cells ? filters::clip_cells(input, options, &report) : filters::clip(input, options, &report);
    finish_filter(o->io, out, report);
  });
}

}  // namespace strata::cli
