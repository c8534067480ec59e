// SceneSpec: what a user asks to see, before anything is read or extracted — the inputs,
// the filters applied to them, how each result is drawn, the camera and the image.
//
// Both front ends produce one: `strata render IN [flags]` (seed 000's first scenario: a
// script drives the renderer from the command line) and `strata render SCENE.json`
// (scene_json.hpp). build_scene (scene_builder.hpp) turns it into a Scene, a Camera and the
// RenderOptions, so the two front ends cannot drift apart.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/math.hpp"
#include "core/name_table.hpp"
#include "filters/clip.hpp"
#include "filters/plane.hpp"
#include "parallel/cost_model.hpp"
#include "parallel/partition.hpp"
#include "render/annotations.hpp"
#include "render/framebuffer.hpp"
#include "render/scene.hpp"

namespace strata::insitu {

/// How an object's extracted surface is drawn (seed 000, figure 9).
enum class ObjectMode : std::uint8_t {
  Surface,           ///< filled surfaces
  SurfaceWithEdges,  ///< surfaces with the edges of their polygons (cell faces for a boundary)
  Wireframe,         ///< only those edges
  Shrink,            ///< every element shrunk toward its centroid, so each stands apart
  ElementEdges,      ///< every edge of every element (a volume's interior edges too)
  Partition,         ///< surfaces coloured by a cell field of partition ids, one colour each
};
/// The names scene files give the modes.
inline constexpr NameTable<ObjectMode, 6> kObjectModeNames{{{{ObjectMode::Surface, "surface"},
                                                             {ObjectMode::SurfaceWithEdges, "surface_with_edges"},
                                                             {ObjectMode::Wireframe, "wireframe"},
                                                             {ObjectMode::Shrink, "shrink"},
                                                             {ObjectMode::ElementEdges, "element_edges"},
                                                             {ObjectMode::Partition, "partition"}}}};
/// The names scene files give the clip modes.
inline constexpr NameTable<filters::ClipOptions::Mode, 2> kClipModeNames{
    {{{filters::ClipOptions::Exact, "exact"}, {filters::ClipOptions::Element, "element"}}}};

/// One filter of a pipeline (Ascent's pipelines) applied to the source before the object's
/// own extraction: the chain's result is drawn as a source would be — a volume by its
/// boundary, a surface as it is. Filters that keep cells (Threshold, Clip) give volumes;
/// Contour and slices give surfaces.
struct PipelineStep {
  enum class Kind : std::uint8_t {
    Contour, Slice, ThreeSlice, Threshold, Clip, Recenter, Calculator, Warp, Glyph
  } kind = Kind::Contour;
  std::string name;                    ///< for messages: "pipelines/pl1/f1"
  std::string field;                   ///< Contour, Threshold: a point field (Threshold: or cell)
  std::vector<double> values;          ///< Contour: isovalues
  int levels = 0;                      ///< Contour: this many values evenly inside the field's range
  std::vector<filters::Plane> planes;  ///< Slice; Clip (kept: where every distance is >= 0)
  bool inside_out = false;             ///< Clip: keep the other side
  /// ThreeSlice: per axis, in [-1, 1] of the half extent from the centre (over every rank).
  /// Slice with `relative`: where the one plane's origin lies in the bounds, likewise.
  Vec3d offsets{};
  bool relative = false;
  double min = 0, max = 0;  ///< Threshold: the kept range
  /// Recenter: `field` becomes of this association; Calculator: the fields it reads.
  mesh::Association association = mesh::Association::Point;
  std::vector<std::string> expressions;  ///< Calculator: one per component of `output_name`
  std::string output_name;
  double scale = 1.0;  ///< Warp: the points move by scale times the vector `field`; Glyph: arrow length per unit
  int count = 5000;    ///< Glyph: at most this many arrows
};

/// One thing to draw: a filter applied to an input mesh, and its style.
struct ObjectSpec {
  std::string name;  ///< how messages call it: "objects[2]", "--contour gauss=0.3"
  /// The source it draws (sources.hpp): a name published to the Session, else a mesh file
  /// (.vtu, .pvtu, .vtp, .vtk, .msh) read on first use.
  std::string input;
  /// What to extract. Auto: a volume mesh gives its boundary, a surface mesh itself.
  /// TextureSlice: the planes drawn without geometry, coloured per pixel by the color_by
  /// point field located in the volume (texture_slice.hpp).
  enum class Source : std::uint8_t { Auto, Boundary, Contour, Slice, TextureSlice } source = Source::Auto;
  std::string contour_field;           ///< Contour: a point field
  std::vector<double> contour_values;  ///< Contour: isovalues
  std::vector<filters::Plane> slices;  ///< Slice, TextureSlice: planes (unit normals)
  /// Filters applied in order to the source before the extraction (Ascent's pipelines).
  std::vector<PipelineStep> pipeline;
  /// Clipping planes: the kept side is where every plane's distance is >= 0 (or the
  /// complement with inside_out). For a boundary they clip the volume, so the cut shows its
  /// interior (element mode: whole cells); for other sources they clip the extracted surface.
  std::vector<filters::Plane> clip;
  filters::ClipOptions::Mode clip_mode = filters::ClipOptions::Exact;
  bool clip_inside_out = false;

  ObjectMode mode = ObjectMode::Surface;
  double shrink_factor = 0.8;                 ///< Shrink: in (0, 1]
  std::string partition_field = "partition";  ///< Partition: a cell field of integer ids

  std::string color_by;                            ///< point or cell field; empty: solid colour
  int component = 0;                               ///< of a vector field; -1 for the magnitude
  std::string colormap = "viridis";                ///< a built-in name or a ParaView .json path
  std::optional<std::pair<double, double>> range;  ///< default: the input field's range
  render::Rgba8 color{255, 255, 255, 255};
  render::Rgba8 edge_color{0, 0, 0, 255};
  float line_width = 1;
  float opacity = 1;  ///< in (0, 1]; below 1 the surface is transparent (edges stay opaque)
  render::Shading shading = render::Shading::Phong;
  bool cull_back_faces = false;  ///< skip triangles facing away (closed, outward-wound surfaces)
  /// The headlight's terms (ParaView's defaults: a face-on surface shows its map colour).
  render::Material material{};
  /// Degrees: a boundary's (or clipped volume's) normals split where faces meet at a larger
  /// angle, so sharp edges stay sharp (vtkPolyDataNormals' 30); 180 keeps every normal smooth.
  double feature_angle = 30;
};

/// The camera as vtkCamera is driven: explicit position and focal point, or fitted to the
/// drawn bounds (vtkRenderer::ResetCamera); then azimuth, elevation and zoom, in that order.
struct CameraSpec {
  std::optional<Vec3d> position, focal_point, view_up;
  std::optional<double> view_angle;  ///< degrees; default 30
  bool parallel = false;
  double azimuth = 0, elevation = 0, zoom = 1;
};

/// How a distributed frame is put together (parallel/: partition, cost_model, composite).
/// The names read and written for these are the enums' tables (kFrameModeNames, ...).
struct ParallelSpec {
  parallel::FrameMode mode = parallel::FrameMode::Auto;  ///< Auto: the cost model picks per frame
  std::optional<parallel::CompositeStrategy> composite;  ///< none ("auto"): the cost model's cheapest
  int radix_k = 4;
  parallel::PartitionMethod partition = parallel::PartitionMethod::Auto;  ///< how rank 0 partitions a file
  bool repartition = false;  ///< "scotch": a .pvtu's pieces repartitioned with PT-Scotch instead
  std::string weights;       ///< a cell field of partition weights (cell cost), or "
};

struct SceneSpec {
  /// Which front end wrote it, so that messages name its keys ("color_by" or "--color-by").
  /// (Actions: Ascent's action lists, where a plot's color_by is its "field".)
  enum class Syntax : std::uint8_t { Json, Flags, Actions } syntax = Syntax::Json;
  /// A key as this syntax spells it: "color_by" or "--color-by".
  std::string key(std::string_view name) const;

  std::vector<ObjectSpec> objects;
  CameraSpec camera;
  int width = 1280, height = 1024;
  render::Rgba8 background{82, 87, 110, 255};  ///< ParaView's default (0.32, 0.34, 0.43)
  bool ssaa = false;
  render::Annotations annotations;  ///< scalar bar and axes triad (overlays)
  bool bounding_box = false;        ///< the drawn bounds' edges, as depth-tested white lines
  ParallelSpec parallel;
};

}  // namespace strata::insitu
