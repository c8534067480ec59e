#include "core/keep_memory.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace strata {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // The largest threshold glibc accepts (it refuses values above half its heap size).
  bool threshold = false;
  for (int mib = 1024; mib >= 32 && !threshold; mib /= 2) threshold = mallopt(M_MMAP_THRESHOLD, mib << 20) == 1;
  return threshold && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
#else
  return false;
#endif
}

}  // namespace strata
