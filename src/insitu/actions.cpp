#include "insitu/actions.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "core/error.hpp"

namespace strata::insitu {
namespace actions_detail {

using Keys = std::initializer_list<std::string_view>;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

std::string join_keys(Keys keys) {
  std::string out;
  for (std::string_view key : keys) out += fmt::format("{}'{}'", out.empty() ? "" : ", ", key);
  return out;
}

/// What a node holds, for "expected X, got Y".
std::string describe(const Node& node) {
  switch (node.kind()) {
    case Node::Kind::Empty:
      return "nothing";
    case Node::Kind::Object:
      return "an object";
    case Node::Kind::String:
      return fmt::format("string \"{}\"", node.as_string());
    case Node::Kind::Int64:
      return fmt::format("number {}", node.as_int64());
    case Node::Kind::Float64:
      return fmt::format("number {}", node.as_double());
    case Node::Kind::Array:
      return fmt::format("a list of {} numbers", node.array_size());
    case Node::Kind::List:
      return "a list";
  }
  return "?";
}

std::string text_of(const Node& node, const std::string& path) {
  if (!node.is_string()) fail("{}: expected a string, got {}", path, describe(node));
  return node.as_string();
}

std::string name_of(const Node& node, const std::string& path) {
  std::string name = text_of(node, path);
  if (name.empty()) fail("{}: expected a name, got an empty string", path);
  return name;
}

double number_of(const Node& node, const std::string& path) {
  if (!node.is_number()) fail("{}: expected a number, got {}", path, describe(node));
  return node.as_double();
}

double number_in(const Node& node, const std::string& path, double lo, double hi) {
  const double value = number_of(node, path);
  if (!(value >= lo && value <= hi)) fail("{}: {} is outside [{}, {}]", path, value, lo, hi);
  return value;
}

int integer_in(const Node& node, const std::string& path, int lo, int hi) {
  const double value = number_of(node, path);
  if (std::floor(value) != value) fail("{}: expected an integer, got {}", path, describe(node));
  if (value < lo || value > hi) fail("{}: {} is outside [{}, {}]", path, value, lo, hi);
  return static_cast<int>(value);
}

/// Ascent's booleans are the strings "true" and "false" (JSON's true and false read as those).
bool flag_of(const Node& node, const std::string& path) {
  if (node.is_string() && (node.as_string() == "true" || node.as_string() == "false"))
    return node.as_string() == "true";
  fail("{}: expected \"true\" or \"false\", got {}", path, describe(node));
}

std::vector<double> numbers_of(const Node& node, const std::string& path) {
  if (node.is_number()) return {node.as_double()};
  if (node.is_array() && node.array_size() > 0) {
    const DataArray array = node.to_data_array();
    std::vector<double> values(array.size());
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = array.as_double(i);
    return values;
  }
  fail("{}: expected a number or a list of numbers, got {}", path, describe(node));
}

/// [x, y, z] (Ascent's camera vectors and colors).
Vec3d triple_of(const Node& node, const std::string& path) {
  if (!node.is_array() || node.array_size() != 3)
    fail("{}: expected a list of 3 numbers, got {}", path, describe(node));
  const DataArray array = node.to_data_array();
  return {array.as_double(0), array.as_double(1), array.as_double(2)};
}

std::vector<std::string> names_of(const Node& node, const std::string& path) {
  std::vector<std::string> names;
  if (node.is_array() && node.array_size() == 0) return names;  // ([] parses as an empty array)
  if (!node.is_list()) fail("{}: expected a list of names, got {}", path, describe(node));
  for (std::size_t i = 0; i < node.child_count(); ++i)
    names.push_back(name_of(node.child_at(i), fmt::format("{}[{}]", path, i)));
  return names;
}

/// The named children of an object that maps names to things ("pipelines", "plots", ...).
std::vector<const Node*> entries_of(const Node& node, const std::string& path, std::string_view what) {
  if (!node.is_object() && !node.is_empty())  // ({} parses as an empty node)
    fail("{}: expected an object of named {}, got {}", path, what, describe(node));
  std::vector<const Node*> entries;
  for (const Node& child : node.children()) entries.push_back(&child);
  return entries;
}

/// One object of known keys: refuses unknown keys, and keys Ascent has that strata does not
/// support, when made; then hands out the keys it has.
class Reader {
 public:
  /// `node` null or empty: an object without keys.
  Reader(const Node* node, std::string path, Keys allowed, Keys unsupported = {}, std::string_view hint = {})
      : node_(node), path_(std::move(path)) {
    if (node_ == nullptr || node_->is_empty()) return;
    if (!node_->is_object()) fail("{}: expected an object, got {}", path_, describe(*node_));
    for (const Node& child : node_->children()) {
      const auto in = [&](Keys keys) { return std::find(keys.begin(), keys.end(), child.name()) != keys.end(); };
      if (in(allowed)) continue;
      if (in(unsupported))
        fail("{}/{}: Ascent's '{}' is not supported by strata{}{}", path_, child.name(), child.name(),
             hint.empty() ? "" : " ", hint);
      fail("{}/{}: unknown key (expected {})", path_, child.name(), join_keys(allowed));
    }
  }

  const std::string& path() const { return path_; }
  std::string path_of(std::string_view key) const { return fmt::format("{}/{}", path_, key); }
  const Node* get(std::string_view key) const {
    return node_ != nullptr && node_->is_object() ? node_->find(key) : nullptr;
  }
  bool has(std::string_view key) const { return get(key) != nullptr; }
  const Node& need(std::string_view key, std::string_view why = {}) const {
    const Node* child = get(key);
    if (child == nullptr) fail("{}: missing '{}'{}{}", path_, key, why.empty() ? "" : " ", why);
    return *child;
  }

  std::string text(std::string_view key) const { return text_of(need(key), path_of(key)); }
  std::string optional_name(std::string_view key) const {
    const Node* child = get(key);
    return child != nullptr ? name_of(*child, path_of(key)) : std::string();
  }
  std::optional<double> optional_number(std::string_view key) const {
    const Node* child = get(key);
    if (child == nullptr) return std::nullopt;
    return number_of(*child, path_of(key));
  }
  bool flag(std::string_view key, bool fallback) const {
    const Node* child = get(key);
    return child != nullptr ? flag_of(*child, path_of(key)) : fallback;
  }
  /// {x, y, z} (Ascent's filter points and normals).
  Vec3d xyz(std::string_view key) const {
    const Reader r(&need(key), path_of(key), {"x", "y", "z"});
    return {number_of(r.need("x"), r.path_of("x")), number_of(r.need("y"), r.path_of("y")),
            number_of(r.need("z"), r.path_of("z"))};
  }

 private:
  const Node* node_;
  std::string path_;
};

// --- Pipelines -----------------------------------------------------------------------

void parse_contour(const Reader& p, FilterStep& step) {
  step.field = name_of(p.need("field"), p.path_of("field"));
  const Node* values = p.get("iso_values");
  const Node* levels = p.get("levels");
  if (values != nullptr && levels != nullptr) fail("{}: give 'iso_values' or 'levels', not both", p.path());
  if (values == nullptr && levels == nullptr) fail("{}: missing 'iso_values' or 'levels'", p.path());
  if (values != nullptr) step.iso_values = numbers_of(*values, p.path_of("iso_values"));
  if (levels != nullptr) step.levels = integer_in(*levels, p.path_of("levels"), 1, 1000000);
}

void parse_slice(const Reader& p, FilterStep& step) {
  const Node& point = p.need("point");
  if (point.is_object() && (point.has("x_offset") || point.has("y_offset") || point.has("z_offset"))) {
    const Reader r(&point, p.path_of("point"), {"x_offset", "y_offset", "z_offset"});
    step.point_offsets = true;
    step.offsets = {number_in(r.need("x_offset"), r.path_of("x_offset"), -1, 1),
                    number_in(r.need("y_offset"), r.path_of("y_offset"), -1, 1),
                    number_in(r.need("z_offset"), r.path_of("z_offset"), -1, 1)};
  } else {
    step.point = p.xyz("point");
  }
  step.normal = p.xyz("normal");
  if (step.normal == Vec3d{}) fail("{}: the normal is zero", p.path_of("normal"));
}

void parse_three_slice(const Reader& p, FilterStep& step) {
  const auto offset = [&](std::string_view key) {
    const Node* child = p.get(key);
    return child != nullptr ? number_in(*child, p.path_of(key), -1, 1) : 0.0;
  };
  step.offsets = {offset("x_offset"), offset("y_offset"), offset("z_offset")};
}

void parse_threshold(const Reader& p, FilterStep& step) {
  step.field = name_of(p.need("field"), p.path_of("field"));
  step.min_value = number_of(p.need("min_value"), p.path_of("min_value"));
  step.max_value = number_of(p.need("max_value"), p.path_of("max_value"));
  if (step.min_value > step.max_value)
    fail("{}: min_value {} is above max_value {}", p.path(), step.min_value, step.max_value);
  step.invert = p.flag("invert", false);
}

void parse_clip(const Reader& p, FilterStep& step) {
  const Reader plane(&p.need("plane", "(strata clips by a plane)"), p.path_of("plane"), {"point", "normal"});
  step.point = plane.xyz("point");
  step.normal = plane.xyz("normal");
  if (step.normal == Vec3d{}) fail("{}: the normal is zero", plane.path_of("normal"));
  step.invert = p.flag("invert", false);
}

// Ascent's association names: "vertex" (points) or "element" (cells).
std::string association_of(const Reader& p) {
  const std::string a = name_of(p.need("association"), p.path_of("association"));
  if (a != "vertex" && a != "element") fail("{}: '{}' is not vertex or element", p.path_of("association"), a);
  return a;
}

FilterStep parse_filter(const Node& node, const std::string& name, const std::string& path) {
  const Reader r(&node, path, {"type", "params"});
  FilterStep step;
  step.name = name;
  step.path = path;
  std::string type = name_of(r.need("type"), r.path_of("type"));
  const std::string written = type;
  if (type.size() > 3 && type.compare(0, 3, "exa") == 0) type = type.substr(3);  // (Ascent's "exa" spellings)
  const Node* params = r.get("params");
  const std::string params_path = r.path_of("params");
  if (type == "contour") {
    step.type = FilterStep::Type::Contour;
    parse_contour(Reader(params, params_path, {"field", "iso_values", "levels"}, {"use_contour_tree"}), step);
  } else if (type == "slice") {
    step.type = FilterStep::Type::Slice;
    const Reader p(params, params_path, {"point", "normal", "topology"}, {"sphere", "cylinder", "box", "plane"},
                   "(strata slices by point and normal)");
    parse_slice(p, step);
    step.topology = p.optional_name("topology");
  } else if (type == "3slice" || type == "three_slice") {
    step.type = FilterStep::Type::ThreeSlice;
    const Reader p(params, params_path, {"x_offset", "y_offset", "z_offset", "topology"});
    parse_three_slice(p, step);
    step.topology = p.optional_name("topology");
  } else if (type == "threshold") {
    step.type = FilterStep::Type::Threshold;
    const Reader p(params, params_path, {"field", "min_value", "max_value", "invert", "topology"},
                   {"extract", "sphere", "cylinder", "box", "plane", "multi_plane"},
                   "(strata thresholds a field between min_value and max_value)");
    parse_threshold(p, step);
    step.topology = p.optional_name("topology");
  } else if (type == "clip") {
    step.type = FilterStep::Type::Clip;
    const Reader p(params, params_path, {"plane", "invert", "topology"}, {"sphere", "cylinder", "box", "multi_plane"},
                   "(strata's clip cuts by a plane: use 'plane')");
    parse_clip(p, step);
    step.topology = p.optional_name("topology");
  } else if (type == "recenter") {
    step.type = FilterStep::Type::Recenter;
    const Reader p(params, params_path, {"field", "association"});
    step.field = name_of(p.need("field"), p.path_of("field"));
    step.association = association_of(p);
  } else if (type == "vector_magnitude") {
    step.type = FilterStep::Type::Calculator;
    const Reader p(params, params_path, {"field", "output_name"});
    step.field = name_of(p.need("field"), p.path_of("field"));
    step.expressions = {fmt::format("mag(\"{}\")", step.field)};
    step.output_name = p.has("output_name") ? p.optional_name("output_name") : step.field + "_magnitude";
  } else if (type == "composite_vector") {
    step.type = FilterStep::Type::Calculator;
    const Reader p(params, params_path, {"field1", "field2", "field3", "output_name"});
    for (const char* key : {"field1", "field2", "field3"})
      if (p.has(key)) step.expressions.push_back(fmt::format("\"{}\"", name_of(p.need(key), p.path_of(key))));
    if (step.expressions.size() < 2) fail("{}: composite_vector needs field1 and field2 (and field3)", p.path());
    step.output_name = p.optional_name("output_name");
    if (step.output_name.empty()) fail("{}: missing 'output_name'", p.path());
  } else if (type == "calculator") {
    step.type = FilterStep::Type::Calculator;
    const Reader p(params, params_path, {"expression", "output_name", "association"});
    const Node& e = p.need("expression");
    if (e.is_list()) {
      for (const Node& c : e.children()) step.expressions.push_back(text_of(c, p.path_of("expression")));
    } else {
      step.expressions = {p.text("expression")};
    }
    step.output_name = p.has("output_name") ? p.optional_name("output_name") : "Result";
    if (p.has("association")) step.association = association_of(p);
  } else if (type == "warp") {
    step.type = FilterStep::Type::Warp;
    const Reader p(params, params_path, {"field", "scale"});
    step.field = name_of(p.need("field"), p.path_of("field"));
    step.scale = p.optional_number("scale").value_or(1.0);
  } else if (type == "glyph") {
    step.type = FilterStep::Type::Glyph;
    const Reader p(params, params_path, {"field", "scale", "count"});
    step.field = name_of(p.need("field"), p.path_of("field"));
    step.scale = p.optional_number("scale").value_or(1.0);
    if (const Node* count = p.get("count")) step.count = integer_in(*count, p.path_of("count"), 1, 10000000);
  } else {
    fail("{}: filter type '{}' is not supported by strata (it runs contour, slice, 3slice, threshold, clip, "
         "recenter, vector_magnitude, composite_vector, calculator, warp and glyph)",
         r.path_of("type"), written);
  }
  return step;
}

PipelineAction parse_pipeline(const Node& node, const std::string& path) {
  PipelineAction pipeline;
  pipeline.name = node.name();
  pipeline.path = path;
  if (!node.is_object() && !node.is_empty())  // ({} parses as an empty node)
    fail("{}: expected an object of named filters, got {}", path, describe(node));
  for (const Node& child : node.children()) {
    const std::string child_path = fmt::format("{}/{}", path, child.name());
    if (child.name() == "pipeline") {
      pipeline.input = name_of(child, child_path);
    } else if (child.name() == "type" || child.name() == "params") {
      fail("{}: a filter's '{}' goes inside a named filter ({}/f1/{})", child_path, child.name(), path, child.name());
    } else {
      pipeline.filters.push_back(parse_filter(child, child.name(), child_path));
    }
  }
  if (pipeline.filters.empty()) fail("{}: the pipeline has no filters", path);
  return pipeline;
}

// --- Scenes --------------------------------------------------------------------------

std::string_view plot_type_name(PlotAction::Type type) {
  switch (type) {
    case PlotAction::Type::Pseudocolor:
      return "pseudocolor";
    case PlotAction::Type::Mesh:
      return "mesh";
    case PlotAction::Type::StrataScene:
      return "strata_scene";
  }
  return "?";
}

PlotAction parse_plot(const Node& node, const std::string& path) {
  const Reader r(&node, path,
                 {"type", "pipeline", "field", "topology", "color_table", "min_value", "max_value", "params"},
                 {"points", "samples", "overlay", "show_internal"});
  PlotAction plot;
  plot.name = node.name();
  plot.path = path;
  const std::string type = name_of(r.need("type"), r.path_of("type"));
  if (type == "pseudocolor") {
    plot.type = PlotAction::Type::Pseudocolor;
  } else if (type == "mesh") {
    plot.type = PlotAction::Type::Mesh;
  } else if (type == "strata_scene") {
    plot.type = PlotAction::Type::StrataScene;
  } else {
    fail("{}: plot type '{}' is not supported by strata (it draws pseudocolor, mesh and strata_scene)",
         r.path_of("type"), type);
  }
  plot.pipeline = r.optional_name("pipeline");
  plot.topology = r.optional_name("topology");
  const Reader params(r.get("params"), r.path_of("params"), {"field", "scene", "file"});
  if (r.has("field") && params.has("field")) fail("{}: the field is given twice (field and params/field)", path);
  plot.field = r.has("field") ? r.optional_name("field") : params.optional_name("field");
  if (plot.type == PlotAction::Type::Pseudocolor && plot.field.empty())
    fail("{}: missing 'field' (a pseudocolor plot colors by a field)", path);
  if (plot.type == PlotAction::Type::Mesh && !plot.field.empty())
    fail("{}: a mesh plot draws the mesh's edges and takes no field", path);
  if (plot.type == PlotAction::Type::StrataScene) {
    const Node* scene = params.get("scene");
    const Node* file = params.get("file");
    if ((scene == nullptr) == (file == nullptr))
      fail("{}: a strata_scene plot needs one of 'scene' (a scene object) and 'file' (a scene file)", params.path());
    if (scene != nullptr) {
      if (!scene->is_object()) fail("{}: expected a scene object, got {}", params.path_of("scene"), describe(*scene));
      plot.scene_json = scene->to_json(-1);
    } else {
      plot.scene_file = name_of(*file, params.path_of("file"));
    }
  } else if (params.has("scene") || params.has("file")) {
    fail("{}: only strata_scene plots take params/{}", params.path(), params.has("scene") ? "scene" : "file");
  }
  if (const Node* table = r.get("color_table")) {
    const Reader t(table, r.path_of("color_table"), {"name", "reverse", "annotation"}, {"discrete", "control_points"});
    if (t.has("name")) plot.color_table.name = name_of(t.need("name"), t.path_of("name"));
    plot.color_table.reverse = t.flag("reverse", false);
    plot.color_table.annotation = t.flag("annotation", true);
  }
  plot.color_table.min = r.optional_number("min_value");
  plot.color_table.max = r.optional_number("max_value");
  if (plot.color_table.min && plot.color_table.max && *plot.color_table.min > *plot.color_table.max)
    fail("{}: min_value {} is above max_value {}", path, *plot.color_table.min, *plot.color_table.max);
  if (plot.type == PlotAction::Type::Mesh && (r.has("color_table") || r.has("min_value") || r.has("max_value")))
    fail("{}: a mesh plot has no color table", path);
  return plot;
}

Rgb color_of(const Node& node, const std::string& path) {
  const Vec3d c = triple_of(node, path);
  for (int i = 0; i < 3; ++i)
    if (!(c[i] >= 0 && c[i] <= 1)) fail("{}: component {} is {}, outside [0, 1]", path, i, c[i]);
  return {c.x, c.y, c.z};
}

/// The image name fields of a render (or of a scene's default render).
void parse_image_name(const Reader& r, RenderAction& render) {
  if (r.has("image_prefix") && r.has("image_name")) fail("{}: give 'image_prefix' or 'image_name', not both", r.path());
  if (r.has("image_prefix")) {
    render.image_prefix = name_of(r.need("image_prefix"), r.path_of("image_prefix"));
    try {
      (void)expand_image_name(render.image_prefix, 0);
    } catch (const Error& e) {
      fail("{}: {}", r.path_of("image_prefix"), e.what());
    }
  } else if (r.has("image_name")) {
    render.image_name = name_of(r.need("image_name"), r.path_of("image_name"));
  }
}

RenderAction parse_render(const Node& node, const std::string& path) {
  const Reader r(
      &node, path,
      {"image_prefix", "image_name", "image_width", "image_height", "camera", "annotations", "bg_color", "fg_color"},
      {"type", "scene_bounds", "render_bg", "world_annotations", "screen_annotations", "shading", "use_original_bounds",
       "dataset_bounds", "auto_camera", "color_bar_position", "db_name", "output_path", "phi", "theta", "axis_scale_x",
       "axis_scale_y", "axis_scale_z"});
  RenderAction render;
  render.name = node.name();
  render.path = path;
  parse_image_name(r, render);
  if (render.image_prefix.empty() && render.image_name.empty())
    fail("{}: missing 'image_prefix' or 'image_name'", path);
  if (const Node* w = r.get("image_width")) render.width = integer_in(*w, r.path_of("image_width"), 1, 16384);
  if (const Node* h = r.get("image_height")) render.height = integer_in(*h, r.path_of("image_height"), 1, 16384);
  render.annotations = r.flag("annotations", true);
  if (const Node* c = r.get("bg_color")) render.bg_color = color_of(*c, r.path_of("bg_color"));
  if (const Node* c = r.get("fg_color")) render.fg_color = color_of(*c, r.path_of("fg_color"));
  if (const Node* camera = r.get("camera")) {
    const Reader c(camera, r.path_of("camera"), {"position", "look_at", "up", "fov", "azimuth", "elevation", "zoom"},
                   {"xpan", "ypan", "near_plane", "far_plane"});
    CameraAction& out = render.camera;
    if (const Node* v = c.get("position")) out.position = triple_of(*v, c.path_of("position"));
    if (const Node* v = c.get("look_at")) out.look_at = triple_of(*v, c.path_of("look_at"));
    if (const Node* v = c.get("up")) {
      out.up = triple_of(*v, c.path_of("up"));
      if (*out.up == Vec3d{}) fail("{}: the up vector is zero", c.path_of("up"));
    }
    if (const Node* v = c.get("fov")) {
      out.fov = number_of(*v, c.path_of("fov"));
      if (!(*out.fov > 0 && *out.fov < 180)) fail("{}: {} is outside (0, 180) degrees", c.path_of("fov"), *out.fov);
    }
    out.azimuth = c.optional_number("azimuth").value_or(0);
    out.elevation = c.optional_number("elevation").value_or(0);
    out.zoom = c.optional_number("zoom").value_or(1);
    if (!(out.zoom > 0)) fail("{}: the zoom must be above 0, got {}", c.path_of("zoom"), out.zoom);
  }
  return render;
}

SceneAction parse_scene(const Node& node, const std::string& path) {
  const Reader r(&node, path, {"plots", "renders", "image_prefix", "image_name"});
  SceneAction scene;
  scene.name = node.name();
  scene.path = path;
  const std::string plots_path = r.path_of("plots");
  for (const Node* plot : entries_of(r.need("plots", "(a scene draws at least one plot)"), plots_path, "plots"))
    scene.plots.push_back(parse_plot(*plot, fmt::format("{}/{}", plots_path, plot->name())));
  if (scene.plots.empty()) fail("{}: the scene has no plots", plots_path);
  RenderAction fallback;  // (the scene's own image name: checked always, used when it has no renders)
  parse_image_name(r, fallback);
  if (const Node* renders = r.get("renders")) {
    const std::string renders_path = r.path_of("renders");
    for (const Node* render : entries_of(*renders, renders_path, "renders"))
      scene.renders.push_back(parse_render(*render, fmt::format("{}/{}", renders_path, render->name())));
  }
  if (scene.renders.empty()) {  // Ascent's default render: 1024x1024, the scene's image name
    fallback.name = "default";
    fallback.path = path;
    if (fallback.image_prefix.empty() && fallback.image_name.empty()) fallback.image_prefix = scene.name + "_";
    scene.renders.push_back(std::move(fallback));
  }
  return scene;
}

// --- Extracts and triggers -----------------------------------------------------------

ExtractAction parse_extract(const Node& node, const std::string& path) {
  const Reader r(&node, path, {"type", "pipeline", "params"});
  ExtractAction extract;
  extract.name = node.name();
  extract.path = path;
  const std::string type = name_of(r.need("type"), r.path_of("type"));
  if (type != "relay")
    fail("{}: extract type '{}' is not supported by strata (it writes relay extracts)", r.path_of("type"), type);
  extract.pipeline = r.optional_name("pipeline");
  const Reader p(&r.need("params", "(a relay extract needs params/path)"), r.path_of("params"),
                 {"path", "protocol", "fields"}, {"topologies", "num_files", "refinement_level", "hdf5_options"});
  extract.output_path = name_of(p.need("path"), p.path_of("path"));
  if (p.has("protocol")) {
    extract.protocol = name_of(p.need("protocol"), p.path_of("protocol"));
    static constexpr std::string_view kProtocols[] = {"vtk",
                                                      "vtu",
                                                      "vtp",
                                                      "blueprint",
                                                      "blueprint/mesh/hdf5",
                                                      "hdf5",
                                                      "blueprint/mesh/yaml",
                                                      "yaml",
                                                      "blueprint/mesh/json",
                                                      "json",
                                                      "silo",
                                                      "overlink"};
    if (std::find(std::begin(kProtocols), std::end(kProtocols), extract.protocol) == std::end(kProtocols))
      fail(
          "{}: unknown protocol '{}' (strata writes VTK: 'vtu', 'vtp' or 'vtk'; Ascent's blueprint, hdf5, yaml, "
          "json, silo and overlink protocols are accepted and written as .vtu)",
          p.path_of("protocol"), extract.protocol);
  }
  extract.format = extract.protocol == "vtp" || extract.protocol == "vtk" ? extract.protocol : "vtu";
  if (const Node* fields = p.get("fields")) extract.fields = names_of(*fields, p.path_of("fields"));
  return extract;
}

Actions parse_list(const Node& list, const std::string& path);

TriggerAction parse_trigger(const Node& node, const std::string& path) {
  const Reader r(&node, path, {"params"}, {"pipeline"});
  TriggerAction trigger;
  trigger.name = node.name();
  trigger.path = path;
  const Reader p(&r.need("params"), r.path_of("params"), {"condition", "actions", "actions_file"});
  trigger.condition = text_of(p.need("condition"), p.path_of("condition"));
  trigger.expression =
      std::make_shared<const TriggerExpression>(TriggerExpression::parse(trigger.condition, p.path_of("condition")));
  if (p.has("actions") == p.has("actions_file"))
    fail("{}: a trigger needs one of 'actions' (a list) and 'actions_file' (a file)", p.path());
  if (p.has("actions"))
    trigger.actions = std::make_shared<const Actions>(parse_list(p.need("actions"), p.path_of("actions")));
  else
    trigger.actions_file = name_of(p.need("actions_file"), p.path_of("actions_file"));
  return trigger;
}

// --- The list ------------------------------------------------------------------------

/// Names must be unique within a kind across the whole list (several add_* actions add up).
template <class T>
void check_unique(const std::vector<T>& items, std::string_view what) {
  for (std::size_t i = 0; i < items.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (items[i].name == items[j].name)
        fail("{}: a second {} named '{}' (the first is {})", items[i].path, what, items[i].name, items[j].path);
}

void check_pipeline_reference(const Actions& actions, const std::string& name, const std::string& path) {
  if (name.empty() || actions.find_pipeline(name) != nullptr) return;
  std::vector<std::string> names;
  for (const PipelineAction& p : actions.pipelines) names.push_back("'" + p.name + "'");
  if (names.empty()) fail("{}: no pipeline '{}' (this action list adds no pipelines)", path, name);
  fail("{}: no pipeline '{}' (this action list adds {})", path, name, join(names));
}

void check_references(const Actions& actions) {
  check_unique(actions.pipelines, "pipeline");
  check_unique(actions.scenes, "scene");
  check_unique(actions.extracts, "extract");
  check_unique(actions.triggers, "trigger");
  for (const PipelineAction& pipeline : actions.pipelines) {
    const std::string input_path = pipeline.path + "/pipeline";
    check_pipeline_reference(actions, pipeline.input, input_path);
    // Inputs must not loop back: follow them at most once around all the pipelines.
    const PipelineAction* at = &pipeline;
    for (std::size_t steps = 0; !at->input.empty(); ++steps) {
      at = actions.find_pipeline(at->input);
      if (at == &pipeline || steps > actions.pipelines.size())
        fail("{}: the pipeline's input leads back to itself", input_path);
    }
  }
  for (const SceneAction& scene : actions.scenes)
    for (const PlotAction& plot : scene.plots)
      check_pipeline_reference(actions, plot.pipeline, plot.path + "/pipeline");
  for (const ExtractAction& extract : actions.extracts)
    check_pipeline_reference(actions, extract.pipeline, extract.path + "/pipeline");
}

Actions parse_list(const Node& list, const std::string& path) {
  Actions actions;
  if (list.is_empty() || (list.is_array() && list.array_size() == 0)) return actions;
  if (!list.is_list()) fail("{}: expected a list of actions, got {}", path, describe(list));
  for (std::size_t i = 0; i < list.child_count(); ++i) {
    const Node& item = list.child_at(i);
    const std::string item_path = fmt::format("{}[{}]", path, i);
    if (!item.is_object()) fail("{}: expected an action (an object with 'action'), got {}", item_path, describe(item));
    const Node* name_node = item.find("action");
    if (name_node == nullptr) fail("{}: missing 'action'", item_path);
    const std::string name = text_of(*name_node, item_path + "/action");
    const auto entries = [&](std::string_view key, auto parse) {
      const Reader r(&item, item_path, {"action", key});
      const std::string entries_path = r.path_of(key);
      std::vector<decltype(parse(item, path))> out;
      for (const Node* entry : entries_of(r.need(key), entries_path, key))
        out.push_back(parse(*entry, fmt::format("{}/{}", entries_path, entry->name())));
      return out;
    };
    const auto append = [](auto& into, auto&& more) {
      for (auto& x : more) into.push_back(std::move(x));
    };
    if (name == "add_pipelines") {
      append(actions.pipelines, entries("pipelines", parse_pipeline));
    } else if (name == "add_scenes") {
      append(actions.scenes, entries("scenes", parse_scene));
    } else if (name == "add_extracts") {
      append(actions.extracts, entries("extracts", parse_extract));
    } else if (name == "add_triggers") {
      append(actions.triggers, entries("triggers", parse_trigger));
    } else if (name == "execute" || name == "reset") {
      const Reader r(&item, item_path, {"action"});
      (name == "execute" ? actions.execute : actions.reset) = true;
    } else if (name == "add_queries" || name == "add_commands" || name == "save_info" || name == "save_session") {
      fail("{}/action: Ascent's '{}' is not supported by strata", item_path, name);
    } else {
      fail(
          "{}/action: unknown action '{}' (expected 'add_pipelines', 'add_scenes', 'add_extracts', 'add_triggers', "
          "'execute' or 'reset')",
          item_path, name);
    }
  }
  check_references(actions);
  return actions;
}

}  // namespace actions_detail

FilterStep parse_filter_step(const Node& node, const std::string& name, const std::string& path) {
  return actions_detail::parse_filter(node, name, path);
}

std::string_view filter_type_name(FilterStep::Type type) {
  switch (type) {
    case FilterStep::Type::Contour:
      return "contour";
    case FilterStep::Type::Slice:
      return "slice";
    case FilterStep::Type::ThreeSlice:
      return "3slice";
    case FilterStep::Type::Threshold:
      return "threshold";
    case FilterStep::Type::Clip:
      return "clip";
    case FilterStep::Type::Recenter:
      return "recenter";
    case FilterStep::Type::Calculator:
      return "calculator";
    case FilterStep::Type::Warp:
      return "warp";
    case FilterStep::Type::Glyph:
      return "glyph";
  }
  return "?";
}

const PipelineAction* Actions::find_pipeline(std::string_view name) const {
  for (const PipelineAction& pipeline : pipelines)
    if (pipeline.name == name) return &pipeline;
  return nullptr;
}

Actions parse_actions(const Node& actions) {
  const std::string path = actions.path();
  return actions_detail::parse_list(actions, path.empty() ? "actions" : path);
}

Actions read_actions_file(const std::string& path) {
  const auto ends_with = [&](std::string_view suffix) {
    return path.size() >= suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".yaml") || ends_with(".yml"))
    fail("{}: YAML actions files are not supported; write the same actions as JSON (a .json file)", path);
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("{}: cannot open the actions file", path);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parse_actions(Node::parse_json(text.str()));
  } catch (const Error& e) {
    fail("{}: {}", path, e.what());
  }
}

std::string expand_image_name(std::string_view prefix, std::int64_t cycle) {
  std::string out;
  bool converted = false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    if (prefix[i] != '%') {
      out += prefix[i];
      continue;
    }
    const std::size_t start = i++;
    if (i < prefix.size() && prefix[i] == '%') {
      out += '%';
      continue;
    }
    const bool zeros = i < prefix.size() && prefix[i] == '0';
    if (zeros) ++i;
    int width = 0;
    while (i < prefix.size() && prefix[i] >= '0' && prefix[i] <= '9' && width < 100)
      width = width * 10 + (prefix[i++] - '0');
    if (i >= prefix.size() || (prefix[i] != 'd' && prefix[i] != 'i'))
      fail("image name '{}': '{}' is not an integer conversion (use %d, %06d or %%)", prefix,
           prefix.substr(start, std::min(prefix.size(), i + 1) - start));
    if (converted) fail("image name '{}': more than one conversion (the cycle goes in once)", prefix);
    if (width >= 100) fail("image name '{}': the width is too large", prefix);
    converted = true;
    out += zeros ? fmt::format("{:0{}d}", cycle, width) : fmt::format("{:{}d}", cycle, width);
  }
  if (!converted) out += fmt::format("{}", cycle);  // (Ascent appends the cycle)
  const std::size_t slash = out.find_last_of('/');
  const std::size_t dot = out.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) out += ".png";
  return out;
}

std::string render_image_file(const RenderAction& render, std::int64_t cycle) {
  if (!render.image_name.empty()) {
    const std::size_t slash = render.image_name.find_last_of('/');
    const std::size_t dot = render.image_name.find_last_of('.');
    const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    return has_extension ? render.image_name : render.image_name + ".png";
  }
  return expand_image_name(render.image_prefix, cycle);
}

}  // namespace strata::insitu
