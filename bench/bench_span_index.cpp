// bench_span_index [RUNS] [--jitter J]: span-space index build and queries against strata's
// own full-scan contour, on the 1.25M-tet box (n = 63, 5 tets per cube, field gauss) and the
// 1.31M-prism shell (mt = 32, nr = 64, field temperature). Prints JSON lines:
//   build     time and memory per index kind, against one full contour
//   value     for a sweep of single isovalues: active fraction, cells tested, query time,
//             query + extraction time and the full-scan contour time
//   values    m evenly spaced isovalues at once (m = 2 .. 64), to push the active fraction
//             up to where the index stops paying off
//   break_even  the active fraction at which query + extraction is as slow as the scan
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/timer.hpp"
#include "filters/contour.hpp"
#include "filters/span_index.hpp"
#include "mesh/generate.hpp"

namespace {

using namespace strata;
using filters::SpanIndex;
using filters::SpanIndexKind;

struct Grid {
  std::string name, field;
  mesh::Mesh mesh;
};

struct Variant {
  SpanIndexKind kind;
  bool cache;
  std::string name;
};

const Variant kVariants[] = {{SpanIndexKind::KdTree, true, "kd+cache"},
                             {SpanIndexKind::KdTree, false, "kd"},
                             {SpanIndexKind::IntervalTree, true, "interval+cache"},
                             {SpanIndexKind::IntervalTree, false, "interval"}};

// Median seconds of `runs` runs after a warm-up; a single run when the warm-up is slow
// (the many-value contours take seconds).
double seconds(int runs, const std::function<void()>& f) {
  Stopwatch clock;
  f();
  runs = clock.seconds() > 0.5 ? 1 : std::max(runs, 1);
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    clock.restart();
    f();
    t.push_back(clock.seconds());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void print(const nlohmann::json& j) {
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);
}

// Full-scan or indexed contour time (median) and the surface's triangle count.
struct ContourTime {
  double seconds = 0;
  std::size_t triangles = 0, visited = 0, tested = 0;
};

ContourTime time_contour(const Grid& g, const std::vector<double>& values, const SpanIndex* index, int runs) {
  filters::ContourOptions o;
  o.field = g.field;
  o.values = values;
  ContourTime t;
  t.seconds = seconds(runs, [&] {
    filters::FilterReport report;
    t.triangles = filters::contour(g.mesh, o, &report, index).cell_count();
    t.visited = report.cells_visited;
    t.tested = report.cells_tested;
  });
  return t;
}

std::vector<SpanIndex> bench_build(const Grid& g, int runs) {
  const auto [lo, hi] = mesh::value_range(g.mesh.fields().get(g.field).data, 0);
  const ContourTime full = time_contour(g, {0.5 * (lo + hi)}, nullptr, runs);
  std::vector<SpanIndex> indices;
  for (const Variant& v : kVariants) {
    const double s = seconds(runs, [&] { SpanIndex::build(g.mesh, g.field, v.kind, v.cache); });
    indices.push_back(SpanIndex::build(g.mesh, g.field, v.kind, v.cache));
    const std::size_t bytes = indices.back().memory_bytes();
    print({{"bench", "span_index"},
           {"case", g.name + "/build"},
           {"index", v.name},
           {"cells", g.mesh.cell_count()},
           {"threads", thread_count()},
           {"build_s", s},
           {"memory_bytes", bytes},
           {"bytes_per_cell", static_cast<double>(bytes) / static_cast<double>(g.mesh.cell_count())},
           {"full_contour_s", full.seconds},
           {"ratio", full.seconds / s}});
  }
  return indices;
}

// One line per isovalue and index: how much of the mesh the surface crosses and what the
// index saves. Appends (active fraction, scan time / indexed time) of kd+cache to `curve`.
void bench_values(const Grid& g, const std::vector<SpanIndex>& indices, const std::vector<double>& values,
                  const std::string& label, int runs, std::vector<std::pair<double, double>>& curve) {
  const ContourTime full = time_contour(g, values, nullptr, runs);
  const double fraction = static_cast<double>(indices[0].count(values)) / static_cast<double>(g.mesh.cell_count());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    filters::QueryStats stats;
    std::vector<std::uint32_t> cells;
    indices[i].query(values, cells, &stats);
    const double q = seconds(runs, [&] {
      cells.clear();
      indices[i].query(values, cells);
    });
    const ContourTime fast = time_contour(g, values, &indices[i], runs);
    nlohmann::json j = {{"bench", "span_index"},
                        {"case", g.name + "/" + label},
                        {"index", kVariants[i].name},
                        {"values", values.size()},
                        {"active_fraction", fraction},
                        {"active_cells", cells.size()},
                        {"nodes_visited", stats.nodes_visited},
                        {"cells_tested", stats.cells_tested},
                        {"query_s", q},
                        {"indexed_contour_s", fast.seconds},
                        {"full_contour_s", full.seconds},
                        {"triangles", full.triangles},
                        {"ratio", full.seconds / fast.seconds}};
    if (values.size() == 1) j["value"] = values[0];
    if (fast.triangles != full.triangles) j["error"] = "triangle counts differ";
    print(j);
    if (i == 0) curve.emplace_back(fraction, full.seconds / fast.seconds);
  }
}

// The smallest active fraction from which the indexed contour is no faster than the scan
// (linear interpolation of the speed-up between measured fractions); -1 if never.
double break_even(std::vector<std::pair<double, double>> curve) {
  std::sort(curve.begin(), curve.end());
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const auto [f0, r0] = curve[i - 1];
    const auto [f1, r1] = curve[i];
    if (r0 > 1 && r1 <= 1) return f0 + (f1 - f0) * (r0 - 1) / (r0 - r1);
  }
  return curve.empty() || curve.front().second <= 1 ? 0 : -1;
}

void bench_grid(const Grid& g, int runs) {
  const std::vector<SpanIndex> indices = bench_build(g, runs);
  const auto [lo, hi] = mesh::value_range(g.mesh.fields().get(g.field).data, 0);
  std::vector<std::pair<double, double>> curve;
  for (int i = 1; i < 10; ++i) bench_values(g, indices, {lo + (hi - lo) * i / 10}, "value", runs, curve);
  for (int m : {2, 4, 8, 16, 32, 64}) {
    std::vector<double> values;
    for (int i = 0; i < m; ++i) values.push_back(lo + (hi - lo) * (i + 0.5) / m);
    bench_values(g, indices, values, "values", runs, curve);
  }
  print({{"bench", "span_index"},
         {"case", g.name + "/break_even"},
         {"index", "kd+cache"},
         {"active_fraction", break_even(curve)}});
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  double jitter = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0) {
      std::fprintf(stderr, "usage: bench_span_index [RUNS] [--jitter J]\n");
      return 0;
    }
    if (std::strcmp(argv[i], "--jitter") == 0 && i + 1 < argc)
      jitter = std::stod(argv[++i]);
    else
      runs = std::stoi(argv[i]);
  }
  mesh::BoxOptions box;
  box.shape = mesh::BoxShape::Tet;
  box.n = 63;
  box.tets_per_hex = 5;
  box.jitter = jitter;
  bench_grid({"tet1.25M", "gauss", mesh::generate_box(box)}, runs);
  bench_grid({"prism1.31M", "temperature", mesh::generate_shell(32, 64)}, runs);
}
