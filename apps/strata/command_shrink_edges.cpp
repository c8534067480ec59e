// strata shrink IN [--factor F] -o OUT and strata edges IN [--mode all|boundary|feature] -o OUT
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/edges.hpp"
#include "filters/shrink.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct ShrinkCommand {
  FilterIo io;
  double factor = 0.5;
};

struct EdgesCommand {
  FilterIo io;
  std::string mode = "all";
  double angle = 30;
};

}  // namespace

void add_shrink_command(CLI::App& app) {
  auto o = std::make_shared<ShrinkCommand>();
  CLI::App* cmd = app.add_subcommand("shrink", "Every cell scaled toward its centroid, as triangles");
  add_filter_io(cmd, o->io);
  cmd->add_option("--factor", o->factor, "Scale factor in (0, 1]")->capture_default_str();
  cmd->callback([o] {
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::FilterReport report;
    finish_filter(o->io, filters::shrink(input, {o->factor}, &report), report);
  });
}

void add_edges_command(CLI::App& app) {
  auto o = std::make_shared<EdgesCommand>();
  CLI::App* cmd = app.add_subcommand("edges", "Unique edges as lines: all, on the boundary, or feature edges");
  add_filter_io(cmd, o->io);
  cmd->add_option("--mode", o->mode, "all, boundary or feature")
      ->check(CLI::IsMember({"all", "boundary", "feature"}))
      ->capture_default_str();
  cmd->add_option("--feature-angle", o->angle, "Dihedral angle (degrees) above which an edge is a feature")
      ->capture_default_str();
  cmd->callback([o] {
    filters::EdgesOptions options;
    options.mode = o->mode == "boundary"  ? filters::EdgesOptions::Boundary
                   : o->mode == "feature" ? filters::EdgesOptions::Feature
                                          : filters::EdgesOptions::All;
    options.feature_angle = o->angle;
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::FilterReport report;
    finish_filter(o->io, filters::edges(input, options, &report), report);
  });
}

}  // namespace strata::cli
