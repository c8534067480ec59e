// UninitializedArray<T>: a fixed-size array of trivial values that is not zero-filled.
//
// For large scratch arrays that a parallel pass writes in full before anything reads them:
// std::vector's value-initialization would zero them first, serially, which for a 100 MB
// array costs more than the parallel pass that fills it.
#pragma once

#include <cstddef>
#include <memory>
#include <type_traits>

namespace strata {

template <class T>
class UninitializedArray {
  static_assert(std::is_trivially_default_constructible_v<T> && std::is_trivially_destructible_v<T>);

 public:
  UninitializedArray() = default;
  explicit UninitializedArray(std::size_t size) : data_(size ? new T[size] : nullptr), size_(size) {}

  std::size_t size() const { return size_; }
  T* begin() { return data_.get(); }
  T* end() { return data_.get() + size_; }
  const T* begin() const { return data_.get(); }
  const T* end() const { return data_.get() + size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[]> data_;  // new T[n] default-initializes: trivial T stays unwritten
  std::size_t size_ = 0;
};

}  // namespace strata
