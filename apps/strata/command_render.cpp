// strata render IN [--boundary] [--contour F=v1,v2]... [--slice o,n]... [--texture-slice o,n]...
//               [--color-by F] ... -o OUT.png
//
// Extracts surfaces from a mesh with the filters and renders them in software. Without any
// of --boundary, --contour or --slice a volume mesh draws its boundary and a surface mesh
// (a .vtp, say) draws itself. The camera is VTK's: explicit (--camera-position and
// --focal-point, with --view-up and --view-angle) or fitted to the drawn bounds like
// vtkRenderer::ResetCamera (looking down -z, y up); then --azimuth, --elevation (and an
// orthogonalized view-up) and --zoom, as vtkCamera's methods; the clipping range always
// encloses the drawn bounds (ResetCameraClippingRange).
#include <algorithm>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/filter_command.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "filters/boundary.hpp"
#include "filters/contour.hpp"
#include "filters/edges.hpp"
#include "filters/slice.hpp"
#include "io/mesh_io.hpp"
#include "render/renderer.hpp"

namespace strata::cli {
namespace {

struct RenderCommand {
  std::string input, output, depth_output;
  bool boundary = false, edges = false, wireframe = false, ssaa = false, json = false, parallel = false;
  std::vector<std::string> contours, slices, texture_slices;
  std::string color_by, colormap = "viridis", range, size = "1280x1024";
  std::string background = "0.32,0.34,0.43", color = "1,1,1", edge_color = "0,0,0", shading = "phong";
  int component = 0, frames = 1;
  float line_width = 1;
  std::string position, focal_point, view_up;
  double view_angle = 0, azimuth = 0, elevation = 0, zoom = 1;
};

Vec3d parse_vec3(const std::string& text, const std::string& what) {
  const auto v = parse_numbers(text, what);
  if (v.size() != 3) fail("{}: '{}' needs 3 numbers x,y,z, not {}", what, text, v.size());
  for (double x : v)
    if (!std::isfinite(x)) fail("{}: '{}' is not finite", what, text);
  return {v[0], v[1], v[2]};
}

std::pair<int, int> parse_size(const std::string& text) {
  const std::size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  const char* s = text.data();
  auto number = [](const char* first, const char* last, int& out) {
    const auto [end, ec] = std::from_chars(first, last, out);
    return ec == std::errc() && end == last && first != last;
  };
  if (x == std::string::npos || !number(s, s + x, w) || !number(s + x + 1, s + text.size(), h) || w < 1 || h < 1 ||
      w > 16384 || h > 16384)
    fail("--size: '{}' is not WIDTHxHEIGHT with sides in 1..16384 (e.g. 1280x1024)", text);
  return {w, h};
}

/// "FIELD=v1,v2" -> the contour options.
filters::ContourOptions parse_contour(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    fail("--contour: '{}' is not FIELD=V1,V2,... (e.g. gauss=0.3,0.6)", text);
  filters::ContourOptions o;
  o.field = text.substr(0, eq);
  o.values = parse_numbers(text.substr(eq + 1), "--contour");
  return o;
}

/// The surfaces to draw, extracted from the input.
struct Surfaces {
  std::vector<mesh::Mesh> meshes;
  std::vector<std::optional<mesh::Mesh>> edges;  ///< per mesh: the edges to draw, if not its triangles'
  double seconds = 0;
};

Surfaces extract(const mesh::Mesh& input, const RenderCommand& o) {
  Surfaces out;
  std::vector<std::string> carry;
  if (!o.color_by.empty() && input.fields().find(o.color_by, mesh::Association::Point)) carry = {o.color_by};
  filters::FilterReport report;
  auto warn = [&] {
    for (const auto& w : report.warnings) fmt::print(stderr, "strata: warning: {}\n", w);
    report.warnings.clear();
  };
  const bool any = o.boundary || !o.contours.empty() || !o.slices.empty() || !o.texture_slices.empty();
  if (o.boundary || !any) {
    if (input.dimension() == 3) {
      out.meshes.push_back(filters::boundary(input, {}, &report));
      std::optional<mesh::Mesh> lines;
      if (o.edges || o.wireframe) lines = filters::edges(input, {filters::EdgesOptions::Boundary});
      out.edges.push_back(std::move(lines));
    } else {
      out.meshes.push_back(input);  // a surface draws itself
      out.edges.emplace_back();
    }
    out.seconds += report.seconds;
    warn();
  }
  for (const auto& text : o.contours) {
    filters::ContourOptions c = parse_contour(text);
    c.carry = carry;
    out.meshes.push_back(filters::contour(input, c, &report));
    out.edges.emplace_back();
    out.seconds += report.seconds;
    warn();
  }
  if (!o.slices.empty()) {
    filters::SliceOptions s;
    for (const auto& p : o.slices) {
      const auto v = parse_numbers(p, "--slice");
      if (v.size() != 6) fail("--slice: '{}' needs 6 numbers ox,oy,oz,nx,ny,nz, not {}", p, v.size());
      const filters::Plane plane{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
      if (!(length(plane.normal) > 0)) fail("--slice: '{}' has a zero normal", p);
      s.planes.push_back(plane.unit());
    }
    s.carry = carry;
    out.meshes.push_back(filters::slice(input, s, &report));
    out.edges.emplace_back();
    out.seconds += report.seconds;
    warn();
  }
  return out;
}

/// The --texture-slice planes as drawables over the input (one point locator for all).
void add_texture_slices(render::Scene& scene, const mesh::Mesh& input, const RenderCommand& o,
                        const render::ColorMap& color_map, std::optional<std::pair<double, double>> range) {
  if (o.texture_slices.empty()) return;
  if (o.color_by.empty()) fail("--texture-slice: needs --color-by with a point field of {}", o.input);
  if (!input.fields().find(o.color_by, mesh::Association::Point))
    fail("--texture-slice: --color-by '{}' is not a point field of {} (a texture slice interpolates point fields)",
         o.color_by, o.input);
  if (input.dimension() != 3) fail("--texture-slice: {} has no 3D cells to slice", o.input);
  auto source = std::make_shared<const mesh::Mesh>(input);  // shares the arrays
  auto locator = std::make_shared<const mesh::PointLocator>(*source);
  for (const auto& p : o.texture_slices) {
    const auto v = parse_numbers(p, "--texture-slice");
    if (v.size() != 6) fail("--texture-slice: '{}' needs 6 numbers ox,oy,oz,nx,ny,nz, not {}", p, v.size());
    for (double x : v)
      if (!std::isfinite(x)) fail("--texture-slice: '{}' is not finite", p);
    if (!(length(Vec3d{v[3], v[4], v[5]}) > 0)) fail("--texture-slice: '{}' has a zero normal", p);
    render::Drawable d;
    d.texture_slice = render::TextureSlice{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, source, locator};
    d.color_by = o.color_by;
    d.component = o.component;
    d.color_map = color_map;
    d.range = range;
    scene.add(std::move(d));
  }
}

render::Camera make_camera(const RenderCommand& o, const render::Scene& scene, int width, int height) {
  render::Camera camera;
  camera.parallel = o.parallel;
  if (o.view_angle != 0) camera.view_angle = o.view_angle;
  if (!(camera.view_angle > 0 && camera.view_angle < 180))
    fail("--view-angle: {} is not in (0, 180) degrees", camera.view_angle);
  if (!o.view_up.empty()) camera.view_up = parse_vec3(o.view_up, "--view-up");
  const bool explicit_camera = !o.position.empty() || !o.focal_point.empty();
  if (explicit_camera) {
    if (o.position.empty() || o.focal_point.empty())
      fail("--camera-position and --focal-point go together (give both, or neither to fit the view)");
    camera.position = parse_vec3(o.position, "--camera-position");
    camera.focal_point = parse_vec3(o.focal_point, "--focal-point");
    if (!(length(camera.focal_point - camera.position) > 0))
      fail("--camera-position: the camera sits on the focal point");
    if (!(length(cross(camera.direction(), camera.view_up)) > 1e-9))
      fail("--view-up: parallel to the view direction (or zero)");
    // The parallel scale that fitting would give, so --parallel works with explicit cameras.
    render::Camera fitted = camera;
    fitted.fit(scene.bounds(), static_cast<double>(width) / height);
    camera.parallel_scale = fitted.parallel_scale;
  } else {
    if (length(camera.view_up) == 0) fail("--view-up: the zero vector");
    camera = render::fit_camera(scene, width, height, camera);
  }
  if (o.azimuth != 0) camera.azimuth(o.azimuth);
  if (o.elevation != 0) {
    camera.elevation(o.elevation);
    camera.orthogonalize_view_up();
  }
  if (!(o.zoom > 0)) fail("--zoom: {} must be positive", o.zoom);
  camera.zoom(o.zoom);
  camera.fit_clipping_range(scene.bounds());
  camera.validate();
  return camera;
}

void run(const RenderCommand& o) {
  Stopwatch total;
  const auto [width, height] = parse_size(o.size);
  if (o.frames < 1) fail("--frames: {} must be at least 1", o.frames);
  render::RenderOptions options;
  options.width = width;
  options.height = height;
  options.background = render::parse_color(o.background, "--background");
  options.ssaa = o.ssaa;
  const render::Rgba8 color = render::parse_color(o.color, "--color");
  const render::Rgba8 edge_color = render::parse_color(o.edge_color, "--edge-color");
  const render::ColorMap color_map = render::ColorMap::from_name_or_file(o.colormap);
  std::optional<std::pair<double, double>> range;
  if (!o.range.empty()) {
    const auto r = parse_numbers(o.range, "--range");
    if (r.size() != 2 || !(r[1] >= r[0])) fail("--range: '{}' is not LO,HI with LO <= HI", o.range);
    range = std::make_pair(r[0], r[1]);
  }
  if (o.edges && o.wireframe) fail("--edges and --wireframe exclude each other");
  if (!(o.line_width >= 1 && o.line_width <= 3)) fail("--line-width: {} is not in 1..3 pixels", o.line_width);

  const mesh::Mesh input = io::read_mesh(o.input);
  if (!o.color_by.empty()) {
    const mesh::Field* f = input.fields().find(o.color_by);
    if (!f) fail("--color-by: no field '{}' in {} (present: {})", o.color_by, o.input, input.fields().describe());
    // One range for all surfaces: the input field's, as ParaView shows it.
    if (!range) range = mesh::value_range(f->data, f->data.components() > 1 ? o.component : 0);
  }
  Surfaces surfaces = extract(input, o);

  render::Scene scene;
  for (std::size_t k = 0; k < surfaces.meshes.size(); ++k) {
    render::Drawable d;
    d.mesh = std::move(surfaces.meshes[k]);
    d.edges = std::move(surfaces.edges[k]);
    if (!o.color_by.empty()) {
      d.color_by = o.color_by;
      d.component = o.component;
      d.color_map = color_map;
      d.range = range;
    }
    d.color = color;
    d.edge_color = edge_color;
    d.line_width = o.line_width;
    d.mode = o.wireframe ? render::DrawMode::Wireframe
             : o.edges   ? render::DrawMode::SurfaceWithEdges
                         : render::DrawMode::Surface;
    d.shading = o.shading == "gouraud" ? render::Shading::Gouraud : render::Shading::Phong;
    if (!d.color_by.empty() && !d.mesh.fields().find(d.color_by)) {
      fmt::print(stderr, "strata: warning: a surface has no field '{}'; drawn in its solid colour\n", d.color_by);
      d.color_by.clear();
    }
    scene.add(std::move(d));
  }
  add_texture_slices(scene, input, o, color_map, range);
  if (scene.triangle_count() == 0)
    fmt::print(stderr, "strata: warning: nothing to draw (the surfaces are empty); the image is the background\n");

  const render::Camera camera = make_camera(o, scene, width, height);
  render::Renderer renderer;
  render::RenderStats stats;
  std::vector<double> times;
  const render::Framebuffer* image = nullptr;
  for (int f = 0; f < o.frames; ++f) {
    image = &renderer.render(scene, camera, options, &stats);
    times.push_back(stats.seconds);
  }
  // Steady state: the median of the frames after the first (which also allocates).
  if (times.size() > 1) times.erase(times.begin());
  std::sort(times.begin(), times.end());
  const double render_s = times[times.size() / 2];
  if (!o.output.empty()) image->write_png(o.output);
  if (!o.depth_output.empty()) image->write_depth(o.depth_output);

  const double total_s = total.seconds();
  if (o.json) {
    nlohmann::json j;
    j["triangles"] = scene.triangle_count();
    j["render_s"] = render_s;
    j["total_s"] = total_s;
    j["filter_s"] = surfaces.seconds;
    j["width"] = width;
    j["height"] = height;
    j["lines"] = stats.lines;
    j["binned"] = stats.binned;
    j["threads"] = thread_count();
    j["camera"] = {{"position", {camera.position.x, camera.position.y, camera.position.z}},
                   {"focal_point", {camera.focal_point.x, camera.focal_point.y, camera.focal_point.z}},
                   {"view_up", {camera.view_up.x, camera.view_up.y, camera.view_up.z}},
                   {"view_angle", camera.view_angle},
                   {"parallel", camera.parallel},
                   {"parallel_scale", camera.parallel_scale},
                   {"clipping_range", {camera.near, camera.far}}};
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{} triangles rendered at {}x{} in {:.4f} s ({:.1f} M triangles/s), {:.3f} s in all{}\n",
             scene.triangle_count(), width, height, render_s, scene.triangle_count() / render_s * 1e-6, total_s,
             o.output.empty() ? "" : " -> " + o.output);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderCommand>();
  CLI::App* cmd = app.add_subcommand("render", "Render surfaces of a mesh (boundary, contours, slices) to a PNG");
  cmd->add_option("input", o->input, "Input mesh (.vtu, .vtp, .vtk, .msh)")->required();
  cmd->add_option("-o,--output", o->output, "Output image (.png)")->required();
  cmd->add_flag("--boundary", o->boundary, "Draw the boundary surface (the default when nothing else is asked)");
  cmd->add_option("--contour", o->contours, "Isosurfaces FIELD=V1,V2,... (repeat for more fields)")->take_all();
  cmd->add_option("--slice", o->slices, "A slice plane ox,oy,oz,nx,ny,nz (repeat for more)")->take_all();
  cmd->add_option("--texture-slice", o->texture_slices,
                  "A texture-mapped slice plane ox,oy,oz,nx,ny,nz, coloured by the --color-by point field (repeat "
                  "for more)")
      ->take_all();
  cmd->add_option("--color-by", o->color_by, "Point or cell field to colour the surfaces by");
  cmd->add_option("--component", o->component, "Component of a vector field (-1: magnitude)")->capture_default_str();
  cmd->add_option("--colormap", o->colormap, "viridis, cool-warm, turbo, grayscale, blue-to-red, or a ParaView .json")
      ->capture_default_str();
  cmd->add_option("--range", o->range, "Scalar range LO,HI of the colour map (default: the field's)");
  cmd->add_option("--color", o->color, "Solid surface colour, #rrggbb or r,g,b in 0..1")->capture_default_str();
  cmd->add_flag("--edges", o->edges, "Draw the surfaces with their edges");
  cmd->add_flag("--wireframe", o->wireframe, "Draw only the edges");
  cmd->add_option("--edge-color", o->edge_color, "Edge colour")->capture_default_str();
  cmd->add_option("--line-width", o->line_width, "Edge width in pixels, 1 to 3")->capture_default_str();
  cmd->add_option("--shading", o->shading, "phong (per pixel) or gouraud (per vertex)")
      ->check(CLI::IsMember({"phong", "gouraud"}))
      ->capture_default_str();
  cmd->add_option("--size", o->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--camera-position", o->position, "Camera position x,y,z (with --focal-point)");
  cmd->add_option("--focal-point", o->focal_point, "Point the camera looks at, x,y,z");
  cmd->add_option("--view-up", o->view_up, "Up direction x,y,z (default 0,1,0)");
  cmd->add_option("--view-angle", o->view_angle, "Vertical field of view in degrees (default 30)");
  cmd->add_flag("--parallel", o->parallel, "Orthographic projection");
  cmd->add_option("--azimuth", o->azimuth, "Rotate the camera about the view-up through the focal point (degrees)");
  cmd->add_option("--elevation", o->elevation, "Rotate the camera up about its right axis (degrees)");
  cmd->add_option("--zoom", o->zoom, "Zoom factor (> 1 magnifies)");
  cmd->add_option("--background", o->background, "Background colour, #rrggbb or r,g,b in 0..1")->capture_default_str();
  cmd->add_flag("--ssaa", o->ssaa, "2x2 supersampling (edges blend with the background)");
  cmd->add_option("--depth", o->depth_output, "Also write the depth buffer as raw float32, rows top to bottom");
  cmd->add_option("--frames", o->frames, "Render this many frames and report the median after the first")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object: triangles, render_s, total_s, camera, ...");
  cmd->callback([o] { run(*o); });
}

}  // namespace strata::cli
