// Commands that derive fields or move points, keeping the cells:
//   strata cell-to-point IN [--fields a,b] [--keep] -o OUT.vtu
//   strata point-to-cell IN [--fields a,b] [--keep] -o OUT.vtu
//   strata warp IN --vector F [--scale S] -o OUT.vtu
//   strata calculator IN -e E [-e E2 -e E3] [--result NAME] [--cells] -o OUT.vtu
//   strata glyph IN --vector F [--scale S] [--max N] [--fixed-length] -o OUT.vtp
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/calculator.hpp"
#include "filters/glyph.hpp"
#include "filters/recenter.hpp"
#include "filters/warp.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct RecenterCommand {
  FilterIo io;
  std::vector<std::string> fields = {"*"};
  bool keep = false;
};

struct WarpCommand {
  FilterIo io;
  filters::WarpOptions options;
};

struct GlyphCommand {
  FilterIo io;
  filters::GlyphOptions options;
  bool fixed = false;
};

struct CalculatorCommand {
  FilterIo io;
  filters::CalculatorOptions options;
  bool cells = false;
};

// Reads the input, runs `filter(input, report)` on it and reports, as every filter command does.
template <class Filter>
void run_filter(const FilterIo& io, Filter&& filter) {
  const mesh::Mesh input = io::read_mesh(io.input, io.read);
  filters::FilterReport report;
  finish_filter(io, filter(input, &report), report);
}

void add_recenter(CLI::App& app, const std::string& name, const std::string& help, mesh::Association from) {
  auto o = std::make_shared<RecenterCommand>();
  CLI::App* cmd = app.add_subcommand(name, help);
  add_filter_io(cmd, o->io);
  cmd->add_option("--fields", o->fields, "Fields to recenter, comma-separated ('*': all)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_flag("--keep", o->keep, "Keep the fields as they were too (ParaView's Pass Cell/Point Data)");
  cmd->callback([o, from] {
    const filters::RecenterOptions options{o->fields, o->keep};
    run_filter(o->io, [&](const mesh::Mesh& input, filters::FilterReport* report) {
      return from == mesh::Association::Cell ? filters::cell_to_point(input, options, report)
                                             : filters::point_to_cell(input, options, report);
    });
  });
}

}  // namespace

void add_derive_commands(CLI::App& app) {
  add_recenter(app, "cell-to-point", "Cell fields averaged to the points (ParaView's Cell Data to Point Data)",
               mesh::Association::Cell);
  add_recenter(app, "point-to-cell", "Point fields averaged over each cell (ParaView's Point Data to Cell Data)",
               mesh::Association::Point);

  auto w = std::make_shared<WarpCommand>();
  CLI::App* warp = app.add_subcommand("warp", "Points moved by a vector field times a scale (Warp By Vector)");
  add_filter_io(warp, w->io);
  warp->add_option("--vector", w->options.vector, "Point field of 2 or 3 components")->required();
  warp->add_option("--scale", w->options.scale, "Scale factor")->capture_default_str();
  warp->callback([w] {
    run_filter(w->io, [&](const mesh::Mesh& input, auto* report) {
      return filters::warp_by_vector(input, w->options, report);
    });
  });

  auto g = std::make_shared<GlyphCommand>();
  CLI::App* glyph = app.add_subcommand("glyph", "Arrows along a vector field at a subsample of the points");
  add_filter_io(glyph, g->io);
  glyph->add_option("--vector", g->options.vector, "Point field of 2 or 3 components")->required();
  glyph->add_option("--scale", g->options.scale, "Arrow length per unit of the vector")->capture_default_str();
  glyph->add_option("--max", g->options.max_glyphs, "At most this many arrows (every Nth point)")
      ->capture_default_str();
  glyph->add_flag("--fixed-length", g->fixed, "Every arrow --scale long, whatever the vector's length");
  glyph->callback([g] {
    g->options.scale_by_magnitude = !g->fixed;
    run_filter(g->io,
               [&](const mesh::Mesh& input, auto* report) { return filters::glyphs(input, g->options, report); });
  });

  auto c = std::make_shared<CalculatorCommand>();
  CLI::App* calc = app.add_subcommand("calculator", "A new field from an expression over fields and coordinates");
  add_filter_io(calc, c->io);
  calc->add_option("-e,--expression", c->options.expressions,
                   "e.g. 'sqrt(coordsX^2 + coordsY^2)', 'mag(velocity)', 'max(T, 0.5) * 2'; repeat for a vector's "
                   "components")
      ->required()
      ->take_all();
  calc->add_option("--result", c->options.result, "Name of the new field")->capture_default_str();
  calc->add_flag("--cells", c->cells, "Over cell fields (coordsX/Y/Z: cell centres), giving a cell field");
  calc->callback([c] {
    if (c->cells) c->options.association = mesh::Association::Cell;
    run_filter(c->io,
               [&](const mesh::Mesh& input, auto* report) { return filters::calculate(input, c->options, report); });
  });
}

}  // namespace strata::cli
