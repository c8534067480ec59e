// bench_raster: strata's software renderer at 1280x1024, smooth-shaded, Z-buffered, opaque.
//
//   bench_raster [--cases iso1M,iso5M,transp] [--frames N]
//       makes the isosurfaces itself (4 or 8 nested values of `gauss` on a uniform grid,
//       about 1.0M and 5.1M triangles, coloured by `distance`), fits the camera VTK-style
//       (then azimuth 30, elevation 20), and times all threads and one; `transp` is two
//       transparent isosurfaces (gauss 0.3 at opacity 0.4, 0.6 at 0.6) over an opaque slice
//       (z = 0.5) on iso1M's grid, and the same surfaces all opaque for reference;
//   bench_raster MESH [--size WxH] [--frames N] [--threads T] [--color-by F]
//                [--camera-position x,y,z --focal-point x,y,z --view-up x,y,z --view-angle D]
//       times a given surface (bench/raster passes the peers' camera this way).
// Prints one JSON line per case: {"bench":"raster","case":…,"triangles":N,"strata_s":median,
// "mtri_per_s":…,"threads":…} plus the stage times of the median frame. The median is over
// N frames after a warm-up frame (steady state, as the peers are measured).
#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "filters/contour.hpp"
#include "filters/slice.hpp"
#include "io/mesh_io.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "render/renderer.hpp"

namespace {

using namespace strata;

struct Args {
  std::string mesh, color_by = "distance", cases = "iso1M,iso5M,transp";
  int width = 1280, height = 1024, frames = 7, threads = 0;
  std::vector<double> position, focal_point, view_up;
  double view_angle = 30;
  bool explicit_camera = false;
};

std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(std::stod(text.substr(start, comma - start)));
    start = comma + 1;
  }
  if (out.size() != 3) fail("expected x,y,z, got '{}'", text);
  return out;
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) fail("{} needs a value", arg);
      return argv[++i];
    };
    if (arg == "--size") {
      const std::string v = value();
      if (std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height) != 2) fail("--size: '{}' is not WxH", v);
    } else if (arg == "--frames") {
      a.frames = std::stoi(value());
    } else if (arg == "--threads") {
      a.threads = std::stoi(value());
    } else if (arg == "--color-by") {
      a.color_by = value();
    } else if (arg == "--cases") {
      a.cases = value();
    } else if (arg == "--camera-position") {
      a.position = numbers(value());
      a.explicit_camera = true;
    } else if (arg == "--focal-point") {
      a.focal_point = numbers(value());
    } else if (arg == "--view-up") {
      a.view_up = numbers(value());
    } else if (arg == "--view-angle") {
      a.view_angle = std::stod(value());
    } else if (!arg.empty() && arg[0] == '-') {
      fail("unknown option {}", arg);
    } else {
      a.mesh = arg;
    }
  }
  if (a.frames < 1) fail("--frames must be at least 1");
  return a;
}

render::Camera camera_for(const Args& a, const render::Scene& scene) {
  render::Camera c;
  c.view_angle = a.view_angle;
  if (a.explicit_camera) {
    if (a.focal_point.empty()) fail("--camera-position needs --focal-point");
    c.position = {a.position[0], a.position[1], a.position[2]};
    c.focal_point = {a.focal_point[0], a.focal_point[1], a.focal_point[2]};
    if (!a.view_up.empty()) c.view_up = {a.view_up[0], a.view_up[1], a.view_up[2]};
    c.fit_clipping_range(scene.bounds());
    return c;
  }
  // A three-quarter view, so that the surfaces overlap in depth as they would in use.
  c = render::fit_camera(scene, a.width, a.height, c);
  c.azimuth(30);
  c.elevation(20);
  c.orthogonalize_view_up();
  c.fit_clipping_range(scene.bounds());
  return c;
}

struct Result {
  double median = 0, transform = 0, bin = 0, raster = 0;
  std::size_t binned = 0, transparent_fragments = 0, transparent_dropped = 0;
};

Result time_frames(const render::Scene& scene, const render::Camera& camera, const Args& a, int threads) {
  std::unique_ptr<ThreadLimit> limit;
  if (threads > 0) limit = std::make_unique<ThreadLimit>(threads);
  render::Renderer renderer;
  render::RenderOptions options;
  options.width = a.width;
  options.height = a.height;
  render::RenderStats stats;
  renderer.render(scene, camera, options, &stats);  // warm-up: allocates the buffers
  std::vector<std::pair<double, render::RenderStats>> runs;
  for (int f = 0; f < a.frames; ++f) {
    renderer.render(scene, camera, options, &stats);
    runs.emplace_back(stats.seconds, stats);
  }
  std::sort(runs.begin(), runs.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  const auto& m = runs[runs.size() / 2];
  return {m.first,
          m.second.transform_s,
          m.second.bin_s,
          m.second.raster_s,
          m.second.binned,
          m.second.transparent_fragments,
          m.second.transparent_dropped};
}

void emit(const std::string& name, const render::Scene& scene, const Result& r, int threads, const Args& a) {
  const std::size_t tris = scene.triangle_count();
  nlohmann::json j = {{"bench", "raster"},    {"case", name},
                      {"triangles", tris},    {"size", fmt::format("{}x{}", a.width, a.height)},
                      {"strata_s", r.median}, {"mtri_per_s", tris / r.median * 1e-6},
                      {"threads", threads},   {"transform_s", r.transform},
                      {"bin_s", r.bin},       {"raster_shade_s", r.raster},
                      {"binned", r.binned}};
  if (r.transparent_fragments > 0) {
    j["transparent_fragments"] = r.transparent_fragments;
    j["transparent_dropped"] = r.transparent_dropped;
  }
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);
}

render::Scene scene_of(mesh::Mesh surface, const std::string& color_by) {
  render::Scene scene;
  render::Drawable d;
  d.mesh = std::move(surface);
  if (!color_by.empty() && d.mesh.fields().find(color_by)) d.color_by = color_by;
  scene.add(std::move(d));
  return scene;
}

mesh::Mesh gauss_grid(int n) {
  const double h = 1.0 / n;
  mesh::Mesh grid(mesh::UniformGrid({0, 0, 0}, {h, h, h}, {n + 1, n + 1, n + 1}));
  grid.add_field({"gauss", mesh::Association::Point, mesh::sample_points(grid, mesh::gauss_field)});
  grid.add_field({"distance", mesh::Association::Point,
                  mesh::sample_points(grid, [](const Vec3d& p) { return mesh::distance_field(p); })});
  return grid;
}

/// Two transparent isosurfaces over an opaque slice, all coloured by distance (all opaque
/// with `opaque`, the reference the cost of transparency is read against).
render::Scene transparent_scene(const mesh::Mesh& grid, bool opaque) {
  render::Scene scene;
  auto add = [&](mesh::Mesh m, float opacity) {
    render::Drawable d;
    d.mesh = std::move(m);
    d.color_by = "distance";
    d.opacity = opaque ? 1.0f : opacity;
    scene.add(std::move(d));
  };
  for (const auto& [value, opacity] : {std::pair{0.3, 0.4f}, std::pair{0.6, 0.6f}}) {
    filters::ContourOptions c;
    c.field = "gauss";
    c.values = {value};
    c.carry = {"distance"};
    add(filters::contour(grid, c), opacity);
  }
  filters::SliceOptions s;
  s.planes = {filters::Plane{{0.5, 0.5, 0.5}, {0, 0, 1}}};
  s.carry = {"distance"};
  add(filters::slice(grid, s), 1.0f);
  return scene;
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc > 1 && std::string(argv[1]) == "--help") {
    std::printf(
        "usage: bench_raster [--cases iso1M,iso5M,transp] [--frames N] | MESH [--size WxH] [--frames N] "
        "[--threads T] [--color-by F] [--camera-position x,y,z --focal-point x,y,z --view-up x,y,z "
        "--view-angle D]\n");
    return 0;
  }
  const Args a = parse(argc, argv);
  if (!a.mesh.empty()) {
    const render::Scene scene = scene_of(io::read_mesh(a.mesh), a.color_by);
    const render::Camera camera = camera_for(a, scene);
    const int threads = a.threads > 0 ? a.threads : thread_count();
    emit(a.mesh, scene, time_frames(scene, camera, a, a.threads), threads, a);
    return 0;
  }
  // Nested isosurfaces of `gauss` on a uniform grid of the unit cube (hexahedra, split
  // into tetrahedra by the contour filter): cubes per axis and isovalues for about 1M and
  // 5M triangles. A uniform grid stores no connectivity, so 5M triangles fit in memory.
  struct Case {
    int n;
    std::vector<double> values;
  };
  const std::map<std::string, Case> sizes = {{"iso1M", {110, {0.15, 0.3, 0.45, 0.6}}},
                                             {"iso5M", {192, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8}}}};
  std::size_t start = 0;
  while (start <= a.cases.size()) {
    const std::size_t comma = std::min(a.cases.find(',', start), a.cases.size());
    const std::string name = a.cases.substr(start, comma - start);
    start = comma + 1;
    if (name == "transp") {
      const mesh::Mesh grid = gauss_grid(sizes.at("iso1M").n);
      const render::Scene scene = transparent_scene(grid, false), twin = transparent_scene(grid, true);
      const render::Camera camera = camera_for(a, scene);
      const std::string label = "transp: 2 transparent isosurfaces over an opaque slice";
      emit(label, scene, time_frames(scene, camera, a, 0), thread_count(), a);
      emit(label + ", single thread", scene, time_frames(scene, camera, a, 1), 1, a);
      emit("transp drawn opaque", twin, time_frames(twin, camera, a, 0), thread_count(), a);
      emit("transp drawn opaque, single thread", twin, time_frames(twin, camera, a, 1), 1, a);
      continue;
    }
    const auto it = sizes.find(name);
    if (it == sizes.end()) fail("unknown case '{}' (iso1M, iso5M, transp)", name);
    mesh::Mesh surface;
    {
      const mesh::Mesh grid = gauss_grid(it->second.n);
      filters::ContourOptions c;
      c.field = "gauss";
      c.values = it->second.values;
      c.carry = {"distance"};
      surface = filters::contour(grid, c);
    }
    const render::Scene scene = scene_of(std::move(surface), a.color_by);
    const render::Camera camera = camera_for(a, scene);
    emit(name, scene, time_frames(scene, camera, a, 0), thread_count(), a);
    emit(name + " single thread", scene, time_frames(scene, camera, a, 1), 1, a);
  }
  return 0;
} catch (const strata::Error& e) {
  std::fprintf(stderr, "bench_raster: %s\n", e.what());
  return 2;
}
