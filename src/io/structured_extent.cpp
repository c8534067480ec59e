#include "io/structured_extent.hpp"

#include <charconv>
#include <cstring>

#include "core/parallel.hpp"

namespace strata::io {

std::array<std::int64_t, 3> Extent::cell_dims(const Extent& whole) const {
  std::array<std::int64_t, 3> out{};
  for (int a = 0; a < 3; ++a) out[static_cast<std::size_t>(a)] = whole.lo(a) == whole.hi(a) ? 1 : hi(a) - lo(a);
  return out;
}

bool Extent::contains(const Extent& inner) const {
  for (int a = 0; a < 3; ++a)
    if (inner.lo(a) < lo(a) || inner.hi(a) > hi(a)) return false;
  return true;
}

std::optional<Extent> parse_extent(std::string_view text) {
  Extent e;
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (auto& value : e.bounds) {
    while (at < end && (*at == ' ' || *at == '\t' || *at == '\n' || *at == '\r')) ++at;
    const auto [next, ec] = std::from_chars(at, end, value);
    if (ec != std::errc{}) return std::nullopt;
    at = next;
  }
  while (at < end && (*at == ' ' || *at == '\t' || *at == '\n' || *at == '\r')) ++at;
  if (at != end) return std::nullopt;
  constexpr std::int64_t kMaxAxis = std::int64_t{1} << 30;
  for (int a = 0; a < 3; ++a)
    if (e.hi(a) < e.lo(a) || e.hi(a) - e.lo(a) >= kMaxAxis || e.lo(a) <= -kMaxAxis || e.hi(a) >= kMaxAxis)
      return std::nullopt;
  return e;
}

void place_block(std::span<std::byte> whole, const std::array<std::int64_t, 3>& whole_dims,
                 std::span<const std::byte> part, const std::array<std::int64_t, 3>& part_dims,
                 const std::array<std::int64_t, 3>& offset, std::size_t tuple_bytes) {
  // One row (constant j, k) at a time: rows are contiguous in both layouts.
  const auto rows = static_cast<std::size_t>(part_dims[1] * part_dims[2]);
  const std::size_t row_bytes = static_cast<std::size_t>(part_dims[0]) * tuple_bytes;
  for_each(IndexRange{0, rows}, [&](std::size_t r) {
    const auto j = static_cast<std::int64_t>(r) % part_dims[1], k = static_cast<std::int64_t>(r) / part_dims[1];
    const std::int64_t target = offset[0] + whole_dims[0] * ((offset[1] + j) + whole_dims[1] * (offset[2] + k));
    std::memcpy(whole.data() + static_cast<std::size_t>(target) * tuple_bytes, part.data() + r * row_bytes, row_bytes);
  });
}

}  // namespace strata::io
