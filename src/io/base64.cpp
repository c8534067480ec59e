#include "io/base64.hpp"

#include <array>
#include <cstring>

#include "core/error.hpp"
#include "io/ascii.hpp"

namespace strata::io {
namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
constexpr std::uint8_t kInvalid = 0xFF;

constexpr std::array<std::uint8_t, 256> make_decode_table() {
  std::array<std::uint8_t, 256> table{};
  for (auto& v : table) v = kInvalid;
  for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<std::uint8_t>(i);
  return table;
}
constexpr auto kDecode = make_decode_table();


void encode_group(const unsigned char* in, int count, char* out) {
  const std::uint32_t v = (std::uint32_t{in[0]} << 16) | (count > 1 ? std::uint32_t{in[1]} << 8 : 0) |
                          (count > 2 ? std::uint32_t{in[2]} : 0);
  out[0] = kAlphabet[(v >> 18) & 63];
  out[1] = kAlphabet[(v >> 12) & 63];
  out[2] = count > 1 ? kAlphabet[(v >> 6) & 63] : '=';
  out[3] = count > 2 ? kAlphabet[v & 63] : '=';
}

}  // namespace

void Base64Encoder::add(std::span<const std::byte> bytes) {
  const auto* in = reinterpret_cast<const unsigned char*>(bytes.data());
  std::size_t n = bytes.size();
  // Complete a group left over from the previous call first.
  while (pending_count_ > 0 && pending_count_ < 3 && n > 0) {
    if (pending_count_ == 2) {
      const unsigned char group[3] = {pending_[0], pending_[1], *in};
      const std::size_t at = out_.size();
      out_.resize(at + 4);
      encode_group(group, 3, out_.data() + at);
      pending_count_ = 0;
    } else {
      pending_[pending_count_++] = *in;
    }
    ++in;
    --n;
  }
  const std::size_t groups = n / 3;
  const std::size_t at = out_.size();
  out_.resize(at + groups * 4);
  char* out = out_.data() + at;
  for (std::size_t g = 0; g < groups; ++g, in += 3, out += 4) encode_group(in, 3, out);
  for (std::size_t k = 0; k < n % 3; ++k) pending_[pending_count_++] = in[k];
}

void Base64Encoder::finish() {
  if (pending_count_ == 0) return;
  const std::size_t at = out_.size();
  out_.resize(at + 4);
  encode_group(pending_, pending_count_, out_.data() + at);
  pending_count_ = 0;
}

void base64_append(std::span<const std::byte> bytes, std::string& out) {
  out.reserve(out.size() + base64_encoded_size(bytes.size()));
  Base64Encoder encoder(out);
  encoder.add(bytes);
  encoder.finish();
}

void Base64Reader::decode_group(std::string_view what) {
  char chars[4];
  int count = 0;
  std::size_t group_start = pos_;
  while (count < 4) {
    while (pos_ < text_.size() && is_ascii_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size())
      fail_at(SourceLocation{name_, base_ + pos_, std::nullopt}, "base64 data ends in the middle of {}", what);
    if (count == 0) group_start = pos_;
    chars[count++] = text_[pos_++];
  }
  std::uint32_t v = 0;
  int valid = 4;
  for (int k = 0; k < 4; ++k) {
    const std::uint8_t d = kDecode[static_cast<unsigned char>(chars[k])];
    // Padding may only end a group, after at least two data characters: "xx==" or "xxx=".
    if (chars[k] == '=' && k >= 2 && (k == 3 || chars[3] == '=')) {
      valid = k;
      break;
    }
    if (d == kInvalid)
      fail_at(SourceLocation{name_, base_ + group_start + static_cast<std::size_t>(k), std::nullopt},
              "invalid base64 character (code {}) in {}", static_cast<int>(static_cast<unsigned char>(chars[k])), what);
    v |= std::uint32_t{d} << (18 - 6 * k);
  }
  pending_[0] = static_cast<unsigned char>(v >> 16);
  pending_[1] = static_cast<unsigned char>(v >> 8);
  pending_[2] = static_cast<unsigned char>(v);
  pending_count_ = valid - 1;
  pending_pos_ = 0;
}

void Base64Reader::read(std::span<std::byte> out, std::string_view what) {
  auto* dst = reinterpret_cast<unsigned char*>(out.data());
  std::size_t need = out.size();
  const auto* src = reinterpret_cast<const unsigned char*>(text_.data());
  while (need > 0) {
    while (pending_pos_ < pending_count_ && need > 0) {
      *dst++ = pending_[pending_pos_++];
      --need;
    }
    // The fast path: whole groups of four data characters straight into the output.
    while (need >= 3 && pos_ + 4 <= text_.size()) {
      const std::uint32_t a = kDecode[src[pos_]], b = kDecode[src[pos_ + 1]], c = kDecode[src[pos_ + 2]],
                          d = kDecode[src[pos_ + 3]];
      if ((a | b | c | d) & 0xC0) break;  // not a data character: take the slow path
      const std::uint32_t v = (a << 18) | (b << 12) | (c << 6) | d;
      dst[0] = static_cast<unsigned char>(v >> 16);
      dst[1] = static_cast<unsigned char>(v >> 8);
      dst[2] = static_cast<unsigned char>(v);
      dst += 3;
      need -= 3;
      pos_ += 4;
    }
    if (need == 0) break;
    decode_group(what);  // whitespace, padding or a tail shorter than a group
  }
}

}  // namespace strata::io
