// Rasterizer: one tile's triangles into a visibility buffer (depth + primitive id).
//
// Edge functions are evaluated in fixed point (kSubpixelBits) at pixel centres, stepped
// incrementally, with the top-left fill rule: a centre exactly on an edge belongs to the
// triangle whose edge is a top or a left edge, so triangles sharing an edge draw each pixel
// once and leave no cracks. Depth is the window depth interpolated from the exact integer
// edge values and tested "less than"; surfaces can be pushed back by a polygon offset so
// that lines drawn over them win. What a pixel shows is resolved afterwards by the shading
// pass, once per pixel, however many triangles covered it (deferred shading).
//
// The fragment hook sees every covered sample with its depth and primitive before the depth
// test (tests use it); the transparent pass's fragment lists get the same samples through a
// type the rasterizer knows, so that the per-sample call inlines.
#pragma once

#include <array>
#include <cstdint>
#include <functional>

#include "render/binning.hpp"

namespace strata::render {

/// Called for every covered sample (x, y in raster pixels); must be thread-safe, tiles run
/// in parallel.
using FragmentHook = std::function<void(int x, int y, float depth, std::uint32_t primitive)>;

/// A tile's visibility buffer, kept in the rasterizing thread's cache.
struct TileBuffer {
  int x0 = 0, y0 = 0, width = 0, height = 0;  ///< the tile's pixels in the raster
  alignas(64) std::array<float, kTileSize * kTileSize> depth;
  alignas(64) std::array<std::uint32_t, kTileSize * kTileSize> id;
  /// Texture slices: the field value of the pixel, valid where `id` is a slice's triangle.
  alignas(64) std::array<float, kTileSize * kTileSize> slice_value;
};

struct RasterSettings {
  float offset_units = 2e-6f;   ///< polygon offset: constant part, in window depth
  float offset_factor = 2.0f;   ///< polygon offset: times the triangle's depth slope per pixel
  bool polygon_offset = false;  ///< the scene has lines: push every surface back
  const FragmentHook* hook = nullptr;
};

/// Clears `buffer` for tile `tile` and rasterizes the tile's bin into it.
void rasterize_tile(int tile, const TileGrid& grid, const Binner& bins, const std::vector<FrameDrawable>& draws,
                    const RasterSettings& settings, TileBuffer& buffer);

class KBuffer;
/// The transparent pass's fragment lists (transparency.hpp): a covered sample in front of the
/// tile's opaque depth goes into `list`, its triangle the source triangle of a clipped piece.
/// (Every fragment passes here, so this is a type the rasterizer knows, not a FragmentHook.)
struct FragmentLists {
  KBuffer* list = nullptr;
  const TileBuffer* opaque = nullptr;
  const std::vector<ExplicitTriangle>* extra = nullptr;
};
/// The same, with every covered sample also given to `lists` (settings.hook is not used).
void rasterize_tile(int tile, const TileGrid& grid, const Binner& bins, const std::vector<FrameDrawable>& draws,
                    const RasterSettings& settings, TileBuffer& buffer, const FragmentLists& lists);

}  // namespace strata::render
