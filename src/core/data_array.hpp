// DataArray: a type-erased array view (element type known at run time) that may keep its
// memory alive.
//
// External arrays (a solver's) are wrapped without a copy and without ownership; owned
// arrays hold a std::vector through a shared keep-alive and are just views over it. Copying
// a DataArray copies the view, never the data. Algorithms resolve the element type once
// with visit() and then work on a typed ArrayView<T>.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "core/array_view.hpp"
#include "core/dtype.hpp"

namespace strata {

class DataArray {
 public:
  DataArray() = default;

  /// Wraps a view of external memory; `keep_alive`, if given, is held as long as any copy.
  template <class T>
  explicit DataArray(ArrayView<T> view, std::shared_ptr<const void> keep_alive = {})
      : dtype_(dtype_v<T>), layout_(view.layout()), owner_(std::move(keep_alive)) {}

  /// Takes ownership of `values` (count = values.size() / components).
  template <class T>
  static DataArray owned(std::vector<T> values, int components = 1) {
    auto holder = std::make_shared<std::vector<T>>(std::move(values));
    ArrayView<T> view(holder->data(), holder->size() / static_cast<std::size_t>(components), components);
    return DataArray(view, std::shared_ptr<const void>(holder, holder.get()));
  }

  /// Wraps contiguous external memory without copying or owning it.
  template <class T>
  static DataArray external(const T* data, std::size_t count, int components = 1) {
    return DataArray(ArrayView<T>(data, count, components));
  }

  DType dtype() const { return dtype_; }
  std::size_t size() const { return layout_.count; }
  bool empty() const { return layout_.count == 0; }
  int components() const { return layout_.components; }
  const RawLayout& layout() const { return layout_; }
  /// True when this array holds (part of) its memory alive.
  bool owns_memory() const { return owner_ != nullptr; }

  /// The typed view; T must be the array's element type.
  template <class T>
  ArrayView<T> view() const {
    if (dtype_v<T> != dtype_) fail("array of {} viewed as {}", dtype_name(dtype_), dtype_name(dtype_v<T>));
    return ArrayView<T>::from_layout(layout_);
  }

  /// Calls f(ArrayView<T>) with the array's element type resolved.
  template <class F>
  decltype(auto) visit(F&& f) const {
    return dispatch_dtype(dtype_, [&](auto tag) { return f(ArrayView<decltype(tag)>::from_layout(layout_)); });
  }

  /// Element (i, c) converted to double (for ranges, printing and tests, not hot loops).
  double as_double(std::size_t i, int c = 0) const {
    return visit([&](auto view) { return static_cast<double>(view(i, c)); });
  }
  std::int64_t as_int64(std::size_t i, int c = 0) const {
    return visit([&](auto view) { return static_cast<std::int64_t>(view(i, c)); });
  }

  /// A packed, owned copy with elements converted to T.
  template <class T>
  std::vector<T> to_vector() const {
    std::vector<T> out(size() * static_cast<std::size_t>(components()));
    visit([&](auto view) {
      const int nc = view.components();
      for (std::size_t i = 0; i < view.size(); ++i)
        for (int c = 0; c < nc; ++c) out[i * nc + c] = static_cast<T>(view(i, c));
    });
    return out;
  }

 private:
  DType dtype_ = DType::Float32;
  RawLayout layout_;
  std::shared_ptr<const void> owner_;
};

}  // namespace strata
