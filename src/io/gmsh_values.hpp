// MshValues: the numbers of a Gmsh MSH 4.1 or 2.2 section, whichever way the file stores them.
//
// ASCII files hold whitespace-separated tokens. Binary files hold the same values raw
// between a section's header line and its $End line: ints of 4 bytes, size_t values of the
// width $MeshFormat declares, doubles of 8, all in the writer's byte order (found by the
// int 1 that follows $MeshFormat). Readers ask for an int, a size or a real and need not
// care which file they have; errors name the line or the byte offset.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "io/hybrid_input.hpp"

namespace strata::io::gmsh {

struct MshFormat {
  int major = 4;  ///< 4 (MSH 4.1) or 2 (MSH 2.x: no entities, tags on each element)
  bool binary = false;
  bool big_endian = false;  ///< of the binary values
  int size_bytes = 8;       ///< width of size_t values in binary files (4 or 8)
};

class MshValues {
 public:
  MshValues(HybridInput& in, const MshFormat& format) : in_(in), format_(format) {}

  /// Starts a section's values: in a binary file they begin right after its header line.
  void begin() {
    if (!format_.binary) return;
    in_.line();
    cursor_.emplace(in_.cursor());
  }
  /// Starts the values of an MSH 2 section, whose count is a text line of its own even in a
  /// binary file (the values follow that line); returns the count.
  std::uint64_t begin_counted(std::string_view what) {
    if (!format_.binary) return in_.number<std::uint64_t>(what);
    in_.line();
    const auto count = in_.number<std::uint64_t>(what);
    in_.line();
    cursor_.emplace(in_.cursor());
    return count;
  }
  /// Ends a section's values, continuing with the text after them.
  void end() {
    if (cursor_) in_.resume(*cursor_);
    cursor_.reset();
  }

  std::int32_t integer(std::string_view what) {
    if (cursor_) return cursor_->read<std::int32_t>(what, format_.big_endian);
    return in_.number<std::int32_t>(what);
  }
  std::uint64_t size(std::string_view what) {
    if (!cursor_) return in_.number<std::uint64_t>(what);
    if (format_.size_bytes == 4) return cursor_->read<std::uint32_t>(what, format_.big_endian);
    return cursor_->read<std::uint64_t>(what, format_.big_endian);
  }
  double real(std::string_view what) {
    if (cursor_) return cursor_->read<double>(what, format_.big_endian);
    return in_.number<double>(what);
  }

  /// Where the next value starts (for error_at).
  std::size_t position() { return cursor_ ? cursor_->offset() : in_.token_start(); }
  std::size_t remaining() const { return cursor_ ? cursor_->remaining() : in_.remaining(); }

  /// Fails unless `count` items fit in the rest of the file, each taking at least
  /// `text_bytes` in an ASCII file or `binary_bytes` in a binary one. Comes before any
  /// allocation sized by a count read from the file.
  void check_count(std::uint64_t count, std::uint64_t text_bytes, std::uint64_t binary_bytes, std::string_view what) {
    const std::uint64_t each = format_.binary ? binary_bytes : text_bytes;
    // Rounded up, as the last item needs no separator. Located where the count ended (not at
    // the next token, which may be lines further on).
    if (each != 0 && count > (remaining() + each - 1) / each)
      in_.error_at(cursor_ ? cursor_->offset() : in_.position(),
                   "{} claims {} entries, more than the {} bytes left in the file can hold", what, count, remaining());
  }

  bool binary() const { return format_.binary; }
  /// Bytes a size_t value takes in a binary file.
  std::uint64_t size_bytes() const { return static_cast<std::uint64_t>(format_.size_bytes); }

  template <class... Args>
  [[noreturn]] void error_at(std::size_t pos, fmt::format_string<Args...> format, Args&&... args) {
    in_.error_at(pos, format, std::forward<Args>(args)...);
  }
  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) {
    in_.error_at(position(), format, std::forward<Args>(args)...);
  }

 private:
  HybridInput& in_;
  MshFormat format_;
  std::optional<ByteCursor> cursor_;
};

}  // namespace strata::io::gmsh
