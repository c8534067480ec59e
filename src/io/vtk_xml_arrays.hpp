// The values of VTK XML <DataArray> elements: decoding them from a file and encoding them
// for the writers, in every format VTK uses.
//
//  - ascii:    numbers separated by whitespace inside the element;
//  - binary:   base64 inside the element;
//  - appended: bytes (raw) or base64 in the <AppendedData> section, at an offset.
// A binary payload starts with a header of header_type words: the byte count of the data,
// or, for compressed files, VTK's zlib block header (see vtk_compression.hpp). Uncompressed
// base64 encodes header and data as one run; compressed base64 encodes them as two.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/data_array.hpp"
#include "io/file_buffer.hpp"

namespace strata::io {

/// How a file stores binary data (the <VTKFile> element's attributes).
struct VtkBinaryFormat {
  bool big_endian = false;
  int header_bytes = 4;  ///< 4 for header_type="UInt32", 8 for "UInt64"
  bool compressed = false;
};

/// Where one array's values are in the file.
struct ArraySource {
  enum class Kind { Ascii, Base64, Raw };
  Kind kind = Kind::Ascii;
  /// Ascii and Base64: the text; Raw: the bytes from the array's offset to the end of the
  /// appended section. Both view the file buffer.
  std::span<const std::byte> bytes;
  std::uint64_t file_offset = 0;  ///< of bytes[0], for messages
};

/// What the reader expects of an array.
struct ArrayRequest {
  DType dtype = DType::Float32;
  int components = 1;
  std::optional<std::uint64_t> tuples;  ///< nullopt: as many as the data holds
  std::string what;                     ///< names the array in messages ("<DataArray Name="T">")
  /// Binary bytes the file may still decode into, shared by its arrays (see read_budget).
  std::uint64_t* budget = nullptr;
  /// Ids: zlib-compressed Int64 values that all fit Int32 are decoded straight to Int32, block
  /// by block, without the Int64 array (else they come as they are: narrow_ids decides).
  bool narrow_ids = false;
};

/// What a file of `file_size` bytes can genuinely decode into: its own bytes, or deflate's
/// best ratio of them. Arrays that claim more between them overlap or lie, and decoding
/// them could exhaust memory (the same compressed block named by a thousand arrays).
std::uint64_t read_budget(std::uint64_t file_size);

/// Decodes one array. Uncompressed raw data of the native byte order whose address suits
/// the element type is returned as a view into `buffer` (zero copy), anything else is
/// copied. Throws strata::Error naming the file and byte offset on malformed data.
DataArray decode_array(const ArraySource& source, const ArrayRequest& request, const VtkBinaryFormat& format,
                       const std::shared_ptr<const FileBuffer>& buffer);

/// A binary payload ready to be written: header words and data (or compressed blocks).
struct BinaryPayload {
  std::vector<std::byte> header;
  std::vector<std::byte> body;
  std::size_t size() const { return header.size() + body.size(); }
};

/// Packs `data` and wraps it in VTK's header (compressed into zlib blocks when `compress`).
BinaryPayload make_payload(const DataArray& data, bool compress, bool header64);

/// Appends the payload as base64 the way VTK writes it.
void append_base64(const BinaryPayload& payload, bool compressed, std::string& out);

/// Appends the values as text, `per_line` numbers to a line, each line starting with
/// `indent`. Floating values are written in the shortest form that reads back exactly.
void append_ascii(const DataArray& data, std::string_view indent, std::string& out, int per_line = 6);

}  // namespace strata::io
