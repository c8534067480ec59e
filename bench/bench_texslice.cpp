// bench_texslice: one 1280x1024 frame of a texture-mapped slice against extracting the
// geometric slice (filters/slice) and rendering it, on 1M+ cell meshes.
//
// usage: bench_texslice [runs [shell|uniform|tets]]   (default 5 runs of all three; medians
// after a warm-up)
// Prints one JSON line per mesh:
//   {"bench": "texslice", "case": "shell mt=32 nr=64", "cells": ..., "texture_s": ...,
//    "geometric_s": ..., "extract_s": ..., "locator_s": ..., "ratio": geometric_s / texture_s}
// texture_s is the frame alone (the plane moved every run costs nothing more); geometric_s is
// extract + prepare + frame, what a new plane costs that way. locator_s is the one-time build
// of the point locator (nothing for uniform and shell grids).
#include <cstdio>
#include <cstdlib>
#include <memory>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "core/parallel.hpp"
#include "filters/slice.hpp"
#include "mesh/analytic_fields.hpp"
#include "mesh/generate.hpp"
#include "render/renderer.hpp"

namespace strata {
namespace {

void run_case(const std::string& name, std::shared_ptr<const mesh::Mesh> m, const std::string& field, int runs) {
  // An oblique plane a little off the centre of the mesh.
  const Vec3d centre = m->bounds().center() + m->bounds().extent() * 0.03;
  const filters::Plane plane{centre, {0.3, 0.2, 1}};
  const auto range = mesh::value_range(m->fields().get(field).data, 0);
  render::RenderOptions options;  // 1280x1024
  render::Camera camera;
  camera.fit(m->bounds(), 1280.0 / 1024);
  camera.azimuth(30);
  camera.elevation(20);
  camera.orthogonalize_view_up();
  camera.fit_clipping_range(m->bounds());

  Stopwatch build;
  auto locator = std::make_shared<const mesh::PointLocator>(*m);
  const double locator_s = build.seconds();
  render::Renderer renderer;
  render::Scene tex_scene;
  render::Drawable tex;
  tex.texture_slice = render::TextureSlice{plane.origin, plane.normal, m, locator};
  tex.color_by = field;
  tex.range = range;
  tex_scene.add(tex);
  const auto texture = bench::time_runs(runs, [&] { renderer.render(tex_scene, camera, options); });

  double extract_s = 0;
  std::size_t triangles = 0;
  const auto geometric = bench::time_runs(runs, [&] {
    Stopwatch clock;
    filters::SliceOptions so;
    so.planes = {plane.unit()};
    so.carry = {field};
    render::Drawable d;
    d.mesh = filters::slice(*m, so);
    extract_s = clock.seconds();
    d.color_by = field;
    d.range = range;
    render::Scene scene;
    scene.add(std::move(d));
    triangles = scene.triangle_count();
    renderer.render(scene, camera, options);
  });
  nlohmann::json j = {{"bench", "texslice"},
                      {"case", name},
                      {"cells", m->cell_count()},
                      {"slice_triangles", triangles},
                      {"texture_s", texture.median},
                      {"geometric_s", geometric.median},
                      {"extract_s", extract_s},
                      {"locator_s", locator_s},
                      {"ratio", geometric.median / texture.median},
                      {"threads", thread_count()}};
  std::printf("%s\n", j.dump().c_str());
  std::fflush(stdout);
}

}  // namespace
}  // namespace strata

int main(int argc, char** argv) try {
  using namespace strata;
  const int runs = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::string only = argc > 2 ? argv[2] : "";
  if (only.empty() || only == "shell")
    run_case("shell mt=32 nr=64", std::make_shared<const mesh::Mesh>(mesh::generate_shell(32, 64)), "temperature",
             runs);
  if (only.empty() || only == "uniform") {
    auto grid =
        std::make_shared<mesh::Mesh>(mesh::UniformGrid({0, 0, 0}, {1.0 / 100, 1.0 / 100, 1.0 / 100}, {101, 101, 101}));
    grid->add_field({"gauss", mesh::Association::Point, mesh::sample_points(*grid, mesh::gauss_field)});
    run_case("uniform 100^3", grid, "gauss", runs);
  }
  if (only.empty() || only == "tets") {
    mesh::BoxOptions o;
    o.n = 60;
    o.jitter = 0.2;
    run_case("jittered tets n=60", std::make_shared<const mesh::Mesh>(mesh::generate_box(o)), "gauss", runs);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_texslice: %s\n", e.what());
  return 1;
}
