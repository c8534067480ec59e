// bench_composite: sort-last compositing of 1280x1024 frames across MPI ranks.
//
//   mpiexec -n P bench_composite [--frames N] [--size WxH] [--cells N]
//
// Every rank makes its own slab (z in [r/P, (r+1)/P]) of a uniform grid of the unit cube
// with the point field `gauss`, contours it and renders its part (the same camera on every
// rank, fitted to the whole cube), as a simulation's ranks would:
//   opaque       isosurfaces gauss = 0.15 and 0.45, opaque;
//   transparent  gauss = 0.15 at opacity 0.4 over 0.45 opaque, its fragments handed back and
//                composited across ranks (parallel/transparent_composite.hpp).
// Then each strategy composites the rank's image N times after a warm-up (the image is
// restored between frames outside the clock). A frame's time is the slowest rank's, from a
// barrier to the end of the gather on rank 0. Prints one JSON line per (strategy, ranks,
// transparent): {"bench":"composite","strategy":…,"ranks":P,"transparent":…,"ms":median,
// "min_ms":…,"gather_ms":…,"bytes_sent":all ranks' per frame,"messages":…,"rounds":…,
// "active":fraction of the pixels drawn on the average rank, "active_rect": of its active
// rectangle's, "final_active": of the final image's, "render_ms": the slowest rank's}.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "filters/contour.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "parallel/communicator.hpp"
#include "parallel/composite.hpp"
#include "parallel/transparent_composite.hpp"
#include "render/renderer.hpp"

namespace {

using namespace strata;
using parallel::CompositeOptions;
using parallel::CompositeStrategy;

struct Args {
  int frames = 9, width = 1280, height = 1024, cells = 96;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) fail("{} needs a value", s);
      return argv[++i];
    };
    if (s == "--frames") {
      a.frames = std::stoi(next());
    } else if (s == "--cells") {
      a.cells = std::stoi(next());
    } else if (s == "--size") {
      const std::string v = next();
      if (std::sscanf(v.c_str(), "%dx%d", &a.width, &a.height) != 2) fail("--size {}: want WxH", v);
    } else {
      fail("usage: bench_composite [--frames N] [--size WxH] [--cells N]");
    }
  }
  if (a.frames < 1) fail("--frames {}", a.frames);
  return a;
}

/// This rank's slab of the n^3-cell unit cube (its share of the z layers), with `gauss`.
mesh::Mesh slab(int n, int rank, int ranks) {
  const int z0 = n * rank / ranks, z1 = n * (rank + 1) / ranks;
  const double h = 1.0 / n;
  mesh::Mesh grid(mesh::UniformGrid({0, 0, z0 * h}, {h, h, h}, {n + 1, n + 1, std::max(1, z1 - z0) + 1}));
  grid.add_field({"gauss", mesh::Association::Point, mesh::sample_points(grid, mesh::gauss_field)});
  return grid;
}

render::Scene scene_of(const mesh::Mesh& grid, bool transparent) {
  render::Scene scene;
  for (const auto& [value, opacity] : {std::pair{0.15, 0.4f}, std::pair{0.45, 1.0f}}) {
    filters::ContourOptions c;
    c.field = "gauss";
    c.values = {value};
    render::Drawable d;
    d.mesh = filters::contour(grid, c);
    d.color_by = "gauss";
    d.range = std::pair{0.0, 1.0};  // the same colours on every rank
    d.opacity = transparent ? opacity : 1.0f;
    scene.add(std::move(d));
  }
  return scene;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  parallel::MpiSession mpi(&argc, &argv);
  try {
    const Args a = parse(argc, argv);
    const auto comm = parallel::Communicator::world();
    const int p = comm.size();
    const mesh::Mesh grid = slab(a.cells, comm.rank(), p);
    render::Camera camera;
    camera.azimuth(30);
    camera.elevation(20);
    Aabb cube;
    cube.lo = {0, 0, 0};
    cube.hi = {1, 1, 1};
    camera.fit(cube, static_cast<double>(a.width) / a.height);
    camera.zoom(1.5);  // the cube's bounding sphere fitted leaves most pixels empty

    const std::vector<CompositeOptions> strategies = {{CompositeStrategy::DirectSend, 4, true, true},
                                                      {CompositeStrategy::BinarySwap, 4, true, true},
                                                      {CompositeStrategy::RadixK, 4, true, true},
                                                      {CompositeStrategy::BinarySwap, 4, false, true}};
    for (bool transparent : {false, true}) {
      const render::Scene scene = scene_of(grid, transparent);
      render::RenderOptions ro{.width = a.width, .height = a.height};
      render::TransparentFragments fragments;
      if (transparent) ro.transparent_out = &fragments;
      render::Renderer renderer;
      std::vector<double> render_s;
      render::Framebuffer rendered;
      for (int f = 0; f <= a.frames; ++f) {
        Stopwatch clock;
        rendered = renderer.render(scene, camera, ro);
        if (f > 0) render_s.push_back(clock.seconds());
      }
      const double render_ms = 1e3 * comm.max(median(render_s));
      const double pixels = static_cast<double>(rendered.pixel_count()) * p;
      const double active_rect = comm.sum(static_cast<double>(parallel::active_rect(rendered).area())) / pixels;
      const double drawn =
          comm.sum(static_cast<double>(std::count_if(rendered.depth(), rendered.depth() + rendered.pixel_count(),
                                                     [](float d) { return d < 1.0f; }))) /
          pixels;
      const auto fragment_count = comm.sum(static_cast<std::int64_t>(fragments.fragments.size()));

      for (const CompositeOptions& o : strategies) {
        std::vector<double> frame_s, gather_s;
        parallel::CompositeStats stats;
        render::Framebuffer image;
        for (int f = 0; f <= a.frames; ++f) {
          image = rendered;
          comm.barrier();
          Stopwatch clock;
          if (transparent)
            parallel::composite_transparent(comm, image, fragments, o, ro.transparent_layers, &stats);
          else
            parallel::composite(comm, image, o, &stats);
          const double t = comm.max(clock.seconds());
          if (f > 0) {
            frame_s.push_back(t);
            gather_s.push_back(comm.max(stats.gather_s));
          }
        }
        const double final_active =
            static_cast<double>(
                std::count_if(image.depth(), image.depth() + image.pixel_count(), [](float d) { return d < 1.0f; })) /
            static_cast<double>(image.pixel_count());
        const auto bytes = comm.sum(static_cast<std::int64_t>(stats.bytes_sent));
        const auto messages = comm.sum(static_cast<std::int64_t>(stats.messages));
        if (!comm.is_root()) continue;
        nlohmann::json j;
        j["bench"] = "composite";
        j["strategy"] =
            std::string(parallel::to_string(o.strategy)) + (o.strategy == CompositeStrategy::RadixK ? "-4" : "");
        j["rle"] = o.rle;
        j["ranks"] = p;
        j["transparent"] = transparent;
        j["size"] = fmt::format("{}x{}", a.width, a.height);
        j["ms"] = 1e3 * median(frame_s);
        j["min_ms"] = 1e3 * *std::min_element(frame_s.begin(), frame_s.end());
        j["gather_ms"] = 1e3 * median(gather_s);
        j["bytes_sent"] = bytes;
        j["messages"] = messages;
        j["rounds"] = stats.rounds;
        j["active_rect"] = std::round(active_rect * 1000) / 1000;
        j["active"] = std::round(drawn * 1000) / 1000;
        j["final_active"] = std::round(final_active * 1000) / 1000;
        j["render_ms"] = render_ms;
        j["frames"] = a.frames;
        if (transparent) j["fragments"] = fragment_count;
        std::printf("%s\n", j.dump().c_str());
        std::fflush(stdout);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_composite: %s\n", e.what());
    return 1;
  }
  return 0;
}
