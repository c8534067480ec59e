// strata contour IN --field F --values a,b,c [--index kd|interval|none] -o OUT.vtp
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "core/timer.hpp"
#include "filters/contour.hpp"
#include "filters/span_index.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct ContourCommand {
  FilterIo io;
  std::string field, values, index = "none";
  std::vector<std::string> carry = {"*"};
  int component = 0;
  bool no_normals = false;
};

}  // namespace

void add_contour_command(CLI::App& app) {
  auto o = std::make_shared<ContourCommand>();
  CLI::App* cmd = app.add_subcommand("contour", "Isosurfaces of a point field for one or several values");
  add_filter_io(cmd, o->io);
  cmd->add_option("--field", o->field, "Point field to contour")->required();
  cmd->add_option("--values", o->values, "Isovalues, comma-separated")->required();
  cmd->add_option("--component", o->component, "Component of a vector field")->capture_default_str();
  cmd->add_option("--index", o->index, "Span-space index: kd (kd-tree), interval (interval tree) or none (full scan)")
      ->check(CLI::IsMember({"kd", "interval", "none"}))
      ->capture_default_str();
  add_carry_option(cmd, o->carry);
  cmd->add_flag("--no-normals", o->no_normals, "Do not compute vertex normals");
  cmd->callback([o] {
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::ContourOptions options;
    options.field = o->field;
    options.values = parse_numbers(o->values, "--values");
    options.component = o->component;
    options.carry = carry_names(o->carry);
    options.normals = !o->no_normals;
    filters::FilterReport report;
    if (o->index == "none") {
      finish_filter(o->io, filters::contour(input, options, &report), report);
      return;
    }
    // The index is built once per field and timestep; its build time is reported apart
    // from the contour's own time.
    Stopwatch build_clock;
    const auto index = filters::SpanIndex::build(input, o->field, *filters::span_index_kind_from_name(o->index),
                                                 true, o->component);
    const double build_seconds = build_clock.seconds();
    const mesh::Mesh out = filters::contour(input, options, &report, &index);
    if (!o->io.json) fmt::print("index ({}) built in {:.4f} s\n", o->index, build_seconds);
    finish_filter(o->io, out, report);
  });
}

}  // namespace strata::cli
