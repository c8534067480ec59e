// Values of a legacy VTK file: the data type names, arrays in ASCII and in BINARY
// (big-endian, packed bits for "bit"), array METADATA blocks and encoded names.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "core/data_array.hpp"
#include "io/hybrid_input.hpp"

namespace strata::io::legacy {

/// One of the type names a legacy file may give an array ("float", "vtktypeint64", ...).
struct ValueType {
  std::string_view name;
  DType file = DType::Float32;    ///< the values as the file holds them (their binary width)
  DType stored = DType::Float32;  ///< the element type of the array strata keeps
  bool bit = false;               ///< "bit": 0/1 values, packed 8 to a byte in binary files
  bool string = false;            ///< "string"/"utf8_string": read past, not kept
};

/// The type named `name` (case-insensitive); nullopt for an unknown name.
std::optional<ValueType> find_value_type(std::string_view name);

/// Reads the type name that is the next token, failing on an unknown one.
ValueType read_value_type(HybridInput& in, std::string_view what);

/// Calls sink(index, value, position) for `count` values of `type` in file order, `value`
/// having the file's C++ type and `position` the byte where it starts (for in.error_at).
/// In a binary file the values start at the current position, which must be just after
/// the line that announced them; in an ASCII file they are whitespace-separated tokens.
/// Checks the count against the bytes left before reading anything.
template <class Sink>
void for_each_value(HybridInput& in, const ValueType& type, std::uint64_t count, std::string_view what, Sink&& sink);

/// An owned array of `tuples` x `components` values of `type`, kept in type.stored.
DataArray read_array(HybridInput& in, const ValueType& type, std::uint64_t tuples, int components,
                     std::string_view what);

/// Reads past `count` strings of a string array (one per line in ASCII files, each with a
/// length prefix in binary ones).
void skip_strings(HybridInput& in, std::uint64_t count, std::string_view what);

/// Reads past an array's METADATA block (COMPONENT_NAMES, INFORMATION) if one follows.
void skip_metadata(HybridInput& in, int components);

/// Undoes VTK's %XX encoding of names (spaces and other special characters).
std::string decode_name(std::string_view encoded);

/// Moves to the first byte after the current line, where a binary array starts.
inline void start_binary_block(HybridInput& in) {
  if (in.binary()) in.line();
}

// --- implementation -------------------------------------------------------------------

namespace detail {

template <class T>
T big_endian_value(const std::byte* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::little && sizeof(T) > 1) value = ByteCursor::byteswap_value(value);
  return value;
}

template <class T, class Sink>
void for_each_binary(HybridInput& in, std::uint64_t count, std::string_view what, Sink& sink) {
  ByteCursor cursor = in.cursor();
  const std::size_t start = cursor.offset();
  cursor.require(count, sizeof(T), what);
  const std::byte* data = cursor.take(count * sizeof(T), what).data();
  for (std::uint64_t i = 0; i < count; ++i) sink(i, big_endian_value<T>(data + i * sizeof(T)), start + i * sizeof(T));
  in.resume(cursor);
}

template <class Sink>
void for_each_binary_bit(HybridInput& in, std::uint64_t count, std::string_view what, Sink& sink) {
  ByteCursor cursor = in.cursor();
  const std::size_t start = cursor.offset();
  const std::uint64_t bytes = count / 8 + (count % 8 != 0);
  const std::byte* data = cursor.take(bytes, what).data();
  // vtkBitArray keeps value i in bit 7 - i % 8 of byte i / 8.
  for (std::uint64_t i = 0; i < count; ++i)
    sink(i, static_cast<std::uint8_t>((std::to_integer<unsigned>(data[i / 8]) >> (7 - i % 8)) & 1u), start + i / 8);
  in.resume(cursor);
}

template <class T, class Sink>
void for_each_text(HybridInput& in, std::uint64_t count, std::string_view what, Sink& sink) {
  // Each value takes at least two bytes: a digit and a separator.
  in.check_count(count, 2, what);
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::size_t pos = in.token_start();
    sink(i, in.number<T>(what), pos);
  }
}

}  // namespace detail

template <class Sink>
void for_each_value(HybridInput& in, const ValueType& type, std::uint64_t count, std::string_view what, Sink&& sink) {
  if (type.string) in.error("{}: string arrays cannot be read as numbers", what);
  if (type.bit) {
    if (in.binary()) {
      detail::for_each_binary_bit(in, count, what, sink);
    } else {
      auto to_bit = [&](std::uint64_t i, std::uint8_t v, std::size_t pos) {
        sink(i, static_cast<std::uint8_t>(v != 0), pos);
      };
      detail::for_each_text<std::uint8_t>(in, count, what, to_bit);
    }
    return;
  }
  dispatch_dtype(type.file, [&](auto tag) {
    using T = decltype(tag);
    if (in.binary()) {
      detail::for_each_binary<T>(in, count, what, sink);
    } else {
      detail::for_each_text<T>(in, count, what, sink);
    }
  });
}

}  // namespace strata::io::legacy
