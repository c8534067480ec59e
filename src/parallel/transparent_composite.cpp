#include "parallel/transparent_composite.hpp"

#include <algorithm>
#include <atomic>
#include <limits>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/fault_injection.hpp"
#include "core/timer.hpp"
#include "parallel/composite_exchange.hpp"
#include "parallel/rle.hpp"

namespace strata::parallel {
namespace {

using render::ShadedFragment;
using render::TransparentFragments;

/// Buffers kept from frame to frame (they only grow): a fresh multi-megabyte vector per frame
/// costs more in first-touch page faults than the compositing itself.
struct Scratch {
  std::vector<std::byte> send, recv;
  std::vector<int> send_counts, send_offsets, recv_counts, recv_offsets;
  std::vector<std::uint32_t> offsets, cursor;
  std::vector<ShadedFragment> merged;
  std::vector<std::uint8_t> touched;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

/// Appends to `out` a rank's fragments inside `region` as one message: uint32 n, then n
/// (uint32 pixel, uint32 count) pairs, pixels ascending, then the fragments (12 bytes each).
/// Returns the fragments written.
std::size_t append_fragments(const TransparentFragments& f, const PixelRect& region, int width,
                             std::vector<std::byte>& out) {
  std::uint32_t n = 0;
  std::size_t total = 0;
  if (!f.offsets.empty())
    for (int y = region.y0; y < region.y1; ++y)
      for (int x = region.x0; x < region.x1; ++x)
        if (const std::size_t c = f.count(static_cast<std::size_t>(y) * width + x)) {
          ++n;
          total += c;
        }
  const std::size_t at = out.size();
  out.resize(at + 4 + 8 * std::size_t{n} + sizeof(ShadedFragment) * total);
  std::byte* head = out.data() + at;
  std::memcpy(head, &n, 4);
  std::byte* pairs = head + 4;
  std::byte* body = pairs + 8 * std::size_t{n};
  if (n == 0) return 0;
  for (int y = region.y0; y < region.y1; ++y)
    for (int x = region.x0; x < region.x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      const auto c = static_cast<std::uint32_t>(f.count(i));
      if (c == 0) continue;
      const auto pixel = static_cast<std::uint32_t>(i);
      std::memcpy(pairs, &pixel, 4);
      std::memcpy(pairs + 4, &c, 4);
      pairs += 8;
      std::memcpy(body, f.at(i), sizeof(ShadedFragment) * c);
      body += sizeof(ShadedFragment) * c;
    }
  return total;
}

/// Calls visit(pixel, count, fragment bytes) for every pixel of a message; checks its size.
template <class Visit>
void for_each_pixel(std::span<const std::byte> message, Visit&& visit) {
  if (message.size() < 4) fail("composite: fragment message of {} bytes", message.size());
  std::uint32_t n;
  std::memcpy(&n, message.data(), 4);
  if (message.size() < 4 + 8 * std::size_t{n}) fail("composite: truncated fragment message");
  const std::byte* pairs = message.data() + 4;
  const std::byte* body = pairs + 8 * std::size_t{n};
  const std::byte* end = message.data() + message.size();
  for (std::uint32_t k = 0; k < n; ++k, pairs += 8) {
    std::uint32_t pixel, count;
    std::memcpy(&pixel, pairs, 4);
    std::memcpy(&count, pairs + 4, 4);
    if (static_cast<std::size_t>(end - body) < sizeof(ShadedFragment) * count)
      fail("composite: fragment message too short");
    visit(pixel, count, body);
    body += sizeof(ShadedFragment) * count;
  }
  if (body != end) fail("composite: fragment message too long");
}

/// out (one message per rank, back to back in s.send, sizes in s.send_counts) to every rank;
/// what each sent here lands in s.recv at s.recv_offsets. One rank: its own message.
void exchange([[maybe_unused]] const Communicator& comm, Scratch& s) {
  if constexpr (kBuiltWithMpi)
    if (comm.size() > 1)
      return detail::alltoallv(comm, s.send, s.send_counts, s.send_offsets, s.recv, s.recv_counts, s.recv_offsets);
  s.recv.swap(s.send);
  s.recv_counts = s.send_counts;
  s.recv_offsets = s.send_offsets;
}

}  // namespace

PixelRect composite_transparent(const Communicator& comm, render::Framebuffer& image,
                                const TransparentFragments& fragments, const CompositeOptions& options, int layers,
                                CompositeStats* stats) {
  Stopwatch clock;
  const int p = comm.size(), me = comm.rank(), w = image.width();
  // Each local stage runs inside the fault agreement (communicator.hpp), so that a rank
  // failing in it stops every rank before the next exchange.
  collectively(comm, [&] {
    if (layers < 1) fail("composite: {} transparent layers", layers);
    if (!fragments.offsets.empty() && (fragments.width != image.width() || fragments.height != image.height() ||
                                       fragments.offsets.size() != image.pixel_count() + 1))
      fail("composite: fragments of a {}x{} image for a {}x{} one", fragments.width, fragments.height, image.width(),
           image.height());
  });
  Scratch& sc = scratch();

  // 1. The opaque surfaces, each rank keeping its finished band.
  CompositeOptions opaque = options;
  opaque.gather = false;
  CompositeStats s;
  const PixelRect region = composite(comm, image, opaque, &s);
  const auto regions = composite_regions(p, image.width(), image.height(), options);

  // 2. Every rank's fragments to the owners of their pixels (one alltoall).
  sc.send.clear();
  sc.send_counts.assign(static_cast<std::size_t>(p), 0);
  sc.send_offsets.assign(static_cast<std::size_t>(p), 0);
  collectively(comm, [&] {
    inject_fault("transparent_composite");
    for (int o = 0; o < p; ++o) {
      const std::size_t before = sc.send.size();
      const std::size_t n = append_fragments(fragments, regions[static_cast<std::size_t>(o)], w, sc.send);
      if (sc.send.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
        fail("composite: too many fragments");
      sc.send_offsets[static_cast<std::size_t>(o)] = static_cast<int>(before);
      sc.send_counts[static_cast<std::size_t>(o)] = static_cast<int>(sc.send.size() - before);
      if (o != me) {
        s.bytes_sent += sc.send.size() - before;
        s.fragments_sent += n;
      }
    }
  });
  if (p > 1) s.messages += static_cast<std::size_t>(p - 1);
  exchange(comm, sc);
  auto message = [&](int r) {
    return std::span<const std::byte>(sc.recv.data() + sc.recv_offsets[static_cast<std::size_t>(r)],
                                      static_cast<std::size_t>(sc.recv_counts[static_cast<std::size_t>(r)]));
  };

  // 3. Per pixel of the band: the lists merged, behind-opaque dropped, ordered, K kept,
  // composited. First the band's lists gathered per pixel (counts, running sum, copy).
  const std::size_t area = region.area();
  const int rw = region.width();
  collectively(comm, [&] {
    auto local = [&](std::uint32_t i) {
      const int y = static_cast<int>(i / static_cast<std::uint32_t>(w)),
                x = static_cast<int>(i % static_cast<std::uint32_t>(w));
      if (!region.contains(x, y)) fail("composite: a fragment for pixel ({}, {}) outside this rank's region", x, y);
      return static_cast<std::size_t>(y - region.y0) * rw + static_cast<std::size_t>(x - region.x0);
    };
    std::vector<std::uint32_t>& offsets = sc.offsets;
    offsets.assign(area + 1, 0);
    std::size_t total = 0;
    for (int r = 0; r < p; ++r)
      for_each_pixel(message(r), [&](std::uint32_t pixel, std::uint32_t count, const std::byte*) {
        offsets[local(pixel) + 1] += count;
        total += count;
      });
    for (std::size_t i = 0; i < area; ++i) offsets[i + 1] += offsets[i];
    sc.merged.resize(total);
    sc.cursor.assign(offsets.begin(), offsets.end() - 1);
    for (int r = 0; r < p; ++r)
      for_each_pixel(message(r), [&](std::uint32_t pixel, std::uint32_t count, const std::byte* body) {
        std::uint32_t& c = sc.cursor[local(pixel)];
        std::memcpy(sc.merged.data() + c, body, sizeof(ShadedFragment) * count);
        c += count;
      });
    const std::vector<float>& opacity = fragments.opacity;
    for (const ShadedFragment& f : sc.merged)
      if (f.drawable >= opacity.size()) fail("composite: fragment of drawable {} of {}", f.drawable, opacity.size());
    sc.touched.assign(area, 0);
    std::atomic<std::size_t> dropped{0};
    tbb::parallel_for(tbb::blocked_range<int>(region.y0, region.y1, 16), [&](const tbb::blocked_range<int>& rows) {
      std::vector<ShadedFragment> list;
      std::size_t rows_dropped = 0;
      for (int y = rows.begin(); y < rows.end(); ++y)
        for (int x = region.x0; x < region.x1; ++x) {
          const std::size_t li = static_cast<std::size_t>(y - region.y0) * rw + static_cast<std::size_t>(x - region.x0);
          if (offsets[li] == offsets[li + 1]) continue;
          const std::size_t i = static_cast<std::size_t>(y) * w + x;
          const float opaque_depth = image.depth()[i];
          list.clear();
          for (std::uint32_t k = offsets[li]; k < offsets[li + 1]; ++k)
            if (sc.merged[k].depth < opaque_depth) list.push_back(sc.merged[k]);
          if (list.empty()) continue;
          std::sort(list.begin(), list.end(), render::composites_before);
          const int n = static_cast<int>(std::min<std::size_t>(list.size(), static_cast<std::size_t>(layers)));
          rows_dropped += list.size() - static_cast<std::size_t>(n);
          render::composite_fragments(list.data(), n, opacity.data(), image.color() + 4 * i);
          sc.touched[li] = 1;
        }
      dropped += rows_dropped;
    });
    s.fragments_dropped = dropped;
  });

  // 4. The finished bands to rank 0: pixels with something drawn or composited replace
  // rank 0's (the rest are the background there already, see composite()).
  PixelRect held = region;
  if (options.gather && p > 1) {
    Stopwatch gather_clock;
    sc.send.clear();
    collectively(comm, [&] {
      if (me != 0 && !region.empty()) {
        if (region.x0 != 0 || region.x1 != w) fail("composite: region not of whole rows");
        sc.send.resize(max_encoded_bytes(region, options.rle));
        const float* depth = image.depth();
        const std::uint8_t* touched = sc.touched.data();
        const std::size_t first = static_cast<std::size_t>(region.y0) * w;  // regions are whole rows
        sc.send.resize(encode_rect(image, region, options.rle, sc.send.data(),
                                   [&](std::size_t i) { return depth[i] < 1.0f || touched[i - first] != 0; }));
        s.bytes_sent += sc.send.size();
        ++s.messages;
      }
    });
    if constexpr (kBuiltWithMpi) detail::gatherv(comm, sc.send, sc.recv, sc.recv_counts, sc.recv_offsets);
    collectively(comm, [&] {
      if (me == 0)
        for (int r = 1; r < p; ++r)
          if (!message(r).empty()) decode_into(message(r), image, Decode::Replace);  // empty: a rank without a region
    });
    held = me == 0 ? whole(image) : PixelRect{};
    s.gather_s = gather_clock.seconds();
  }
  s.seconds = clock.seconds();
  if (stats) *stats = s;
  return held;
}

}  // namespace strata::parallel
