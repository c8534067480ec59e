// The scalar a drawable is coloured by, as Float32: what the scene resolves per point or
// cell and what a texture slice interpolates per pixel.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "mesh/field.hpp"

namespace strata::render {

/// Values of `field` converted to Float32: component `component`, or the magnitude for -1.
/// Throws strata::Error for a component the field does not have.
std::vector<float> field_values(const mesh::Field& field, int component);

/// The range of the finite values (NaNs and infinities are not data); (inf, -inf) if none.
std::pair<double, double> finite_range(const float* values, std::size_t count);

}  // namespace strata::render
