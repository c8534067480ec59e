#include "core/uninitialized_array.hpp"

#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strata::detail {

void* allocate_scratch(std::size_t bytes) {
  constexpr std::size_t kHuge = std::size_t{2} << 20;
  void* p = nullptr;
  if (bytes >= 2 * kHuge) {
    const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
    p = std::aligned_alloc(kHuge, rounded);
#if defined(__linux__)
    if (p) ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  } else {
    p = std::malloc(bytes);
  }
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace strata::detail
