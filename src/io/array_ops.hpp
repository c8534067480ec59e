// Whole-array operations the readers and writers share: element type conversion,
// concatenation, gathering tuples by index and packing any layout into bytes.
//
// All of them run in parallel on large arrays and produce owned, contiguous arrays.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "core/data_array.hpp"

namespace strata::io {

/// An owned array of `count` tuples whose bytes are not initialized: `bytes` receives them
/// for the caller to fill. Large arrays are placed on transparent huge pages, which makes
/// first touching them (page faults) far cheaper than for a zero-filled std::vector.
DataArray uninitialized_array(DType type, std::size_t count, int components, std::span<std::byte>& bytes);

/// Copies `src` into `dst` (same size), in parallel chunks when it is large.
void parallel_copy(std::span<std::byte> dst, std::span<const std::byte> src);

/// A contiguous owned copy of `data` with elements converted to `type` (values cast as
/// static_cast does; callers check ranges where it matters).
DataArray convert_array(const DataArray& data, DType type);

/// Integer ids of any type as Int32 when every value fits and there are fewer than 2^31 of
/// them (nearly always: a mesh has fewer than 2^31 points), which halves the memory traffic
/// of every filter pass against Int64; else as Int64.
DataArray narrow_ids(const DataArray& ids);

/// `data` itself when it already has element type `type`, else convert_array(data, type).
DataArray as_dtype(const DataArray& data, DType type);

/// The tuples of `parts` one after the other, converted to `type`; all parts must have
/// `components` components.
DataArray concat_arrays(std::span<const DataArray> parts, DType type, int components);

/// out[i] = data[index[i]] for every i: an owned array of data's type and components.
DataArray gather_tuples(const DataArray& data, std::span<const std::size_t> index);

/// The array's tuples packed back to back in native byte order.
std::vector<std::byte> pack_array(const DataArray& data);

/// Reverses the bytes of each `element_size`-byte element of `bytes` (big-endian files).
void byteswap_elements(std::span<std::byte> bytes, std::size_t element_size);

}  // namespace strata::io
