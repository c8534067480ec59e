// Shading: resolving a tile's visibility buffer into colours, once per pixel.
//
// For each pixel the primitive that won the depth test is looked up, the perspective-correct
// barycentrics of the pixel centre are recomputed from its screen-space vertices (exact
// integer edge functions, weighted by 1/w), and its attributes are interpolated there: the
// colouring scalar, looked up in the colour map per pixel (sharp bands), and either the
// normal (Phong: lit per pixel) or the per-vertex lighting (Gouraud). Lines are flat.
#pragma once

#include "render/framebuffer.hpp"
#include "render/rasterizer.hpp"

namespace strata::render {

/// Writes the tile's pixels (colour and depth) into `target`, whose size is the raster's.
void shade_tile(const TileBuffer& tile, const std::vector<FrameDrawable>& draws, const Binner& bins,
                const FrameTransform& frame, Rgba8 background, Framebuffer& target);

/// The colour (packed RGBA8, opaque) that shade_tile gives primitive `id` of `bins` at raster
/// pixel (px, py): the transparent pass shades its fragments with it.
std::uint32_t shade_fragment(std::uint32_t id, int px, int py, const std::vector<FrameDrawable>& draws,
                             const Binner& bins, const FrameTransform& frame);

}  // namespace strata::render
