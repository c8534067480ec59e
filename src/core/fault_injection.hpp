// Fault injection: a testing aid that proves a failure on one rank ends a collective call on
// every rank (the Session's "a solver is never hurt" promise) at places no input can reach,
// such as the middle of an image exchange.
//
// STRATA_INJECT_FAULT names the site ("composite", "sort_middle", "transparent_composite",
// "filter"); inject_fault(site) then throws there — std::bad_alloc at "filter", strata::Error
// elsewhere. Tests set the variable on one rank only. Unset (as always outside tests), it
// costs one getenv per call at a handful of places per frame.
#pragma once

#include <string_view>

namespace strata {

/// Throws when STRATA_INJECT_FAULT equals `site` (see above); otherwise nothing.
void inject_fault(std::string_view site);

}  // namespace strata
