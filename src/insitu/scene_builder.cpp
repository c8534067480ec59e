#include "insitu/scene_builder.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/fault_injection.hpp"
#include "core/timer.hpp"
#include "filters/boundary.hpp"
#include "filters/calculator.hpp"
#include "filters/contour.hpp"
#include "filters/edges.hpp"
#include "filters/feature_normals.hpp"
#include "filters/glyph.hpp"
#include "filters/recenter.hpp"
#include "filters/shrink.hpp"
#include "filters/slice.hpp"
#include "filters/threshold.hpp"
#include "filters/warp.hpp"
#include "io/mesh_io.hpp"
#include "mesh/point_locator.hpp"
#include "render/annotations.hpp"

namespace strata::insitu {
namespace {

/// Runs the filters and accumulates their time and warnings.
struct FilterRun {
  BuiltScene& out;
  const SceneContext& context;
  filters::FilterReport report;
  std::string path;  ///< the input being filtered
  /// Whether the mesh being filtered is the source itself (not a pipeline's result), whose
  /// seams with other ranks the context knows.
  bool original = true;

  /// Hands a boundary or contour surface to the context (distributed runs) to finish it.
  void finish(mesh::Mesh& surface, SurfaceOrigin origin) const {
    if (!context.finish_surface || !original) return;
    Stopwatch clock;
    context.finish_surface(surface, origin, path);
    out.filter_s += clock.seconds();
  }

  template <class F>
  mesh::Mesh operator()(F&& filter) {
    inject_fault("filter");
    mesh::Mesh m = filter(&report);
    out.filter_s += report.seconds;
    for (auto& w : report.warnings) out.warnings.push_back(std::move(w));
    report = {};
    return m;
  }
};

/// What names a contour or a slice of a source in the step cache.
std::string contour_text(const filters::ContourOptions& c) {
  return fmt::format("contour {}:{} {}", c.field, c.component, fmt::join(c.values, " "));
}
std::string slice_text(const std::vector<filters::Plane>& planes) {
  std::string text = "slice";
  for (const filters::Plane& p : planes)
    text += fmt::format(" {} {} {} {} {} {};", p.origin.x, p.origin.y, p.origin.z, p.normal.x, p.normal.y, p.normal.z);
  return text;
}

/// Where the context keeps cut cells and the mesh is a source itself: the key of a surface
/// of it, decided by `decided_by` ("points" or a point field).
std::optional<SurfaceKey> cut_cell_key(const FilterRun& run, std::string surface, std::string decided_by) {
  if (!run.original || !run.context.known_cut_cells || !run.context.remember_cut_cells) return std::nullopt;
  return SurfaceKey{run.path, std::move(surface), std::move(decided_by)};
}

/// The options visiting only the cells kept for the surface (one list for a contour, one
/// per plane for a slice).
void visit_only(filters::ContourOptions& c, const CutCells& kept) { c.cells = std::span<const std::uint32_t>(kept.at(0)); }
void visit_only(filters::SliceOptions& s, const CutCells& kept) { s.cells.assign(kept.begin(), kept.end()); }

/// Runs `filter(options, report)`, a contour or slice of the source that the step cache
/// knows as `key`: on the cells it crossed last time when they were kept (its deciding array
/// unchanged), else on every cell, keeping those it crosses. With `blend`, also how its
/// points were made.
template <class Options, class Filter>
mesh::Mesh with_cut_cells(const std::optional<SurfaceKey>& key, Options o, FilterRun& run,
                          std::optional<filters::PointBlend>* blend, Filter&& filter) {
  const CutCells* known = key ? run.context.known_cut_cells(*key) : nullptr;
  if (known) visit_only(o, *known);
  o.report_cut_cells = key && !known;
  o.report_blend = blend != nullptr;
  return run([&](auto* r) {
    mesh::Mesh out = filter(o, r);
    if (o.report_cut_cells) run.context.remember_cut_cells(*key, std::move(r->cut_cells));
    if (blend) *blend = std::move(r->blend);
    return out;
  });
}

/// A contour that visits only the cells it crossed last time, when its field kept its values.
mesh::Mesh contour_of(const mesh::Mesh& m, const filters::ContourOptions& c, FilterRun& run,
                      std::optional<filters::PointBlend>* blend = nullptr) {
  return with_cut_cells(cut_cell_key(run, contour_text(c), c.field), c, run, blend,
                        [&](const auto& o, auto* r) { return filters::contour(m, o, r); });
}

/// A slice that visits only the cells each plane crossed last time, when the points kept
/// their positions.
mesh::Mesh slice_of(const mesh::Mesh& m, const filters::SliceOptions& s, FilterRun& run,
                    std::optional<filters::PointBlend>* blend = nullptr) {
  return with_cut_cells(cut_cell_key(run, slice_text(s.planes), "points"), s, run, blend,
                        [&](const auto& o, auto* r) { return filters::slice(m, o, r); });
}

/// Whether `local` holds on every rank (one rank: itself). Collective.
bool on_every_rank(const SceneContext& context, bool local) {
  if (!context.min_max) return local;
  double lo = local ? 1 : 0, hi = lo;
  context.min_max(std::span<double>(&lo, 1), std::span<double>(&hi, 1));
  return lo == 1;
}

/// The boundary of `input` itself: on a distributed input, without the faces between ranks.
filters::BoundaryOptions boundary_options(const FilterRun& run) {
  filters::BoundaryOptions b;
  if (run.context.interior_faces && run.original) b.interior_faces = run.context.interior_faces(run.path);
  if (run.context.boundary_faces && run.original) b.faces = run.context.boundary_faces(run.path);
  return b;
}

filters::ClipOptions clip_options(const ObjectSpec& o) {
  filters::ClipOptions c;
  c.planes = o.clip;
  c.mode = o.clip_mode;
  c.inside_out = o.clip_inside_out;
  return c;
}

/// The surface (and the edges to draw, when not the surface's own) of one object.
struct Extracted {
  mesh::Mesh surface;
  std::optional<mesh::Mesh> edges;
};

/// The range over every rank (one rank: the range itself).
std::pair<double, double> global_range(const SceneContext& context, std::pair<double, double> range) {
  if (!context.min_max) return range;
  context.min_max(std::span<double>(&range.first, 1), std::span<double>(&range.second, 1));
  return range;
}

// Only the field the object is coloured by (a point or a cell field): what else a surface
// carries would cost every frame and never be drawn.
std::vector<std::string> carried(const mesh::Mesh& input, const ObjectSpec& o) {
  if (!o.color_by.empty() && input.fields().find(o.color_by)) return {o.color_by};
  return {};
}

/// Boundary of a volume: clipped, shrunk or whole, with the edges its mode asks for.
Extracted extract_volume(const mesh::Mesh& input, const ObjectSpec& o, FilterRun& run) {
  using filters::EdgesOptions;
  Extracted x;
  const bool clipped = !o.clip.empty();
  if (o.mode == ObjectMode::Shrink || o.mode == ObjectMode::ElementEdges) {
    // The kept cells themselves: shrunk, or their edges.
    mesh::Mesh cells = clipped ? run([&](auto* r) { return filters::clip_cells(input, clip_options(o), r); }) : input;
    if (o.mode == ObjectMode::Shrink) {
      x.surface = run([&](auto* r) { return filters::shrink(cells, {o.shrink_factor}, r); });
    } else {
      const filters::BoundaryOptions b = clipped ? filters::BoundaryOptions{} : boundary_options(run);
      x.surface = run([&](auto* r) { return filters::boundary(cells, b, r); });
      run.finish(x.surface, SurfaceOrigin::Boundary);
      x.edges = run([&](auto* r) { return filters::edges(cells, {EdgesOptions::All}, r); });
    }
    return x;
  }
  if (clipped) {
    x.surface = run([&](auto* r) { return filters::clip(input, clip_options(o), r); });
    // The edges of the kept cells' faces (hexahedra show quadrilaterals, not the triangles
    // the surface is drawn with).
    if (o.mode == ObjectMode::SurfaceWithEdges || o.mode == ObjectMode::Wireframe) {
      const mesh::Mesh cells = run([&](auto* r) { return filters::clip_cells(input, clip_options(o), r); });
      x.edges = run([&](auto* r) { return filters::edges(cells, {EdgesOptions::Boundary}, r); });
    }
    return x;
  }
  x.surface = run([&](auto* r) { return filters::boundary(input, boundary_options(run), r); });
  run.finish(x.surface, SurfaceOrigin::Boundary);
  if (o.mode == ObjectMode::SurfaceWithEdges || o.mode == ObjectMode::Wireframe)
    x.edges = run([&](auto* r) { return filters::edges(input, {EdgesOptions::Boundary}, r); });
  return x;
}

/// The key under which the whole surface of object `o` (a contour or slice of a source,
/// then clipped) is kept from step to step; none for surfaces that cannot be kept: of a
/// pipeline's result, shrunk or drawn with their elements' edges, or coloured by a cell
/// field (which the blends do not remake).
std::optional<SurfaceKey> kept_surface_key(const mesh::Mesh& input, const ObjectSpec& o, const FilterRun& run) {
  if (!run.original || !run.context.known_surface || !run.context.remember_surface) return std::nullopt;
  if (o.mode == ObjectMode::Shrink || o.mode == ObjectMode::ElementEdges) return std::nullopt;
  if (!o.color_by.empty() && !input.fields().find(o.color_by, mesh::Association::Point)) return std::nullopt;
  std::string text;
  if (o.source == ObjectSpec::Source::Contour) {
    filters::ContourOptions c;
    c.field = o.contour_field;
    c.values = o.contour_values;
    text = contour_text(c);
  } else if (o.source == ObjectSpec::Source::Slice)
    text = slice_text(o.slices);
  else
    return std::nullopt;
  text += fmt::format(" | clip {} {} {} | colour {}", slice_text(o.clip), static_cast<int>(o.clip_mode), o.clip_inside_out,
                      o.color_by);
  return SurfaceKey{run.path, std::move(text), o.source == ObjectSpec::Source::Contour ? o.contour_field : "points"};
}

/// A surface from a filter (or the input itself), then clipped and shrunk as asked. A
/// contour or slice whose deciding array kept its contents since an earlier step is that
/// step's surface, recoloured (on every rank, or on none).
Extracted extract_surface(const mesh::Mesh& input, const ObjectSpec& o, FilterRun& run) {
  Extracted x;
  const std::optional<SurfaceKey> whole = kept_surface_key(input, o, run);
  if (whole) {
    Stopwatch clock;
    const KeptSurface* kept = run.context.known_surface(*whole);
    const bool use = on_every_rank(run.context, kept != nullptr);
    if (use) x.surface = recoloured(*kept, input);
    run.out.filter_s += clock.seconds();
    if (use) return x;
  }
  std::optional<filters::PointBlend> made, clipped;
  switch (o.source) {
    case ObjectSpec::Source::Contour: {
      filters::ContourOptions c;
      c.field = o.contour_field;
      c.values = o.contour_values;
      c.carry = carried(input, o);
      c.seam_keys = static_cast<bool>(run.context.finish_surface) && run.original;
      x.surface = contour_of(input, c, run, whole ? &made : nullptr);
      run.finish(x.surface, SurfaceOrigin::Contour);
      break;
    }
    case ObjectSpec::Source::Slice: {
      filters::SliceOptions s;
      s.planes = o.slices;
      s.carry = carried(input, o);
      x.surface = slice_of(input, s, run, whole ? &made : nullptr);
      break;
    }
    default:
      x.surface = input;  // a surface mesh draws itself
  }
  if (!o.clip.empty()) {
    filters::ClipOptions c = clip_options(o);
    c.report_blend = whole.has_value();
    x.surface = run([&](auto* r) {
      mesh::Mesh out = filters::clip(x.surface, c, r);
      clipped = std::move(r->blend);
      return out;
    });
  }
  if (o.mode == ObjectMode::Shrink)
    x.surface = run([&](auto* r) { return filters::shrink(x.surface, {o.shrink_factor}, r); });
  if (o.mode == ObjectMode::ElementEdges) x.edges = run([&](auto* r) { return filters::edges(x.surface, {}, r); });
  if (whole && made && (o.clip.empty() || clipped)) {
    KeptSurface kept{x.surface, o.color_by, {std::move(*made)}, {false}};
    if (clipped) kept.blends.push_back(std::move(*clipped)), kept.same_type.push_back(true);
    run.context.remember_surface(*whole, std::move(kept));
  }
  return x;
}

/// The bounds of `m` over every rank.
Aabb global_bounds(const SceneContext& context, const mesh::Mesh& m) {
  Aabb b = m.bounds();
  if (!context.min_max) return b;
  double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
  if (b.empty()) std::fill(lo, lo + 3, HUGE_VAL), std::fill(hi, hi + 3, -HUGE_VAL);
  context.min_max(lo, hi);
  return Aabb{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

/// The isovalues of a contour step: its values, or `levels` values evenly inside the
/// field's range over every rank (VTK-h's spacing: range / (levels + 1) apart).
std::vector<double> step_isovalues(const mesh::Mesh& m, const PipelineStep& step, const SceneContext& context) {
  if (step.levels <= 0) return step.values;
  const mesh::Field* f = m.fields().find(step.field, mesh::Association::Point);
  if (!f) fail("no point field '{}' to contour (present: {})", step.field, m.fields().describe());
  auto range = f->data.size() > 0 ? mesh::value_range(f->data, 0) : std::make_pair(HUGE_VAL, -HUGE_VAL);
  range = global_range(context, range);
  std::vector<double> values;
  const double step_size = (range.second - range.first) / (step.levels + 1);
  for (int i = 1; i <= step.levels; ++i) values.push_back(range.first + i * step_size);
  return values;
}

/// Three axis-aligned planes through the centre of the bounds, each moved by its offset
/// times the half extent (Ascent's three_slice).
std::vector<filters::Plane> three_planes(const Aabb& b, const Vec3d& offsets) {
  const Vec3d c = (b.lo + b.hi) * 0.5, half = (b.hi - b.lo) * 0.5;
  return {filters::Plane{{c.x + offsets.x * half.x, c.y, c.z}, {1, 0, 0}},
          filters::Plane{{c.x, c.y + offsets.y * half.y, c.z}, {0, 1, 0}},
          filters::Plane{{c.x, c.y, c.z + offsets.z * half.z}, {0, 0, 1}}};
}

/// One step of a pipeline: its input's every field goes through (ParaView's default).
mesh::Mesh run_step(const mesh::Mesh& m, const PipelineStep& step, FilterRun& run) {
  using Kind = PipelineStep::Kind;
  switch (step.kind) {
    case Kind::Contour: {
      filters::ContourOptions c;
      c.field = step.field;
      c.values = step_isovalues(m, step, run.context);
      c.carry = {"*"};
      return contour_of(m, c, run);
    }
    case Kind::Slice:
    case Kind::ThreeSlice: {
      filters::SliceOptions s;
      if (step.kind == Kind::ThreeSlice) {
        s.planes = three_planes(global_bounds(run.context, m), step.offsets);
      } else {
        s.planes = step.planes;
        if (step.relative && !s.planes.empty()) {
          const Aabb b = global_bounds(run.context, m);
          const Vec3d c = (b.lo + b.hi) * 0.5, half = (b.hi - b.lo) * 0.5;
          s.planes[0].origin = {c.x + step.offsets.x * half.x, c.y + step.offsets.y * half.y,
                                c.z + step.offsets.z * half.z};
        }
      }
      return slice_of(m, s, run);
    }
    case Kind::Threshold: {
      filters::ThresholdOptions t;
      t.field = step.field;
      t.lo = step.min;
      t.hi = step.max;
      return run([&](auto* r) { return filters::threshold_cells(m, t, r); });
    }
    case Kind::Clip: {
      filters::ClipOptions c;
      c.planes = step.planes;
      c.inside_out = step.inside_out;
      return run([&](auto* r) { return filters::clip_cells(m, c, r); });
    }
    case Kind::Recenter: {
      const filters::RecenterOptions r{{step.field}, false};
      if (step.association == mesh::Association::Point) {
        if (m.fields().find(step.field, mesh::Association::Point)) return m;  // (already there)
        return run([&](auto* report) { return filters::cell_to_point(m, r, report); });
      }
      if (m.fields().find(step.field, mesh::Association::Cell)) return m;
      return run([&](auto* report) { return filters::point_to_cell(m, r, report); });
    }
    case Kind::Calculator: {
      const filters::CalculatorOptions c{step.expressions, step.output_name, step.association};
      return run([&](auto* r) { return filters::calculate(m, c, r); });
    }
    case Kind::Warp: {
      const filters::WarpOptions w{step.field, step.scale};
      return run([&](auto* r) { return filters::warp_by_vector(m, w, r); });
    }
    case Kind::Glyph: {
      filters::GlyphOptions g;
      g.vector = step.field;
      g.scale = step.scale;
      g.max_glyphs = static_cast<std::size_t>(step.count);
      return run([&](auto* r) { return filters::glyphs(m, g, r); });
    }
  }
  fail("unknown pipeline step");
}

/// The source after the object's pipeline (the source itself when it has none).
mesh::Mesh run_pipeline(const mesh::Mesh& source, const ObjectSpec& o, FilterRun& run) {
  mesh::Mesh m = source;  // shares the arrays
  for (const PipelineStep& step : o.pipeline) {
    try {
      m = run_step(m, step, run);
    } catch (const parallel::RemoteError&) {
      throw;  // another rank's, agreed already: passed on as it is, or the ranks fall out of step
    } catch (const Error& e) {
      if (step.name.empty()) throw;
      throw Error(fmt::format("{}: {}", step.name, e.what()));
    }
    run.original = false;
  }
  return m;
}

render::DrawMode draw_mode(ObjectMode mode) {
  switch (mode) {
    case ObjectMode::SurfaceWithEdges:
      return render::DrawMode::SurfaceWithEdges;
    case ObjectMode::Wireframe:
    case ObjectMode::ElementEdges:
      return render::DrawMode::Wireframe;
    default:
      return render::DrawMode::Surface;
  }
}

/// The largest integer id of a partition field, checked to be a cell field of integers.
int partition_count(const mesh::Mesh& input, const ObjectSpec& o, const std::string& key, const SceneContext& context) {
  const mesh::Field* f = input.fields().find(o.partition_field);
  if (!f || f->association != mesh::Association::Cell)
    fail("{}: no cell field '{}' in {} (present: {})", key, o.partition_field, o.input, input.fields().describe());
  const auto [lo, hi] = mesh::value_range(f->data, 0);
  if (f->data.size() > 0 && (lo < 0 || hi > 1e6 || std::floor(lo) != lo || std::floor(hi) != hi))
    fail("{}: cell field '{}' holds {}..{}, not ids 0..1e6", key, o.partition_field, lo, hi);
  // Every rank needs the same palette: the largest id anywhere.
  const auto [all_lo, all_hi] =
      global_range(context, f->data.size() > 0 ? std::make_pair(lo, hi) : std::make_pair(0.0, 0.0));
  (void)all_lo;
  return static_cast<int>(all_hi) + 1;
}

render::Drawable make_drawable(const mesh::Mesh& input, const ObjectSpec& o, Extracted x, const SceneSpec& spec,
                               BuiltScene& out, const SceneContext& context) {
  render::Drawable d;
  d.mesh = std::move(x.surface);
  d.edges = std::move(x.edges);
  d.mode = draw_mode(o.mode);
  d.color = o.color;
  d.edge_color = o.edge_color;
  d.line_width = o.line_width;
  d.opacity = o.opacity;
  d.shading = o.shading;
  d.material = o.material;
  d.cull_back_faces = o.cull_back_faces;
  // Loaded even when unused, so that a misspelt map is reported, not ignored.
  render::ColorMap color_map = render::ColorMap::from_name_or_file(o.colormap);
  if (o.mode == ObjectMode::Partition) {
    const int count =
        partition_count(input, o, spec.syntax == SceneSpec::Syntax::Flags ? "--partition" : "partition_field", context);
    d.color_by = o.partition_field;
    d.color_map = categorical_map(count);
    d.range = std::make_pair(-0.5, count - 0.5);
    d.shading = render::Shading::Phong;
  } else if (!o.color_by.empty()) {
    const mesh::Field* f = input.fields().find(o.color_by);
    if (!f)
      fail("{}: no field '{}' in {} (present: {})", spec.key("color_by"), o.color_by, o.input,
           input.fields().describe());
    d.color_by = o.color_by;
    d.component = o.component;
    d.color_map = std::move(color_map);
    // One range for all of an input's surfaces: the input field's, as ParaView shows it.
    d.range = o.range ? *o.range
                      : global_range(context, mesh::value_range(f->data, f->data.components() > 1 ? o.component : 0));
  }
  // (An empty surface may lack the field; it draws nothing, and keeps its colouring so that
  // every rank's drawable is the same.)
  if (!d.color_by.empty() && d.mesh.point_count() > 0 && !d.mesh.fields().find(d.color_by)) {
    out.warnings.push_back(
        fmt::format("{}: the surface has no field '{}'; drawn in its solid colour", o.name, d.color_by));
    d.color_by.clear();
  }
  return d;
}

/// A volume mesh shared with the texture slices that sample it, and its point locator,
/// built once per input however many planes use it.
struct SampledVolume {
  std::shared_ptr<const mesh::Mesh> mesh;
  std::shared_ptr<const mesh::PointLocator> locator;
};

/// One drawable per texture-slice plane of `o`.
void add_texture_slices(const mesh::Mesh& input, const ObjectSpec& o, const SceneSpec& spec, SampledVolume& volume,
                        BuiltScene& out, const SceneContext& context, int dimension) {
  if (o.color_by.empty()) fail("texture slices need {} with a point field of {}", spec.key("color_by"), o.input);
  const mesh::Field* f = input.fields().find(o.color_by, mesh::Association::Point);
  if (!f)
    fail("{}: '{}' is not a point field of {} (a texture slice interpolates point fields; present: {})",
         spec.key("color_by"), o.color_by, o.input, input.fields().describe());
  if (dimension != 3) fail("texture slices: {} has no 3D cells to slice", o.input);
  // (Scene::add refuses an opacity below 1.)
  if (!o.clip.empty() || o.mode != ObjectMode::Surface) fail("texture slices take no clipping planes or mode");
  if (!volume.mesh) {
    Stopwatch clock;
    volume.mesh = std::make_shared<const mesh::Mesh>(input);  // shares the arrays
    volume.locator = std::make_shared<const mesh::PointLocator>(*volume.mesh);
    out.filter_s += clock.seconds();
  }
  const render::ColorMap color_map = render::ColorMap::from_name_or_file(o.colormap);
  const auto range =
      o.range ? *o.range
              : global_range(context, mesh::value_range(f->data, f->data.components() > 1 ? o.component : 0));
  for (const filters::Plane& plane : o.slices) {
    render::Drawable d;
    d.texture_slice = render::TextureSlice{plane.origin, plane.normal, volume.mesh, volume.locator};
    d.color_by = o.color_by;
    d.component = o.component;
    d.color_map = color_map;
    d.range = range;
    d.shading = o.shading;
    d.material = o.material;
    out.scene.add(std::move(d));
  }
}

}  // namespace

std::string SceneSpec::key(std::string_view name) const {
  if (syntax == Syntax::Json) return std::string(name);
  if (syntax == Syntax::Actions)
    return name == "color_by" ? "field" : name == "scalar_bar" ? "annotations" : std::string(name);
  std::string flag = "--" + std::string(name);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

render::ColorMap categorical_map(int count) {
  // ColorBrewer's "Paired" palette: 12 colours that stay distinct side by side.
  static constexpr unsigned char kPalette[12][3] = {{166, 206, 227}, {31, 120, 180}, {178, 223, 138}, {51, 160, 44},
                                                    {251, 154, 153}, {227, 26, 28},  {253, 191, 111}, {255, 127, 0},
                                                    {202, 178, 214}, {106, 61, 154}, {255, 255, 153}, {177, 89, 40}};
  if (count < 1) count = 1;
  // Steps: id k covers [k - 0.5, k + 0.5) of the range, i.e. t in [k / count, (k + 1) / count).
  std::vector<render::ColorPoint> points;
  for (int k = 0; k < count; ++k) {
    const auto* c = kPalette[k % 12];
    const double r = c[0] / 255.0, g = c[1] / 255.0, b = c[2] / 255.0;
    points.push_back({static_cast<double>(k) / count, r, g, b});
    points.push_back({std::nextafter(static_cast<double>(k + 1) / count, 0.0), r, g, b});
  }
  return render::ColorMap("partition", std::move(points));
}

render::Camera place_camera(const CameraSpec& spec, const Aabb& bounds, int width, int height) {
  render::Camera camera;
  camera.parallel = spec.parallel;
  if (spec.view_angle) camera.view_angle = *spec.view_angle;
  if (!(camera.view_angle > 0 && camera.view_angle < 180))
    fail("camera view angle {} is not in (0, 180) degrees", camera.view_angle);
  if (spec.view_up) camera.view_up = *spec.view_up;
  if (!(length(camera.view_up) > 0)) fail("camera view-up is the zero vector");
  const double aspect = static_cast<double>(width) / height;
  if (spec.position || spec.focal_point) {
    if (!spec.position || !spec.focal_point)
      fail("camera position and focal point go together (give both, or neither to fit the view)");
    camera.position = *spec.position;
    camera.focal_point = *spec.focal_point;
    if (!(length(camera.focal_point - camera.position) > 0)) fail("camera position sits on the focal point");
    if (!(length(cross(camera.direction(), camera.view_up)) > 1e-9))
      fail("camera view-up is parallel to the view direction");
    // The parallel scale that fitting would give, so parallel projection works with explicit cameras.
    render::Camera fitted = camera;
    fitted.fit(bounds, aspect);
    camera.parallel_scale = fitted.parallel_scale;
  } else {
    camera.fit(bounds, aspect);
  }
  if (spec.azimuth != 0) camera.azimuth(spec.azimuth);
  if (spec.elevation != 0) {
    camera.elevation(spec.elevation);
    camera.orthogonalize_view_up();
  }
  if (!(spec.zoom > 0)) fail("camera zoom {} must be positive", spec.zoom);
  camera.zoom(spec.zoom);
  camera.fit_clipping_range(bounds);
  camera.validate();
  return camera;
}

mesh::Mesh apply_pipeline(const mesh::Mesh& source, const std::vector<PipelineStep>& steps, const SceneContext& context,
                          std::vector<std::string>* warnings) {
  BuiltScene out;
  FilterRun run{out, context, {}, {}};
  ObjectSpec o;
  o.pipeline = steps;
  mesh::Mesh m = run_pipeline(source, o, run);
  if (warnings) warnings->insert(warnings->end(), out.warnings.begin(), out.warnings.end());
  return m;
}

BuiltScene build_scene(const SceneSpec& spec, const SceneContext& context) {
  BuiltScene out;
  if (spec.width < 1 || spec.height < 1 || spec.width > 16384 || spec.height > 16384)
    fail("image size {}x{} is not within 1x1 .. 16384x16384", spec.width, spec.height);
  out.options.width = spec.width;
  out.options.height = spec.height;
  out.options.background = spec.background;
  out.options.ssaa = spec.ssaa;

  std::map<std::string, mesh::Mesh> inputs;  // each file read once, however many objects use it
  std::map<std::string, SampledVolume> sampled;
  FilterRun run{out, context, {}, {}};
  for (const ObjectSpec& o : spec.objects) {
    try {
      auto it = inputs.find(o.input);
      if (it == inputs.end()) {
        Stopwatch clock;
        it = inputs.emplace(o.input, context.source ? context.source(o.input) : io::read_mesh(o.input)).first;
        out.read_s += clock.seconds();
      }
      run.path = o.input;
      run.original = true;
      mesh::Mesh input = run_pipeline(it->second, o, run);
      // The dimension over every rank: a rank without cells must take the path the others take.
      double local_dimension = input.dimension(), dimension = local_dimension;
      if (context.min_max) context.min_max(std::span<double>(&local_dimension, 1), std::span<double>(&dimension, 1));
      // Cells a pipeline kept (clipped, thresholded) get seams of their own, so that their
      // boundary shows no faces between ranks and its shading no seam.
      if (!run.original && dimension == 3 && context.adopt_volume) {
        Stopwatch clock;
        run.path = context.adopt_volume(input, o.input);
        run.original = true;
        out.filter_s += clock.seconds();
      }
      if (o.source == ObjectSpec::Source::Boundary && dimension != 3)
        fail("boundary of {} asked for, but it has no 3D cells", o.input);
      if (o.source == ObjectSpec::Source::TextureSlice) {
        add_texture_slices(input, o, spec, sampled[o.input], out, context, static_cast<int>(dimension));
        continue;
      }
      const bool volume =
          dimension == 3 && (o.source == ObjectSpec::Source::Auto || o.source == ObjectSpec::Source::Boundary);
      Extracted x = volume ? extract_volume(input, o, run) : extract_surface(input, o, run);
      // The faces of cells meet at sharp edges (a box's, a clip's rim): split the normals
      // there, after the seams' normals are finished (the split points are not shared).
      if (volume && o.mode != ObjectMode::Shrink)
        x.surface = run([&](auto* r) { return filters::split_feature_normals(x.surface, {o.feature_angle}, r); });
      out.scene.add(make_drawable(input, o, std::move(x), spec, out, context));
    } catch (const parallel::RemoteError&) {
      throw;  // another rank's, agreed already: passed on as it is, or the ranks fall out of step
    } catch (const Error& e) {
      // (An error that names the object already, such as a reader's about the object's
      // input file, is not named twice.)
      if (o.name.empty() || std::string_view(e.what()).starts_with(o.name + ":")) throw;
      throw Error(fmt::format("{}: {}", o.name, e.what()));
    }
  }
  // Bounds over every rank: the camera and the clipping range frame the whole scene.
  Aabb bounds = out.scene.bounds();
  if (context.min_max) {
    double lo[3] = {bounds.lo.x, bounds.lo.y, bounds.lo.z}, hi[3] = {bounds.hi.x, bounds.hi.y, bounds.hi.z};
    context.min_max(lo, hi);
    bounds.lo = {lo[0], lo[1], lo[2]};
    bounds.hi = {hi[0], hi[1], hi[2]};
  }
  double triangles = static_cast<double>(out.scene.triangle_count()), most = triangles;
  if (context.min_max) context.min_max(std::span<double>(&triangles, 1), std::span<double>(&most, 1));
  if (most == 0 && spec.objects.size() > 0)
    out.warnings.push_back("nothing to draw (the surfaces are empty); the image is the background");
  out.bounds = bounds;
  if (spec.bounding_box) render::add_bounding_box(out.scene, bounds);
  out.annotations = spec.annotations;
  if (spec.annotations.scalar_bar) {
    bool coloured = false;
    for (const auto& d : out.scene.drawables()) coloured |= !d.source.color_by.empty();
    if (!coloured)
      fail("{}: no surface is coloured by a field (give one a {})", spec.key("scalar_bar"), spec.key("color_by"));
  }
  out.camera = place_camera(spec.camera, bounds, spec.width, spec.height);
  return out;
}

}  // namespace strata::insitu
