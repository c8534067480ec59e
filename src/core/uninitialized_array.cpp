#include "core/uninitialized_array.hpp"

#include <algorithm>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace strata {

void* allocate_scratch(std::size_t bytes) {
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  // From one huge page on: a 4 MiB array on 4 KiB pages took 1,000 first-touch faults,
  // a third of reading a 1M-cell .vts's point field (docs/PERFORMANCE.md). The rounding
  // costs at most the rest of the last huge page.
  const bool huge = bytes >= kHugePage;
  const std::size_t alignment = huge ? kHugePage : 64;
  const std::size_t rounded = std::max<std::size_t>((bytes + alignment - 1) / alignment * alignment, alignment);
  void* p = std::aligned_alloc(alignment, rounded);
  if (!p) throw std::bad_alloc();
#if defined(__linux__)
  if (huge) ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure is harmless
#endif
  return p;
}

}  // namespace strata
