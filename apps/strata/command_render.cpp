// strata render IN [--boundary] [--contour F=v1,v2]... [--slice o,n]... [--texture-slice o,n]...
//               [--color-by F] [--color-by-boundary F] [--color-by-contour F] [--color-by-slice F] ... -o OUT.png
//               [--scalar-bar [--scalar-bar-title T]] [--axes] [--bounding-box]
// strata render SCENE.json -o OUT.png
//
// The flags (or the scene file, insitu/scene_json.hpp) become a SceneSpec, which
// insitu::build_scene reads, filters and places the camera for.
// Extracts surfaces from a mesh with the filters and renders them in software. Without any
// of --boundary, --contour or --slice a volume mesh draws its boundary and a surface mesh
// (a .vtp, say) draws itself. The camera is VTK's: explicit (--camera-position and
// --focal-point, with --view-up and --view-angle) or fitted to the drawn bounds like
// vtkRenderer::ResetCamera (looking down -z, y up); then --azimuth, --elevation (and an
// orthogonalized view-up) and --zoom, as vtkCamera's methods; the clipping range always
// encloses the drawn bounds (ResetCameraClippingRange).
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/diagnostics.hpp"
#include "apps/strata/filter_command.hpp"
#include "apps/strata/read_options.hpp"
#include "core/parallel.hpp"
#include "core/timer.hpp"
#include "filters/plane.hpp"
#include "insitu/distributed_render.hpp"
#include "insitu/scene_builder.hpp"
#include "insitu/scene_json.hpp"
#include "render/annotations.hpp"
#include "render/renderer.hpp"

namespace strata::cli {
namespace {

/// a followed by b (flag choices: a table's names and the extra ones a flag takes).
std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

struct RenderCommand {
  std::string input, output, depth_output, rgba_output;
  io::ReadOptions read;  ///< --subdivision, --step, --time: for every file the scene reads
  bool boundary = false, edges = false, wireframe = false, ssaa = false, json = false, parallel = false;
  std::vector<std::string> contours, slices, texture_slices;
  std::string color_by, colormap = "viridis", range, size = "1280x1024";
  // Per object: a field (and map) for the boundary, the contours or the slices alone, over
  // --color-by and --colormap.
  std::string color_by_boundary, color_by_contour, color_by_slice;
  std::string colormap_boundary, colormap_contour, colormap_slice;
  std::string background = "0.32,0.34,0.43", color = "1,1,1", edge_color = "0,0,0", shading = "phong";
  int component = 0, frames = 1;
  float line_width = 1;
  float opacity = 1, slice_opacity = 1;
  std::string position, focal_point, view_up;
  double view_angle = 0, azimuth = 0, elevation = 0, zoom = 1;
  double shrink = 0;  ///< 0: off
  bool element_edges = false, clip_inside_out = false;
  std::string partition, clip_mode = "exact";
  std::vector<std::string> clips;
  bool scalar_bar = false, axes = false, bounding_box = false, cull = false;
  std::string scalar_bar_title;
  // Distributed runs (mpiexec): scene key "parallel".
  std::string mode = "auto", composite = "auto", partition_method = "auto", partition_weights;
  int radix_k = 4;
  // Lighting (scene keys "ambient", "diffuse", "specular", "lighting"): ParaView's defaults.
  double ambient = 0, diffuse = 1, specular = 0, specular_power = 100;
  bool no_lighting = false;
  double feature_angle = 30;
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

/// "FIELD=v1,v2" -> the field and its values.
std::pair<std::string, std::vector<double>> parse_contour(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    fail("--contour: '{}' is not FIELD=V1,V2,... (e.g. gauss=0.3,0.6)", text);
  return {text.substr(0, eq), parse_numbers(text.substr(eq + 1), "--contour")};
}

filters::Plane parse_plane(const std::string& text, const std::string& what) {
  const auto v = parse_numbers(text, what);
  if (v.size() != 6) fail("{}: '{}' needs 6 numbers ox,oy,oz,nx,ny,nz, not {}", what, text, v.size());
  const filters::Plane plane{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
  if (!(length(plane.normal) > 0)) fail("{}: '{}' has a zero normal", what, text);
  return plane.unit();
}

/// The style every object drawn from the command line shares.
insitu::ObjectSpec style(const RenderCommand& o) {
  insitu::ObjectSpec s;
  s.input = o.input;
  s.color_by = o.color_by;
  s.component = o.component;
  s.colormap = o.colormap;
  if (!o.range.empty()) {
    const auto r = parse_numbers(o.range, "--range");
    if (r.size() != 2 || !(r[1] >= r[0])) fail("--range: '{}' is not LO,HI with LO <= HI", o.range);
    s.range = std::make_pair(r[0], r[1]);
  }
  s.color = render::parse_color(o.color, "--color");
  s.edge_color = render::parse_color(o.edge_color, "--edge-color");
  if (!(o.line_width >= 1 && o.line_width <= 3)) fail("--line-width: {} is not in 1..3 pixels", o.line_width);
  s.line_width = o.line_width;
  if (!(o.opacity > 0 && o.opacity <= 1)) fail("--opacity: {} is not in (0, 1] (1 is opaque)", o.opacity);
  s.opacity = o.opacity;
  s.shading = render::kShadingNames.parse(o.shading, "--shading");
  const int modes = o.edges + o.wireframe + (o.shrink > 0) + o.element_edges + !o.partition.empty();
  if (modes > 1) fail("--edges, --wireframe, --shrink, --element-edges and --partition exclude each other");
  if (o.shrink != 0 && !(o.shrink > 0 && o.shrink <= 1)) fail("--shrink: {} is not in (0, 1]", o.shrink);
  using insitu::ObjectMode;
  s.mode = o.edges                ? ObjectMode::SurfaceWithEdges
           : o.wireframe          ? ObjectMode::Wireframe
           : o.shrink > 0         ? ObjectMode::Shrink
           : o.element_edges      ? ObjectMode::ElementEdges
           : !o.partition.empty() ? ObjectMode::Partition
                                  : ObjectMode::Surface;
  if (o.shrink > 0) s.shrink_factor = o.shrink;
  if (!o.partition.empty()) s.partition_field = o.partition;
  for (const auto& p : o.clips) s.clip.push_back(parse_plane(p, "--clip"));
  s.clip_mode = o.clip_mode == "element" ? filters::ClipOptions::Element : filters::ClipOptions::Exact;
  s.clip_inside_out = o.clip_inside_out;
  s.cull_back_faces = o.cull;
  if (!(o.feature_angle >= 0 && o.feature_angle <= 180))
    fail("--feature-angle: {} is not in 0..180 degrees", o.feature_angle);
  s.feature_angle = o.feature_angle;
  if (o.no_lighting) {
    s.material = render::Material::unlit();
  } else {
    auto coefficient = [](double v, const char* flag, double most) {
      if (!(v >= 0 && v <= most)) fail("{}: {} is not in 0..{}", flag, v, most);
      return v;
    };
    s.material.ambient = coefficient(o.ambient, "--ambient", 1);
    s.material.diffuse = coefficient(o.diffuse, "--diffuse", 1);
    s.material.specular = coefficient(o.specular, "--specular", 1);
    s.material.specular_power = coefficient(o.specular_power, "--specular-power", 1000);
  }
  return s;
}

/// An object's own colouring flags over the shared ones.
void colour_object(insitu::ObjectSpec& s, const std::string& color_by, const std::string& colormap) {
  if (!color_by.empty()) s.color_by = color_by;
  if (!colormap.empty()) s.colormap = colormap;
}

void annotations_from_flags(const RenderCommand& o, insitu::SceneSpec& spec) {
  bool coloured = false;
  for (const auto& object : spec.objects) coloured |= !object.color_by.empty();
  if (o.scalar_bar && !coloured) fail("--scalar-bar needs --color-by FIELD (the bar shows that field's map)");
  if (!o.scalar_bar_title.empty() && !o.scalar_bar) fail("--scalar-bar-title needs --scalar-bar");
  spec.annotations.scalar_bar = o.scalar_bar;
  spec.annotations.scalar_bar_title = o.scalar_bar_title;
  spec.annotations.axes = o.axes;
  spec.bounding_box = o.bounding_box;
}

/// The scene the command-line flags describe: one object per --boundary, --contour and
/// the --slice planes together.
insitu::SceneSpec scene_from_flags(const RenderCommand& o) {
  insitu::SceneSpec spec;
  spec.syntax = insitu::SceneSpec::Syntax::Flags;
  std::tie(spec.width, spec.height) = parse_size(o.size);
  spec.background = render::parse_color(o.background, "--background");
  spec.ssaa = o.ssaa;
  const insitu::ObjectSpec base = style(o);
  const bool any = o.boundary || !o.contours.empty() || !o.slices.empty() || !o.texture_slices.empty();
  if (o.boundary || !any) {
    insitu::ObjectSpec b = base;
    b.name = o.boundary ? "--boundary" : o.input;
    b.source = o.boundary ? insitu::ObjectSpec::Source::Boundary : insitu::ObjectSpec::Source::Auto;
    colour_object(b, o.color_by_boundary, o.colormap_boundary);
    spec.objects.push_back(b);
  }
  for (const auto& text : o.contours) {
    insitu::ObjectSpec c = base;
    c.name = "--contour " + text;
    c.source = insitu::ObjectSpec::Source::Contour;
    std::tie(c.contour_field, c.contour_values) = parse_contour(text);
    colour_object(c, o.color_by_contour, o.colormap_contour);
    spec.objects.push_back(c);
  }
  if (!o.slices.empty()) {
    insitu::ObjectSpec sl = base;
    sl.name = "--slice";
    sl.source = insitu::ObjectSpec::Source::Slice;
    if (!(o.slice_opacity > 0 && o.slice_opacity <= 1))
      fail("--slice-opacity: {} is not in (0, 1] (1 is opaque)", o.slice_opacity);
    sl.opacity = o.slice_opacity;
    for (const auto& p : o.slices) sl.slices.push_back(parse_plane(p, "--slice"));
    colour_object(sl, o.color_by_slice, o.colormap_slice);
    spec.objects.push_back(sl);
  }
  if (!o.texture_slices.empty()) {
    insitu::ObjectSpec t = base;
    t.name = "--texture-slice";
    t.source = insitu::ObjectSpec::Source::TextureSlice;
    // Texture slices are opaque surfaces without modes or clipping.
    t.mode = insitu::ObjectMode::Surface;
    t.clip.clear();
    t.opacity = 1;
    for (const auto& p : o.texture_slices) t.slices.push_back(parse_plane(p, "--texture-slice"));
    spec.objects.push_back(t);
  }

  insitu::CameraSpec& c = spec.camera;
  c.parallel = o.parallel;
  if (o.view_angle != 0) {
    if (!(o.view_angle > 0 && o.view_angle < 180)) fail("--view-angle: {} is not in (0, 180) degrees", o.view_angle);
    c.view_angle = o.view_angle;
  }
  if (!o.view_up.empty()) {
    c.view_up = parse_vec3(o.view_up, "--view-up");
    if (!(length(*c.view_up) > 0)) fail("--view-up: the zero vector");
  }
  if (!o.position.empty() || !o.focal_point.empty()) {
    if (o.position.empty() || o.focal_point.empty())
      fail("--camera-position and --focal-point go together (give both, or neither to fit the view)");
    c.position = parse_vec3(o.position, "--camera-position");
    c.focal_point = parse_vec3(o.focal_point, "--focal-point");
    if (!(length(*c.focal_point - *c.position) > 0)) fail("--camera-position: the camera sits on the focal point");
    const Vec3d up = c.view_up.value_or(Vec3d{0, 1, 0});
    if (!(length(cross(normalize(*c.focal_point - *c.position), up)) > 1e-9))
      fail("--view-up: parallel to the view direction (or zero)");
  }
  if (!(o.zoom > 0)) fail("--zoom: {} must be positive", o.zoom);
  c.azimuth = o.azimuth;
  c.elevation = o.elevation;
  c.zoom = o.zoom;
  annotations_from_flags(o, spec);
  // (The flags' values were checked against the same tables.)
  spec.parallel.mode = parallel::kFrameModeNames.parse(o.mode, "--mode");
  if (o.composite != "auto")
    spec.parallel.composite = parallel::kCompositeStrategyNames.parse(o.composite, "--composite");
  spec.parallel.radix_k = o.radix_k;
  spec.parallel.repartition = o.partition_method == "scotch";
  if (!spec.parallel.repartition)
    spec.parallel.partition = parallel::kPartitionMethodNames.parse(o.partition_method, "--partition-method");
  spec.parallel.weights = o.partition_weights;
  return spec;
}

/// The scene's "parallel" settings as the parallel layer's options.
insitu::ParallelRenderOptions parallel_options(const insitu::SceneSpec& spec, const RenderCommand& o) {
  insitu::ParallelRenderOptions p = insitu::parallel_render_options(spec.parallel);
  p.frames = o.frames;
  p.depth = !o.depth_output.empty();
  p.distribute.read = o.read;
  return p;
}

/// With a scene file only these say something the scene does not: where the output goes.
bool outside_the_scene(const CLI::Option& option) {
  for (const char* name : {"input", "--output", "--depth", "--rgba", "--frames", "--json", "--help", "--subdivision", "--step", "--time"})
    if (option.get_name() == name) return true;
  return false;
}

/// The image formats -o writes: PNG only (JPEG comes with the viewer's encoder). Checked
/// before anything is read or drawn, so a wrong name costs nothing.
void check_image_name(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return;
  fail("{}: cannot write {} images (strata render writes .png)",
       path, ext.empty() ? std::string("extension-less") : "'" + ext + "'");
}

void run(const RenderCommand& o, const CLI::App& cmd) {
  Stopwatch total;
  check_image_name(o.output);
  if (o.frames < 1) fail("--frames: {} must be at least 1", o.frames);
  insitu::SceneSpec spec;
  if (o.input.ends_with(".json")) {
    for (const CLI::Option* option : cmd.get_options())
      if (option->count() > 0 && !outside_the_scene(*option))
        fail("{}: with a scene file, {} belongs in the scene", o.input, option->get_name());
    spec = insitu::read_scene_json(o.input);
  } else {
    spec = scene_from_flags(o);
  }
  const parallel::Communicator comm = parallel::Communicator::world();
  insitu::ParallelFrame frame = insitu::render_distributed(comm, spec, parallel_options(spec, o));
  if (!comm.is_root()) return;  // rank 0 writes and reports
  const insitu::BuiltScene& built = frame.built;
  for (const auto& w : built.warnings) warning(w);
  const render::Camera& camera = built.camera;
  const int width = spec.width, height = spec.height;
  const render::RenderStats& stats = frame.stats;
  const render::Framebuffer* image = &frame.image;
  const double render_s = frame.median.seconds;
  const std::size_t triangles = frame.triangles;
  // What the cost model chose, and why (--json reports it as parallel.reason).
  if (comm.size() > 1) note(fmt::format("{} ranks: {}", comm.size(), frame.choice.reason));
  Stopwatch write_clock;
  if (!o.output.empty()) image->write_png(o.output);
  if (!o.depth_output.empty()) image->write_depth(o.depth_output);
  if (!o.rgba_output.empty()) image->write_rgba(o.rgba_output);
  const double write_s = write_clock.seconds();

  const double total_s = total.seconds();
  if (o.json) {
    nlohmann::json j;
    j["triangles"] = triangles;
    j["render_s"] = render_s;
    j["total_s"] = total_s;
    j["read_s"] = comm.size() > 1 ? frame.inputs.read_s : built.read_s;
    j["filter_s"] = frame.filter_s;  // the slowest rank's
    j["write_s"] = write_s;
    // The last frame's stages (render_s is the median frame).
    j["stages"] = {{"transform_s", stats.transform_s},
                   {"bin_s", stats.bin_s},
                   {"raster_s", stats.raster_s},
                   {"resolve_s", stats.resolve_s}};
    j["width"] = width;
    j["height"] = height;
    j["lines"] = stats.lines;
    j["binned"] = stats.binned;
    j["transparent_fragments"] = stats.transparent_fragments;
    j["threads"] = thread_count();
    j["ranks"] = comm.size();
    if (comm.size() > 1) {
      j["parallel"] = {{"mode", parallel::mode_name(frame.choice.mode)},
                       {"strategy", parallel::to_string(frame.choice.strategy)},
                       {"reason", frame.choice.reason},
                       {"partition_s", frame.inputs.partition_s},
                       {"distribute_s", frame.inputs.distribute_s},
                       {"local_render_s", frame.median.render_s},
                       {"composite_s", frame.median.composite_s},
                       {"gather_s", frame.median.gather_s},
                       {"resolve_s", frame.last.resolve_s},
                       {"bytes_sent", frame.composite.bytes_sent}};
      if (!frame.partition.method.empty())
        j["parallel"]["partition"] = {{"method", frame.partition.method},
                                      {"edge_cut", frame.partition.edge_cut},
                                      {"imbalance", frame.partition.imbalance}};
    }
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
  fmt::print("{} triangles rendered at {}x{} in {:.4f} s ({:.1f} M triangles/s), {:.3f} s in all{}\n", triangles, width,
             height, render_s, static_cast<double>(triangles) / render_s * 1e-6, total_s,
             o.output.empty() ? "" : " -> " + o.output);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto o = std::make_shared<RenderCommand>();
  CLI::App* cmd = app.add_subcommand("render", "Render surfaces of a mesh (boundary, contours, slices) to a PNG");
  cmd->add_option("input", o->input, "Input mesh (any format docs/io.md lists), or a scene file (.json, docs/scene.md)")
      ->required();
  add_read_options(cmd, o->read);
  cmd->add_option("-o,--output", o->output, "Output image (.png)")->required();
  cmd->add_flag("--boundary", o->boundary, "Draw the boundary surface (the default when nothing else is asked)");
  cmd->add_option("--contour", o->contours, "Isosurfaces FIELD=V1,V2,... (repeat for more fields)")->take_all();
  cmd->add_option("--slice", o->slices, "A slice plane ox,oy,oz,nx,ny,nz (repeat for more)")->take_all();
  cmd->add_option("--texture-slice", o->texture_slices,
                  "A texture-mapped slice plane ox,oy,oz,nx,ny,nz, coloured by the --color-by point field (repeat "
                  "for more)")
      ->take_all();
  cmd->add_option("--color-by", o->color_by, "Point or cell field to colour the surfaces by");
  cmd->add_option("--color-by-boundary", o->color_by_boundary, "Field to colour the boundary by (over --color-by)");
  cmd->add_option("--color-by-contour", o->color_by_contour, "Field to colour the isosurfaces by (over --color-by)");
  cmd->add_option("--color-by-slice", o->color_by_slice, "Field to colour the slices by (over --color-by)");
  cmd->add_option("--colormap-boundary", o->colormap_boundary, "Colour map of the boundary (over --colormap)");
  cmd->add_option("--colormap-contour", o->colormap_contour, "Colour map of the isosurfaces (over --colormap)");
  cmd->add_option("--colormap-slice", o->colormap_slice, "Colour map of the slices (over --colormap)");
  cmd->add_option("--component", o->component, "Component of a vector field (-1: magnitude)")->capture_default_str();
  cmd->add_option(
         "--colormap", o->colormap,
         "viridis, cool-warm, turbo, jet, inferno, ..., a ParaView preset name (\"Cool to Warm\"), or a ParaView .json")
      ->capture_default_str();
  cmd->add_option("--range", o->range, "Scalar range LO,HI of the colour map (default: the field's)");
  cmd->add_option("--color", o->color, "Solid surface colour: a CSS name (steelblue), #rrggbb or r,g,b in 0..1")
      ->capture_default_str();
  cmd->add_flag("--edges", o->edges, "Draw the surfaces with their edges");
  cmd->add_flag("--wireframe", o->wireframe, "Draw only the edges");
  cmd->add_option("--edge-color", o->edge_color, "Edge colour")->capture_default_str();
  cmd->add_option("--line-width", o->line_width, "Edge width in pixels, 1 to 3")->capture_default_str();
  cmd->add_option("--opacity", o->opacity,
                  "Opacity of the boundary and isosurfaces, in (0, 1]; below 1 they are transparent")
      ->capture_default_str();
  cmd->add_option("--slice-opacity", o->slice_opacity, "Opacity of the slices, in (0, 1]")->capture_default_str();
  cmd->add_flag("--cull-back-faces", o->cull, "Skip triangles facing away from the camera (closed surfaces only)");
  cmd->add_option("--shading", o->shading, "phong (per pixel) or gouraud (per vertex)")
      ->check(CLI::IsMember(render::kShadingNames.names()))
      ->capture_default_str();
  cmd->add_option("--ambient", o->ambient, "Ambient light term in 0..1 (added to every pixel's colour)")
      ->capture_default_str();
  cmd->add_option("--diffuse", o->diffuse, "Diffuse light term in 0..1 (1: a face-on surface shows its map colour)")
      ->capture_default_str();
  cmd->add_option("--specular", o->specular, "Specular (white highlight) term in 0..1")->capture_default_str();
  cmd->add_option("--specular-power", o->specular_power, "Specular exponent (larger: smaller highlights)")
      ->capture_default_str();
  cmd->add_flag("--no-lighting", o->no_lighting, "Draw every pixel in its colour-map colour, unlit");
  cmd->add_option("--feature-angle", o->feature_angle,
                  "Degrees: a boundary's normals split where faces meet at a larger angle (180: all smooth)")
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
  cmd->add_option("--background", o->background, "Background colour: a CSS name, #rrggbb or r,g,b in 0..1")
      ->capture_default_str();
  cmd->add_flag("--ssaa", o->ssaa, "2x2 supersampling (edges blend with the background)");
  cmd->add_option("--depth", o->depth_output, "Also write the depth buffer as raw float32, rows top to bottom");
  cmd->add_option("--rgba", o->rgba_output, "Also write the image as raw RGBA8 bytes, rows top to bottom");
  cmd->add_option("--frames", o->frames, "Render this many frames and report the median after the first")
      ->capture_default_str();
  cmd->add_option("--shrink", o->shrink, "Draw every element shrunk toward its centroid by this factor in (0, 1]");
  cmd->add_flag("--element-edges", o->element_edges, "Draw every edge of every element");
  cmd->add_option("--partition", o->partition, "Colour the surfaces by this cell field of partition ids");
  cmd->add_option("--clip", o->clips, "Clip by a plane ox,oy,oz,nx,ny,nz, keeping the side the normal points to")
      ->take_all();
  cmd->add_option("--clip-mode", o->clip_mode, "exact (cut cells) or element (keep whole cells by centroid)")
      ->check(CLI::IsMember({"exact", "element"}))
      ->capture_default_str();
  cmd->add_flag("--clip-inside-out", o->clip_inside_out, "Keep the complement of the clipped region instead");
  cmd->add_flag("--scalar-bar", o->scalar_bar, "Draw a scalar bar of the --color-by field at the right");
  cmd->add_option("--scalar-bar-title", o->scalar_bar_title, "The scalar bar's title (default: the field's name)");
  cmd->add_flag("--axes", o->axes, "Draw an axes triad (X red, Y green, Z blue) at the bottom left");
  cmd->add_flag("--bounding-box", o->bounding_box, "Draw the edges of the drawn bounds, depth-tested");
  cmd->add_option("--mode", o->mode, "Distributed frames: sort-last, sort-middle, or auto (the cost model picks)")
      ->check(CLI::IsMember(parallel::kFrameModeNames.names()))
      ->capture_default_str();
  cmd->add_option("--composite", o->composite, "Sort-last compositing: direct-send, binary-swap, radix-k, or auto")
      ->check(CLI::IsMember(with(std::vector<std::string>{"auto"}, parallel::kCompositeStrategyNames.names())))
      ->capture_default_str();
  cmd->add_option("--radix-k", o->radix_k, "Group size of radix-k compositing")
      ->check(CLI::Range(2, 64))
      ->capture_default_str();
  cmd->add_option("--partition-method", o->partition_method,
                  "How rank 0 partitions an input under mpiexec: metis, shell, blocks, or auto; scotch "
                  "repartitions a .pvtu's pieces across the ranks with PT-Scotch")
      ->check(CLI::IsMember(with(parallel::kPartitionMethodNames.names(), {"scotch"})))
      ->capture_default_str();
  cmd->add_option("--partition-weights", o->partition_weights, "Cell field of partition weights (cell cost)");
  cmd->add_flag("--json", o->json, "Print one JSON object: triangles, render_s, total_s, camera, ...");
  cmd->callback([o, cmd] { run(*o, *cmd); });
}

}  // namespace strata::cli
