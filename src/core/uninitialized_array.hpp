// UninitializedArray<T>: a fixed-size array of trivial values that is not zero-filled.
//
// For large scratch arrays that a parallel pass writes in full before anything reads them:
// std::vector's value-initialization would zero them first, serially, which for a 100 MB
// array costs more than the parallel pass that fills it. Large arrays are also backed by
// transparent huge pages where the kernel offers them: first-touch page faults on 4 KB
// pages were a quarter of the boundary filter's time.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <type_traits>

namespace strata {

/// `bytes` of uninitialized memory, 64-byte aligned and, from 2 MiB on, 2 MiB-aligned and
/// advised as transparent huge pages; release with std::free. Throws std::bad_alloc. Also
/// what io's uninitialized DataArrays are made of.
void* allocate_scratch(std::size_t bytes);

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};

template <class T>
class UninitializedArray {
  static_assert(std::is_trivially_default_constructible_v<T> && std::is_trivially_destructible_v<T>);

 public:
  UninitializedArray() = default;
  explicit UninitializedArray(std::size_t size)
      : data_(size ? static_cast<T*>(allocate_scratch(size * sizeof(T))) : nullptr), size_(size) {
    static_assert(alignof(T) <= alignof(std::max_align_t));
  }

  std::size_t size() const { return size_; }
  T* begin() { return data_.get(); }
  T* end() { return data_.get() + size_; }
  const T* begin() const { return data_.get(); }
  const T* end() const { return data_.get() + size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

 private:
  std::unique_ptr<T[], FreeDeleter> data_;  // trivial T: no constructor to run
  std::size_t size_ = 0;
};

}  // namespace strata
