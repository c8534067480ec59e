#include "parallel/cost_model.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace strata::parallel {
namespace {

int ceil_log(int p, int k) {
  int rounds = 0;
  for (std::int64_t span = 1; span < p; span *= k) ++rounds;
  return rounds;
}

}  // namespace

Prediction predict(const FrameLoad& load, const NetworkModel& m, int radix_k) {
  Prediction out;
  const double p = load.ranks;
  if (load.ranks <= 1) return out;
  const double alpha = m.latency_s, beta = 1 / m.bytes_per_s;
  const double n = static_cast<double>(load.pixels), a = std::clamp(load.active, 0.0, 1.0);
  const double share = (p - 1) / p;
  const double gather = (p - 1) * alpha + share * n * 4 * beta;
  const double exchange = share * a * n * 8 * (beta + m.merge_pixel_s / 8);
  const double f = static_cast<double>(load.fragments);
  const double fragments = share * f * 12 * beta + f / p * m.fragment_s;

  out.direct_send = (p - 1) * alpha + share * a * n * 8 * beta + a * n * m.merge_pixel_s + fragments + gather;
  const bool power_of_two = (load.ranks & (load.ranks - 1)) == 0;
  const double fold = power_of_two ? 0 : alpha + a * n * 8 * (beta + m.merge_pixel_s / 8);
  out.binary_swap = ceil_log(load.ranks, 2) * alpha + exchange + fold + fragments + gather;
  const int k = std::max(2, radix_k);
  out.radix_k = ceil_log(load.ranks, k) * (k - 1) * alpha + exchange + fragments + gather;
  const double per_rank = static_cast<double>(load.triangles) / p;
  const double band = n * 4 / p / m.deflate_bytes_per_s + share * n * 4 / m.inflate_bytes_per_s;
  out.sort_middle =
      (p - 1) * alpha + per_rank * share * m.triangle_bytes * beta + per_rank * m.triangle_setup_s + band + gather;
  return out;
}

std::string_view mode_name(FrameMode mode) { return kFrameModeNames.name(mode); }

FrameChoice choose_frame(const FrameLoad& load, FrameMode forced, const NetworkModel& model, int radix_k) {
  FrameChoice c;
  c.predicted = predict(load, model, radix_k);
  const Prediction& t = c.predicted;
  // The cheapest sort-last strategy.
  c.strategy = CompositeStrategy::BinarySwap;
  double sort_last = t.binary_swap;
  if (t.radix_k < sort_last) c.strategy = CompositeStrategy::RadixK, sort_last = t.radix_k;
  if (t.direct_send < sort_last) c.strategy = CompositeStrategy::DirectSend, sort_last = t.direct_send;
  if (load.ranks <= 1) {
    c.mode = FrameMode::SortLast;
    c.reason = "one rank: nothing to composite";
    return c;
  }
  const auto ms = [](double s) { return s * 1e3; };
  if (forced != FrameMode::Auto) {
    if (forced == FrameMode::SortMiddle && load.texture_slices) {
      c.mode = FrameMode::SortLast;
      c.reason = "sort-middle asked for, but texture slices cannot travel to band owners: sort-last";
      return c;
    }
    c.mode = forced;
    c.reason = fmt::format("{} as asked (predicted sort-last {} {:.2f} ms, sort-middle {:.2f} ms)", mode_name(forced),
                           to_string(c.strategy), ms(sort_last), ms(t.sort_middle));
    return c;
  }
  if (load.texture_slices) {
    c.mode = FrameMode::SortLast;
    c.reason = fmt::format("texture slices cannot travel to band owners: sort-last {} ({:.2f} ms predicted)",
                           to_string(c.strategy), ms(sort_last));
    return c;
  }
  c.mode = t.sort_middle < sort_last ? FrameMode::SortMiddle : FrameMode::SortLast;
  c.reason = fmt::format(
      "{} predicted: sort-middle {:.2f} ms for {} triangles vs sort-last {} {:.2f} ms for {} pixels "
      "({:.0f}% drawn{}) on {} ranks",
      mode_name(c.mode), ms(t.sort_middle), load.triangles, to_string(c.strategy), ms(sort_last), load.pixels,
      100 * load.active, load.fragments ? fmt::format(", {} transparent fragments", load.fragments) : "", load.ranks);
  return c;
}

}  // namespace strata::parallel
