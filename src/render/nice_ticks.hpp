// Tick values and labels for a scalar range: "nice" steps of 1, 2 or 5 times a power of
// ten, as a person would mark an axis, and labels as short as %g would print them.
#pragma once

#include <string>
#include <vector>

namespace strata::render {

struct Ticks {
  std::vector<double> values;  ///< increasing, inside [lo, hi]
  double step = 0;             ///< between neighbours (0 for one value)
  int exponent = 0;            ///< step = mantissa * 10^exponent, mantissa 1, 2 or 5
};

/// The ticks of the finest nice step that puts at most `max_count` (2..1000) values in
/// [lo, hi]. Each value is the double nearest to its decimal (k * mantissa * 10^e), so 0.6
/// is 0.6, not 0.6000000000000001. lo == hi gives the one value lo; a non-finite or
/// inverted range is a strata::Error. A range of a few ulps far from zero, where no nice
/// step fits, gets its two ends (step 0).
Ticks nice_ticks(double lo, double hi, int max_count);

/// A tick's label: fixed notation for moderate magnitudes, scientific otherwise, with just
/// the digits the step needs, trailing zeros dropped, "1e-09" written "1e-9" and never "-0".
std::string format_tick(double value, const Ticks& ticks);

}  // namespace strata::render
