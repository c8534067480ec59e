#include "filters/point_blend.hpp"

#include <cmath>
#include <type_traits>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::filters {

void PointBlend::append(const PointBlend& other) {
  const std::uint32_t base = offsets.back();
  for (std::size_t p = 1; p < other.offsets.size(); ++p) offsets.push_back(base + other.offsets[p]);
  ids.insert(ids.end(), other.ids.begin(), other.ids.end());
  weights.insert(weights.end(), other.weights.begin(), other.weights.end());
}

namespace {

template <class Out, class View>
DataArray blend_into(const PointBlend& blend, const View& view) {
  const int nc = view.components();
  std::vector<Out> out(blend.size() * static_cast<std::size_t>(nc));
  for_each(IndexRange{0, blend.size()}, [&](std::size_t p) {
    for (int c = 0; c < nc; ++c) {
      double sum = 0;
      for (std::uint32_t k = blend.offsets[p]; k < blend.offsets[p + 1]; ++k)
        sum += blend.weights[k] * static_cast<double>(view(blend.ids[k], c));
      if constexpr (std::is_integral_v<Out>)
        out[p * nc + c] = static_cast<Out>(std::llround(sum));
      else
        out[p * nc + c] = static_cast<Out>(sum);
    }
  });
  return DataArray::owned(std::move(out), nc);
}

}  // namespace

DataArray apply(const PointBlend& blend, const DataArray& input, bool same_type) {
  if (input.size() != blend.input_points)
    fail("point blend: a field of {} values for {} input points", input.size(), blend.input_points);
  return input.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    return same_type ? blend_into<T>(blend, view) : blend_into<float>(blend, view);
  });
}

}  // namespace strata::filters
