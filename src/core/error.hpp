// strata::Error — the one exception type for bad input and failed operations.
//
// An error carries a message and, where it is known, where it happened: the file and a
// byte offset or a line number. what() renders all of it as one line, which is what the
// command-line program prints on stderr before exiting with code 2.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace strata {

/// Where in an input an error was found.
struct SourceLocation {
  std::string file;                   ///< path or a descriptive name ("<memory>")
  std::optional<std::uint64_t> byte;  ///< byte offset in the file, if known
  std::optional<std::uint64_t> line;  ///< 1-based line number, if known
};

class Error : public std::runtime_error {
 public:
  explicit Error(std::string message);
  Error(SourceLocation where, std::string message);

  /// The message without the location prefix.
  const std::string& message() const { return message_; }
  const std::optional<SourceLocation>& where() const { return where_; }

 private:
  std::string message_;
  std::optional<SourceLocation> where_;
};

/// Throws strata::Error with a fmt-formatted message.
template <class... Args>
[[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
  throw Error(fmt::format(format, std::forward<Args>(args)...));
}

/// Throws strata::Error located at `where`.
template <class... Args>
[[noreturn]] void fail_at(SourceLocation where, fmt::format_string<Args...> format, Args&&... args) {
  throw Error(std::move(where), fmt::format(format, std::forward<Args>(args)...));
}

}  // namespace strata
