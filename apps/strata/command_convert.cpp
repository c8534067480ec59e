// strata convert IN OUT [--json]: between the mesh formats strata reads and writes. An OUT
// ending .pvd writes a series: each step (--all-steps: every one) as OUT/OUT_NNNNNN.vtu, and
// the .pvd index that lists them with their times.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/read_options.hpp"
#include "apps/strata/write_options.hpp"
#include "core/timer.hpp"
#include "filters/cell_subset.hpp"
#include "io/mesh_io.hpp"
#include "insitu/extracts.hpp"
#include "io/pvtu.hpp"

namespace strata::cli {
namespace {

struct ConvertOptions {
  std::string input, output;
  int pieces = 1;
  bool json = false;
  bool all_steps = false;
  WriteOptions write;
  io::ReadOptions read;
};

// The cells cut into `count` runs of consecutive cells, as equal as they can be (more pieces
// than cells gives empty ones). A plain split for tests and quick looks, not a partition:
// `strata partition` makes a real decomposition.
std::vector<mesh::Mesh> split_cells(const mesh::Mesh& m, int count) {
  const std::size_t n = m.cell_count(), k = static_cast<std::size_t>(count);
  std::vector<mesh::Mesh> pieces;
  std::vector<std::uint8_t> keep(n);
  for (std::size_t i = 0; i < k; ++i) {
    std::fill(keep.begin(), keep.end(), std::uint8_t{0});
    std::fill(keep.begin() + static_cast<std::ptrdiff_t>(n * i / k),
              keep.begin() + static_cast<std::ptrdiff_t>(n * (i + 1) / k), std::uint8_t{1});
    mesh::Mesh piece = filters::extract_cells(m, keep);
    for (const auto& field : m.fields().all())
      if (field.association == mesh::Association::Global) piece.add_field(field);
    pieces.push_back(std::move(piece));
  }
  return pieces;
}

// The steps of `o.input` as a series: one .vtu per step in a folder named for the .pvd, and
// the .pvd (insitu's writer, as the in-situ extracts write theirs) with each step's time.
// Returns the cells and points of the steps together, and the steps written.
struct SeriesWritten {
  std::size_t cells = 0, points = 0, steps = 0;
};

SeriesWritten write_series(const ConvertOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<double> times = io::read_times(o.input);
  std::vector<std::size_t> steps;
  if (o.all_steps) {
    for (std::size_t i = 0; i < std::max<std::size_t>(times.size(), 1); ++i) steps.push_back(i);
  } else {
    steps.push_back(io::select_time_step(o.input, times, o.read));
  }
  const fs::path pvd(o.output);
  const std::string stem = pvd.stem().string();
  const fs::path folder = pvd.parent_path() / stem;
  fs::create_directories(folder);
  std::vector<std::pair<double, std::string>> index;
  SeriesWritten written;
  for (std::size_t step : steps) {
    io::ReadOptions read = o.read;
    read.step = step;
    read.time.reset();
    const mesh::Mesh m = io::read_mesh(o.input, read);
    const std::string name = fmt::format("{}_{:06d}.vtu", stem, step);
    io::write_mesh(m, (folder / name).string(), o.write.resolve());
    index.emplace_back(times.empty() ? 0.0 : times[step], stem + "/" + name);
    written.cells += m.cell_count();
    written.points += m.point_count();
    ++written.steps;
  }
  std::ofstream out(o.output, std::ios::binary | std::ios::trunc);
  out << insitu::pvd_text(index);
  if (!out) fail("{}: cannot write the series index", o.output);
  return written;
}

void convert(const ConvertOptions& o) {
  std::string ext = std::filesystem::path(o.output).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  const bool pvtu = ext == ".pvtu";
  if (o.pieces != 1 && !pvtu) fail("--pieces {}: only a .pvtu output has pieces, not {}", o.pieces, o.output);
  if (o.all_steps && ext != ".pvd") fail("--all-steps writes a series: the output must be a .pvd, not {}", o.output);
  if (ext == ".pvd") {
    const Stopwatch clock;
    const SeriesWritten series = write_series(o);
    if (o.json)
      fmt::print("{}\n", nlohmann::json{{"cells", series.cells},
                                         {"points", series.points},
                                         {"steps", series.steps},
                                         {"total_s", clock.seconds()}}
                              .dump());
    return;
  }
  const Stopwatch total;
  const mesh::Mesh input = io::read_mesh(o.input, o.read);
  const double read_s = total.seconds();
  const Stopwatch write_clock;
  if (o.pieces == 1) io::write_mesh(input, o.output, o.write.resolve());
  else io::write_pvtu(split_cells(input, o.pieces), o.output, o.write.resolve());
  const double write_s = write_clock.seconds();
  if (!o.json) return;
  const nlohmann::json j = {{"cells", input.cell_count()},      {"points", input.point_count()},
                            {"bytes", written_bytes(o.output)}, {"read_s", read_s},
                            {"write_s", write_s},               {"total_s", total.seconds()}};
  fmt::print("{}\n", j.dump());
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* cmd =
      app.add_subcommand("convert", "Convert a mesh between formats (any format strata reads to .vtu/.pvtu/.vtp, "
                                    "or a .pvd series of .vtu files)");
  cmd->add_option("input", o->input, "Input mesh (.vtu, .pvtu, .vtp, .vtk, .msh)")->required();
  cmd->add_option("output", o->output, "Output mesh (.vtu, .pvtu, .vtp; .pvd: a series, OUT/OUT_NNNNNN.vtu per step)")
      ->required();
  cmd->add_flag("--all-steps", o->all_steps,
                "Write every time step of the input (Exodus, .pvd) into the .pvd series, not only --step's");
  cmd->add_option("--pieces", o->pieces,
                  "Pieces of a .pvtu output: runs of consecutive cells (points as Float32); 1 keeps the mesh as it is")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  add_write_options(cmd, o->write);
  add_read_options(cmd, o->read);
  cmd->add_flag("--json", o->json, "Print one JSON object: cells, points, bytes written, times");
  cmd->callback([o] { convert(*o); });
}

}  // namespace strata::cli
