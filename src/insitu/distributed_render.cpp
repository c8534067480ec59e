#include "insitu/distributed_render.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "core/timer.hpp"
#include "parallel/sort_middle.hpp"
#include "parallel/transparent_composite.hpp"
#include "render/annotations.hpp"
#include "render/geometry_stage.hpp"

namespace strata::insitu {
namespace {

/// What this rank's scene holds that decides how a frame is put together.
struct LocalLoad {
  std::int64_t triangles = 0, transparent = 0, lines = 0, texture = 0;
};

LocalLoad local_load(const render::Scene& scene) {
  LocalLoad l;
  for (const auto& d : scene.drawables()) {
    l.triangles += static_cast<std::int64_t>(d.triangle_count);
    l.transparent += d.draws_surface() && d.source.opacity < 1;
    l.lines += d.draws_lines() && d.line_count > 0;
    l.texture += d.texture != nullptr;
  }
  return l;
}

/// The fraction of the image the projected bounding box of this rank's geometry covers (the
/// part of its image that sort-last sends).
double projected_fraction(const render::Scene& scene, const render::Camera& camera, int width, int height) {
  const Aabb b = scene.bounds();
  if (b.empty()) return 0;
  const render::FrameTransform frame(camera, width, height);
  double x0 = 1, y0 = 1, x1 = -1, y1 = -1;
  for (int k = 0; k < 8; ++k) {
    const double p[3] = {k & 1 ? b.hi.x : b.lo.x, k & 2 ? b.hi.y : b.lo.y, k & 4 ? b.hi.z : b.lo.z};
    const float* m = frame.mvp;
    const double x = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
    const double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
    const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
    if (!(w > 1e-12)) return 1;  // behind the eye: assume all of it
    x0 = std::min(x0, x / w), x1 = std::max(x1, x / w), y0 = std::min(y0, y / w), y1 = std::max(y1, y / w);
  }
  const double fx = std::clamp(x1, -1.0, 1.0) - std::clamp(x0, -1.0, 1.0);
  const double fy = std::clamp(y1, -1.0, 1.0) - std::clamp(y0, -1.0, 1.0);
  return std::max(0.0, fx) * std::max(0.0, fy) / 4;
}

/// The warnings every rank gave (on rank 0): a warning of one rank only ("isovalue outside
/// the field's range", of that rank's cells) says nothing about the whole mesh.
std::vector<std::string> common_warnings(const parallel::Communicator& comm, const std::vector<std::string>& mine) {
  if (comm.size() == 1) return mine;
  std::string joined;
  for (const auto& w : mine) joined += w + '\n';
  const auto all = comm.gather(std::as_bytes(std::span<const char>(joined.data(), joined.size())));
  std::vector<std::string> out;
  if (!comm.is_root()) return out;
  std::map<std::string, int> count;
  for (const auto& bytes : all) {
    const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    std::set<std::string> seen;  // once per rank
    for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
      if (seen.insert(text.substr(at, end - at)).second) ++count[text.substr(at, end - at)];
  }
  for (const auto& w : mine)
    if (count[w] == comm.size() && std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  return out;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

ParallelRenderOptions parallel_render_options(const ParallelSpec& spec) {
  ParallelRenderOptions p;
  p.mode = spec.mode;
  p.strategy = spec.composite;
  p.radix_k = spec.radix_k;
  p.distribute.repartition = spec.repartition;
  p.distribute.partition.method = spec.partition;
  p.distribute.partition.weight_field = spec.weights;
  return p;
}

ParallelFrame render_distributed(const parallel::Communicator& comm, const SceneSpec& spec,
                                 const ParallelRenderOptions& options) {
  Sources sources(comm, options.distribute);
  return render_distributed(sources, spec, options);
}

ParallelFrame render_distributed(Sources& inputs, const SceneSpec& spec, const ParallelRenderOptions& options) {
  if (options.frames < 1) fail("frames {} must be at least 1", options.frames);
  ParallelFrame out;
  build_distributed(inputs, spec, out);
  render_built_frames(inputs.communicator(), out, options);
  return out;
}

void build_distributed(Sources& inputs, const SceneSpec& spec, ParallelFrame& out) {
  const parallel::Communicator& comm = inputs.communicator();
  inputs.forget_derived();
  out.built = collectively(comm, [&] { return build_scene(spec, inputs.context()); });
  out.built.warnings = common_warnings(comm, out.built.warnings);
  out.filter_s = comm.max(out.built.filter_s);
  out.inputs = inputs.times();
  out.partition = inputs.last_partition();
}

void render_built_frames(const parallel::Communicator& comm, ParallelFrame& out, const ParallelRenderOptions& options) {
  if (options.frames < 1) fail("frames {} must be at least 1", options.frames);
  const int p = comm.size();
  const render::Scene& scene = out.built.scene;
  const render::Camera& camera = out.built.camera;

  // The frame's load over all ranks, and the way to put it together.
  const LocalLoad mine = local_load(scene);
  const std::int64_t triangles = comm.sum(mine.triangles);
  std::int64_t maxes[3] = {mine.transparent, mine.lines, mine.texture};
  const int scale = out.built.options.ssaa ? 2 : 1;
  const int width = out.built.options.width * scale, height = out.built.options.height * scale;
  double active = projected_fraction(scene, camera, width, height);
  comm.allreduce(maxes, parallel::ReduceOp::Max);
  active = comm.max(active);
  out.triangles = static_cast<std::size_t>(triangles);
  const bool transparent = maxes[0] > 0, lines = maxes[1] > 0;
  parallel::FrameLoad load;
  load.ranks = p;
  load.pixels = static_cast<std::int64_t>(width) * height;
  load.active = active;
  load.triangles = triangles;
  // Fragments are not known before the frame: one layer over the covered pixels.
  load.fragments = transparent ? static_cast<std::int64_t>(active * load.pixels) : 0;
  load.texture_slices = maxes[2] > 0;
  out.choice = choose_frame(load, options.mode, {}, options.radix_k);
  if (options.strategy) out.choice.strategy = *options.strategy;

  render::RenderOptions ro = out.built.options;
  ro.polygon_offset = lines;  // alike on every rank, whatever its own scene holds
  ro.resolve_ssaa = p == 1;
  parallel::CompositeOptions co;
  co.strategy = out.choice.strategy;
  co.radix_k = options.radix_k;
  co.rle = options.rle;
  co.gather = true;

  render::Renderer own_renderer;
  render::Renderer& renderer = options.renderer ? *options.renderer : own_renderer;
  render::Framebuffer work;
  render::TransparentFragments fragments;
  std::vector<double> totals, renders, composites, gathers;
  for (int f = 0; f < options.frames; ++f) {
    Stopwatch frame_clock, clock;
    FrameTimes t;
    if (p == 1) {
      out.image = renderer.render(scene, camera, ro, &out.stats);
      t.render_s = out.stats.seconds;  // the frame as one rank renders it, without the copy
    } else if (out.choice.mode == parallel::FrameMode::SortLast) {
      if (transparent) ro.transparent_out = &fragments;
      collectively(comm, [&] { work = renderer.render(scene, camera, ro, &out.stats); });
      t.render_s = clock.seconds();
      clock.restart();
      if (transparent)
        composite_transparent(comm, work, fragments, co, ro.transparent_layers, &out.composite);
      else
        composite(comm, work, co, &out.composite);
      t.composite_s = clock.seconds() - out.composite.gather_s;
      t.gather_s = out.composite.gather_s;
    } else {
      comm.agree("");
      parallel::SortMiddleStats sm;
      render_sort_middle(comm, scene, camera, ro, work, options.depth, &sm);
      t.render_s = sm.raster_s;
      out.stats = sm.render;
      t.composite_s = sm.geometry_s + sm.exchange_s;
      t.gather_s = sm.gather_s;
    }
    if (p > 1 && comm.is_root()) {
      clock.restart();
      if (ro.ssaa)
        work.downsample_2x2_into(out.image);
      else if (f + 1 == options.frames)
        out.image = std::move(work);  // the last frame: 10 MB (colour and depth) not copied
      else
        out.image = work;
      t.resolve_s = clock.seconds();
    }
    t.seconds = p == 1 ? t.render_s : frame_clock.seconds();
    out.last = t;
    totals.push_back(t.seconds), renders.push_back(t.render_s), composites.push_back(t.composite_s),
        gathers.push_back(t.gather_s);
  }
  out.transparent_fragments =
      static_cast<std::size_t>(comm.sum(static_cast<std::int64_t>(out.stats.transparent_fragments)));
  // Steady state: the frames after the first (which also allocates).
  auto steady = [](std::vector<double> v) {
    if (v.size() > 1) v.erase(v.begin());
    return median_of(std::move(v));
  };
  out.median = {steady(renders), steady(composites), steady(gathers), out.last.resolve_s, steady(totals)};
  if (comm.is_root() && out.built.annotations.any())
    render::draw_annotations(out.image, scene, camera, out.built.annotations);
}

}  // namespace strata::insitu
