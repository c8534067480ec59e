// What the geometry stage hands the rasterizer: screen-space vertices in fixed point, the
// rare explicit triangles (clipped pieces and line quads), and the primitive ids the
// visibility buffer stores.
//
// Screen space: x to the right, y down, pixel (i, j) covers [i, i+1) x [j, j+1) with its
// sample at the centre; coordinates are fixed point with kSubpixelBits fractional bits.
// Depth is window depth (z_ndc + 1) / 2 in [0, 1].
#pragma once

#include <cstdint>
#include <vector>

namespace strata::render {

inline constexpr int kSubpixelBits = 8;
inline constexpr int kSubpixel = 1 << kSubpixelBits;
inline constexpr int kTileShift = 6;
inline constexpr int kTileSize = 1 << kTileShift;  // 64 x 64 pixels
/// Vertices are kept within this many pixels outside the image (the guard band): beyond
/// it triangles are clipped, so that fixed-point edge functions cannot overflow int64.
inline constexpr double kGuardPixels = 16384;

// Outcodes of a clip-space vertex.
inline constexpr std::uint8_t kOutLeft = 1, kOutRight = 2, kOutBottom = 4, kOutTop = 8;
inline constexpr std::uint8_t kOutNear = 16, kOutFar = 32, kOutGuard = 64;
inline constexpr std::uint8_t kOutViewport = kOutLeft | kOutRight | kOutBottom | kOutTop;
inline constexpr std::uint8_t kOutReject = kOutViewport | kOutNear | kOutFar;  ///< all three out: drop
inline constexpr std::uint8_t kOutClip = kOutNear | kOutFar | kOutGuard;       ///< any out: clip

/// A primitive id: a scene-wide triangle index, or (kExplicitBit set) an index into the
/// frame's explicit triangles. kNoPrimitive marks an empty pixel.
inline constexpr std::uint32_t kExplicitBit = 0x80000000u;
inline constexpr std::uint32_t kNoPrimitive = 0xffffffffu;

/// A vertex on screen: fixed-point position (meaningless where its outcode has kOutClip
/// bits), window depth and 1 / w_clip. Packed in 16 bytes, so that the rasterizer's
/// random accesses to a triangle's vertices touch one cache line per vertex.
struct ScreenVertex {
  std::int32_t x, y;
  float z, inv_w;
};

/// Per-frame screen-space vertices of one drawable.
struct ScreenVertices {
  std::vector<ScreenVertex> v;
  std::vector<std::uint8_t> code;                    ///< outcode (read by the binner only)
  std::vector<float> light_diffuse, light_specular;  ///< Gouraud only: per-vertex lighting
  void resize(std::size_t n, bool gouraud);
};

enum class ExplicitKind : std::uint8_t { ClippedTriangle, LineQuad };

/// A triangle that does not come straight from a drawable's index list: a piece of a
/// triangle cut by the near, far or guard-band planes, or half of a line's quad.
struct ExplicitTriangle {
  std::int32_t x[3], y[3];
  float z[3], inv_w[3];
  float bary[3][3];      ///< clipped pieces: each vertex's barycentrics in the source triangle
  std::uint32_t source;  ///< clipped: scene triangle id; line: drawable index
  ExplicitKind kind;
  bool polygon_offset;  ///< pushed back behind lines (surfaces of scenes with edges)
};

/// Pixels whose centres lie in the bounding box of a fixed-point triangle, clamped to the
/// rectangle [0, width) x [0, height); false when there are none.
struct PixelRect {
  int x0, y0, x1, y1;  ///< inclusive
};
inline bool pixel_bounds(std::int64_t minx, std::int64_t miny, std::int64_t maxx, std::int64_t maxy, int width,
                         int height, PixelRect& r) {
  constexpr std::int64_t half = kSubpixel / 2;
  // First centre at or right of min (ceil), last centre at or left of max (floor).
  std::int64_t x0 = (minx - half + kSubpixel - 1) >> kSubpixelBits, x1 = (maxx - half) >> kSubpixelBits;
  std::int64_t y0 = (miny - half + kSubpixel - 1) >> kSubpixelBits, y1 = (maxy - half) >> kSubpixelBits;
  x0 = x0 < 0 ? 0 : x0;
  y0 = y0 < 0 ? 0 : y0;
  x1 = x1 >= width ? width - 1 : x1;
  y1 = y1 >= height ? height - 1 : y1;
  if (x0 > x1 || y0 > y1) return false;
  r = {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(x1), static_cast<int>(y1)};
  return true;
}

}  // namespace strata::render
