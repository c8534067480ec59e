#include "parallel/rle.hpp"

#include "core/error.hpp"

namespace strata::parallel {

std::size_t max_encoded_bytes(const PixelRect& rect, bool rle) {
  const std::size_t area = rect.area();
  // Worst case with rle: active and inactive pixels alternate, a run header per active pixel
  // pair boundary: (area + 1) / 2 runs.
  return sizeof(MessageHeader) + 8 * area + (rle ? 8 * ((area + 1) / 2 + 1) : 0);
}

std::size_t encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle, std::byte* out) {
  const float* depth = image.depth();
  return encode_rect(image, rect, rle, out, [depth](std::size_t i) { return depth[i] < 1.0f; });
}

std::vector<std::byte> encode_rect(const render::Framebuffer& image, const PixelRect& rect, bool rle) {
  std::vector<std::byte> bytes(max_encoded_bytes(rect, rle));
  bytes.resize(encode_rect(image, rect, rle, bytes.data()));
  return bytes;
}

namespace {

/// Applies `n` carried pixels starting at linear position `pos` of the rectangle.
template <Decode mode>
void apply(const std::byte* in, std::size_t n, std::size_t pos, const PixelRect& r, render::Framebuffer& image) {
  const int rw = r.width();
  int x = r.x0 + static_cast<int>(pos % static_cast<std::size_t>(rw));
  int y = r.y0 + static_cast<int>(pos / static_cast<std::size_t>(rw));
  std::uint8_t* color = image.color();
  float* depth = image.depth();
  const std::size_t w = static_cast<std::size_t>(image.width());
  while (n > 0) {
    // The rest of this row in one go.
    const std::size_t span = std::min<std::size_t>(n, static_cast<std::size_t>(r.x1 - x));
    std::size_t i = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
    for (std::size_t k = 0; k < span; ++k, ++i, in += 8) {
      if constexpr (mode == Decode::Replace) {
        std::memcpy(color + 4 * i, in, 4);
        std::memcpy(depth + i, in + 4, 4);
      } else {
        std::uint32_t c, c0;
        float d;
        std::memcpy(&c, in, 4);
        std::memcpy(&d, in + 4, 4);
        std::memcpy(&c0, color + 4 * i, 4);
        if (wins(d, c, depth[i], c0)) {
          std::memcpy(color + 4 * i, &c, 4);
          depth[i] = d;
        }
      }
    }
    n -= span;
    x = r.x0;
    ++y;
  }
}

template <Decode mode>
void decode_body(const std::byte* in, const std::byte* end, const MessageHeader& h, render::Framebuffer& image) {
  const PixelRect& r = h.rect;
  const std::size_t area = r.area();
  if (!h.rle) {
    if (static_cast<std::size_t>(end - in) != 8 * area || h.pixels != area)
      fail("composite: raw message of the wrong size");
    apply<mode>(in, area, 0, r, image);
    return;
  }
  std::size_t pos = 0, pixels = 0;
  while (in < end) {
    if (end - in < 8) fail("composite: truncated run header");
    std::uint32_t skip, count;
    std::memcpy(&skip, in, 4);
    std::memcpy(&count, in + 4, 4);
    in += 8;
    pos += skip;
    if (pos + count > area || static_cast<std::size_t>(end - in) < 8 * std::size_t{count})
      fail("composite: run beyond its rectangle");
    apply<mode>(in, count, pos, r, image);
    in += 8 * std::size_t{count};
    pos += count;
    pixels += count;
  }
  if (pixels != h.pixels) fail("composite: message carries {} pixels, its header says {}", pixels, h.pixels);
}

}  // namespace

PixelRect decode_into(std::span<const std::byte> message, render::Framebuffer& image, Decode mode) {
  if (message.size() < sizeof(MessageHeader)) fail("composite: message of {} bytes has no header", message.size());
  MessageHeader h;
  std::memcpy(&h, message.data(), sizeof h);
  const PixelRect& r = h.rect;
  if (!r.empty() && (r.x0 < 0 || r.y0 < 0 || r.x1 > image.width() || r.y1 > image.height()))
    fail("composite: rectangle [{}, {}) x [{}, {}) outside the {}x{} image", r.x0, r.x1, r.y0, r.y1, image.width(),
         image.height());
  if (r.empty()) return {};
  const std::byte* in = message.data() + sizeof h;
  const std::byte* end = message.data() + message.size();
  if (mode == Decode::Merge)
    decode_body<Decode::Merge>(in, end, h, image);
  else
    decode_body<Decode::Replace>(in, end, h, image);
  return r;
}

}  // namespace strata::parallel
