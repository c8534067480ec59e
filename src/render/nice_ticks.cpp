#include "render/nice_ticks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace strata::render {
namespace {

/// k * mantissa * 10^e as the double nearest the decimal: parsing its text rounds once, so
/// 3 * 0.1 is 0.3 and 3 * 10^30 is 3e30 (10^30 itself is no double).
double tick_value(long long k, int mantissa, int e) {
  const std::string text = fmt::format("{}e{}", k * mantissa, e);
  double value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

/// The integer range [first, last] of k with lo <= k * step <= hi, forgiving rounding.
void tick_span(double lo, double hi, double step, long long& first, long long& last) {
  constexpr double kSlack = 1e-9;
  first = static_cast<long long>(std::ceil(lo / step - kSlack));
  last = static_cast<long long>(std::floor(hi / step + kSlack));
}

/// Drops trailing zeros of a decimal fraction ("1.500" -> "1.5", "2.0" -> "2").
std::string trim_fraction(std::string s) {
  if (s.find('.') == std::string::npos) return s;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

Ticks nice_ticks(double lo, double hi, int max_count) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) fail("ticks: range [{}, {}] is not finite and ordered", lo, hi);
  if (max_count < 2 || max_count > 1000) fail("ticks: at most {} ticks is not in 2..1000", max_count);
  Ticks t;
  if (lo == hi) {
    t.values = {lo};
    return t;
  }
  static constexpr int kMantissas[3] = {1, 2, 5};
  // Start a decade below the step that would give exactly max_count intervals. Halves keep
  // the span finite for [-1e308, 1e308]; the clamp keeps a subnormal span's log finite.
  const double unit = (hi * 0.5 - lo * 0.5) * (2.0 / max_count);
  const int first_e = static_cast<int>(std::clamp(std::floor(std::log10(unit)), -330.0, 310.0)) - 1;
  for (int e = first_e; e <= 310; ++e) {
    for (int m : kMantissas) {
      const double step = tick_value(1, m, e);
      // Steps that underflow or overflow a double, or ticks too many steps from zero to
      // count in an integer, are skipped.
      if (!(step > 0) || !std::isfinite(step) || std::abs(lo / step) > 1e15 || std::abs(hi / step) > 1e15) continue;
      long long first = 0, last = 0;
      tick_span(lo, hi, step, first, last);
      if (last - first + 1 > max_count) continue;
      t.step = step;
      t.exponent = e;
      for (long long k = first; k <= last; ++k) t.values.push_back(tick_value(k, m, e));
      return t;
    }
  }
  // No nice step fits (a range of a few ulps far from zero): the ends themselves.
  t.values = {lo, hi};
  return t;
}

std::string format_tick(double value, const Ticks& ticks) {
  if (ticks.step == 0) return trim_fraction(fmt::format("{:.6g}", value));
  // Anything within a billionth of a step of zero is zero (and never "-0").
  if (std::abs(value) < ticks.step * 1e-9) return "0";
  const int magnitude = static_cast<int>(std::floor(std::log10(std::abs(value))));
  if (magnitude < 6 && ticks.exponent >= -5) return trim_fraction(fmt::format("{:.{}f}", value, std::max(0, -ticks.exponent)));
  // Scientific: the mantissa keeps the digits down to the step's decade.
  const std::string s = fmt::format("{:.{}e}", value, std::max(0, magnitude - ticks.exponent));
  const std::size_t epos = s.find('e');
  std::string mantissa = trim_fraction(s.substr(0, epos));
  const int exponent = std::stoi(s.substr(epos + 1));
  return fmt::format("{}e{}", mantissa, exponent);
}

}  // namespace strata::render
