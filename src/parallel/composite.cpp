#include "parallel/composite.hpp"

#include "core/error.hpp"
#include "core/fault_injection.hpp"
#include "core/timer.hpp"
#include "parallel/composite_exchange.hpp"
#include "parallel/composite_schedule.hpp"
#include "parallel/rle.hpp"

namespace strata::parallel {
namespace {

constexpr int kTagBase = 1000;  // + round; the gather uses + the round count

/// Every rank's active rectangle (composite_exchange.hpp).
std::vector<PixelRect> allgather_rects([[maybe_unused]] const Communicator& comm, const render::Framebuffer& image) {
  const PixelRect mine = active_rect(image);
  if constexpr (kBuiltWithMpi)
    if (comm.size() > 1) return detail::allgather_rects(comm, image, mine);
  return {mine};
}

/// An exchange of one round (or the gather): none on one rank, where there are no rounds.
void exchange_round([[maybe_unused]] const Communicator& comm, [[maybe_unused]] const detail::Exchange& x,
                    [[maybe_unused]] int tag, [[maybe_unused]] render::Framebuffer& image, [[maybe_unused]] bool rle,
                    [[maybe_unused]] CompositeStats& s) {
  if constexpr (kBuiltWithMpi) detail::run_exchange(comm, x, tag, image, rle, Decode::Merge, s);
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
    detail::Exchange x;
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
    exchange_round(comm, x, kTagBase + static_cast<int>(i), image, options.rle, s);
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
    detail::Exchange x;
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
    exchange_round(comm, x, kTagBase + static_cast<int>(rounds.size()), image, options.rle, s);
    region = me == 0 ? whole_image : PixelRect{};
    s.gather_s = gather_clock.seconds();
  }
  s.seconds = clock.seconds();
  if (stats) *stats = s;
  return region;
}

}  // namespace strata::parallel
