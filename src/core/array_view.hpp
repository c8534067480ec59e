// ArrayView<T>: a non-owning, typed, strided view over memory someone else owns.
//
// This is how a solver hands its arrays to strata without a copy (gridlib's storage
// abstraction). A view describes `count` tuples of `components` values of type T:
//  - array-of-structs: one base pointer, components adjacent, tuples `stride` bytes apart;
//  - struct-of-arrays: one base pointer per component, each with the same tuple stride.
// Nothing downstream may assume a layout: element (i, c) lives at base[c] + i * stride.
// Reads go through memcpy so that unaligned solver or file memory is fine.
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>

#include "core/error.hpp"

namespace strata {

/// Tensors (3x3) are the widest tuples a view carries.
inline constexpr int kMaxComponents = 9;

/// The untyped description shared by ArrayView<T> and DataArray.
struct RawLayout {
  std::array<const std::byte*, kMaxComponents> base{};  ///< address of component c of tuple 0
  std::size_t count = 0;                                 ///< number of tuples
  std::ptrdiff_t stride = 0;                             ///< bytes from tuple i to tuple i + 1
  int components = 1;
};

template <class T>
class ArrayView {
 public:
  using value_type = T;

  ArrayView() = default;

  /// Contiguous tuples: element (i, c) is data[i * components + c].
  ArrayView(const T* data, std::size_t count, int components = 1)
      : ArrayView(strided(data, count, components, static_cast<std::ptrdiff_t>(sizeof(T)) * components)) {}

  /// Array-of-structs: the first tuple's first component at `first`, components adjacent,
  /// tuples `stride_bytes` apart (e.g. sizeof(SolverNode)).
  static ArrayView strided(const T* first, std::size_t count, int components, std::ptrdiff_t stride_bytes) {
    check_components(components);
    ArrayView view;
    view.layout_.count = count;
    view.layout_.components = components;
    view.layout_.stride = stride_bytes;
    const auto* base = reinterpret_cast<const std::byte*>(first);
    if (base == nullptr) return view;  // an empty array's: no offset from null (undefined)
    for (int c = 0; c < components; ++c) view.layout_.base[c] = base + c * sizeof(T);
    return view;
  }

  /// Struct-of-arrays: one pointer per component (x[], y[], z[]), tuples `stride_bytes` apart
  /// in each (sizeof(T) when each component array is dense).
  static ArrayView soa(std::initializer_list<const T*> components, std::size_t count,
                       std::ptrdiff_t stride_bytes = sizeof(T)) {
    check_components(static_cast<int>(components.size()));
    ArrayView view;
    view.layout_.count = count;
    view.layout_.components = static_cast<int>(components.size());
    view.layout_.stride = stride_bytes;
    int c = 0;
    for (const T* pointer : components) view.layout_.base[c++] = reinterpret_cast<const std::byte*>(pointer);
    return view;
  }

  /// Rebuilds a typed view from an untyped layout (used by DataArray).
  static ArrayView from_layout(const RawLayout& layout) {
    ArrayView view;
    view.layout_ = layout;
    return view;
  }

  std::size_t size() const { return layout_.count; }
  bool empty() const { return layout_.count == 0; }
  int components() const { return layout_.components; }
  const RawLayout& layout() const { return layout_; }

  /// Element c of tuple i.
  T operator()(std::size_t i, int c = 0) const {
    assert(i < layout_.count && c < layout_.components);
    T value;
    std::memcpy(&value, layout_.base[c] + static_cast<std::ptrdiff_t>(i) * layout_.stride, sizeof(T));
    return value;
  }

  /// True when the tuples are packed back to back (data()[i * components + c]) and aligned.
  bool contiguous() const {
    if (layout_.base[0] == nullptr) return layout_.count == 0;  // (no offsets from null)
    if (layout_.stride != static_cast<std::ptrdiff_t>(sizeof(T)) * layout_.components) return false;
    for (int c = 1; c < layout_.components; ++c)
      if (layout_.base[c] != layout_.base[0] + c * sizeof(T)) return false;
    return reinterpret_cast<std::uintptr_t>(layout_.base[0]) % alignof(T) == 0;
  }

  /// The packed array; only meaningful when contiguous().
  const T* data() const { return reinterpret_cast<const T*>(layout_.base[0]); }

 private:
  static void check_components(int components) {
    if (components < 1 || components > kMaxComponents)
      fail("array view: {} components (must be 1 to {})", components, kMaxComponents);
  }

  RawLayout layout_;
};

}  // namespace strata
