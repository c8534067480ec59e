// Base64 (RFC 4648, '=' padding) as VTK's XML formats use it for inline and appended data.
//
// VTK encodes a compressed array's block header and its compressed blocks as two separately
// padded base64 runs written back to back, so the decoder treats '=' as the end of one run
// and carries on with the next. It also skips whitespace, which inline data is wrapped in.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace strata::io {

/// Characters needed for `bytes` bytes, padding included.
inline std::size_t base64_encoded_size(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

/// Streams bytes into base64 text appended to `out`; finish() pads the last group.
class Base64Encoder {
 public:
  explicit Base64Encoder(std::string& out) : out_(out) {}
  void add(std::span<const std::byte> bytes);
  void finish();

 private:
  std::string& out_;
  unsigned char pending_[2] = {};
  int pending_count_ = 0;
};

/// Appends the base64 encoding of `bytes` (one padded run) to `out`.
void base64_append(std::span<const std::byte> bytes, std::string& out);

/// Sequential decoding of base64 text; errors name the file and the byte offset of the
/// offending character.
class Base64Reader {
 public:
  /// `text` starts at byte `base_offset` of the file called `name`.
  Base64Reader(std::string_view text, std::string name, std::uint64_t base_offset)
      : text_(text), name_(std::move(name)), base_(base_offset) {}

  /// Decodes exactly out.size() bytes; `what` names them in the error when the text runs out.
  void read(std::span<std::byte> out, std::string_view what);
  /// An upper bound on the bytes still decodable (to check sizes before allocating).
  std::uint64_t max_remaining() const {
    return (text_.size() - pos_ + 3) / 4 * 3 + static_cast<std::uint64_t>(pending_count_ - pending_pos_);
  }
  /// Byte offset in the file of the next character to decode.
  std::uint64_t file_offset() const { return base_ + pos_; }
  const std::string& name() const { return name_; }

 private:
  void decode_group(std::string_view what);  // one group of four into pending_, slowly

  std::string_view text_;
  std::string name_;
  std::uint64_t base_;
  std::size_t pos_ = 0;
  unsigned char pending_[3] = {};
  int pending_count_ = 0;
  int pending_pos_ = 0;
};

}  // namespace strata::io
