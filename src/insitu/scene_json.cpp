#include "insitu/scene_json.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "insitu/action_scenes.hpp"
#include "insitu/actions.hpp"
#include "insitu/node.hpp"

namespace strata::insitu {
namespace {

using nlohmann::json;

const char* scene_type_name(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::discarded:
      return "nothing";
    default:
      return "a number";
  }
}

/// A JSON value and its key path, with typed getters whose errors name both.
class SceneValue {
 public:
  SceneValue(const json& j, std::string path, const std::string& what) : j_(j), path_(std::move(path)), what_(what) {}

  const json& value() const { return j_; }
  const std::string& path() const { return path_; }

  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: {}: {}", what_, path_, fmt::format(format, std::forward<Args>(args)...));
  }

  /// Rejects keys other than `known` (a scene typo must not pass silently).
  void expect_object(std::initializer_list<const char*> known) const {
    if (!j_.is_object()) error("expected an object, got {}", scene_type_name(j_));
    for (const auto& [key, v] : j_.items()) {
      bool ok = false;
      for (const char* k : known) ok |= key == k;
      if (!ok) fail("{}: {}: unknown key (known: {})", what_, child_path(key), fmt::join(known, ", "));
    }
  }
  bool has(const char* key) const { return j_.contains(key); }
  SceneValue operator[](const char* key) const { return {j_.at(key), child_path(key), what_}; }
  SceneValue operator[](std::size_t i) const { return {j_.at(i), fmt::format("{}[{}]", path_, i), what_}; }

  double number() const {
    if (!j_.is_number()) error("expected a number, got {}", scene_type_name(j_));
    const double x = j_.get<double>();
    if (!std::isfinite(x)) error("{} is not finite", x);
    return x;
  }
  int integer() const {
    const double x = number();
    if (std::floor(x) != x || std::abs(x) > 1e9) error("expected an integer, got {}", x);
    return static_cast<int>(x);
  }
  bool boolean() const {
    // (The strings too: a scene inside Ascent actions passed through a Node, which holds
    // booleans as Conduit does, as "true" and "false".)
    if (j_.is_string() && (j_.get<std::string>() == "true" || j_.get<std::string>() == "false"))
      return j_.get<std::string>() == "true";
    if (!j_.is_boolean()) error("expected true or false, got {}", scene_type_name(j_));
    return j_.get<bool>();
  }
  std::string string() const {
    if (!j_.is_string()) error("expected a string, got {}", scene_type_name(j_));
    return j_.get<std::string>();
  }
  std::size_t array_size() const {
    if (!j_.is_array()) error("expected an array, got {}", scene_type_name(j_));
    return j_.size();
  }
  std::vector<double> numbers(std::size_t count = 0) const {
    const std::size_t n = array_size();
    if (count > 0 && n != count) error("expected {} numbers, got {}", count, n);
    std::vector<double> v;
    for (std::size_t i = 0; i < n; ++i) v.push_back((*this)[i].number());
    return v;
  }
  Vec3d vec3() const {
    const auto v = numbers(3);
    return {v[0], v[1], v[2]};
  }
  /// The value `table` names by this string.
  template <class Enum, std::size_t N>
  Enum choice(const NameTable<Enum, N>& table) const {
    const std::string s = string();
    if (const auto v = table.find(s)) return *v;
    error("'{}' is not one of {}", s, table.list());
  }
  /// "#rrggbb", "r,g,b" (0..1, as ParaView writes it) or [r, g, b] in 0..1.
  render::Rgba8 color() const {
    if (j_.is_string()) {
      try {
        return render::parse_color(j_.get<std::string>(), path_);
      } catch (const Error& e) {
        fail("{}: {}", what_, e.what());
      }
    }
    const auto v = numbers(3);
    render::Rgba8 c;
    std::uint8_t* out[3] = {&c.r, &c.g, &c.b};
    for (int i = 0; i < 3; ++i) {
      if (!(v[i] >= 0 && v[i] <= 1)) error("colour component {} is not in 0..1", v[i]);
      *out[i] = static_cast<std::uint8_t>(std::lround(v[i] * 255));
    }
    return c;
  }
  /// [ox, oy, oz, nx, ny, nz] with a non-zero normal, returned with a unit normal.
  filters::Plane plane() const {
    const auto v = numbers(6);
    const filters::Plane p{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}};
    if (!(length(p.normal) > 0)) error("the plane's normal is zero");
    return p.unit();
  }
  std::vector<filters::Plane> planes() const {
    std::vector<filters::Plane> out;
    const std::size_t n = array_size();
    if (n == 0) error("expected at least one plane [ox, oy, oz, nx, ny, nz]");
    for (std::size_t i = 0; i < n; ++i) out.push_back((*this)[i].plane());
    return out;
  }

 private:
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  const json& j_;
  std::string path_;
  const std::string& what_;
};

void read_clip(const SceneValue& n, ObjectSpec& o) {
  n.expect_object({"planes", "mode", "inside_out"});
  if (!n.has("planes")) n.error("needs \"planes\": [[ox, oy, oz, nx, ny, nz], ...]");
  o.clip = n["planes"].planes();
  if (n.has("mode")) o.clip_mode = n["mode"].choice(kClipModeNames);
  if (n.has("inside_out")) o.clip_inside_out = n["inside_out"].boolean();
}

void read_source(const SceneValue& n, ObjectSpec& o) {
  int sources = 0;
  if (n.has("boundary")) {
    ++sources;
    if (!n["boundary"].boolean()) n["boundary"].error("only true makes sense (leave it out otherwise)");
    o.source = ObjectSpec::Source::Boundary;
  }
  if (n.has("contour")) {
    ++sources;
    const SceneValue c = n["contour"];
    c.expect_object({"field", "values"});
    if (!c.has("field") || !c.has("values")) c.error("needs \"field\" and \"values\"");
    o.source = ObjectSpec::Source::Contour;
    o.contour_field = c["field"].string();
    o.contour_values = c["values"].numbers();
    if (o.contour_values.empty()) c["values"].error("expected at least one isovalue");
  }
  if (n.has("slice")) {
    ++sources;
    o.source = ObjectSpec::Source::Slice;
    o.slices = n["slice"].planes();
  }
  if (n.has("texture_slice")) {
    ++sources;
    o.source = ObjectSpec::Source::TextureSlice;
    o.slices = n["texture_slice"].planes();
  }
  if (sources > 1) n.error("give at most one of \"boundary\", \"contour\", \"slice\" and \"texture_slice\"");
}

/// "lighting": false (every pixel its colour), then "ambient", "diffuse", "specular" and
/// "specular_power" over ParaView's defaults (0, 1, 0, 100).
void read_lighting(const SceneValue& n, render::Material& m) {
  if (n.has("lighting") && !n["lighting"].boolean()) m = render::Material::unlit();
  auto coefficient = [&](const char* key, double& out, double most) {
    if (!n.has(key)) return;
    out = n[key].number();
    if (!(out >= 0 && out <= most)) n[key].error("{} is not in 0..{}", out, most);
  };
  coefficient("ambient", m.ambient, 1);
  coefficient("diffuse", m.diffuse, 1);
  coefficient("specular", m.specular, 1);
  coefficient("specular_power", m.specular_power, 1000);
}

void read_style(const SceneValue& n, ObjectSpec& o) {
  if (n.has("mode")) {
    o.mode = n["mode"].choice(kObjectModeNames);
  }
  if (n.has("shrink_factor")) {
    o.shrink_factor = n["shrink_factor"].number();
    if (!(o.shrink_factor > 0 && o.shrink_factor <= 1))
      n["shrink_factor"].error("{} is not in (0, 1]", o.shrink_factor);
  }
  if (n.has("partition_field")) o.partition_field = n["partition_field"].string();
  if (n.has("color_by")) o.color_by = n["color_by"].string();
  if (n.has("component")) o.component = n["component"].integer();
  if (n.has("colormap")) o.colormap = n["colormap"].string();
  if (n.has("range")) {
    const auto r = n["range"].numbers(2);
    if (!(r[1] >= r[0])) n["range"].error("[{}, {}] has its low end above its high end", r[0], r[1]);
    o.range = std::make_pair(r[0], r[1]);
  }
  if (n.has("color")) o.color = n["color"].color();
  if (n.has("edge_color")) o.edge_color = n["edge_color"].color();
  if (n.has("line_width")) {
    o.line_width = static_cast<float>(n["line_width"].number());
    if (!(o.line_width >= 1 && o.line_width <= 3)) n["line_width"].error("{} is not in 1..3 pixels", o.line_width);
  }
  if (n.has("opacity")) {
    o.opacity = static_cast<float>(n["opacity"].number());
    if (!(o.opacity > 0 && o.opacity <= 1)) n["opacity"].error("{} is not in (0, 1] (1 is opaque)", o.opacity);
  }
  if (n.has("cull_back_faces")) o.cull_back_faces = n["cull_back_faces"].boolean();
  if (n.has("shading")) o.shading = n["shading"].choice(render::kShadingNames);
  read_lighting(n, o.material);
  if (n.has("feature_angle")) {
    o.feature_angle = n["feature_angle"].number();
    if (!(o.feature_angle >= 0 && o.feature_angle <= 180))
      n["feature_angle"].error("{} is not in 0..180 degrees", o.feature_angle);
  }
}

// "pipeline": filters in Ascent's form, in order, run on the input before the object's own
// extraction: [{"type": "calculator", "params": {"expression": ..., "output_name": ...}}, ...].
void read_pipeline(const SceneValue& n, ObjectSpec& o) {
  if (!n.value().is_array()) n.error("expected a list of filters ({{\"type\": ..., \"params\": {{...}}}})");
  for (std::size_t i = 0; i < n.value().size(); ++i) {
    const std::string path = fmt::format("{}[{}]", n.path(), i);
    const Node filter = Node::parse_json(n.value()[i].dump());
    o.pipeline.push_back(pipeline_step(parse_filter_step(filter, fmt::format("f{}", i), path), ""));
  }
}

ObjectSpec read_object(const SceneValue& n, const std::string& what, const std::string& base_dir) {
  n.expect_object({"input", "pipeline", "boundary", "contour", "slice", "texture_slice", "clip", "mode",
                   "shrink_factor", "partition_field", "color_by", "component", "colormap", "range", "color",
                   "edge_color", "line_width", "opacity", "shading", "cull_back_faces", "lighting", "ambient",
                   "diffuse", "specular", "specular_power", "feature_angle"});
  ObjectSpec o;
  o.name = what + ": " + n.path();
  if (!n.has("input")) n.error("needs \"input\": a mesh file");
  o.input = n["input"].string();
  if (!base_dir.empty() && std::filesystem::path(o.input).is_relative())
    o.input = (std::filesystem::path(base_dir) / o.input).string();
  if (n.has("pipeline")) read_pipeline(n["pipeline"], o);
  read_source(n, o);
  if (n.has("clip")) read_clip(n["clip"], o);
  read_style(n, o);
  // A colour map file is relative to the scene too.
  if (!base_dir.empty() && o.colormap.ends_with(".json") && std::filesystem::path(o.colormap).is_relative())
    o.colormap = (std::filesystem::path(base_dir) / o.colormap).string();
  return o;
}

void read_camera(const SceneValue& n, CameraSpec& c) {
  n.expect_object({"position", "focal_point", "view_up", "view_angle", "parallel", "azimuth", "elevation", "zoom"});
  if (n.has("position")) c.position = n["position"].vec3();
  if (n.has("focal_point")) c.focal_point = n["focal_point"].vec3();
  if (n.has("position") != n.has("focal_point")) n.error("\"position\" and \"focal_point\" go together");
  if (n.has("view_up")) c.view_up = n["view_up"].vec3();
  if (n.has("view_angle")) {
    c.view_angle = n["view_angle"].number();
    if (!(*c.view_angle > 0 && *c.view_angle < 180))
      n["view_angle"].error("{} is not in (0, 180) degrees", *c.view_angle);
  }
  if (n.has("parallel")) c.parallel = n["parallel"].boolean();
  if (n.has("azimuth")) c.azimuth = n["azimuth"].number();
  if (n.has("elevation")) c.elevation = n["elevation"].number();
  if (n.has("zoom")) {
    c.zoom = n["zoom"].number();
    if (!(c.zoom > 0)) n["zoom"].error("{} must be positive", c.zoom);
  }
}

/// true, false, or {"title": T}.
void read_scalar_bar(const SceneValue& n, render::Annotations& a) {
  if (n.value().is_boolean()) {
    a.scalar_bar = n.boolean();
    return;
  }
  n.expect_object({"title"});
  a.scalar_bar = true;
  if (n.has("title")) a.scalar_bar_title = n["title"].string();
}
/// "parallel": {"mode", "composite", "radix_k", "partition", "weights"}; the names are
/// checked here, so that a typo fails before any rank reads anything.
void read_parallel(const SceneValue& n, ParallelSpec& p) {
  n.expect_object({"mode", "composite", "radix_k", "partition", "weights"});
  if (n.has("mode")) {
    const std::string s = n["mode"].string();
    const auto mode = parallel::kFrameModeNames.find(s);
    if (!mode) n["mode"].error("'{}' is not one of {}", s, parallel::kFrameModeNames.list());
    p.mode = *mode;
  }
  if (n.has("composite") && n["composite"].string() != "auto") {
    const std::string s = n["composite"].string();
    p.composite = parallel::kCompositeStrategyNames.find(s);
    if (!p.composite) n["composite"].error("'{}' is not one of auto, {}", s, parallel::kCompositeStrategyNames.list());
  }
  if (n.has("radix_k")) {
    p.radix_k = n["radix_k"].integer();
    if (p.radix_k < 2 || p.radix_k > 64) n["radix_k"].error("{} is not in 2..64", p.radix_k);
  }
  if (n.has("partition")) {
    const std::string s = n["partition"].string();
    const auto method = parallel::kPartitionMethodNames.find(s);
    if (!method && s != "scotch")
      n["partition"].error("'{}' is not one of {}, scotch", s, parallel::kPartitionMethodNames.list());
    p.repartition = !method;
    if (method) p.partition = *method;
  }
  if (n.has("weights")) p.weights = n["weights"].string();
}

}  // namespace

SceneSpec parse_scene_json(std::string_view text, const std::string& what, const std::string& base_dir) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // nlohmann's message already says "at line L, column C".
    fail("{}: not valid JSON: {}", what, e.what());
  }
  const SceneValue root(doc, "", what);
  if (!doc.is_object()) fail("{}: expected a JSON object at the top, got {}", what, scene_type_name(doc));
  root.expect_object(
      {"objects", "camera", "size", "background", "ssaa", "scalar_bar", "axes", "bounding_box", "parallel"});
  SceneSpec spec;
  if (!root.has("objects")) fail("{}: needs \"objects\": the list of things to draw", what);
  const SceneValue objects = root["objects"];
  const std::size_t n = objects.array_size();
  if (n == 0) objects.error("expected at least one object");
  for (std::size_t i = 0; i < n; ++i) spec.objects.push_back(read_object(objects[i], what, base_dir));
  if (root.has("camera")) read_camera(root["camera"], spec.camera);
  if (root.has("size")) {
    const SceneValue s = root["size"];
    const auto v = s.numbers(2);
    if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || v[0] < 1 || v[1] < 1 || v[0] > 16384 || v[1] > 16384)
      s.error("[{}, {}] is not [width, height] with integer sides in 1..16384", v[0], v[1]);
    spec.width = static_cast<int>(v[0]);
    spec.height = static_cast<int>(v[1]);
  }
  if (root.has("background")) spec.background = root["background"].color();
  if (root.has("ssaa")) spec.ssaa = root["ssaa"].boolean();
  if (root.has("scalar_bar")) read_scalar_bar(root["scalar_bar"], spec.annotations);
  if (root.has("axes")) spec.annotations.axes = root["axes"].boolean();
  if (root.has("bounding_box")) spec.bounding_box = root["bounding_box"].boolean();
  if (root.has("parallel")) read_parallel(root["parallel"], spec.parallel);
  return spec;
}

SceneSpec read_scene_json(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("{}: cannot open the scene file", path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_scene_json(buffer.str(), path, dir);
}

}  // namespace strata::insitu
