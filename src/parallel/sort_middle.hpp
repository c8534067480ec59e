// Sort-middle rendering (seed 001, TERRA): the image is cut into bands that ranks own, and
// geometry travels to the band owners instead of images travelling to a compositor.
//
// Bands are rows of 64x64 tiles dealt round-robin (row r to rank r mod P), so that a view
// with its geometry in the middle of the frame still spreads over every rank. Each rank runs
// the geometry stage on its own drawables (the renderer's vertex pass), finds the tile rows
// each triangle and line segment covers, and sends each band owner, in one batched message,
// the primitives that fall in its rows: compact indexed pieces with positions, normals and the
// colouring scalar, per drawable. (They travel in object space: the owner's vertex pass
// transforms them again, the same arithmetic on the same floats, so every pixel is the one a
// single rank draws.) Owners rasterize their rows only, resolve opaque and transparent
// fragments exactly as one rank does (each owner has every fragment of its pixels), compress
// their band with zlib in parallel, and the bands gather to rank 0.
//
// Texture-mapped slices sample the volume on the rank that holds it, so they cannot travel:
// scenes with them render sort-last (cost_model.hpp chooses).
#pragma once
#include <cstddef>
#include <vector>

#include "parallel/communicator.hpp"
#include "render/camera.hpp"
#include "render/framebuffer.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace strata::parallel {

/// Which tile rows a rank owns: row r belongs to rank r mod ranks.
std::vector<std::uint8_t> band_rows(int tile_rows, int ranks, int rank);

struct SortMiddleStats {
  double geometry_s = 0;  ///< vertex pass and sorting primitives into bands
  double exchange_s = 0;  ///< packing and the batched messages
  double raster_s = 0;    ///< building the band's scene and rasterizing it
  double gather_s = 0;    ///< compressing the band and gathering it on rank 0
  double seconds = 0;
  std::size_t triangles_sent = 0;  ///< this rank's, to other ranks (one per owner)
  std::size_t bytes_sent = 0;      ///< this rank's primitives to other ranks
  std::size_t band_bytes = 0;      ///< this rank's compressed band
  render::RenderStats render;      ///< the band's rasterization
};

/// Renders `scene` (this rank's drawables; every rank has the same drawables in the same
/// order, some perhaps empty) by bands (collective). On return rank 0's `image` holds the
/// frame at the raster's size (twice the image's with options.ssaa; not resolved); the other
/// ranks' images hold their own rows. `depth`: gather depth too (else rank 0's depth is
/// only valid in its own rows).
void render_sort_middle(const Communicator& comm, const render::Scene& scene, const render::Camera& camera,
                        const render::RenderOptions& options, render::Framebuffer& image, bool depth,
                        SortMiddleStats* stats = nullptr);

}  // namespace strata::parallel
