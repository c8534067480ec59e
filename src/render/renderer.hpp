// Renderer: one frame of a Scene through a Camera into a Framebuffer.
//
//   transform (per vertex, parallel) -> bin (per triangle chunk, parallel)
//   -> rasterize + shade (per tile, parallel: threads own tiles)
//      [-> transparent fragments of the tile, sorted and composited] [-> 2x2 resolve]
//
// A Renderer keeps its per-frame buffers (screen-space vertices, bins) between frames, so
// rendering the same scene again allocates nothing; a Renderer is used by one thread at a
// time (it is parallel inside). The renderer needs no memory beyond those buffers, the
// framebuffer, one tile buffer per thread and, for scenes with transparent surfaces, one
// k-buffer per thread (transparency.hpp: 388 KiB at the default 8 layers).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "render/binning.hpp"
#include "render/camera.hpp"
#include "render/framebuffer.hpp"
#include "render/rasterizer.hpp"
#include "render/scene.hpp"

namespace strata::render {

class TransparentPass;
struct TransparentFragments;

struct RenderOptions {
  int width = 1280, height = 1024;
  Rgba8 background{82, 87, 110, 255};  ///< ParaView's default (0.32, 0.34, 0.43)
  /// 2x2 supersampling: rasterize at twice the size and average. Off by default: then no
  /// pixel is blended with the background, and the background colour is exact.
  bool ssaa = false;
  /// Sees every opaque surface's covered samples (testing). Slows rendering.
  FragmentHook fragment_hook{};
  /// Transparent fragments kept per pixel (per sample with ssaa), 1 to 64; a pixel with more
  /// keeps its nearest ones (transparency.hpp). Each thread holds 4096 (12 K + 1) bytes.
  int transparent_layers = 8;
  /// For distributed frames (parallel/), which must rasterize alike on every rank:
  /// whether surfaces are pushed behind coincident lines (default: when this scene draws
  /// lines; a rank's scene may have none while another's has some) ...
  std::optional<bool> polygon_offset{};
  /// ... whether supersampled frames are resolved (false: the frame stays at twice the size,
  /// to be composited before it is resolved) ...
  bool resolve_ssaa = true;
  /// ... and, when not empty, which rows of 64x64 tiles to draw (one flag per tile row; the
  /// other rows are left undefined): a sort-middle band owner's rows.
  std::vector<std::uint8_t> tile_rows{};
  /// Set: the transparent surfaces' fragments are handed back here (shaded, per pixel,
  /// transparency.hpp) instead of composited, and the image holds the opaque surfaces only;
  /// for compositing across ranks (parallel/transparent_composite.hpp). With ssaa, needs
  /// resolve_ssaa off (fragments are per raster sample).
  TransparentFragments* transparent_out = nullptr;
};

struct RenderStats {
  std::size_t triangles = 0;  ///< submitted (drawn surfaces)
  std::size_t binned = 0;     ///< that reached a tile (the rest were culled, outside, or too small)
  std::size_t clipped = 0;    ///< that went through the clipper
  std::size_t lines = 0;
  std::size_t transparent_triangles = 0;  ///< of the triangles, those with opacity < 1
  std::size_t transparent_fragments = 0;  ///< kept and composited
  std::size_t transparent_dropped = 0;    ///< beyond transparent_layers in their pixel
  double transform_s = 0, bin_s = 0, raster_s = 0, resolve_s = 0;
  double seconds = 0;  ///< the whole frame
};

/// A camera looking at the scene VTK-style: the default camera (looking down -z, y up,
/// 30 degrees) fitted to the scene's bounds, as vtkRenderer::ResetCamera does.
Camera fit_camera(const Scene& scene, int width, int height, Camera camera = {});


class Renderer {
 public:
  /// Renders the scene. The camera's clipping range is used as given (see Camera::fit).
  /// The image lives in the renderer until the next render (copy it to keep it): reusing
  /// its memory saves the page faults of a fresh 10 MB buffer every frame.
  const Framebuffer& render(const Scene& scene, const Camera& camera, const RenderOptions& options,
                            RenderStats* stats = nullptr);

 private:
  Framebuffer raster_, resolved_;
  std::vector<ScreenVertices> screen_;
  std::vector<FrameDrawable> draws_, see_through_;  ///< the frame's drawables, opaque and transparent
  std::vector<TextureSliceFrame> slices_;           ///< per drawable, for texture slices
  Binner binner_;
  std::shared_ptr<TransparentPass> transparent_;  ///< made by the first frame that needs it
};

}  // namespace strata::render
