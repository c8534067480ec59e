#include "core/dtype.hpp"

#include <array>

namespace strata {
namespace {

constexpr std::array<std::string_view, kDTypeCount> kNames = {
    "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Float32", "Float64"};

}  // namespace

std::size_t dtype_size(DType type) {
  return dispatch_dtype(type, [](auto v) { return sizeof(v); });
}

std::string_view dtype_name(DType type) { return kNames[static_cast<int>(type)]; }

std::optional<DType> dtype_from_name(std::string_view name) {
  for (int i = 0; i < kDTypeCount; ++i)
    if (kNames[i] == name) return static_cast<DType>(i);
  return std::nullopt;
}

bool dtype_is_integer(DType type) { return type != DType::Float32 && type != DType::Float64; }

}  // namespace strata
