#include "parallel/composite.hpp"

#include <array>
#include <limits>
#include <new>

#include "core/error.hpp"
#include "core/fault_injection.hpp"
#include "core/timer.hpp"
#include "parallel/composite_schedule.hpp"
#include "parallel/rle.hpp"

namespace strata::parallel {
namespace {

constexpr int kTagBase = 1000;  // + round; the gather uses + the round count

/// Message buffers kept from frame to frame (growing only), so that a steady stream of
/// frames does not fault in fresh pages for every message.
struct Buffers {
  std::vector<std::vector<std::byte>> slots;
  std::byte* get(std::size_t slot, std::size_t bytes) {
    if (slots.size() <= slot) slots.resize(slot + 1);
    if (slots[slot].size() < bytes) slots[slot].resize(bytes);
    return slots[slot].data();
  }
};
Buffers& send_buffers() {
  thread_local Buffers b;
  return b;
}
Buffers& recv_buffers() {
  thread_local Buffers b;
  return b;
}

/// Every rank's active rectangle (an allgather of 6 ints each: the rectangle and the image
/// size). Every rank checks that all images have its size, so a mismatch fails on all ranks
/// alike instead of leaving some waiting for messages that never come.
std::vector<PixelRect> allgather_rects(const Communicator& comm, const render::Framebuffer& image) {
  const PixelRect mine = active_rect(image);
  std::vector<PixelRect> all(static_cast<std::size_t>(comm.size()));
  if (comm.size() == 1) {
    all[0] = mine;
    return all;
  }
  const std::array<int, 6> send = {mine.x0, mine.y0, mine.x1, mine.y1, image.width(), image.height()};
  std::vector<int> got(6 * static_cast<std::size_t>(comm.size()));
  MPI_Allgather(send.data(), 6, MPI_INT, got.data(), 6, MPI_INT, comm.handle());
  for (int r = 0; r < comm.size(); ++r) {
    const int* g = got.data() + 6 * r;
    if (g[4] != image.width() || g[5] != image.height())
      fail("composite: rank {} has a {}x{} image, rank {} one of {}x{}", r, g[4], g[5], comm.rank(), image.width(),
           image.height());
    all[static_cast<std::size_t>(r)] = {g[0], g[1], g[2], g[3]};
  }
  return all;
}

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
                  Decode mode, CompositeStats& s) {
  std::vector<MPI_Request> recv(x.from.size()), send(x.to.size());
  Buffers& rb = recv_buffers();
  Buffers& sb = send_buffers();
  std::string error;
  auto note = [&](const std::exception& e) {
    if (error.empty()) error = dynamic_cast<const std::bad_alloc*>(&e) ? "out of memory" : e.what();
  };
  // Every receive first, so that no send waits for its receiver to get there.
  for (std::size_t k = 0; k < x.from.size(); ++k) {
    const std::size_t cap = max_encoded_bytes(x.rect_in[k], rle);
    if (cap > static_cast<std::size_t>(std::numeric_limits<int>::max()))
      fail("composite: a message of up to {} bytes is beyond MPI's int counts", cap);
    MPI_Irecv(rb.get(k, cap), static_cast<int>(cap), MPI_BYTE, x.from[k], tag, comm.handle(), &recv[k]);
  }
  for (std::size_t k = 0; k < x.to.size(); ++k) {
    std::byte* out = sb.get(k, max_encoded_bytes(x.rect_out[k], rle));
    std::size_t n = 0;
    try {
      if (error.empty()) {
        inject_fault("composite");
        n = encode_rect(image, x.rect_out[k], rle, out);
      }
    } catch (const std::exception& e) {
      note(e);
    }
    MPI_Isend(out, static_cast<int>(n), MPI_BYTE, x.to[k], tag, comm.handle(), &send[k]);
    s.bytes_sent += n;
    ++s.messages;
  }
  // Merge in arrival order: the merge rule makes the order irrelevant. (An empty message is
  // a failed sender's: nothing to merge.)
  for (std::size_t done = 0; done < recv.size(); ++done) {
    int k = 0;
    MPI_Status status;
    MPI_Waitany(static_cast<int>(recv.size()), recv.data(), &k, &status);
    int bytes = 0;
    MPI_Get_count(&status, MPI_BYTE, &bytes);
    if (bytes == 0 || !error.empty()) continue;
    try {
      decode_into({rb.slots[static_cast<std::size_t>(k)].data(), static_cast<std::size_t>(bytes)}, image, mode);
    } catch (const std::exception& e) {
      note(e);
    }
  }
  MPI_Waitall(static_cast<int>(send.size()), send.data(), MPI_STATUSES_IGNORE);
  comm.agree(error);
}

}  // namespace

std::string_view to_string(CompositeStrategy strategy) { return kCompositeStrategyNames.name(strategy); }

std::vector<PixelRect> composite_regions(int ranks, int width, int height, const CompositeOptions& options) {
  const auto rounds = detail::schedule(ranks, width, height, options);
  if (rounds.empty()) return {PixelRect{0, 0, width, height}};
  return rounds.back().keep;
}

PixelRect composite(const Communicator& comm, render::Framebuffer& image, const CompositeOptions& options,
                    CompositeStats* stats) {
  Stopwatch clock;
  CompositeStats s;
  const int p = comm.size(), me = comm.rank();
  const auto rounds = detail::schedule(p, image.width(), image.height(), options);
  const auto active = detail::active_after_rounds(rounds, allgather_rects(comm, image));
  s.rounds = static_cast<int>(rounds.size());

  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const detail::Round& round = rounds[i];
    const std::vector<PixelRect>& act = active[i];
    Exchange x;
    for (int from : round.recvs[me]) {
      const PixelRect r = intersect(act[static_cast<std::size_t>(from)], round.keep[me]);
      if (r.empty()) continue;
      x.from.push_back(from);
      x.rect_in.push_back(r);
    }
    for (int to : round.sends[me]) {
      const PixelRect r = intersect(act[me], round.keep[static_cast<std::size_t>(to)]);
      if (r.empty()) {
        ++s.skipped;
        continue;
      }
      x.to.push_back(to);
      x.rect_out.push_back(r);
    }
    run_exchange(comm, x, kTagBase + static_cast<int>(i), image, options.rle, Decode::Merge, s);
  }

  const PixelRect whole_image = whole(image);
  PixelRect region = rounds.empty() ? whole_image : rounds.back().keep[me];
  if (options.gather && p > 1) {
    // Every finished region to rank 0. Rank 0's pixels outside its own region are a merge
    // of some ranks' pixels, never nearer than the final ones, so merging each region in
    // gives the final image (and its inactive pixels are the background there already).
    Stopwatch gather_clock;
    const std::vector<PixelRect>& act = active.back();
    const std::vector<PixelRect>& regions = rounds.back().keep;
    Exchange x;
    if (me == 0) {
      for (int r = 1; r < p; ++r) {
        const PixelRect rect = intersect(act[static_cast<std::size_t>(r)], regions[static_cast<std::size_t>(r)]);
        if (rect.empty()) continue;
        x.from.push_back(r);
        x.rect_in.push_back(rect);
      }
    } else {
      const PixelRect rect = intersect(act[me], region);
      if (!rect.empty()) {
        x.to.push_back(0);
        x.rect_out.push_back(rect);
      }
    }
    run_exchange(comm, x, kTagBase + static_cast<int>(rounds.size()), image, options.rle, Decode::Merge, s);
    region = me == 0 ? whole_image : PixelRect{};
    s.gather_s = gather_clock.seconds();
  }
  s.seconds = clock.seconds();
  if (stats) *stats = s;
  return region;
}

}  // namespace strata::parallel
