// The messages of sort-last compositing between ranks, over MPI (builds with STRATA_MPI=ON;
// composite.cpp and transparent_composite.cpp call them only for more than one rank).
#include <array>
#include <limits>
#include <new>

#include "core/error.hpp"
#include "core/fault_injection.hpp"
#include "parallel/composite_exchange.hpp"

namespace strata::parallel::detail {
namespace {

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

}  // namespace

std::vector<PixelRect> allgather_rects(const Communicator& comm, const render::Framebuffer& image,
                                       const PixelRect& mine) {
  std::vector<PixelRect> all(static_cast<std::size_t>(comm.size()));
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

void alltoallv(const Communicator& comm, const std::vector<std::byte>& send, const std::vector<int>& send_counts,
               const std::vector<int>& send_offsets, std::vector<std::byte>& recv, std::vector<int>& recv_counts,
               std::vector<int>& recv_offsets) {
  const int p = comm.size();
  recv_counts.resize(static_cast<std::size_t>(p));
  recv_offsets.resize(static_cast<std::size_t>(p));
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm.handle());
  std::size_t total = 0;
  for (int r = 0; r < p; ++r) {
    recv_offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
    total += static_cast<std::size_t>(recv_counts[static_cast<std::size_t>(r)]);
  }
  if (total > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    fail("composite: {} bytes of fragments", total);
  recv.resize(total);
  MPI_Alltoallv(send.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, recv.data(), recv_counts.data(),
                recv_offsets.data(), MPI_BYTE, comm.handle());
}

void gatherv(const Communicator& comm, const std::vector<std::byte>& send, std::vector<std::byte>& recv,
             std::vector<int>& recv_counts, std::vector<int>& recv_offsets) {
  const int p = comm.size();
  const int bytes = static_cast<int>(send.size());
  recv_counts.resize(static_cast<std::size_t>(p));
  recv_offsets.resize(static_cast<std::size_t>(p));
  MPI_Gather(&bytes, 1, MPI_INT, recv_counts.data(), 1, MPI_INT, 0, comm.handle());
  std::size_t all = 0;
  if (comm.rank() == 0)
    for (int r = 0; r < p; ++r) {
      recv_offsets[static_cast<std::size_t>(r)] = static_cast<int>(all);
      all += static_cast<std::size_t>(recv_counts[static_cast<std::size_t>(r)]);
    }
  recv.resize(all);
  MPI_Gatherv(send.data(), bytes, MPI_BYTE, recv.data(), recv_counts.data(), recv_offsets.data(), MPI_BYTE, 0,
              comm.handle());
}

}  // namespace strata::parallel::detail
