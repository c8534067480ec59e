#include "parallel/transparent_composite.hpp"

#include <algorithm>
#include <atomic>

#include <tbb/parallel_for.h>

#include "core/error.hpp"
#include "core/timer.hpp"
#include "parallel/rle.hpp"

namespace strata::parallel {
namespace {

using render::ShadedFragment;
using render::TransparentFragments;

/// A rank's fragments inside `region`, as a message: uint32 n, n pixel indices, n counts,
/// then the fragments (12 bytes each), pixels ascending.
std::vector<std::byte> fragments_in(const TransparentFragments& f, const PixelRect& region, int width) {
  std::vector<std::uint32_t> pixel, count;
  std::size_t total = 0;
  if (!f.offsets.empty())
    for (int y = region.y0; y < region.y1; ++y)
      for (int x = region.x0; x < region.x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        const std::size_t n = f.count(i);
        if (n == 0) continue;
        pixel.push_back(static_cast<std::uint32_t>(i));
        count.push_back(static_cast<std::uint32_t>(n));
        total += n;
      }
  std::vector<std::byte> out(4 + 8 * pixel.size() + sizeof(ShadedFragment) * total);
  std::byte* o = out.data();
  const auto n = static_cast<std::uint32_t>(pixel.size());
  std::memcpy(o, &n, 4);
  o += 4;
  if (n == 0) return out;
  std::memcpy(o, pixel.data(), 4 * pixel.size());
  o += 4 * pixel.size();
  std::memcpy(o, count.data(), 4 * count.size());
  o += 4 * count.size();
  for (std::size_t k = 0; k < pixel.size(); ++k) {
    std::memcpy(o, f.at(pixel[k]), sizeof(ShadedFragment) * count[k]);
    o += sizeof(ShadedFragment) * count[k];
  }
  return out;
}

/// A decoded fragments message (views into its bytes).
struct FragmentList {
  std::vector<std::uint32_t> pixel, count;
  std::vector<ShadedFragment> fragments;
};

FragmentList parse(std::span<const std::byte> bytes) {
  FragmentList l;
  if (bytes.size() < 4) fail("composite: fragment message of {} bytes", bytes.size());
  std::uint32_t n;
  std::memcpy(&n, bytes.data(), 4);
  if (bytes.size() < 4 + 8 * std::size_t{n}) fail("composite: truncated fragment message");
  l.pixel.resize(n);
  l.count.resize(n);
  std::memcpy(l.pixel.data(), bytes.data() + 4, 4 * std::size_t{n});
  std::memcpy(l.count.data(), bytes.data() + 4 + 4 * std::size_t{n}, 4 * std::size_t{n});
  const std::size_t rest = bytes.size() - 4 - 8 * std::size_t{n};
  std::size_t total = 0;
  for (std::uint32_t c : l.count) total += c;
  if (rest != total * sizeof(ShadedFragment)) fail("composite: fragment message of the wrong size");
  l.fragments.resize(total);
  if (total) std::memcpy(l.fragments.data(), bytes.data() + 4 + 8 * std::size_t{n}, rest);
  return l;
}

}  // namespace

PixelRect composite_transparent(const Communicator& comm, render::Framebuffer& image,
                                const TransparentFragments& fragments, const CompositeOptions& options, int layers,
                                CompositeStats* stats) {
  Stopwatch clock;
  const int p = comm.size(), me = comm.rank(), w = image.width();
  if (layers < 1) fail("composite: {} transparent layers", layers);
  if (!fragments.offsets.empty() &&
      (fragments.width != image.width() || fragments.height != image.height() ||
       fragments.offsets.size() != image.pixel_count() + 1))
    fail("composite: fragments of a {}x{} image for a {}x{} one", fragments.width, fragments.height, image.width(),
         image.height());

  // 1. The opaque surfaces, each rank keeping its finished band.
  CompositeOptions opaque = options;
  opaque.gather = false;
  CompositeStats s;
  const PixelRect region = composite(comm, image, opaque, &s);
  const auto regions = composite_regions(p, image.width(), image.height(), options);

  // 2. Every rank's fragments to the owners of their pixels.
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  for (int o = 0; o < p; ++o) {
    out[static_cast<std::size_t>(o)] = fragments_in(fragments, regions[static_cast<std::size_t>(o)], w);
    if (o != me) {
      s.bytes_sent += out[static_cast<std::size_t>(o)].size();
      s.fragments_sent += (out[static_cast<std::size_t>(o)].size() - 4) / (8 + sizeof(ShadedFragment));  // upper bound
    }
  }
  const auto in = comm.alltoall(out);
  if (p > 1) s.messages += static_cast<std::size_t>(p - 1);
  std::vector<FragmentList> lists;
  for (const auto& bytes : in) lists.push_back(parse(bytes));

  // 3. Per pixel of the band: the lists merged, behind-opaque dropped, ordered, K kept,
  // composited. First the band's lists gathered per pixel (counts, running sum, copy).
  const std::size_t area = region.area();
  const int rw = region.width();
  auto local = [&](std::uint32_t i) {
    const int y = static_cast<int>(i / static_cast<std::uint32_t>(w)), x = static_cast<int>(i % static_cast<std::uint32_t>(w));
    return static_cast<std::size_t>(y - region.y0) * rw + static_cast<std::size_t>(x - region.x0);
  };
  std::vector<std::uint32_t> offsets(area + 1, 0);
  std::size_t total = 0;
  for (const FragmentList& l : lists)
    for (std::size_t k = 0; k < l.pixel.size(); ++k) {
      offsets[local(l.pixel[k]) + 1] += l.count[k];
      total += l.count[k];
    }
  for (std::size_t i = 0; i < area; ++i) offsets[i + 1] += offsets[i];
  std::vector<ShadedFragment> merged(total);
  {
    std::vector<std::uint32_t> cursor(offsets.begin(), offsets.end() - 1);
    for (const FragmentList& l : lists) {
      const ShadedFragment* f = l.fragments.data();
      for (std::size_t k = 0; k < l.pixel.size(); ++k) {
        std::uint32_t& c = cursor[local(l.pixel[k])];
        std::copy(f, f + l.count[k], merged.begin() + c);
        c += l.count[k];
        f += l.count[k];
      }
    }
  }
  const std::vector<float>& opacity = fragments.opacity;
  std::vector<std::uint8_t> touched(area, 0);
  std::atomic<std::size_t> dropped{0};
  tbb::parallel_for(region.y0, region.y1, [&](int y) {
    std::vector<ShadedFragment> list;
    std::size_t row_dropped = 0;
    for (int x = region.x0; x < region.x1; ++x) {
      const std::size_t li = static_cast<std::size_t>(y - region.y0) * rw + static_cast<std::size_t>(x - region.x0);
      if (offsets[li] == offsets[li + 1]) continue;
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float opaque_depth = image.depth()[i];
      list.clear();
      for (std::uint32_t k = offsets[li]; k < offsets[li + 1]; ++k)
        if (merged[k].depth < opaque_depth) list.push_back(merged[k]);
      if (list.empty()) continue;
      std::sort(list.begin(), list.end(), render::composites_before);
      const int n = static_cast<int>(std::min<std::size_t>(list.size(), static_cast<std::size_t>(layers)));
      row_dropped += list.size() - static_cast<std::size_t>(n);
      for (const ShadedFragment& f : list)
        if (f.drawable >= opacity.size()) fail("composite: fragment of drawable {} of {}", f.drawable, opacity.size());
      render::composite_fragments(list.data(), n, opacity.data(), image.color() + 4 * i);
      touched[li] = 1;
    }
    dropped += row_dropped;
  });
  s.fragments_dropped = dropped;

  // 4. The finished bands to rank 0: pixels with something drawn or composited replace
  // rank 0's (the rest are the background there already, see composite()).
  PixelRect held = region;
  if (options.gather && p > 1) {
    Stopwatch gather_clock;
    std::vector<std::byte> band;
    if (me != 0) {
      band.resize(max_encoded_bytes(region, options.rle));
      const float* depth = image.depth();
      band.resize(encode_rect(image, region, options.rle, band.data(), [&](std::size_t i) {
        return depth[i] < 1.0f || touched[local(static_cast<std::uint32_t>(i))] != 0;
      }));
      s.bytes_sent += band.size();
      ++s.messages;
    }
    const auto bands = comm.gather(band);
    if (me == 0)
      for (int r = 1; r < p; ++r) decode_into(bands[static_cast<std::size_t>(r)], image, Decode::Replace);
    held = me == 0 ? whole(image) : PixelRect{};
    s.gather_s = gather_clock.seconds();
  }
  s.seconds = clock.seconds();
  if (stats) *stats = s;
  return held;
}

}  // namespace strata::parallel
