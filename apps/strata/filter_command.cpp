#include "apps/strata/filter_command.hpp"

#include "apps/strata/diagnostics.hpp"

#include <charconv>

#include <nlohmann/json.hpp>

#include "filters/measure.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {

void add_filter_io(CLI::App* cmd, FilterIo& io) {
  cmd->add_option("input", io.input, "Input mesh (.vtu, .vtk, .msh)")->required();
  cmd->add_option("-o,--output", io.output, "Output file (.vtp, or .vtu)");
  cmd->add_flag("--json", io.json, "Print one JSON object with the output's size and the filter's time");
  add_write_options(cmd, io.write);
  add_read_options(cmd, io.read);
}

void add_carry_option(CLI::App* cmd, std::vector<std::string>& carry) {
  cmd->add_option("--carry", carry,
                  "Fields the output carries, comma-separated: '*' (every point and cell field) or 'none'")
      ->delimiter(',')
      ->capture_default_str();
}

std::vector<std::string> carry_names(const std::vector<std::string>& given) {
  if (given.size() == 1 && given[0] == "none") return {};
  return given;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    double value = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), value);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size())
      fail("{}: '{}' is not a number (expected a comma-separated list such as 0.2,0.5)", what, item);
    out.push_back(value);
    start = comma + 1;
  }
  return out;
}

void finish_filter(const FilterIo& io, const mesh::Mesh& output, const filters::FilterReport& report) {
  for (const auto& w : report.warnings) warning(w);
  Stopwatch write_clock;
  if (!io.output.empty()) io::write_mesh(output, io.output, io.write.resolve());
  const double write_s = write_clock.seconds();
  const int dimension = output.dimension();
  nlohmann::json j;
  j["cells"] = output.cell_count();
  j["points"] = output.point_count();
  if (dimension == 1) {
    j["lines"] = output.cell_count();
    j["length"] = filters::total_length(output);
  } else if (dimension != 3) {  // (an empty output too)
    j["triangles"] = output.cell_count();
    j["area"] = filters::surface_area(output);
  }
  j["cells_visited"] = report.cells_visited;
  j["filter_s"] = report.seconds;
  j["write_s"] = write_s;
  j["total_s"] = io.clock.seconds();
  if (io.json) {
    fmt::print("{}\n", j.dump());
    return;
  }
  if (dimension == 1)
    fmt::print("{} lines, {} points, length {:.6g}", output.cell_count(), output.point_count(), j["length"].get<double>());
  else if (dimension != 3)
    fmt::print("{} triangles, {} points, area {:.6g}", output.cell_count(), output.point_count(), j["area"].get<double>());
  else
    fmt::print("{} cells, {} points", output.cell_count(), output.point_count());
  fmt::print(" in {:.4f} s{}\n", report.seconds, io.output.empty() ? "" : " -> " + io.output);
}

}  // namespace strata::cli
