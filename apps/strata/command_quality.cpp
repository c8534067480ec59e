// strata quality IN [--metric m1,m2] [--histogram] [--bins N] [-o OUT.vtu] [--json]
#include <algorithm>

#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/read_options.hpp"
#include "apps/strata/write_options.hpp"
#include "core/timer.hpp"
#include "filters/quality.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct QualityCommand {
  std::string input, output;
  std::vector<std::string> metrics;
  bool histogram = false, json = false;
  int bins = 20;
  WriteOptions write;
  io::ReadOptions read;
};

/// The times of the command's stages: read_s, filter_s, write_s, total_s.
struct QualityTimes {
  double read_s = 0, filter_s = 0, write_s = 0, total_s = 0;
};

nlohmann::json to_json(const filters::QualityResult& result, const QualityTimes& t, bool with_histogram) {
  nlohmann::json metrics = nlohmann::json::array();
  for (const auto& m : result.metrics) {
    nlohmann::json j = {{"name", m.name}, {"cells", m.cells}, {"min", m.min}, {"max", m.max}, {"mean", m.mean}};
    if (with_histogram)
      j["histogram"] = {{"lo", m.histogram.lo}, {"hi", m.histogram.hi}, {"counts", m.histogram.counts}};
    metrics.push_back(j);
  }
  return {{"cells", result.mesh.cell_count()}, {"points", result.mesh.point_count()}, {"metrics", metrics},
          {"read_s", t.read_s}, {"filter_s", t.filter_s}, {"write_s", t.write_s}, {"total_s", t.total_s}};
}

void print_text(const filters::QualityResult& result, bool with_histogram) {
  for (const auto& m : result.metrics) {
    fmt::print("{:<20} cells {:>9}  min {:<12.6g} max {:<12.6g} mean {:.6g}\n", m.name, m.cells, m.min, m.max, m.mean);
    if (!with_histogram) continue;
    const std::size_t peak = *std::max_element(m.histogram.counts.begin(), m.histogram.counts.end());
    const double width = (m.histogram.hi - m.histogram.lo) / static_cast<double>(m.histogram.counts.size());
    for (std::size_t b = 0; b < m.histogram.counts.size(); ++b) {
      const std::size_t n = m.histogram.counts[b];
      const int bar = peak ? static_cast<int>(40.0 * static_cast<double>(n) / static_cast<double>(peak)) : 0;
      fmt::print("  [{:>11.5g}, {:>11.5g}) {:>9} {}\n", m.histogram.lo + b * width, m.histogram.lo + (b + 1) * width,
                 n, std::string(static_cast<std::size_t>(bar), '#'));
    }
  }
}

}  // namespace

void add_quality_command(CLI::App& app) {
  auto o = std::make_shared<QualityCommand>();
  CLI::App* cmd = app.add_subcommand("quality", "Per-cell element quality with histograms, to find bad elements");
  cmd->add_option("input", o->input, "Input mesh (.vtu, .vtk, .msh)")->required();
  add_read_options(cmd, o->read);
  cmd->add_option("--metric", o->metrics, "Metrics (default all): volume, aspect_ratio, scaled_jacobian, min_dihedral_angle")
      ->delimiter(',');
  cmd->add_flag("--histogram", o->histogram, "Print a histogram of each metric");
  cmd->add_option("--bins", o->bins, "Histogram bins")->capture_default_str()->check(CLI::Range(1, 10000));
  cmd->add_option("-o,--output", o->output, "Write the mesh with one cell field per metric (.vtu)");
  cmd->add_flag("--json", o->json, "Print one JSON object");
  add_write_options(cmd, o->write);
  cmd->callback([o] {
    const Stopwatch total;
    QualityTimes times;
    const mesh::Mesh input = io::read_mesh(o->input, o->read);
    times.read_s = total.seconds();
    filters::QualityOptions options;
    options.metrics = o->metrics;
    options.bins = o->bins;
    filters::FilterReport report;
    const filters::QualityResult result = filters::quality(input, options, &report);
    times.filter_s = report.seconds;
    const Stopwatch write_clock;
    if (!o->output.empty()) io::write_mesh(result.mesh, o->output, o->write.resolve());
    times.write_s = write_clock.seconds();
    times.total_s = total.seconds();
    if (o->json) fmt::print("{}\n", to_json(result, times, o->histogram).dump());
    else print_text(result, o->histogram);
  });
}

}  // namespace strata::cli
