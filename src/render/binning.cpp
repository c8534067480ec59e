#include "render/binning.hpp"

#include <algorithm>


namespace strata::render {
namespace {

constexpr std::size_t kTriangleChunk = 16384;
constexpr std::size_t kLineChunk = 4096;

/// Appends (tile, id) for every tile the pixel rectangle touches.
inline void emit(std::vector<std::uint32_t>& tiles, std::vector<std::uint32_t>& ids, std::uint32_t* counts,
                 const PixelRect& r, const TileGrid& grid, std::uint32_t id) {
  const int tx0 = r.x0 >> kTileShift, tx1 = r.x1 >> kTileShift;
  const int ty0 = r.y0 >> kTileShift, ty1 = r.y1 >> kTileShift;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      const std::uint32_t tile = static_cast<std::uint32_t>(ty * grid.tiles_x + tx);
      tiles.push_back(tile);
      ids.push_back(id);
      ++counts[tile];
    }
}

/// Bins an explicit triangle (its index in the chunk's extra list, flagged).
inline bool emit_explicit(const ExplicitTriangle& t, std::uint32_t local, std::vector<std::uint32_t>& tiles,
                          std::vector<std::uint32_t>& ids, std::uint32_t* counts, const TileGrid& grid) {
  const std::int64_t minx = std::min({t.x[0], t.x[1], t.x[2]}), maxx = std::max({t.x[0], t.x[1], t.x[2]});
  const std::int64_t miny = std::min({t.y[0], t.y[1], t.y[2]}), maxy = std::max({t.y[0], t.y[1], t.y[2]});
  PixelRect r;
  if (!pixel_bounds(minx, miny, maxx, maxy, grid.width, grid.height, r)) return false;
  emit(tiles, ids, counts, r, grid, kExplicitBit | local);
  return true;
}

}  // namespace

void Binner::bin_chunk(Chunk& c, const std::vector<FrameDrawable>& draws, const FrameTransform& frame,
                       const TileGrid& grid) const {
  c.tiles.clear();
  c.ids.clear();
  c.extra.clear();
  c.tile_counts.assign(static_cast<std::size_t>(grid.count()), 0);
  c.binned = c.clipped = 0;
  std::uint32_t* counts = c.tile_counts.data();
  const FrameDrawable& fd = draws[c.drawable];
  const PreparedDrawable& d = *fd.prepared;

  if (c.lines) {
    for (std::size_t s = c.begin; s < c.end; ++s) {
      const std::size_t first = c.extra.size();
      line_quad(d, s, c.drawable, frame, c.extra);
      for (std::size_t k = first; k < c.extra.size(); ++k)
        c.binned += emit_explicit(c.extra[k], static_cast<std::uint32_t>(k), c.tiles, c.ids, counts, grid);
    }
    return;
  }

  const ScreenVertices& sv = *fd.screen;
  const std::uint32_t* tri = d.triangles;
  const ScreenVertex* V = sv.v.data();
  const std::uint8_t* code = sv.code.data();
  const bool cull = d.source.cull_back_faces;
  const int width = grid.width, height = grid.height;
  c.tiles.reserve(c.end - c.begin);
  c.ids.reserve(c.end - c.begin);
  for (std::size_t t = c.begin; t < c.end; ++t) {
    const std::uint32_t i0 = tri[3 * t], i1 = tri[3 * t + 1], i2 = tri[3 * t + 2];
    const std::uint8_t c0 = code[i0], c1 = code[i1], c2 = code[i2];
    if (c0 & c1 & c2 & kOutReject) continue;
    const std::uint32_t id = fd.first_triangle + static_cast<std::uint32_t>(t);
    if ((c0 | c1 | c2) & kOutClip) {
      ++c.clipped;
      const std::size_t first = c.extra.size();
      clip_triangle(d, static_cast<std::uint32_t>(t), id, sv, frame, c.extra);
      // Culling of the pieces: they keep the source's winding.
      for (std::size_t k = first; k < c.extra.size(); ++k) {
        const ExplicitTriangle& e = c.extra[k];
        const std::int64_t area = static_cast<std::int64_t>(e.x[1] - e.x[0]) * (e.y[2] - e.y[0]) -
                                  static_cast<std::int64_t>(e.y[1] - e.y[0]) * (e.x[2] - e.x[0]);
        if (area == 0 || (cull && area > 0)) continue;
        c.binned += emit_explicit(e, static_cast<std::uint32_t>(k), c.tiles, c.ids, counts, grid);
      }
      continue;
    }
    const std::int64_t x0 = V[i0].x, x1 = V[i1].x, x2 = V[i2].x;
    const std::int64_t y0 = V[i0].y, y1 = V[i1].y, y2 = V[i2].y;
    // Positive area is clockwise on screen (y down), i.e. back-facing in OpenGL terms.
    const std::int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    if (area == 0 || (cull && area > 0)) continue;
    PixelRect r;
    if (!pixel_bounds(std::min({x0, x1, x2}), std::min({y0, y1, y2}), std::max({x0, x1, x2}), std::max({y0, y1, y2}),
                      width, height, r))
      continue;
    ++c.binned;
    if ((r.x0 >> kTileShift) == (r.x1 >> kTileShift) && (r.y0 >> kTileShift) == (r.y1 >> kTileShift)) {
      // One tile: the common case for fine meshes.
      const std::uint32_t tile = static_cast<std::uint32_t>((r.y0 >> kTileShift) * grid.tiles_x + (r.x0 >> kTileShift));
      c.tiles.push_back(tile);
      c.ids.push_back(id);
      ++counts[tile];
    } else {
      emit(c.tiles, c.ids, counts, r, grid, id);
    }
  }
}

void Binner::build(const std::vector<FrameDrawable>& draws, const FrameTransform& frame, const TileGrid& grid) {
  // Fixed chunks: drawables in order, triangles then lines.
  std::size_t n = 0;
  auto next = [&]() -> Chunk& {
    if (chunks_.size() <= n) chunks_.emplace_back();
    return chunks_[n++];
  };
  stats_ = {};
  auto add_chunks = [&](std::uint32_t drawable, bool lines, std::size_t count, std::size_t size) {
    for (std::size_t b = 0; b < count; b += size) {
      Chunk& c = next();
      c.drawable = drawable;
      c.lines = lines;
      c.begin = b;
      c.end = std::min(count, b + size);
    }
  };
  for (std::uint32_t k = 0; k < draws.size(); ++k) {
    const PreparedDrawable& d = *draws[k].prepared;
    if (draws[k].draw_surface) {
      stats_.triangles += d.triangle_count;
      add_chunks(k, false, d.triangle_count, kTriangleChunk);
    }
    if (draws[k].draw_lines) {
      stats_.lines += d.line_count;
      add_chunks(k, true, d.line_count, kLineChunk);
    }
  }
  const std::size_t chunk_count = n;
  for_each_task(chunk_count, [&](std::size_t i) { bin_chunk(chunks_[i], draws, frame, grid); });

  // Counting sort: tile-major, chunk order within a tile.
  const std::size_t tiles = static_cast<std::size_t>(grid.count());
  tile_begin_.assign(tiles + 1, 0);
  std::vector<std::uint32_t> cursor(chunk_count * tiles);
  std::uint32_t extra_total = 0;
  for (std::size_t i = 0; i < chunk_count; ++i) {
    chunks_[i].extra_base = extra_total;
    extra_total += static_cast<std::uint32_t>(chunks_[i].extra.size());
    stats_.binned += chunks_[i].binned;
    stats_.clipped += chunks_[i].clipped;
  }
  std::uint32_t total = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    tile_begin_[t] = total;
    for (std::size_t i = 0; i < chunk_count; ++i) {
      cursor[i * tiles + t] = total;
      total += chunks_[i].tile_counts[t];
    }
  }
  tile_begin_[tiles] = total;
  if (entries_.size() < total) entries_.resize(total);
  explicit_.resize(extra_total);
  for_each_task(chunk_count, [&](std::size_t i) {
    Chunk& c = chunks_[i];
    std::uint32_t* cur = cursor.data() + i * tiles;
    for (std::size_t k = 0; k < c.ids.size(); ++k) {
      std::uint32_t id = c.ids[k];
      if (id & kExplicitBit) id = kExplicitBit | (c.extra_base + (id & ~kExplicitBit));
      entries_[cur[c.tiles[k]]++] = id;
    }
    std::copy(c.extra.begin(), c.extra.end(), explicit_.begin() + c.extra_base);
  });
}

}  // namespace strata::render
