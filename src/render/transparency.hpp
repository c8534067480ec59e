// Transparency: order-independent compositing of the surfaces whose opacity is below 1.
//
// Opaque surfaces go through the Z-buffer as before. Transparent ones are binned on their own
// and, per tile, after the tile's opaque pixels are shaded, rasterized again through the
// rasterizer's fragment hook: every sample nearer than the opaque depth is kept in the
// tile's k-buffer, a per-pixel list sorted by (depth, scene triangle id) as it fills. Each
// pixel's fragments are then shaded exactly as opaque pixels are (shade_fragment), put in
// the order (depth, drawable, colour) — so even fragments tied in depth are composited the
// same way whatever order the triangles came in — and composited front to back over the
// opaque colour:  C = sum_i T_i a_i c_i + T_n c_opaque,  T_0 = 1,  T_{i+1} = T_i (1 - a_i).
//
// Bounded memory: each thread keeps one k-buffer of kTileSize^2 pixels x `layers` slots
// (RenderOptions::transparent_layers, K, default 8) of 12 bytes plus a 1-byte count per pixel,
// 4096 (12 K + 1) bytes: 397,312 bytes (388 KiB) per thread for K = 8, plus a 32 KiB scratch
// visibility buffer (the rasterizer's), allocated once per thread and reused from frame to
// frame; the transparent bins are the size of the opaque ones for the same triangles.
// Overflow: a pixel keeps its K nearest fragments (the K smallest in the (depth, triangle id)
// order, whatever the arrival order); farther ones are dropped and counted
// (RenderStats::transparent_dropped). Behind K layers of opacity a, the dropped layers can
// change the pixel by at most (1 - a)^K of full scale.
//
// Lines (edges) of a transparent drawable are drawn opaque, so they stay crisp; the depth
// buffer holds the opaque surfaces only. With supersampling, fragments are per sample.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/binning.hpp"
#include "render/framebuffer.hpp"
#include "render/geometry_stage.hpp"
#include "render/rasterizer.hpp"

namespace strata::render {

/// One transparent sample: its depth, the scene id of its triangle (the source triangle
/// for a clipped piece; the sort key after depth) and the primitive to shade.
struct Fragment {
  float depth;
  std::uint32_t triangle;
  std::uint32_t primitive;
};

/// A tile's per-pixel fragment lists, each sorted by (depth, triangle) and at most
/// `layers` long.
class KBuffer {
 public:
  explicit KBuffer(int layers);
  int layers() const { return layers_; }
  void clear();
  /// Inserts a fragment into pixel `pixel`'s list (tile-local index), keeping the nearest
  /// `layers` fragments.
  void insert(int pixel, const Fragment& f);
  int count(int pixel) const { return count_[static_cast<std::size_t>(pixel)]; }
  const Fragment* fragments(int pixel) const { return slots_.data() + static_cast<std::size_t>(pixel) * layers_; }
  std::size_t kept() const;
  std::size_t dropped() const { return dropped_; }
  /// The bytes one KBuffer of `layers` holds (the per-thread bound).
  static std::size_t bytes(int layers);

 private:
  int layers_;
  std::vector<Fragment> slots_;
  std::vector<std::uint8_t> count_;
  std::size_t dropped_ = 0;
};

inline constexpr int kMaxTransparentLayers = 64;

/// Splits a frame's drawables: `transparent` gets the surfaces whose opacity is below 1
/// (and no lines), which `draws` then no longer draws. False when there are none.
bool split_transparent(std::vector<FrameDrawable>& draws, std::vector<FrameDrawable>& transparent);

/// The transparent pass of a frame: its own bins, and one k-buffer per thread. Kept by the
/// Renderer between frames.
class TransparentPass {
 public:
  TransparentPass();
  ~TransparentPass();
  /// Frame setup: bins the transparent drawables' surfaces (those with draw_surface set in
  /// `draws`) and makes sure the k-buffers have `layers` slots; counters are reset.
  void begin_frame(const std::vector<FrameDrawable>& draws, const FrameTransform& frame, const TileGrid& grid,
                   int layers);
  /// Composites tile `tile`'s transparent fragments over the opaque colour already in
  /// `target`, whose opaque depth is `opaque`'s. Called from the tile loop (any thread).
  void composite_tile(int tile, const TileGrid& grid, const std::vector<FrameDrawable>& draws,
                      const RasterSettings& opaque_settings, const TileBuffer& opaque, const FrameTransform& frame,
                      Framebuffer& target);
  const Binner& binner() const { return binner_; }
  /// Fragments kept and dropped (overflow) over the frame, summed over threads.
  std::size_t kept() const;
  std::size_t dropped() const;

 private:
  struct PerThread;
  PerThread& local();
  Binner binner_;
  int layers_ = 0;
  struct Threads;
  std::unique_ptr<Threads> threads_;
};

}  // namespace strata::render
