// TextScanner: whitespace-separated tokens and numbers from a text buffer, with errors that
// name the file and line. Line numbers are computed only when an error is reported.
#pragma once

#include <charconv>
#include <cstdint>
#include <string_view>
#include <type_traits>

#include "core/error.hpp"
#include "io/ascii.hpp"

namespace strata::io {

class TextScanner {
 public:
  TextScanner(std::string_view text, std::string name, std::size_t base_offset = 0)
      : text_(text), name_(std::move(name)), base_(base_offset) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::size_t position() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  std::string_view rest() const { return text_.substr(pos_); }

  /// The next whitespace-delimited token; empty at the end of the text.
  std::string_view token() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_ascii_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }

  /// The rest of the current line (without the newline), advancing past it.
  std::string_view line() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    std::string_view out = text_.substr(start, pos_ - start);
    if (pos_ < text_.size()) ++pos_;
    if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
    return out;
  }

  /// Parses the next token as T; `what` names the value in the error message.
  template <class T>
  T number(std::string_view what) {
    skip_space();
    const std::size_t start = pos_;
    const std::string_view word = token();
    if (word.empty()) error_at(start, "unexpected end of file while reading {}", what);
    T value{};
    const char* first = word.data();
    const char* last = word.data() + word.size();
    if constexpr (std::is_floating_point_v<T>) {
      if (*first == '+') ++first;
    }
    auto [end, ec] = std::from_chars(first, last, value);
    // from_chars accepts "nan" and "inf" as VTK and Gmsh write them; anything else left
    // over is genuinely not a number.
    if (ec != std::errc() || end != last) {
      error_at(start, "expected a number for {}, found '{}'", what, word.substr(0, 40));
    }
    return value;
  }

  /// Consumes the next token and checks it equals `keyword`.
  void expect(std::string_view keyword) {
    skip_space();
    const std::size_t start = pos_;
    const std::string_view word = token();
    if (word != keyword) error_at(start, "expected '{}', found '{}'", keyword, word.substr(0, 40));
  }

  /// 1-based line number of byte `pos` of the text.
  std::uint64_t line_of(std::size_t pos) const {
    std::uint64_t line = 1;
    for (std::size_t i = 0; i < pos && i < text_.size(); ++i) line += text_[i] == '\n';
    return line;
  }

  template <class... Args>
  [[noreturn]] void error_at(std::size_t pos, fmt::format_string<Args...> format, Args&&... args) const {
    fail_at(SourceLocation{name_, std::nullopt, line_of(pos)}, format, std::forward<Args>(args)...);
  }
  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    error_at(pos_, format, std::forward<Args>(args)...);
  }

  const std::string& name() const { return name_; }

 private:
  void skip_space() {
    while (pos_ < text_.size() && is_ascii_space(text_[pos_])) ++pos_;
  }

  std::string_view text_;
  std::string name_;
  std::size_t base_;
  std::size_t pos_ = 0;
};

}  // namespace strata::io
