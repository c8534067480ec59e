// Actions: an Ascent action list (a list of {action: ..., ...} objects), parsed and checked
// once into plain structs, so that nothing downstream reads a Node or a string key again.
//
// parse_actions accepts the subset of Ascent's actions that strata runs (docs/actions.md has
// the table): add_pipelines (contour, slice, 3slice, threshold, clip by a plane), add_scenes
// (pseudocolor, mesh and strata_scene plots; renders with camera and colors), add_extracts
// (relay, which strata writes as VTK), add_triggers (a condition and actions), execute and
// reset. Anything else, and every unknown key, wrong type, missing key or bad value, is a
// strata::Error whose message starts with the key path, list places as [i]:
//   "actions[0]/pipelines/pl1/f1/params/iso_values: expected a number or a list of numbers,
//    got string "x""
// Names given in the input are kept in its order. Every struct carries `path`, the place it
// came from, for later messages.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.hpp"
#include "insitu/node.hpp"
#include "insitu/trigger_expression.hpp"

namespace strata::insitu {

/// A color with components in [0, 1] (Ascent's bg_color / fg_color: [r, g, b]).
struct Rgb {
  double r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// One filter of a pipeline; the pipeline applies its filters in order.
struct FilterStep {
  enum class Type { Contour, Slice, ThreeSlice, Threshold, Clip, Recenter, Calculator, Warp, Glyph };
  Type type = Type::Contour;
  std::string name, path;  ///< the filter's name in its pipeline ("f1") and its path
  std::string topology;    ///< "" = the mesh's only (or first) topology
  // contour: iso_values, or levels > 0 evenly spaced values inside the field's range.
  // threshold: the field and [min_value, max_value].
  std::string field;
  std::vector<double> iso_values;
  int levels = 0;
  // slice: the plane through point with normal (not necessarily unit); when point_offsets,
  // `offsets` places the point inside the bounds instead (-1 = minimum, 1 = maximum).
  // clip: the plane (point, normal); the side the normal points to is removed unless invert.
  Vec3d point{}, normal{0, 0, 1};
  bool point_offsets = false;
  // three_slice: the three axis planes' places in the bounds, each in [-1, 1] (0 = center).
  Vec3d offsets{};
  double min_value = 0, max_value = 0;
  bool invert = false;
  // recenter: `field` to the `association` ("vertex" or "element"), as Ascent's recenter;
  // calculator: `expressions` (filters/expression.hpp, one per component) into
  // `output_name` over the association's fields (Ascent's vector_magnitude is one:
  // mag(field); its composite_vector another: the three fields); warp: the points moved by
  // `scale` times the vector `field`; glyph: arrows along the vector `field`, `scale` long
  // per unit, at most `count` of them.
  std::string association = "vertex";
  std::vector<std::string> expressions;
  std::string output_name;
  double scale = 1.0;
  int count = 5000;
};
/// "contour", "slice", "3slice", "threshold", "clip" (Ascent's names), "recenter",
/// "calculator", "warp" or "glyph".
std::string_view filter_type_name(FilterStep::Type type);

/// One filter in Ascent's form ({"type": ..., "params": {...}}) named `name` at `path`.
FilterStep parse_filter_step(const Node& node, const std::string& name, const std::string& path);

struct PipelineAction {
  std::string name, path;
  std::string input;  ///< the pipeline whose result it starts from ("pipeline" key); "" = the published mesh
  std::vector<FilterStep> filters;
};

struct ColorTable {
  std::string name = "cool to warm";
  std::optional<double> min, max;  ///< the plot's min_value / max_value (Ascent keeps them on the plot)
  bool reverse = false;
  bool annotation = true;  ///< draw the color bar
};

struct PlotAction {
  enum class Type { Pseudocolor, Mesh, StrataScene };
  Type type = Type::Pseudocolor;
  std::string name, path;
  std::string pipeline;  ///< "" = the published mesh
  std::string topology;  ///< "" = the mesh's only (or first) topology
  std::string field;     ///< required for pseudocolor
  ColorTable color_table;
  std::string scene_json;  ///< strata_scene: params/scene, as JSON text (one line)
  std::string scene_file;  ///< strata_scene: params/file
};

struct CameraAction {
  std::optional<Vec3d> position, look_at, up;
  std::optional<double> fov;          ///< degrees
  double azimuth = 0, elevation = 0;  ///< degrees, applied after the rest (as Ascent)
  double zoom = 1;                    ///< > 1 is closer
};

struct RenderAction {
  std::string name, path;
  /// Exactly one is set: image_name as given (".png" added when it has no extension), or
  /// image_prefix expanded with the cycle (expand_image_name). A scene without renders gets
  /// one render named "default" at the scene's path.
  std::string image_prefix, image_name;
  int width = 1024, height = 1024;
  CameraAction camera;
  bool annotations = true;
  std::optional<Rgb> bg_color, fg_color;
};

struct SceneAction {
  std::string name, path;
  std::vector<PlotAction> plots;
  std::vector<RenderAction> renders;  ///< never empty
};

struct ExtractAction {
  std::string name, path;
  std::string pipeline;     ///< "" = the published mesh
  std::string output_path;  ///< params/path
  /// params/protocol as given (Ascent's default "blueprint/mesh/hdf5"). strata always writes
  /// VTK: `format` is "vtp" or "vtk" when the protocol says so, else "vtu".
  std::string protocol = "blueprint/mesh/hdf5";
  std::string format = "vtu";
  std::vector<std::string> fields;  ///< the fields to keep; empty = all
};

struct Actions;

struct TriggerAction {
  std::string name, path;
  std::string condition;                                ///< as written
  std::shared_ptr<const TriggerExpression> expression;  ///< parsed and type-checked
  std::shared_ptr<const Actions> actions;               ///< params/actions, checked as a list of its own; or null
  std::string actions_file;                             ///< params/actions_file (read when the trigger fires); or ""
};

struct Actions {
  std::vector<PipelineAction> pipelines;
  std::vector<SceneAction> scenes;
  std::vector<ExtractAction> extracts;
  std::vector<TriggerAction> triggers;
  bool execute = false, reset = false;  ///< the list held these (Ascent no longer needs them)

  const PipelineAction* find_pipeline(std::string_view name) const;
};

/// Parses and checks an Ascent action list (a list node; an empty node or [] is an empty
/// list). Paths in messages start with the node's path, or "actions" for a root.
Actions parse_actions(const Node& actions);

/// Reads a JSON actions file; errors start with the file name. YAML files are refused.
Actions read_actions_file(const std::string& path);

/// Ascent's image file name for a cycle: a prefix with a printf-style integer conversion
/// (%d, %i, %06d, %4d; %% is a '%') has it replaced by the cycle, a prefix without one gets
/// the cycle appended ("out_" -> "out_12"); ".png" is added when the name has no extension.
/// Any other conversion, or more than one, is a strata::Error.
std::string expand_image_name(std::string_view prefix, std::int64_t cycle);

/// The file a render writes at `cycle`.
std::string render_image_file(const RenderAction& render, std::int64_t cycle);

}  // namespace strata::insitu
