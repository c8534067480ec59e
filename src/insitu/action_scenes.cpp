#include "insitu/action_scenes.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <fmt/ranges.h>

#include "core/error.hpp"
#include "insitu/scene_json.hpp"
#include "render/color_map.hpp"

namespace strata::insitu {
namespace {

/// One of Ascent's filters as a PipelineStep.
PipelineStep step_of(const FilterStep& f, const std::string& pipeline) {
  using Type = FilterStep::Type;
  using Kind = PipelineStep::Kind;
  PipelineStep s;
  s.name = f.path.empty() ? fmt::format("pipelines/{}/{}", pipeline, f.name) : f.path;
  s.field = f.field;
  switch (f.type) {
    case Type::Contour:
      s.kind = Kind::Contour;
      s.values = f.iso_values;
      s.levels = f.levels;
      break;
    case Type::Slice:
      s.kind = Kind::Slice;
      s.planes = {filters::Plane{f.point, f.normal}};
      s.relative = f.point_offsets;
      s.offsets = f.offsets;
      break;
    case Type::ThreeSlice:
      s.kind = Kind::ThreeSlice;
      s.offsets = f.offsets;
      break;
    case Type::Threshold:
      s.kind = Kind::Threshold;
      s.min = f.min_value;
      s.max = f.max_value;
      break;
    case Type::Clip:
      // Ascent removes the side the normal points to; strata's clip keeps it.
      s.kind = Kind::Clip;
      s.planes = {filters::Plane{f.point, f.normal * -1.0}};
      s.inside_out = f.invert;
      break;
    case Type::Recenter:
    case Type::Calculator:
      s.kind = f.type == Type::Recenter ? Kind::Recenter : Kind::Calculator;
      s.association = f.association == "element" ? mesh::Association::Cell : mesh::Association::Point;
      s.expressions = f.expressions;
      s.output_name = f.output_name;
      break;
    case Type::Warp:
    case Type::Glyph:
      s.kind = f.type == Type::Warp ? Kind::Warp : Kind::Glyph;
      s.scale = f.scale;
      s.count = f.count;
      break;
  }
  return s;
}

void append_steps(const Actions& actions, const std::string& name, std::vector<PipelineStep>& steps,
                  std::vector<std::string>& visiting) {
  if (name.empty()) return;
  if (std::find(visiting.begin(), visiting.end(), name) != visiting.end())
    fail("pipelines/{}: the pipelines start from each other in a cycle ({} -> {})", name, fmt::join(visiting, " -> "),
         name);
  const PipelineAction* p = actions.find_pipeline(name);
  if (!p) fail("no pipeline '{}'", name);
  visiting.push_back(name);
  append_steps(actions, p->input, steps, visiting);
  for (const FilterStep& f : p->filters) steps.push_back(step_of(f, name));
  visiting.pop_back();
}

render::Rgba8 rgba_of(const Rgb& c) {
  auto level = [](double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255 + 0.5); };
  return {level(c.r), level(c.g), level(c.b), 255};
}

/// The objects of one plot.
/// The objects of one plot; a strata_scene plot's "parallel" settings go to `parallel`.
std::vector<ObjectSpec> plot_objects(const Actions& actions, const PlotAction& plot, const std::string& source,
                                     ParallelSpec& parallel) {
  const std::vector<PipelineStep> steps = pipeline_steps(actions, plot.pipeline);
  const std::string input = plot.topology.empty() ? source : plot.topology;
  if (plot.type == PlotAction::Type::StrataScene) {
    SceneSpec scene =
        plot.scene_file.empty() ? parse_scene_json(plot.scene_json, plot.path) : read_scene_json(plot.scene_file);
    for (ObjectSpec& o : scene.objects) {
      o.name = fmt::format("{}/{}", plot.path, o.name);
      o.pipeline.insert(o.pipeline.begin(), steps.begin(), steps.end());
    }
    parallel = scene.parallel;
    return scene.objects;
  }
  ObjectSpec o;
  o.name = plot.path;
  o.input = input;
  o.pipeline = steps;
  if (plot.type == PlotAction::Type::Mesh) {
    o.mode = ObjectMode::Wireframe;
    o.edge_color = {255, 255, 255, 255};
    return {o};
  }
  o.color_by = plot.field;
  o.colormap = colormap_for_table(plot.color_table.name, plot.path + "/color_table/name");
  if (plot.color_table.min || plot.color_table.max) {
    if (!plot.color_table.min || !plot.color_table.max)
      fail("{}: min_value and max_value go together (give both, or neither for the field's range)", plot.path);
    o.range = std::make_pair(*plot.color_table.min, *plot.color_table.max);
  }
  return {o};
}

CameraSpec camera_of(const CameraAction& c) {
  CameraSpec s;
  s.position = c.position;
  s.focal_point = c.look_at;
  s.view_up = c.up;
  s.view_angle = c.fov;
  s.azimuth = c.azimuth;
  s.elevation = c.elevation;
  s.zoom = c.zoom;
  return s;
}

}  // namespace

PipelineStep pipeline_step(const FilterStep& filter, const std::string& pipeline) { return step_of(filter, pipeline); }

std::vector<PipelineStep> pipeline_steps(const Actions& actions, const std::string& name) {
  std::vector<PipelineStep> steps;
  std::vector<std::string> visiting;
  append_steps(actions, name, steps, visiting);
  return steps;
}

std::string colormap_for_table(const std::string& table, const std::string& path) {
  std::string key;
  for (char c : table)
    key += c == ' ' || c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (key == "cool-to-warm" || key == "coolwarm") key = "cool-warm";
  if (key == "gray" || key == "grey" || key == "greyscale") key = "grayscale";
  const auto names = render::ColorMap::builtin_names();
  if (std::find(names.begin(), names.end(), key) == names.end())
    fail("{}: no color table '{}' in strata (it has: cool to warm, {})", path, table, fmt::join(names, ", "));
  return key;
}

std::vector<PlannedRender> plan_renders(const Actions& actions, const std::string& source, std::int64_t cycle,
                                        const std::string& default_dir) {
  std::vector<PlannedRender> out;
  for (const SceneAction& scene : actions.scenes) {
    std::vector<ObjectSpec> objects;
    ParallelSpec parallel;
    bool coloured = false, strata_scene = false;
    for (const PlotAction& plot : scene.plots) {
      strata_scene |= plot.type == PlotAction::Type::StrataScene;
      try {
        for (ObjectSpec& o : plot_objects(actions, plot, source, parallel)) {
          coloured |= !o.color_by.empty();
          objects.push_back(std::move(o));
        }
      } catch (const Error& e) {
        if (std::string_view(e.what()).starts_with(plot.path)) throw;
        throw Error(fmt::format("{}: {}", plot.path, e.what()));
      }
    }
    for (const RenderAction& render : scene.renders) {
      PlannedRender r;
      r.name = render.path;
      r.key = scene.name + "/" + render.name;
      const std::filesystem::path image = render_image_file(render, cycle);
      r.file = image.is_absolute() ? image.string() : (std::filesystem::path(default_dir) / image).string();
      r.spec.objects = objects;
      r.spec.parallel = parallel;
      // Messages name Ascent's keys, unless strata scenes (with their own keys) are mixed in.
      if (!strata_scene) r.spec.syntax = SceneSpec::Syntax::Actions;
      r.spec.width = render.width;
      r.spec.height = render.height;
      r.spec.camera = camera_of(render.camera);
      if (render.bg_color) r.spec.background = rgba_of(*render.bg_color);
      if (render.fg_color) r.spec.annotations.text_color = rgba_of(*render.fg_color);
      // Ascent's annotations: the color bar of the first coloured plot (as its color
      // table's annotation flag asks).
      bool bar = false;
      for (const PlotAction& plot : scene.plots)
        bar |= plot.type == PlotAction::Type::Pseudocolor && plot.color_table.annotation;
      r.spec.annotations.scalar_bar = render.annotations && coloured && bar;
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace strata::insitu
