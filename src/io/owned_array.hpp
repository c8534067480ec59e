// owned_array: DataArray::owned for what a reader produced, safe for empty arrays.
#pragma once

#include <utility>
#include <vector>

#include "core/data_array.hpp"

namespace strata::io {

/// Like DataArray::owned, but an empty array still gets a buffer: a view computes each
/// component's address from data(), and offsetting the null pointer of an empty vector by a
/// component is undefined behaviour (UBSan reports it for a file with "POINTS 0 float").
template <class T>
DataArray owned_array(std::vector<T> values, int components = 1) {
  if (values.empty()) values.reserve(1);
  return DataArray::owned(std::move(values), components);
}

}  // namespace strata::io
