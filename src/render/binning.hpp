// Binning: sorting a frame's triangles into the screen tiles they touch, so that threads
// can then own tiles and rasterize without locks.
//
// The triangles are cut into fixed chunks (independent of the thread count). Each chunk, in
// parallel, rejects what cannot produce a pixel — outside the view, back-facing when culled,
// zero area, or too small to cover any pixel centre (most triangles of a fine isosurface) —
// clips what must be clipped, and records (tile, primitive) pairs. A counting sort over
// (tile, chunk) then lays all tiles' lists out in one array, each list in chunk order and
// within a chunk in triangle order: the result is the same whatever the threads did.
#pragma once

#include <cstdint>
#include <vector>

#include "render/geometry_stage.hpp"
#include "render/raster_types.hpp"
#include "render/scene.hpp"

namespace strata::render {

/// One drawable as the frame sees it.
struct FrameDrawable {
  const PreparedDrawable* prepared = nullptr;
  const ScreenVertices* screen = nullptr;
  std::uint32_t first_triangle = 0;  ///< scene id of its triangle 0
  bool draw_surface = false, draw_lines = false;
  const TextureSliceFrame* slice = nullptr;  ///< texture slices: the frame's pixel -> value map
};

/// The index of the drawable that scene triangle `id` belongs to (draws are in id order;
/// a linear walk, as frames hold a handful of drawables).
inline std::size_t drawable_index(const std::vector<FrameDrawable>& draws, std::uint32_t id) {
  std::size_t k = 0;
  while (k + 1 < draws.size() && id >= draws[k + 1].first_triangle) ++k;
  return k;
}

struct TileGrid {
  int width = 0, height = 0, tiles_x = 0, tiles_y = 0;
  TileGrid() = default;
  TileGrid(int w, int h)
      : width(w), height(h), tiles_x((w + kTileSize - 1) / kTileSize), tiles_y((h + kTileSize - 1) / kTileSize) {}
  int count() const { return tiles_x * tiles_y; }
};

struct BinStats {
  std::size_t triangles = 0;  ///< submitted
  std::size_t binned = 0;     ///< reached at least one tile
  std::size_t clipped = 0;    ///< went through the clipper
  std::size_t lines = 0;
};

class Binner {
 public:
  /// Bins every drawable's triangles (and line quads) for `grid`.
  void build(const std::vector<FrameDrawable>& draws, const FrameTransform& frame, const TileGrid& grid);

  /// Primitive ids of tile t: entries()[tile_begin(t) .. tile_begin(t + 1)).
  const std::vector<std::uint32_t>& entries() const { return entries_; }
  std::uint32_t tile_begin(int tile) const { return tile_begin_[static_cast<std::size_t>(tile)]; }
  const std::vector<ExplicitTriangle>& explicit_triangles() const { return explicit_; }
  const BinStats& stats() const { return stats_; }

 private:
  struct Chunk {
    std::uint32_t drawable = 0;
    bool lines = false;
    std::size_t begin = 0, end = 0;
    // Output, reused from frame to frame.
    std::vector<std::uint32_t> tiles, ids;
    std::vector<ExplicitTriangle> extra;
    std::vector<std::uint32_t> tile_counts;
    std::size_t binned = 0, clipped = 0;
    std::uint32_t extra_base = 0;
  };
  void bin_chunk(Chunk& chunk, const std::vector<FrameDrawable>& draws, const FrameTransform& frame,
                 const TileGrid& grid) const;

  std::vector<Chunk> chunks_;
  std::vector<std::uint32_t> entries_, tile_begin_;
  std::vector<ExplicitTriangle> explicit_;
  BinStats stats_;
};

}  // namespace strata::render
