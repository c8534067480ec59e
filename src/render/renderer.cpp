#include "render/renderer.hpp"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "render/geometry_stage.hpp"
#include "render/shading.hpp"
#include "render/transparency.hpp"

namespace strata::render {
namespace {

bool owned_row(const std::vector<std::uint8_t>& rows, int row) {
  return static_cast<std::size_t>(row) < rows.size() && rows[static_cast<std::size_t>(row)] != 0;
}

}  // namespace

Camera fit_camera(const Scene& scene, int width, int height, Camera camera) {
  if (width < 1 || height < 1) fail("image size {}x{} is empty", width, height);
  camera.fit(scene.bounds(), static_cast<double>(width) / height);
  return camera;
}

const Framebuffer& Renderer::render(const Scene& scene, const Camera& camera, const RenderOptions& options,
                                    RenderStats* stats) {
  Stopwatch frame_clock;
  const int scale = options.ssaa ? 2 : 1;
  if (options.width < 1 || options.height < 1 || options.width * scale > 16384 || options.height * scale > 16384)
    fail("image size {}x{} is not within 1x1 .. {}x{}", options.width, options.height, 16384 / scale, 16384 / scale);
  if (options.transparent_layers < 1 || options.transparent_layers > kMaxTransparentLayers)
    fail("transparent layers {} is not in 1..{}", options.transparent_layers, kMaxTransparentLayers);
  if (options.transparent_out && options.ssaa && options.resolve_ssaa)
    fail("transparent fragments are handed back only for frames left unresolved (resolve_ssaa off)");
  const int width = options.width * scale, height = options.height * scale;
  Framebuffer& target = raster_;
  target.resize(width, height);
  FrameTransform frame(camera, width, height);
  frame.line_scale = scale;
  RenderStats s;

  // Geometry: every vertex once.
  Stopwatch clock;
  const auto& drawables = scene.drawables();
  if (screen_.size() < drawables.size()) screen_.resize(drawables.size());
  std::vector<FrameDrawable>& draws = draws_;  // kept, so that a frame allocates nothing
  draws.assign(drawables.size(), FrameDrawable{});
  std::vector<TextureSliceFrame>& slices = slices_;
  if (slices.size() < drawables.size()) slices.resize(drawables.size());
  std::uint32_t first = 0;
  bool any_lines = false;
  for (std::size_t k = 0; k < drawables.size(); ++k) {
    const PreparedDrawable& d = drawables[k];
    FrameDrawable& fd = draws[k];
    fd.prepared = &d;
    fd.screen = &screen_[k];
    fd.first_triangle = first;
    fd.draw_surface = d.draws_surface();
    fd.draw_lines = d.draws_lines() && d.line_count > 0;
    any_lines |= fd.draw_lines;
    first += static_cast<std::uint32_t>(d.triangle_count);
    if (fd.draw_surface) transform_vertices(d, frame, screen_[k]);
    if (d.texture) fd.slice = &(slices[k] = TextureSliceFrame(*d.texture, frame));
  }
  if (options.polygon_offset) any_lines = *options.polygon_offset;
  frame.polygon_offset = any_lines;
  s.transform_s = clock.seconds();

  // Binning; transparent surfaces into bins of their own.
  clock.restart();
  const TileGrid grid(width, height);
  std::vector<FrameDrawable>& see_through = see_through_;
  const bool transparent = split_transparent(draws, see_through);
  binner_.build(draws, frame, grid);
  if (transparent) {
    if (!transparent_) transparent_ = std::make_shared<TransparentPass>();
    transparent_->begin_frame(see_through, frame, grid, options.transparent_layers, options.transparent_out != nullptr);
  }
  s.bin_s = clock.seconds();

  // Rasterize and resolve, tile by tile; each thread keeps one tile buffer.
  clock.restart();
  RasterSettings settings;
  settings.polygon_offset = any_lines;
  settings.hook = options.fragment_hook ? &options.fragment_hook : nullptr;
  tbb::enumerable_thread_specific<TileBuffer> buffers;
  tbb::parallel_for(tbb::blocked_range<int>(0, grid.count(), 1), [&](const tbb::blocked_range<int>& range) {
    TileBuffer& buffer = buffers.local();
    for (int t = range.begin(); t < range.end(); ++t) {
      if (!options.tile_rows.empty() && !owned_row(options.tile_rows, t / grid.tiles_x)) continue;
      rasterize_tile(t, grid, binner_, draws, settings, buffer);
      shade_tile(buffer, draws, binner_, frame, options.background, target);
      if (transparent) transparent_->composite_tile(t, grid, see_through, settings, buffer, frame, target);
    }
  });
  if (TransparentFragments* out = options.transparent_out) {
    if (transparent) {
      transparent_->collect(grid, *out);
    } else {  // none this frame; the opacities still, which the other ranks' fragments use
      *out = TransparentFragments{width, height, {}, {}, std::vector<float>(drawables.size())};
      for (std::size_t k = 0; k < drawables.size(); ++k) out->opacity[k] = drawables[k].source.opacity;
    }
  }
  s.raster_s = clock.seconds();

  if (options.ssaa && options.resolve_ssaa) {
    clock.restart();
    target.downsample_2x2_into(resolved_);
    s.resolve_s = clock.seconds();
  }
  const BinStats& b = binner_.stats();
  s.triangles = b.triangles;
  s.binned = b.binned;
  s.clipped = b.clipped;
  s.lines = b.lines;
  if (transparent) {
    const BinStats& tb = transparent_->binner().stats();
    s.transparent_triangles = tb.triangles;
    s.triangles += tb.triangles;
    s.binned += tb.binned;
    s.clipped += tb.clipped;
    s.transparent_fragments = transparent_->kept();
    s.transparent_dropped = transparent_->dropped();
  }
  s.seconds = frame_clock.seconds();
  if (stats) *stats = s;
  return options.ssaa && options.resolve_ssaa ? resolved_ : target;
}

}  // namespace strata::render
