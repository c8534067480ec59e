#include "parallel/composite_schedule.hpp"

#include <algorithm>

#include "core/error.hpp"

namespace strata::parallel {

std::vector<int> radix_factors(int ranks, int k) {
  if (k < 2) fail("radix-k: k is {}, must be at least 2", k);
  std::vector<int> primes;  // of `ranks`, largest first
  for (int n = ranks, p = 2; n > 1;) {
    if (static_cast<long long>(p) * p > n) {
      primes.push_back(n);
      break;
    }
    if (n % p == 0) {
      primes.push_back(p);
      n /= p;
    } else {
      ++p;
    }
  }
  std::sort(primes.rbegin(), primes.rend());
  // First fit, largest first: a prime joins the first factor it keeps within k; a prime
  // above k is a round of its own.
  std::vector<int> factors;
  for (int p : primes) {
    auto fits = std::find_if(factors.begin(), factors.end(), [&](int f) { return f * p <= k; });
    if (p <= k && fits != factors.end())
      *fits *= p;
    else
      factors.push_back(p);
  }
  return factors;
}

namespace detail {

PixelRect band(const PixelRect& region, int k, int t) {
  if (region.empty()) return {};
  const long long h = region.height();
  const int y0 = region.y0 + static_cast<int>(h * t / k), y1 = region.y0 + static_cast<int>(h * (t + 1) / k);
  if (y1 <= y0) return {};
  return {region.x0, y0, region.x1, y1};
}

namespace {

/// A round of groups over ranks [0, n): the members of a group differ only in their digit
/// (r / stride) % k, share one region, and member with digit t keeps its part t.
Round group_round(int ranks, int n, int stride, int k, const std::vector<PixelRect>& region) {
  Round round{std::vector<std::vector<int>>(static_cast<std::size_t>(ranks)),
              std::vector<std::vector<int>>(static_cast<std::size_t>(ranks)),
              std::vector<PixelRect>(static_cast<std::size_t>(ranks))};
  for (int r = 0; r < n; ++r) {
    const int d = (r / stride) % k, base = r - d * stride;
    for (int t = 0; t < k; ++t) {
      const int m = base + t * stride;
      if (m == r) continue;
      round.sends[r].push_back(m);
      round.recvs[r].push_back(m);
    }
    round.keep[r] = band(region[r], k, d);
  }
  return round;
}

/// Binary swap's first round for a rank count that is not a power of two: rank s >= pow
/// sends its image to s - pow and drops out.
Round fold_round(int ranks, int pow, const std::vector<PixelRect>& region) {
  Round round{std::vector<std::vector<int>>(static_cast<std::size_t>(ranks)),
              std::vector<std::vector<int>>(static_cast<std::size_t>(ranks)),
              std::vector<PixelRect>(static_cast<std::size_t>(ranks))};
  for (int r = 0; r < pow; ++r) round.keep[r] = region[r];
  for (int s = pow; s < ranks; ++s) {
    round.sends[s].push_back(s - pow);
    round.recvs[s - pow].push_back(s);
  }
  return round;
}

}  // namespace

std::vector<Round> schedule(int ranks, int width, int height, const CompositeOptions& options) {
  if (ranks < 1) fail("composite: {} ranks", ranks);
  std::vector<PixelRect> region(static_cast<std::size_t>(ranks), PixelRect{0, 0, width, height});
  std::vector<Round> rounds;
  auto add = [&](Round round) {
    region = round.keep;
    rounds.push_back(std::move(round));
  };
  if (ranks == 1) return rounds;
  switch (options.strategy) {
    case CompositeStrategy::DirectSend:
      add(group_round(ranks, ranks, 1, ranks, region));
      break;
    case CompositeStrategy::BinarySwap: {
      int pow = 1;
      while (pow * 2 <= ranks) pow *= 2;
      if (pow < ranks) add(fold_round(ranks, pow, region));
      for (int stride = 1; stride < pow; stride *= 2) add(group_round(ranks, pow, stride, 2, region));
      break;
    }
    case CompositeStrategy::RadixK: {
      int stride = 1;
      for (int k : radix_factors(ranks, options.radix_k)) {
        add(group_round(ranks, ranks, stride, k, region));
        stride *= k;
      }
      break;
    }
  }
  return rounds;
}

std::vector<std::vector<PixelRect>> active_after_rounds(const std::vector<Round>& rounds,
                                                        const std::vector<PixelRect>& initial) {
  std::vector<std::vector<PixelRect>> out{initial};
  for (const Round& round : rounds) {
    const std::vector<PixelRect>& before = out.back();
    std::vector<PixelRect> after(before.size());
    for (std::size_t t = 0; t < before.size(); ++t) {
      // What it keeps of its own, grown by what it receives (each sender's rectangle in t's part).
      after[t] = intersect(before[t], round.keep[t]);
      for (int s : round.recvs[t])
        after[t] = bounding(after[t], intersect(before[static_cast<std::size_t>(s)], round.keep[t]));
    }
    out.push_back(std::move(after));
  }
  return out;
}

}  // namespace detail
}  // namespace strata::parallel
