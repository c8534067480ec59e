// PointBlend: how each point of a surface filter's output was made from its input's points
// — a weighted sum of a few of them — kept so that the output's point fields can be made
// again from new values of the input's without running the filter again.
//
// A solver's slice of a static mesh, or its contour of a field it never changes, has the
// same triangles every step; only the fields it is coloured by change. The filters that
// make such surfaces (contour, slice, clip of triangles) report their blend when asked
// (FilterReport::blend), and apply() then gives exactly the values the filter would have
// carried: the same weights, summed in the same order, rounded the same way.
#pragma once

#include <cstdint>
#include <vector>

#include "core/data_array.hpp"

namespace strata::filters {

struct PointBlend {
  /// Output point p is the sum over k in [offsets[p], offsets[p + 1]) of
  /// weights[k] * input[ids[k]], computed in double in that order.
  std::vector<std::uint32_t> offsets{0};
  std::vector<std::uint32_t> ids;
  std::vector<double> weights;
  std::size_t input_points = 0;  ///< points of the input the ids refer to

  std::size_t size() const { return offsets.size() - 1; }
  void add(std::uint32_t id, double weight) {
    ids.push_back(id);
    weights.push_back(weight);
  }
  void end_point() { offsets.push_back(static_cast<std::uint32_t>(ids.size())); }
  /// Appends `other`'s points (over the same input) after this one's.
  void append(const PointBlend& other);
};

/// The blended field: one tuple per output point, of `input`'s components, as Float32 (the
/// type the surface filters carry fields in) or, with `same_type`, of `input`'s type (as
/// the triangle clip carries them, integers rounded to nearest). Throws strata::Error when
/// `input` has not the blend's input point count.
DataArray apply(const PointBlend& blend, const DataArray& input, bool same_type = false);

}  // namespace strata::filters
