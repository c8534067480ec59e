#include "io/legacy_vtk_values.hpp"

#include <array>
#include <vector>

#include "io/owned_array.hpp"

namespace strata::io::legacy {
namespace {

// Binary widths follow VTK on LP64 systems (long is 8 bytes). vtkIdType arrays are written
// as 4-byte ints for compatibility and read back into 64-bit ids.
constexpr std::array kTypes = {
    ValueType{"bit", DType::UInt8, DType::UInt8, true, false},
    ValueType{"unsigned_char", DType::UInt8, DType::UInt8},
    ValueType{"char", DType::Int8, DType::Int8},
    ValueType{"signed_char", DType::Int8, DType::Int8},
    ValueType{"unsigned_short", DType::UInt16, DType::UInt16},
    ValueType{"short", DType::Int16, DType::Int16},
    ValueType{"unsigned_int", DType::UInt32, DType::UInt32},
    ValueType{"int", DType::Int32, DType::Int32},
    ValueType{"unsigned_long", DType::UInt64, DType::UInt64},
    ValueType{"long", DType::Int64, DType::Int64},
    ValueType{"unsigned_long_long", DType::UInt64, DType::UInt64},
    ValueType{"long_long", DType::Int64, DType::Int64},
    ValueType{"vtktypeint8", DType::Int8, DType::Int8},
    ValueType{"vtktypeuint8", DType::UInt8, DType::UInt8},
    ValueType{"vtktypeint16", DType::Int16, DType::Int16},
    ValueType{"vtktypeuint16", DType::UInt16, DType::UInt16},
    ValueType{"vtktypeint32", DType::Int32, DType::Int32},
    ValueType{"vtktypeuint32", DType::UInt32, DType::UInt32},
    ValueType{"vtktypeint64", DType::Int64, DType::Int64},
    ValueType{"vtktypeuint64", DType::UInt64, DType::UInt64},
    ValueType{"vtktypefloat32", DType::Float32, DType::Float32},
    ValueType{"vtktypefloat64", DType::Float64, DType::Float64},
    ValueType{"vtkidtype", DType::Int32, DType::Int64},
    ValueType{"float", DType::Float32, DType::Float32},
    ValueType{"double", DType::Float64, DType::Float64},
    ValueType{"string", DType::UInt8, DType::UInt8, false, true},
    ValueType{"utf8_string", DType::UInt8, DType::UInt8, false, true},
};

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Binary strings carry their length in 1, 2, 4 or 8 big-endian bytes; the top two bits of
// the first byte say which (11, 10, 01, 00) and the remaining bits hold the length.
std::uint64_t read_string_length(ByteCursor& cursor) {
  const auto first = cursor.read<std::uint8_t>("string length");
  switch (first >> 6) {
    case 3:
      return first & 0x3Fu;
    case 2:
      return ((first & 0x3Fu) << 8) | cursor.read<std::uint8_t>("string length");
    case 1: {
      std::uint64_t length = first & 0x3Fu;
      for (int k = 0; k < 3; ++k) length = (length << 8) | cursor.read<std::uint8_t>("string length");
      return length;
    }
    default:
      break;
  }
  std::uint64_t length = first;
  for (int k = 0; k < 7; ++k) length = (length << 8) | cursor.read<std::uint8_t>("string length");
  return length;
}

void skip_metadata_information(HybridInput& in, std::string_view header) {
  // "INFORMATION n": n keys, each a "NAME key LOCATION class" line and a "DATA ..." line,
  // blank lines between them allowed.
  std::string_view rest = header.substr(11);
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
  const auto count = HybridInput::parse_number<std::uint64_t>(rest);
  if (!count) in.error("bad METADATA line '{}'", header.substr(0, 40));
  in.check_count(*count, 4, "METADATA INFORMATION");
  for (std::uint64_t line = 0; line < 2 * *count; ++line) {
    if (in.at_end()) in.error("unexpected end of file in a METADATA INFORMATION block");
    in.line();
  }
}

}  // namespace

std::optional<ValueType> find_value_type(std::string_view name) {
  for (const ValueType& type : kTypes)
    if (keyword_equals(type.name, name)) return type;
  return std::nullopt;
}

ValueType read_value_type(HybridInput& in, std::string_view what) {
  const std::size_t pos = in.token_start();
  const std::string_view name = in.token();
  if (name.empty()) in.error_at(pos, "unexpected end of file while reading the data type of {}", what);
  const auto type = find_value_type(name);
  if (!type) in.error_at(pos, "unknown data type '{}' for {}", name.substr(0, 40), what);
  return *type;
}

DataArray read_array(HybridInput& in, const ValueType& type, std::uint64_t tuples, int components,
                     std::string_view what) {
  if (components < 1 || components > kMaxComponents)
    in.error("{} has {} components; strata arrays have 1 to {}", what, components, kMaxComponents);
  // A coarse bound first so that tuples * components cannot overflow (bits are the densest).
  if (tuples > in.remaining() * 8 / static_cast<std::uint64_t>(components) + 1)
    in.error("{} claims {} tuples, more than the file can hold", what, tuples);
  const std::uint64_t count = tuples * static_cast<std::uint64_t>(components);
  return dispatch_dtype(type.stored, [&](auto tag) {
    using Stored = decltype(tag);
    std::vector<Stored> values;
    for_each_value(in, type, count, what, [&](std::uint64_t i, auto value, std::size_t) {
      if (i == 0) values.resize(count);  // only once the count has been checked
      values[i] = static_cast<Stored>(value);
    });
    return owned_array(std::move(values), components);
  });
}

void skip_strings(HybridInput& in, std::uint64_t count, std::string_view what) {
  in.line();  // the rest of the line that announced the array
  in.check_count(count, 1, what);
  if (!in.binary()) {
    for (std::uint64_t i = 0; i < count; ++i) {
      if (in.remaining() == 0) in.error("unexpected end of file in string array {}", what);
      in.line();
    }
    return;
  }
  ByteCursor cursor = in.cursor();
  for (std::uint64_t i = 0; i < count; ++i) cursor.take(read_string_length(cursor), what);
  in.resume(cursor);
}

void skip_metadata(HybridInput& in, int components) {
  if (!keyword_equals(in.peek_token(), "METADATA")) return;
  in.token();
  in.line();
  // Lines up to the first blank one; component names are one line each and may be blank.
  while (in.remaining() > 0) {
    const std::string_view line = in.line();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos) return;
    const std::string_view content = line.substr(first);
    if (keyword_equals(content.substr(0, 15), "COMPONENT_NAMES")) {
      for (int c = 0; c < components && in.remaining() > 0; ++c) in.line();
    } else if (keyword_equals(content.substr(0, 11), "INFORMATION")) {
      skip_metadata_information(in, content);
    }
  }
}

std::string decode_name(std::string_view encoded) {
  std::string out;
  out.reserve(encoded.size());
  for (std::size_t i = 0; i < encoded.size(); ++i) {
    if (encoded[i] == '%' && i + 2 < encoded.size() && hex_digit(encoded[i + 1]) >= 0 &&
        hex_digit(encoded[i + 2]) >= 0) {
      out += static_cast<char>(hex_digit(encoded[i + 1]) * 16 + hex_digit(encoded[i + 2]));
      i += 2;
    } else {
      out += encoded[i];
    }
  }
  return out;
}

}  // namespace strata::io::legacy
