#include "core/fault_injection.hpp"

#include <cstdlib>
#include <new>

#include "core/error.hpp"

namespace strata {

void inject_fault(std::string_view site) {
  const char* wanted = std::getenv("STRATA_INJECT_FAULT");
  if (wanted == nullptr || site != wanted) return;
  if (site == "filter") throw std::bad_alloc();
  fail("injected fault at {} (STRATA_INJECT_FAULT)", site);
}

}  // namespace strata
