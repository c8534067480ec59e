// The messages between ranks that sort-last compositing posts itself (composite.hpp and
// transparent_composite.hpp say which and why): composite_exchange_mpi.cpp, in builds with MPI only; a build without it
// has one rank, and no rounds to exchange.
#pragma once

#include <vector>

#include "parallel/communicator.hpp"
#include "parallel/composite.hpp"
#include "parallel/pixel_rect.hpp"
#include "parallel/rle.hpp"
#include "render/framebuffer.hpp"

namespace strata::parallel::detail {

/// Every rank's active rectangle (an allgather of 6 ints each: the rectangle and the image
/// size), `mine` being this rank's. Every rank checks that all images have its size, so a
/// mismatch fails on all ranks alike instead of leaving some waiting for messages that never
/// come. More than one rank.
std::vector<PixelRect> allgather_rects(const Communicator& comm, const render::Framebuffer& image,
                                       const PixelRect& mine);

/// One exchange: rank `me` receives rect_in[k] from from[k] and sends rect_out[k] to to[k]
/// (only non-empty rectangles travel), merging as messages arrive.
struct Exchange {
  std::vector<int> from, to;
  std::vector<PixelRect> rect_in, rect_out;
};

/// Runs one exchange inside the ranks' fault agreement: a rank that fails (encoding, merging)
/// still sends an empty message where its data was due and receives what is due to it, so
/// that no rank waits forever; then every rank agrees, and all throw if any failed.
void run_exchange(const Communicator& comm, const Exchange& x, int tag, render::Framebuffer& image, bool rle,
                  Decode mode, CompositeStats& s);

/// Transparent fragments to the owners of their pixels: the messages back to back in `send`
/// (send_counts and send_offsets per destination rank) to every rank; what each sent here
/// lands in `recv` at recv_offsets[r] (recv_counts[r] bytes). More than one rank.
void alltoallv(const Communicator& comm, const std::vector<std::byte>& send, const std::vector<int>& send_counts,
               const std::vector<int>& send_offsets, std::vector<std::byte>& recv, std::vector<int>& recv_counts,
               std::vector<int>& recv_offsets);

/// Every rank's `send` to rank 0, back to back in `recv` at recv_offsets[r] (rank 0 only).
/// More than one rank.
void gatherv(const Communicator& comm, const std::vector<std::byte>& send, std::vector<std::byte>& recv,
             std::vector<int>& recv_counts, std::vector<int>& recv_offsets);

}  // namespace strata::parallel::detail
