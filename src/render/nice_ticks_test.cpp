// Nice ticks: exact values for typical, negative, tiny and huge ranges; compact labels.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "render/nice_ticks.hpp"

namespace strata::render {
namespace nice_ticks_test {

using V = std::vector<double>;

std::vector<std::string> labels(const Ticks& t) {
  std::vector<std::string> out;
  for (double v : t.values) out.push_back(format_tick(v, t));
  return out;
}

TEST(NiceTicks, UnitRangeBySize) {
  // Exact equality: each value is the double nearest its decimal.
  EXPECT_EQ(nice_ticks(0, 1, 6).values, (V{0, 0.2, 0.4, 0.6, 0.8, 1}));
  EXPECT_EQ(nice_ticks(0, 1, 5).values, (V{0, 0.5, 1}));
  EXPECT_EQ(nice_ticks(0, 1, 3).values, (V{0, 0.5, 1}));
  EXPECT_EQ(nice_ticks(0, 1, 2).values, (V{0, 1}));
  EXPECT_EQ(nice_ticks(0, 1, 11).values, (V{0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1}));
  EXPECT_EQ(labels(nice_ticks(0, 1, 6)), (std::vector<std::string>{"0", "0.2", "0.4", "0.6", "0.8", "1"}));
}

TEST(NiceTicks, NegativeAndOffsetRanges) {
  EXPECT_EQ(nice_ticks(-3.7, 12.1, 6).values, (V{0, 5, 10}));
  EXPECT_EQ(nice_ticks(-3.7, 12.1, 8).values, (V{-2, 0, 2, 4, 6, 8, 10, 12}));
  EXPECT_EQ(labels(nice_ticks(-3.7, 12.1, 8)),
            (std::vector<std::string>{"-2", "0", "2", "4", "6", "8", "10", "12"}));
  EXPECT_EQ(nice_ticks(-1, 1, 5).values, (V{-1, -0.5, 0, 0.5, 1}));
  EXPECT_EQ(labels(nice_ticks(-1, 1, 5)), (std::vector<std::string>{"-1", "-0.5", "0", "0.5", "1"}));
  EXPECT_EQ(nice_ticks(273.15, 373.15, 6).values, (V{280, 300, 320, 340, 360}));
  EXPECT_EQ(nice_ticks(-0.3, -0.1, 3).values, (V{-0.3, -0.2, -0.1}));
}

TEST(NiceTicks, TinyAndHugeMagnitudes) {
  EXPECT_EQ(nice_ticks(1e-9, 5e-9, 5).values, (V{1e-9, 2e-9, 3e-9, 4e-9, 5e-9}));
  EXPECT_EQ(labels(nice_ticks(1e-9, 5e-9, 5)), (std::vector<std::string>{"1e-9", "2e-9", "3e-9", "4e-9", "5e-9"}));
  EXPECT_EQ(nice_ticks(0.00012, 0.00031, 3).values, (V{0.0002, 0.0003}));
  EXPECT_EQ(labels(nice_ticks(0.00012, 0.00031, 3)), (std::vector<std::string>{"0.0002", "0.0003"}));
  // 10^30 is no double: the ticks are the literals' doubles (the nearest), exactly.
  const Ticks huge = nice_ticks(0, 3e30, 4);
  EXPECT_EQ(huge.values, (V{0, 1e30, 2e30, 3e30}));
  EXPECT_EQ(labels(huge), (std::vector<std::string>{"0", "1e30", "2e30", "3e30"}));
  EXPECT_EQ(labels(nice_ticks(0, 1.5e30, 4)), (std::vector<std::string>{"0", "5e29", "1e30", "1.5e30"}));
  EXPECT_EQ(labels(nice_ticks(0, 2e6, 3)), (std::vector<std::string>{"0", "1e6", "2e6"}));
  EXPECT_EQ(labels(nice_ticks(0, 5e5, 2)), (std::vector<std::string>{"0", "500000"}));
}

TEST(NiceTicks, AtMostMaxCountAndNeverMinusZero) {
  for (int n = 2; n <= 12; ++n)
    for (double lo : {-7.3, -1e-3, 0.0, 2.5})
      for (double span : {1e-6, 0.37, 1.0, 42.0, 9e8}) {
        const Ticks t = nice_ticks(lo, lo + span, n);
        ASSERT_GE(t.values.size(), 1u);
        EXPECT_LE(t.values.size(), static_cast<std::size_t>(n));
        for (double v : t.values) {
          EXPECT_GE(v, lo - span * 1e-9);
          EXPECT_LE(v, lo + span + span * 1e-9);
          EXPECT_NE(format_tick(v, t), "-0");
        }
      }
  EXPECT_EQ(format_tick(-0.0, nice_ticks(-1, 1, 3)), "0");
}

TEST(NiceTicks, DegenerateAndBadRanges) {
  EXPECT_EQ(nice_ticks(4.25, 4.25, 5).values, (V{4.25}));
  EXPECT_EQ(format_tick(4.25, nice_ticks(4.25, 4.25, 5)), "4.25");
  EXPECT_THROW(nice_ticks(1, 0, 5), Error);
  EXPECT_THROW(nice_ticks(0, std::numeric_limits<double>::infinity(), 5), Error);
  EXPECT_THROW(nice_ticks(std::numeric_limits<double>::quiet_NaN(), 1, 5), Error);
  EXPECT_THROW(nice_ticks(0, 1, 1), Error);
  EXPECT_THROW(nice_ticks(0, 1, 100000), Error);
}

TEST(NiceTicks, ExtremeRangesStayFiniteAndFew) {
  const double big = std::numeric_limits<double>::max();
  const Ticks wide = nice_ticks(-big, big, 5);
  ASSERT_GE(wide.values.size(), 1u);
  EXPECT_LE(wide.values.size(), 5u);
  for (double v : wide.values) EXPECT_TRUE(std::isfinite(v));
  EXPECT_EQ(nice_ticks(-1e308, 1e308, 5).values, (V{-1e308, -5e307, 0, 5e307, 1e308}));
  EXPECT_EQ(labels(nice_ticks(-1e308, 1e308, 5)), (std::vector<std::string>{"-1e308", "-5e307", "0", "5e307", "1e308"}));
  const Ticks sub = nice_ticks(0, 5e-324, 3);  // one subnormal step
  EXPECT_LE(sub.values.size(), 3u);
  // A few ulps at 1e20: no nice step of its own, so the two ends.
  const double lo = 1e20, hi = std::nextafter(std::nextafter(lo, 2e20), 2e20);
  const Ticks ulps = nice_ticks(lo, hi, 4);
  EXPECT_LE(ulps.values.size(), 4u);
  EXPECT_GE(ulps.values.size(), 1u);
  for (double v : ulps.values) {
    EXPECT_GE(v, lo);
    EXPECT_LE(v, hi);
    EXPECT_FALSE(format_tick(v, ulps).empty());
  }
}

}  // namespace nice_ticks_test
}  // namespace strata::render
