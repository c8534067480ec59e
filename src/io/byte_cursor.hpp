// ByteCursor: bounds-checked reads of binary data, with errors that name the file and the
// byte offset. Every length read from a file is checked against the bytes that remain
// before anything is allocated, so a header claiming 10^15 cells fails cleanly.
#pragma once

#include <bit>
#include <cstring>
#include <span>
#include <string>

#include "core/error.hpp"

namespace strata::io {

class ByteCursor {
 public:
  ByteCursor(std::span<const std::byte> bytes, std::string name, std::size_t base_offset = 0)
      : bytes_(bytes), name_(std::move(name)), base_(base_offset) {}

  std::size_t offset() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  bool at_end() const { return pos_ >= bytes_.size(); }
  void seek(std::size_t pos) {
    if (pos > bytes_.size()) error("seek past the end of the data");
    pos_ = pos;
  }

  /// Checks that `count` items of `size` bytes remain; `what` names them in the error.
  void require(std::uint64_t count, std::uint64_t size, std::string_view what) const {
    if (size != 0 && count > remaining() / size)
      error("{} needs {} x {} bytes but only {} remain (truncated or corrupt file)", what, count, size, remaining());
  }

  /// Reads one T stored little-endian (or big-endian when `big_endian`).
  template <class T>
  T read(std::string_view what, bool big_endian = false) {
    require(1, sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    if (big_endian != (std::endian::native == std::endian::big)) value = byteswap_value(value);
    return value;
  }

  /// `count` raw bytes, advancing past them.
  std::span<const std::byte> take(std::uint64_t count, std::string_view what) {
    require(count, 1, what);
    auto out = bytes_.subspan(pos_, static_cast<std::size_t>(count));
    pos_ += static_cast<std::size_t>(count);
    return out;
  }

  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    fail_at(SourceLocation{name_, base_ + pos_, std::nullopt}, format, std::forward<Args>(args)...);
  }

  template <class T>
  static T byteswap_value(T value) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
    std::memcpy(&value, b, sizeof(T));
    return value;
  }

 private:
  std::span<const std::byte> bytes_;
  std::string name_;
  std::size_t base_;
  std::size_t pos_ = 0;
};

}  // namespace strata::io
