// Fingerprints: a 64-bit digest of an array's values, to tell whether a solver changed an
// array in place between two steps (same address, perhaps new contents) without keeping a
// copy of it. Equal contents give equal fingerprints; different contents give different
// ones except with a chance of about 2^-64 (not a cryptographic hash: the inputs are a
// solver's own arrays, not an adversary's).
#pragma once

#include <cstdint>

#include "core/data_array.hpp"

namespace strata {

/// The digest of `array`'s dtype, shape and values in element order (tuple by tuple,
/// component by component), whatever its layout: a strided view and a packed copy of the
/// same values agree. Parallel over chunks of fixed size, so the result does not depend
/// on the thread count.
std::uint64_t fingerprint(const DataArray& array);

}  // namespace strata
