// strata threshold IN --field F --range lo,hi [--criterion all|any|average] [--cells] -o OUT
#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "filters/threshold.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct ThresholdCommand {
  FilterIo io;
  std::string field, range, criterion = "all";
  int component = 0;
  bool cells = false;
};

}  // namespace

void add_threshold_command(CLI::App& app) {
  auto o = std::make_shared<ThresholdCommand>();
  CLI::App* cmd = app.add_subcommand("threshold", "Cells whose field lies in a range, shown by their surface");
  add_filter_io(cmd, o->io);
  cmd->add_option("--field", o->field, "Point or cell field")->required();
  cmd->add_option("--range", o->range, "lo,hi (inclusive)")->required();
  cmd->add_option("--component", o->component, "Component of a vector field (-1: magnitude)")->capture_default_str();
  cmd->add_option("--criterion", o->criterion, "For point fields: all, any or average of a cell's points")
      ->check(CLI::IsMember({"all", "any", "average"}))
      ->capture_default_str();
  cmd->add_flag("--cells", o->cells, "Output the selected cells (.vtu) instead of their surface");
  cmd->callback([o] {
    const auto range = parse_numbers(o->range, "--range");
    if (range.size() != 2) fail("--range: '{}' needs two numbers lo,hi", o->range);
    filters::ThresholdOptions options;
    options.field = o->field;
    options.component = o->component;
    options.lo = range[0];
    options.hi = range[1];
    options.criterion = o->criterion == "any"       ? filters::ThresholdOptions::AnyPoint
                        : o->criterion == "average" ? filters::ThresholdOptions::CellAverage
                                                    : filters::ThresholdOptions::AllPoints;
    const mesh::Mesh input = io::read_mesh(o->io.input, o->io.read);
    filters::FilterReport report;
    const mesh::Mesh out =
        o->cells ? filters::threshold_cells(input, options, &report) : filters::threshold(input, options, &report);
    finish_filter(o->io, out, report);
  });
}

}  // namespace strata::cli
