#include "io/array_ops.hpp"

#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <type_traits>
#include <utility>

#include "core/parallel.hpp"
#include "core/uninitialized_array.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

constexpr std::size_t kCopyGrain = std::size_t{1} << 20;  // bytes per parallel memcpy chunk
constexpr std::size_t kTupleGrain = 1u << 14;

// Uninitialized memory (core's scratch allocation: 64-byte aligned, huge pages when large),
// shared so that DataArrays can hold it.
std::shared_ptr<std::byte> allocate_uninitialized(std::size_t bytes) {
  return std::shared_ptr<std::byte>(static_cast<std::byte*>(allocate_scratch(bytes)), FreeDeleter{});
}

// static_cast, except that a floating value that an integer type cannot hold (NaN, out of
// range) becomes 0 or the nearest limit instead of undefined behaviour.
template <class To, class From>
To safe_cast(From value) {
  if constexpr (std::is_floating_point_v<From> && std::is_integral_v<To>) {
    if (!(value == value)) return To{0};
    if (value <= static_cast<From>(std::numeric_limits<To>::lowest())) return std::numeric_limits<To>::lowest();
    if (value >= static_cast<From>(std::numeric_limits<To>::max())) return std::numeric_limits<To>::max();
  }
  return static_cast<To>(value);
}

// True when the tuples lie back to back in memory (alignment not required).
bool is_packed(const RawLayout& layout, std::size_t element_size) {
  const auto nc = static_cast<std::size_t>(layout.components);
  if (layout.base[0] == nullptr) return layout.count == 0;  // (no offsets from null)
  if (layout.stride != static_cast<std::ptrdiff_t>(element_size * nc)) return false;
  for (std::size_t c = 1; c < nc; ++c)
    if (layout.base[c] != layout.base[0] + c * element_size) return false;
  return true;
}

template <class T>
std::span<T> as_typed(std::vector<std::byte>& bytes) {
  return {reinterpret_cast<T*>(bytes.data()), bytes.size() / sizeof(T)};
}

}  // namespace

DataArray uninitialized_array(DType type, std::size_t count, int components, std::span<std::byte>& bytes) {
  const std::size_t size = count * static_cast<std::size_t>(components) * dtype_size(type);
  std::shared_ptr<std::byte> memory = allocate_uninitialized(size);
  bytes = std::span<std::byte>(memory.get(), size);
  return dispatch_dtype(type, [&](auto tag) {
    using T = decltype(tag);
    return DataArray(ArrayView<T>(reinterpret_cast<const T*>(memory.get()), count, components),
                     std::shared_ptr<const void>(memory, memory.get()));
  });
}

void parallel_copy(std::span<std::byte> dst, std::span<const std::byte> src) {
  if (src.empty()) return;
  for_each_chunk(
      IndexRange{0, src.size()},
      [&](std::size_t begin, std::size_t end) { std::memcpy(dst.data() + begin, src.data() + begin, end - begin); },
      kCopyGrain);
}

DataArray convert_array(const DataArray& data, DType type) {
  std::span<std::byte> bytes;
  DataArray out = uninitialized_array(type, data.size(), data.components(), bytes);
  dispatch_dtype(type, [&](auto tag) {
    using To = decltype(tag);
    auto* values = reinterpret_cast<To*>(bytes.data());
    const int nc = data.components();
    data.visit([&](auto view) {
      for_each_chunk(
          IndexRange{0, view.size()},
          [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
              for (int c = 0; c < nc; ++c) values[i * nc + c] = safe_cast<To>(view(i, c));
          },
          kTupleGrain);
    });
  });
  return out;
}

DataArray narrow_ids(const DataArray& ids) {
  // Offsets into more than 2^31 ids would not fit Int32 either.
  if (ids.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    return as_dtype(ids, DType::Int64);
  if (ids.dtype() == DType::Int32) return ids;
  const bool fits = ids.visit([&](auto view) {
    return reduce(
        IndexRange{0, view.size()}, true,
        [&](std::size_t begin, std::size_t end) {
          bool ok = true;
          for (std::size_t i = begin; i < end; ++i) {
            const auto id = view(i);
            if constexpr (std::is_integral_v<decltype(id)>) ok &= std::in_range<std::int32_t>(id);
            else ok = false;  // not ids: the caller has checked the type, keep it wide
          }
          return ok;
        },
        [](bool x, bool y) { return x && y; }, kTupleGrain);
  });
  return convert_array(ids, fits ? DType::Int32 : DType::Int64);
}

DataArray as_dtype(const DataArray& data, DType type) {
  return data.dtype() == type ? data : convert_array(data, type);
}

DataArray concat_arrays(std::span<const DataArray> parts, DType type, int components) {
  std::size_t total = 0;
  for (const auto& part : parts) total += part.size();
  // Written in place at its final size: a zero-filled vector cost a serial memset and its
  // page faults before the parallel copy (a fifth of a 4-block .vtm's read).
  std::span<std::byte> bytes;
  DataArray joined = uninitialized_array(type, total, components, bytes);
  dispatch_dtype(type, [&](auto tag) {
    using To = decltype(tag);
    auto* out = reinterpret_cast<To*>(bytes.data());
    const auto nc = static_cast<std::size_t>(components);
    std::size_t first = 0;
    for (const auto& part : parts) {
      if (part.components() != components)
        fail("cannot join arrays of {} and {} components", components, part.components());
      part.visit([&](auto view) {
        for_each_chunk(
            IndexRange{0, view.size()},
            [&](std::size_t begin, std::size_t end) {
              for (std::size_t i = begin; i < end; ++i)
                for (std::size_t c = 0; c < nc; ++c)
                  out[(first + i) * nc + c] = safe_cast<To>(view(i, static_cast<int>(c)));
            },
            kTupleGrain);
      });
      first += part.size();
    }
  });
  return joined;
}

DataArray gather_tuples(const DataArray& data, std::span<const std::size_t> index) {
  return data.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    const int nc = view.components();
    std::vector<T> out(index.size() * static_cast<std::size_t>(nc));
    for_each_chunk(
        IndexRange{0, index.size()},
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i)
            for (int c = 0; c < nc; ++c) out[i * nc + c] = view(index[i], c);
        },
        kTupleGrain);
    return owned_array(std::move(out), nc);
  });
}

std::vector<std::byte> pack_array(const DataArray& data) {
  const std::size_t element_size = dtype_size(data.dtype());
  const auto nc = static_cast<std::size_t>(data.components());
  std::vector<std::byte> out(data.size() * nc * element_size);
  if (out.empty()) return out;
  if (is_packed(data.layout(), element_size)) {
    parallel_copy(out, std::span<const std::byte>(data.layout().base[0], out.size()));
    return out;
  }
  // Strided or struct-of-arrays: element by element, with the element type known so that
  // each copy is a single load and store.
  data.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    auto typed = as_typed<T>(out);
    for_each_chunk(
        IndexRange{0, view.size()},
        [&](std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i)
            for (std::size_t c = 0; c < nc; ++c) typed[i * nc + c] = view(i, static_cast<int>(c));
        },
        kTupleGrain);
  });
  return out;
}

void byteswap_elements(std::span<std::byte> bytes, std::size_t element_size) {
  if (element_size < 2) return;
  const std::size_t count = bytes.size() / element_size;
  for_each_chunk(
      IndexRange{0, count},
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          std::byte* e = bytes.data() + i * element_size;
          for (std::size_t k = 0; k < element_size / 2; ++k) std::swap(e[k], e[element_size - 1 - k]);
        }
      },
      kTupleGrain);
}

}  // namespace strata::io
