// Active-pixel encoding of a rectangle of a framebuffer, the unit every compositing message
// carries, and its decoding straight into the receiver's pixels (no intermediate image).
//
// A message: a 24-byte header (the rectangle, whether run-length encoded, the pixels it
// carries), then the pixels of the rectangle in row-major order, each 8 bytes (RGBA8 as
// one little-endian word, the float depth). Run-length encoded, only the active pixels
// travel: the body is a sequence of runs (uint32 skip, uint32 count, then `count` pixels),
// `skip` inactive pixels followed by `count` active ones; trailing inactive pixels are not
// written. Inactive means depth == 1 (nothing drawn), whose colour is the background every
// rank shares, so leaving them out changes nothing at the receiver (see merge rule below).
//
// The merge rule (compositing's total order): the smaller depth wins; on equal depth the
// smaller packed colour. Merging is then a minimum, independent of the order messages
// arrive in, of the rank count and of the strategy.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

#include "parallel/pixel_rect.hpp"
#include "render/framebuffer.hpp"

namespace strata::parallel {

static_assert(std::endian::native == std::endian::little, "messages store RGBA8 as a little-endian word");

/// Whether pixel (depth d, packed colour c) wins over (d0, c0).
inline bool wins(float d, std::uint32_t c, float d0, std::uint32_t c0) { return d < d0 || (d == d0 && c < c0); }

struct MessageHeader {
  PixelRect rect;
  std::uint32_t rle = 0;     ///< 1: run-length encoded body
  std::uint32_t pixels = 0;  ///< pixels in the body
};
static_assert(sizeof(MessageHeader) == 24);

/// The most bytes encode_rect writes for `rect`.
std::size_t max_encoded_bytes(const PixelRect& rect, bool rle);

/// Encodes `rect` of `image` into `out` (at least max_encoded_bytes long); returns the
/// bytes written. With rle, pixels for which active(pixel index) is false are left out;
/// the default (depth < 1) is compositing's.
template <class Active>
std::size_t encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle, std::byte* out,
                        Active&& active);
std::size_t encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle, std::byte* out);
/// The same into a vector of the right size (tests, occasional messages).
std::vector<std::byte> encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle);

enum class Decode {
  Merge,    ///< each pixel merged by the rule above
  Replace,  ///< each carried pixel overwrites the receiver's (finished regions)
};

/// Decodes a message into `image` (the same size as the sender's); returns its rectangle.
/// Throws strata::Error on a malformed message.
PixelRect decode_into(std::span<const std::byte> message, render::Framebuffer& image, Decode mode = Decode::Merge);

// ---- implementation of the template ---------------------------------------------------

namespace detail {
inline void put_pixel(std::byte*& out, const render::Framebuffer& image, std::size_t i) {
  std::memcpy(out, image.color() + 4 * i, 4);
  std::memcpy(out + 4, image.depth() + i, 4);
  out += 8;
}
inline void put_word(std::byte*& out, std::uint32_t v) {
  std::memcpy(out, &v, 4);
  out += 4;
}
}  // namespace detail

template <class Active>
std::size_t encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle, std::byte* out,
                        Active&& active) {
  std::byte* const begin = out;
  MessageHeader header{rect, rle ? 1u : 0u, 0};
  out += sizeof header;
  std::uint32_t pixels = 0;
  if (!rle) {
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x)
        detail::put_pixel(out, image, static_cast<std::size_t>(y) * image.width() + x);
    pixels = static_cast<std::uint32_t>(rect.area());
  } else {
    std::uint32_t skip = 0, count = 0;
    std::byte* count_at = nullptr;  // where the open run's count goes
    for (int y = rect.y0; y < rect.y1; ++y)
      for (int x = rect.x0; x < rect.x1; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * image.width() + x;
        if (!active(i)) {
          if (count_at) {  // close the run
            std::memcpy(count_at, &count, 4);
            count_at = nullptr;
            count = 0;
          }
          ++skip;
          continue;
        }
        if (!count_at) {  // open a run after `skip` inactive pixels
          detail::put_word(out, skip);
          count_at = out;
          out += 4;
          skip = 0;
        }
        detail::put_pixel(out, image, i);
        ++count;
        ++pixels;
      }
    if (count_at) std::memcpy(count_at, &count, 4);
  }
  header.pixels = pixels;
  std::memcpy(begin, &header, sizeof header);
  return static_cast<std::size_t>(out - begin);
}

}  // namespace strata::parallel
