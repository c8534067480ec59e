// bench_io FILE [RUNS]: time strata's reading of a mesh file (any format read_mesh reads); prints one JSON line.
// bench/io runs it beside VTK's reader on the same file.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "io/mesh_io.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: bench_io FILE [RUNS]\n");
    return argc < 2 ? 2 : 0;
  }
  const std::string file = argv[1];
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  std::size_t cells = 0;
  const auto t = strata::bench::time_runs(runs, [&] { cells = strata::io::read_mesh(file).cell_count(); });
  nlohmann::json j = {{"bench", "io"}, {"file", file}, {"cells", cells}, {"runs", runs},
                      {"strata_s", t.median}, {"strata_min_s", t.min}, {"strata_max_s", t.max}};
  std::printf("%s\n", j.dump().c_str());
}
