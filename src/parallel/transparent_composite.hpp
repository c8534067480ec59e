// Transparent surfaces across ranks, by exchanging per-pixel fragment lists for the
// transparent layer only (issue 5, "Transparent scenes across ranks").
//
// Each rank renders with RenderOptions::transparent_out: its image holds its opaque surfaces
// and its transparent fragments come back shaded, per pixel, unsorted across ranks. Then:
//  1. the opaque images composite (composite.hpp) with gather off, so every rank owns a
//     finished band of the image with its final opaque colour and depth;
//  2. every rank sends each band's owner its fragments inside that band (one alltoall);
//  3. the owner merges each pixel's lists, drops the fragments behind the final opaque depth,
//     orders the rest by (depth, drawable, colour), keeps the nearest `layers` (K, the
//     renderer's transparent_layers) and composites them front to back over the opaque colour
//     with the same function as the one-rank renderer (render::composite_fragments);
//  4. with gather, the bands go to rank 0 (run-length encoded: pixels with nothing drawn and
//     no fragments stay out).
// Equal to the one-rank image while no pixel overflows K: the serial renderer's fragments
// are the same shaded values, in the same order, through the same arithmetic. Beyond K both
// keep the K nearest, but ties in depth may pick differently (the serial k-buffer breaks
// them by triangle id, which differs between ranks' meshes).
#pragma once

#include "parallel/composite.hpp"
#include "render/transparency.hpp"

namespace strata::parallel {

/// Composites `image` (this rank's opaque surfaces) and `fragments` (its transparent ones,
/// from the same render) across ranks; returns the region this rank holds, as composite()
/// does. Collective. `layers` is K, the fragments kept per pixel.
PixelRect composite_transparent(const Communicator& comm, render::Framebuffer& image,
                                const render::TransparentFragments& fragments, const CompositeOptions& options,
                                int layers, CompositeStats* stats = nullptr);

}  // namespace strata::parallel
