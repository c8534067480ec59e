#include "core/fingerprint.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/parallel.hpp"

namespace strata {
namespace {

constexpr std::uint64_t kMultiplier = 0x9E3779B97F4A7C15ull;  // 2^64 / golden ratio

/// A final avalanche (the murmur3 / splitmix64 finaliser), so that nearby inputs spread.
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdull;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ull;
  h ^= h >> 33;
  return h;
}

/// Four independent lanes over 8-byte words (so the multiplies overlap), then the tail.
std::uint64_t hash_bytes(const unsigned char* p, std::size_t n, std::uint64_t seed) {
  std::uint64_t lane[4] = {seed, seed ^ 1, seed ^ 2, seed ^ 3};
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32)
    for (int k = 0; k < 4; ++k) {
      std::uint64_t w;
      std::memcpy(&w, p + i + 8 * k, 8);
      lane[k] = (lane[k] ^ w) * kMultiplier;
      lane[k] ^= lane[k] >> 29;
    }
  std::uint64_t h = mix(lane[0]) ^ mix(lane[1] + 1) * 3 ^ mix(lane[2] + 2) * 5 ^ mix(lane[3] + 3) * 7;
  for (; i < n; ++i) h = (h ^ p[i]) * kMultiplier;
  return mix(h ^ n);
}

constexpr std::size_t kChunkBytes = std::size_t{1} << 18;  // fixed: the digest must not depend on threads

/// The digest of a packed buffer: chunks hashed in parallel, then their digests in order.
std::uint64_t hash_packed(const unsigned char* p, std::size_t n, std::uint64_t seed) {
  const std::size_t chunks = (n + kChunkBytes - 1) / kChunkBytes;
  std::vector<std::uint64_t> parts(chunks);
  for_each_task(chunks, [&](std::size_t k) {
    const std::size_t begin = k * kChunkBytes;
    parts[k] = hash_bytes(p + begin, std::min(kChunkBytes, n - begin), seed + k);
  });
  return hash_bytes(reinterpret_cast<const unsigned char*>(parts.data()), parts.size() * sizeof(std::uint64_t), seed);
}

}  // namespace

std::uint64_t fingerprint(const DataArray& array) {
  const std::uint64_t seed =
      mix((static_cast<std::uint64_t>(array.dtype()) << 56) ^ (static_cast<std::uint64_t>(array.components()) << 48) ^
          array.size());
  return array.visit([&](auto view) -> std::uint64_t {
    using T = typename decltype(view)::value_type;
    const std::size_t count = view.size() * static_cast<std::size_t>(view.components());
    if (view.contiguous())
      return hash_packed(reinterpret_cast<const unsigned char*>(view.data()), count * sizeof(T), seed);
    // Any other layout: its values packed chunk by chunk, hashed as a packed copy would be.
    const std::size_t per_chunk = kChunkBytes / sizeof(T), chunks = (count + per_chunk - 1) / per_chunk;
    const int components = view.components();
    std::vector<std::uint64_t> parts(chunks);
    for_each_task(chunks, [&](std::size_t k) {
      const std::size_t begin = k * per_chunk, end = std::min(count, begin + per_chunk);
      std::vector<T> packed(end - begin);
      for (std::size_t e = begin; e < end; ++e) packed[e - begin] = view(e / components, static_cast<int>(e % components));
      parts[k] = hash_bytes(reinterpret_cast<const unsigned char*>(packed.data()), packed.size() * sizeof(T), seed + k);
    });
    return hash_bytes(reinterpret_cast<const unsigned char*>(parts.data()), parts.size() * sizeof(std::uint64_t), seed);
  });
}

}  // namespace strata
