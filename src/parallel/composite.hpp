// Sort-last compositing: every rank rendered its own part of the scene into a full-size
// framebuffer; the partial images merge by depth into one (DESIGN.md, seed 000 section 4).
//
// Strategies (all built from one engine of rounds, composite_schedule.hpp):
//  DirectSend   the image is cut into horizontal bands, one per rank; every rank sends each
//               band's owner the part of its active rectangle (where it drew anything, the
//               projected bounding rectangle of its geometry) inside that band, nothing
//               when they are disjoint; owners merge. One round, P (P - 1) messages at most.
//  BinarySwap   ranks beyond the largest power of two 2^m first fold their image into a
//               partner among the first 2^m and drop out; then m rounds in which pairs swap
//               halves of their current region, each keeping one half.
//  RadixK       rounds with group sizes k_i whose product is P (IceT's radix-k: P factored
//               into factors <= radix_k where it can be; a prime above radix_k is a round of
//               its own); in each round a group splits its region into k_i parts and every
//               member receives its part from the others. Radix-2 on 2^m ranks is binary swap.
// Each message carries the sender's active rectangle clipped to the receiver's part,
// run-length encoded (rle.hpp) unless options.rle is off. Active rectangles travel once
// (an allgather of 4 ints per rank); from them every rank knows which messages will come
// and how big they can be, so empty messages are never sent and every receive is posted
// before any send (MPI_Irecv, MPI_Isend, then merge as they arrive with MPI_Waitany).
//
// The merge rule is a total order (rle.hpp: nearer depth, then smaller packed colour), so the
// result does not depend on strategy, rank count or message order, and an opaque scene split
// across ranks composites to exactly the one-rank image.
//
// Limits: regions are horizontal bands of rows, so with more ranks than image rows some ranks
// own nothing (still correct). All images must have the same size and background; the
// background is never sent (an inactive pixel, depth 1, is the background everywhere).
// A job of one rank returns at once without MPI.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "core/name_table.hpp"
#include "parallel/communicator.hpp"
#include "parallel/pixel_rect.hpp"
#include "render/framebuffer.hpp"

namespace strata::parallel {

enum class CompositeStrategy { DirectSend, BinarySwap, RadixK };
inline constexpr NameTable<CompositeStrategy, 3> kCompositeStrategyNames{
    {{{CompositeStrategy::DirectSend, "direct-send"},
      {CompositeStrategy::BinarySwap, "binary-swap"},
      {CompositeStrategy::RadixK, "radix-k"}}}};

/// "direct-send", "binary-swap", "radix-k" (kCompositeStrategyNames).
std::string_view to_string(CompositeStrategy strategy);

struct CompositeOptions {
  CompositeStrategy strategy = CompositeStrategy::BinarySwap;
  int radix_k = 4;     ///< radix-k group size (rounds factor the rank count, IceT-style), >= 2
  bool rle = true;     ///< run-length encode inactive pixels
  bool gather = true;  ///< final image on rank 0; false: each rank keeps its finished region
};

struct CompositeStats {
  double seconds = 0, gather_s = 0;          ///< the whole composite, and its gather to rank 0
  std::size_t bytes_sent = 0, messages = 0;  ///< by this rank, gather included
  int rounds = 0;                            ///< exchange rounds, the gather not counted
  /// Messages this rank did not send because its active rectangle and the receiver's part
  /// were disjoint (or its rectangle empty): direct send's saving.
  std::size_t skipped = 0;
  /// composite_transparent: fragments sent to other ranks' regions, and those dropped
  /// beyond the K nearest of a pixel.
  std::size_t fragments_sent = 0, fragments_dropped = 0;
};

/// Depth-composites every rank's `image` (all the same size, rendered with the same
/// background). Returns the region of the final image this rank holds (the whole image on
/// rank 0 with gather; empty elsewhere). Pixels of `image` outside the returned region are
/// left partly merged (not meaningful). Collective: every rank calls it with the same options.
PixelRect composite(const Communicator& comm, render::Framebuffer& image, const CompositeOptions& options,
                    CompositeStats* stats = nullptr);

/// The finished region of every rank under `options` with gather off, for `ranks` ranks and
/// a width x height image. The regions tile the image (some may be empty).
std::vector<PixelRect> composite_regions(int ranks, int width, int height, const CompositeOptions& options);

/// The factors of `ranks` radix-k uses, in round order (empty for one rank).
std::vector<int> radix_factors(int ranks, int k);

}  // namespace strata::parallel
