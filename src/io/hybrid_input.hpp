// HybridInput: a text file that may carry binary blocks (legacy VTK BINARY, Gmsh's binary
// MSH). Keywords and headers are text, read as tokens and lines through a TextScanner; the
// arrays of a binary file are raw bytes right after a text line, read through a ByteCursor
// that starts and ends at the same position. Errors name the line in text files and the byte
// offset in binary ones, so a user can find the spot in whichever editor suits the file.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "io/byte_cursor.hpp"
#include "io/file_buffer.hpp"
#include "io/text_scanner.hpp"

namespace strata::io {

class HybridInput {
 public:
  explicit HybridInput(const FileBuffer& buffer)
      : bytes_(buffer.bytes()), name_(buffer.name()), scanner_(buffer.text(), buffer.name()) {}

  /// From here on, errors are located by byte offset rather than by line.
  void set_binary(bool binary) { binary_ = binary; }
  bool binary() const { return binary_; }
  const std::string& name() const { return name_; }

  std::size_t position() const { return scanner_.position(); }
  void seek(std::size_t pos) { scanner_.seek(pos); }
  std::size_t remaining() const { return bytes_.size() - std::min(bytes_.size(), scanner_.position()); }
  /// Skips whitespace; true when nothing else is left.
  bool at_end() { return scanner_.at_end(); }
  /// Skips whitespace and returns the position of the next token.
  std::size_t token_start() {
    scanner_.at_end();
    return scanner_.position();
  }

  std::string_view token() { return scanner_.token(); }
  std::string_view peek_token() {
    const std::size_t pos = scanner_.position();
    const std::string_view word = scanner_.token();
    scanner_.seek(pos);
    return word;
  }
  /// The rest of the current line, advancing past its newline.
  std::string_view line() { return scanner_.line(); }

  /// Parses the next token as a T (text, in either kind of file).
  template <class T>
  T number(std::string_view what) {
    const std::size_t start = token_start();
    const std::string_view word = scanner_.token();
    if (word.empty()) error_at(start, "unexpected end of file while reading {}", what);
    const auto parsed = parse_number<T>(word);
    if (!parsed) error_at(start, "expected a number for {}, found '{}'", what, word.substr(0, 40));
    return *parsed;
  }

  /// A cursor over the binary bytes that start here; resume() continues after them.
  ByteCursor cursor() const {
    ByteCursor cursor(bytes_, name_);
    cursor.seek(scanner_.position());
    return cursor;
  }
  void resume(const ByteCursor& cursor) { scanner_.seek(cursor.offset()); }

  /// Fails unless `count` items of at least `bytes_each` bytes fit in what remains: the check
  /// that comes before any allocation sized by a count read from the file. (It skips no
  /// whitespace: in a binary file the next byte may be data.)
  void check_count(std::uint64_t count, std::uint64_t bytes_each, std::string_view what) const {
    // Rounded up: the last item needs no separator after it.
    if (bytes_each != 0 && count > (remaining() + bytes_each - 1) / bytes_each)
      error("{} claims {} entries, more than the {} bytes left in the file can hold", what, count, remaining());
  }

  template <class... Args>
  [[noreturn]] void error_at(std::size_t pos, fmt::format_string<Args...> format, Args&&... args) const {
    if (binary_) fail_at(SourceLocation{name_, pos, std::nullopt}, format, std::forward<Args>(args)...);
    scanner_.error_at(pos, format, std::forward<Args>(args)...);
  }
  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    error_at(scanner_.position(), format, std::forward<Args>(args)...);
  }

  /// from_chars for the whole word; "nan"/"inf" are accepted for floating types (VTK and Gmsh
  /// both write them), a leading '+' for any type.
  template <class T>
  static std::optional<T> parse_number(std::string_view word) {
    const char* first = word.data();
    const char* last = word.data() + word.size();
    if (first != last && *first == '+') ++first;
    T value{};
    auto [end, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || end != last || first == last) return std::nullopt;
    return value;
  }

 private:
  std::span<const std::byte> bytes_;
  std::string name_;
  TextScanner scanner_;
  bool binary_ = false;
};

/// Case-insensitive comparison of ASCII keywords.
inline bool keyword_equals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

}  // namespace strata::io
