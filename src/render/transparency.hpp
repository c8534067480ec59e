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

/// The order of the k-buffer: nearer first, then the lower scene triangle id.
inline bool kbuffer_order(const Fragment& a, const Fragment& b) {
  return a.depth < b.depth || (a.depth == b.depth && a.triangle < b.triangle);
}

// (Inline: the rasterizer calls it for every transparent fragment.)
inline void KBuffer::insert(int pixel, const Fragment& f) {
  Fragment* list = slots_.data() + static_cast<std::size_t>(pixel) * layers_;
  int n = count_[static_cast<std::size_t>(pixel)];
  if (n == layers_) {
    // Full: the new fragment displaces the farthest, or is itself the farthest and dropped.
    ++dropped_;
    if (!kbuffer_order(f, list[n - 1])) return;
    --n;
  }
  int j = n;
  for (; j > 0 && kbuffer_order(f, list[j - 1]); --j) list[j] = list[j - 1];
  list[j] = f;
  count_[static_cast<std::size_t>(pixel)] = static_cast<std::uint8_t>(n + 1);
}

inline constexpr int kMaxTransparentLayers = 64;

/// A transparent fragment after shading: what is composited, here and across ranks.
struct ShadedFragment {
  float depth;
  std::uint32_t drawable;  ///< index in the scene (its opacity)
  std::uint32_t rgba;      ///< shaded colour, packed as Rgba8::packed
};

/// Compositing order: depth, then drawable, then colour. Fragments equal in all three are
/// interchangeable, so the result does not depend on which triangle came first.
inline bool composites_before(const ShadedFragment& a, const ShadedFragment& b) {
  if (a.depth != b.depth) return a.depth < b.depth;
  if (a.drawable != b.drawable) return a.drawable < b.drawable;
  return a.rgba < b.rgba;
}

/// Front-to-back "over" of n shaded fragments (in composites_before order) onto the opaque
/// colour `under` (RGBA8 bytes), drawable d having opacity[d]. The one compositing function
/// of the serial renderer and of the parallel compositor, so their results are bit-equal.
void composite_fragments(const ShadedFragment* s, int n, const float* opacity, std::uint8_t* under);

/// A frame's transparent fragments handed back instead of composited
/// (RenderOptions::transparent_out): per pixel (rows top to bottom) the kept fragments,
/// shaded and in composites_before order, in compressed rows: pixel i's are
/// fragments[offsets[i] .. offsets[i + 1]).
struct TransparentFragments {
  int width = 0, height = 0;
  std::vector<std::uint32_t> offsets;  ///< width * height + 1 (empty when no pixel has any)
  std::vector<ShadedFragment> fragments;
  std::vector<float> opacity;  ///< per drawable of the scene
  std::size_t count(std::size_t pixel) const { return offsets.empty() ? 0 : offsets[pixel + 1] - offsets[pixel]; }
  const ShadedFragment* at(std::size_t pixel) const {
    return fragments.data() + (offsets.empty() ? 0 : offsets[pixel]);
  }
};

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
  /// With `capture`, composite_tile keeps the shaded fragments (for collect) instead of
  /// compositing them.
  void begin_frame(const std::vector<FrameDrawable>& draws, const FrameTransform& frame, const TileGrid& grid,
                   int layers, bool capture = false);
  /// Composites tile `tile`'s transparent fragments over the opaque colour already in
  /// `target`, whose opaque depth is `opaque`'s. Called from the tile loop (any thread).
  void composite_tile(int tile, const TileGrid& grid, const std::vector<FrameDrawable>& draws,
                      const RasterSettings& opaque_settings, const TileBuffer& opaque, const FrameTransform& frame,
                      Framebuffer& target);
  /// The captured fragments of the frame (begin_frame with capture) as per-pixel lists.
  void collect(const TileGrid& grid, TransparentFragments& out) const;
  const Binner& binner() const { return binner_; }
  /// Fragments kept and dropped (overflow) over the frame, summed over threads.
  std::size_t kept() const;
  std::size_t dropped() const;

 private:
  struct PerThread;
  PerThread& local();
  Binner binner_;
  int layers_ = 0;
  std::vector<float> opacity_;  ///< per drawable
  bool capture_ = false;
  struct Captured;  ///< per tile: its pixels' fragments
  std::vector<Captured> captured_;
  struct Threads;
  std::unique_ptr<Threads> threads_;
};

}  // namespace strata::render
