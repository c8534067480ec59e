#include "render/field_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::render {

/// Values of `field` converted to Float32: component `component`, or the magnitude for -1.
std::vector<float> field_values(const mesh::Field& field, int component) {
  const DataArray& data = field.data;
  const int nc = data.components();
  if (component >= nc || component < -1)
    fail("color by '{}': component {} does not exist (the field has {})", field.name, component, nc);
  if (nc == 1) component = 0;
  std::vector<float> out(data.size());
  data.visit([&](auto view) {
    for_each(IndexRange{0, view.size()}, [&](std::size_t i) {
      if (component >= 0) {
        out[i] = static_cast<float>(view(i, component));
      } else {
        double sum = 0;
        for (int c = 0; c < nc; ++c) sum += static_cast<double>(view(i, c)) * static_cast<double>(view(i, c));
        out[i] = static_cast<float>(std::sqrt(sum));
      }
    });
  });
  return out;
}

std::pair<double, double> finite_range(const float* v, std::size_t n) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(v[i])) {
      lo = std::min(lo, static_cast<double>(v[i]));
      hi = std::max(hi, static_cast<double>(v[i]));
    }
  return {lo, hi};
}

}  // namespace strata::render
