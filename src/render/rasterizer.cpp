#include "render/rasterizer.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "render/transparency.hpp"

namespace strata::render {
namespace {

// What a covered sample is shown to before the depth test, as a type, so that the per-sample
// call inlines: nothing (opaque surfaces), a FragmentHook (tests), or the transparent pass's
// fragment lists.
struct NoHook {
  static constexpr bool kActive = false;
  void operator()(int, int, float, std::uint32_t) const {}
};
struct CallHook {
  static constexpr bool kActive = true;
  const FragmentHook& hook;
  void operator()(int x, int y, float z, std::uint32_t id) const { hook(x, y, z, id); }
};
struct ListHook {
  static constexpr bool kActive = true;
  const FragmentLists& lists;
  void operator()(int x, int y, float z, std::uint32_t id) const {
    const TileBuffer& opaque = *lists.opaque;
    const int i = (y - opaque.y0) * kTileSize + (x - opaque.x0);
    if (!(z < opaque.depth[static_cast<std::size_t>(i)])) return;  // behind the opaque surface
    const std::uint32_t triangle = (id & kExplicitBit) ? (*lists.extra)[id & ~kExplicitBit].source : id;
    lists.list->insert(i, {z, triangle, id});
  }
};

/// Rasterizes one triangle, given in fixed point, into the tile. With kSlice (a texture
/// slice's polygon) a sample that wins the depth test is kept only where its plane point lies
/// in a cell, with the field value there: holes in the mesh leave what is behind visible.
template <class Hook, bool kSlice = false>
inline void draw_triangle(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, std::int64_t x2,
                          std::int64_t y2, float z0, float z1, float z2, std::uint32_t id, bool offset,
                          const RasterSettings& settings, const Hook& hook, TileBuffer& tile,
                          const TextureSliceFrame* slice = nullptr) {
  constexpr bool kHook = Hook::kActive;
  std::int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  if (area == 0) return;
  if (area < 0) {
    // Make the winding positive so that inside means all edge functions >= 0.
    std::swap(x1, x2);
    std::swap(y1, y2);
    std::swap(z1, z2);
    area = -area;
  }
  PixelRect r;
  if (!pixel_bounds(std::min({x0, x1, x2}) - tile.x0 * std::int64_t{kSubpixel},
                    std::min({y0, y1, y2}) - tile.y0 * std::int64_t{kSubpixel},
                    std::max({x0, x1, x2}) - tile.x0 * std::int64_t{kSubpixel},
                    std::max({y0, y1, y2}) - tile.y0 * std::int64_t{kSubpixel}, tile.width, tile.height, r))
    return;
  // Edge a->b: E(p) = A (px - xa) + B (py - ya), A = ya - yb, B = xb - xa. Edge k is the one
  // opposite vertex k, so E_k is proportional to vertex k's barycentric coordinate.
  const std::int64_t A0 = y1 - y2, B0 = x2 - x1;
  const std::int64_t A1 = y2 - y0, B1 = x0 - x2;
  const std::int64_t A2 = y0 - y1, B2 = x1 - x0;
  // Top-left rule: a top edge (horizontal, A == 0, going right: B > 0) or a left edge
  // (going up the screen, A > 0) owns the centres on it; others need E > 0, i.e. E - 1 >= 0.
  auto bias = [](std::int64_t A, std::int64_t B) -> std::int64_t { return (A > 0 || (A == 0 && B > 0)) ? 0 : -1; };
  const std::int64_t px = (static_cast<std::int64_t>(tile.x0 + r.x0) << kSubpixelBits) + kSubpixel / 2;
  const std::int64_t py = (static_cast<std::int64_t>(tile.y0 + r.y0) << kSubpixelBits) + kSubpixel / 2;
  std::int64_t row0 = A0 * (px - x1) + B0 * (py - y1) + bias(A0, B0);
  std::int64_t row1 = A1 * (px - x2) + B1 * (py - y2) + bias(A1, B1);
  std::int64_t row2 = A2 * (px - x0) + B2 * (py - y0) + bias(A2, B2);
  const std::int64_t sx0 = A0 * kSubpixel, sx1 = A1 * kSubpixel, sx2 = A2 * kSubpixel;
  const std::int64_t sy0 = B0 * kSubpixel, sy1 = B1 * kSubpixel, sy2 = B2 * kSubpixel;
  const float inv_area = 1.0f / static_cast<float>(area);
  const float dz1 = (z1 - z0) * inv_area, dz2 = (z2 - z0) * inv_area;
  float bias_z = z0;
  if (offset) {
    const float slope_x = std::abs(static_cast<float>(A1) * dz1 + static_cast<float>(A2) * dz2) * kSubpixel;
    const float slope_y = std::abs(static_cast<float>(B1) * dz1 + static_cast<float>(B2) * dz2) * kSubpixel;
    bias_z += settings.offset_units + settings.offset_factor * std::max(slope_x, slope_y);
  }
  float* depth = tile.depth.data();
  std::uint32_t* ids = tile.id.data();
  // Texture slices: the last pixel's cell, tried first for the next (nothing for other triangles).
  [[maybe_unused]] std::conditional_t<kSlice, mesh::Location, char> at{};
  for (int y = r.y0; y <= r.y1; ++y) {
    std::int64_t e0 = row0, e1 = row1, e2 = row2;
    const int base = y * kTileSize;
    for (int x = r.x0; x <= r.x1; ++x) {
      if ((e0 | e1 | e2) >= 0) {
        const float z = bias_z + static_cast<float>(e1) * dz1 + static_cast<float>(e2) * dz2;
        if constexpr (kSlice) {
          // The locate is the expensive part: only for samples that would be seen (or hooked).
          float value;
          if ((kHook || z < depth[base + x]) && slice->sample(tile.x0 + x, tile.y0 + y, value, at)) {
            if constexpr (kHook) hook(tile.x0 + x, tile.y0 + y, z, id);
            if (z < depth[base + x]) {
              depth[base + x] = z;
              ids[base + x] = id;
              tile.slice_value[base + x] = value;
            }
          }
        } else {
          if constexpr (kHook) hook(tile.x0 + x, tile.y0 + y, z, id);
          if (z < depth[base + x]) {
            depth[base + x] = z;
            ids[base + x] = id;
          }
        }
      }
      e0 += sx0;
      e1 += sx1;
      e2 += sx2;
    }
    row0 += sy0;
    row1 += sy1;
    row2 += sy2;
  }
}

template <class Hook>
void rasterize_bin(const std::uint32_t* begin, const std::uint32_t* end, const Binner& bins,
                   const std::vector<FrameDrawable>& draws, const RasterSettings& settings, const Hook& hook,
                   TileBuffer& tile) {
  const std::vector<ExplicitTriangle>& extra = bins.explicit_triangles();
  // Scene ids rise through a bin (chunks are in drawable order), so the drawable of an
  // indexed triangle is found by moving a cursor forward.
  std::size_t k = 0;
  const FrameDrawable* fd = draws.empty() ? nullptr : &draws[0];
  auto drawable_end = [&](std::size_t i) { return draws[i].first_triangle + draws[i].prepared->triangle_count; };
  for (const std::uint32_t* p = begin; p != end; ++p) {
    const std::uint32_t id = *p;
    if (id & kExplicitBit) {
      const ExplicitTriangle& t = extra[id & ~kExplicitBit];
      const TextureSliceFrame* slice = t.kind == ExplicitKind::ClippedTriangle ? draws[drawable_index(draws, t.source)].slice : nullptr;
      if (slice)
        draw_triangle<Hook, true>(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2], t.z[0], t.z[1], t.z[2], id,
                                  t.polygon_offset, settings, hook, tile, slice);
      else
        draw_triangle<Hook>(t.x[0], t.y[0], t.x[1], t.y[1], t.x[2], t.y[2], t.z[0], t.z[1], t.z[2], id,
                            t.polygon_offset, settings, hook, tile);
      continue;
    }
    while (id >= drawable_end(k)) fd = &draws[++k];
    const std::uint32_t* tri = fd->prepared->triangles + 3 * static_cast<std::size_t>(id - fd->first_triangle);
    const ScreenVertex& a = fd->screen->v[tri[0]];
    const ScreenVertex& b = fd->screen->v[tri[1]];
    const ScreenVertex& c = fd->screen->v[tri[2]];
    if (fd->slice)
      draw_triangle<Hook, true>(a.x, a.y, b.x, b.y, c.x, c.y, a.z, b.z, c.z, id, settings.polygon_offset, settings,
                                hook, tile, fd->slice);
    else
      draw_triangle<Hook>(a.x, a.y, b.x, b.y, c.x, c.y, a.z, b.z, c.z, id, settings.polygon_offset, settings, hook,
                          tile);
  }
}

// Clears `buffer` for the tile and returns its bin's entries.
std::pair<const std::uint32_t*, const std::uint32_t*> begin_tile(int tile, const TileGrid& grid, const Binner& bins,
                                                                 TileBuffer& buffer) {
  const int tx = tile % grid.tiles_x, ty = tile / grid.tiles_x;
  buffer.x0 = tx * kTileSize;
  buffer.y0 = ty * kTileSize;
  buffer.width = std::min(kTileSize, grid.width - buffer.x0);
  buffer.height = std::min(kTileSize, grid.height - buffer.y0);
  buffer.depth.fill(1.0f);
  buffer.id.fill(kNoPrimitive);
  const std::uint32_t* entries = bins.entries().data();
  return {entries + bins.tile_begin(tile), entries + bins.tile_begin(tile + 1)};
}

}  // namespace

void rasterize_tile(int tile, const TileGrid& grid, const Binner& bins, const std::vector<FrameDrawable>& draws,
                    const RasterSettings& settings, TileBuffer& buffer) {
  const auto [begin, end] = begin_tile(tile, grid, bins, buffer);
  if (settings.hook)
    rasterize_bin(begin, end, bins, draws, settings, CallHook{*settings.hook}, buffer);
  else
    rasterize_bin(begin, end, bins, draws, settings, NoHook{}, buffer);
}

void rasterize_tile(int tile, const TileGrid& grid, const Binner& bins, const std::vector<FrameDrawable>& draws,
                    const RasterSettings& settings, TileBuffer& buffer, const FragmentLists& lists) {
  const auto [begin, end] = begin_tile(tile, grid, bins, buffer);
  rasterize_bin(begin, end, bins, draws, settings, ListHook{lists}, buffer);
}

}  // namespace strata::render
