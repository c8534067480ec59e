// bench_contour FILE FIELD [RUNS]: strata's contour (one and three values), slice and
// boundary on a mesh file; prints one JSON line per case. bench/contour runs the VTK
// peers on the same file in the same invocation and reports the ratios.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "filters/boundary.hpp"
#include "filters/contour.hpp"
#include "filters/slice.hpp"
#include "io/mesh_io.hpp"

namespace {

using namespace strata;

void emit(const std::string& name, const std::string& file, const bench::Timing& t, const mesh::Mesh& out,
          std::size_t cells) {
  nlohmann::json j = {{"bench", "contour"}, {"case", name},         {"file", file},
                      {"cells", cells},     {"strata_s", t.median}, {"strata_min_s", t.min},
                      {"triangles", out.cell_count()}, {"points", out.point_count()}};
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: bench_contour FILE FIELD [RUNS]\n");
    return argc < 3 ? 2 : 0;
  }
  const std::string file = argv[1], field = argv[2];
  const int runs = argc > 3 ? std::stoi(argv[3]) : 5;
  const mesh::Mesh input = io::read_mesh(file);
  const std::size_t cells = input.cell_count();
  mesh::Mesh out;

  for (const auto& values : {std::vector<double>{0.43}, std::vector<double>{0.20, 0.43, 0.66}}) {
    filters::ContourOptions o;
    o.field = field;
    o.values = values;
    o.carry = {};
    const auto t = bench::time_runs(runs, [&] { out = filters::contour(input, o); });
    emit(fmt::format("contour {} value{}", values.size(), values.size() > 1 ? "s" : ""), file, t, out, cells);
  }
  filters::SliceOptions s;
  s.planes = {{{0.5, 0.5, 0.5}, {0.3, 0.4, 0.866}}};
  const auto ts = bench::time_runs(runs, [&] { out = filters::slice(input, s); });
  emit("slice", file, ts, out, cells);
  const auto tb = bench::time_runs(runs, [&] { out = filters::boundary(input); });
  emit("boundary", file, tb, out, cells);
}
