// Decoding <DataArray> values: ascii text, base64 and raw bytes, plain or zlib-compressed.
#include <algorithm>
#include <atomic>
#include <bit>
#include <charconv>
#include <cstring>
#include <limits>
#include <utility>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/ascii.hpp"
#include "io/base64.hpp"
#include "io/byte_cursor.hpp"
#include "io/owned_array.hpp"
#include "io/vtk_compression.hpp"
#include "io/vtk_xml_arrays.hpp"

namespace strata::io {
namespace {

// ---- Where errors are reported -------------------------------------------------------

std::uint64_t line_of(const FileBuffer& buffer, std::uint64_t offset) {
  const std::string_view text = buffer.text().substr(0, std::min<std::uint64_t>(offset, buffer.size()));
  return 1 + static_cast<std::uint64_t>(std::count(text.begin(), text.end(), '\n'));
}

template <class... Args>
[[noreturn]] void fail_in_text(const FileBuffer& buffer, std::uint64_t offset, fmt::format_string<Args...> format,
                               Args&&... args) {
  fail_at(SourceLocation{buffer.name(), offset, line_of(buffer, offset)}, format, std::forward<Args>(args)...);
}

template <class... Args>
[[noreturn]] void fail_in_bytes(const FileBuffer& buffer, std::uint64_t offset, fmt::format_string<Args...> format,
                                Args&&... args) {
  fail_at(SourceLocation{buffer.name(), offset, std::nullopt}, format, std::forward<Args>(args)...);
}

// ---- Ascii ---------------------------------------------------------------------------


// Parses one number at [first, last); returns the end of it, or nullptr if it is not one.
template <class T>
const char* parse_number(const char* first, const char* last, T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    if (first != last && *first == '+') ++first;
    auto [end, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range) {
      // Values beyond float's range (a denormal, say) still parse as double.
      double wide = 0;
      auto [wide_end, wide_ec] = std::from_chars(first, last, wide);
      if (wide_ec != std::errc()) return nullptr;
      value = static_cast<T>(wide);
      return wide_end;
    }
    return ec == std::errc() ? end : nullptr;
  } else {
    if (first != last && *first == '+') ++first;
    auto [end, ec] = std::from_chars(first, last, value);
    return ec == std::errc() ? end : nullptr;
  }
}

template <class T>
DataArray decode_ascii_as(const ArraySource& source, const ArrayRequest& request, const FileBuffer& buffer) {
  const char* const begin = reinterpret_cast<const char*>(source.bytes.data());
  const char* const last = begin + source.bytes.size();
  auto offset_of = [&](const char* p) { return source.file_offset + static_cast<std::uint64_t>(p - begin); };
  const auto nc = static_cast<std::uint64_t>(request.components);

  std::optional<std::uint64_t> expected;
  if (request.tuples) {
    // Every number takes at least one character and a separator: check before allocating.
    if (*request.tuples > (source.bytes.size() / 2 + 1) / nc)
      fail_in_text(buffer, source.file_offset, "{}: {} tuples of {} cannot fit in {} characters of text", request.what,
                   *request.tuples, nc, source.bytes.size());
    expected = *request.tuples * nc;
  }
  std::vector<T> values;
  values.reserve(expected.value_or(0));
  const char* p = begin;
  while (true) {
    while (p < last && is_ascii_space(*p)) ++p;
    if (p == last) break;
    if (expected && values.size() == *expected)
      fail_in_text(buffer, offset_of(p), "{}: more than the expected {} values", request.what, *expected);
    T value{};
    const char* end = parse_number(p, last, value);
    if (!end || (end < last && !is_ascii_space(*end))) {
      const char* word_end = p;
      while (word_end < last && !is_ascii_space(*word_end) && word_end - p < 40) ++word_end;
      fail_in_text(buffer, offset_of(p), "{}: expected a {} value, found '{}'", request.what, dtype_name(dtype_v<T>),
                   std::string_view(p, static_cast<std::size_t>(word_end - p)));
    }
    values.push_back(value);
    p = end;
  }
  if (expected && values.size() != *expected)
    fail_in_text(buffer, offset_of(last), "{}: {} values, expected {} (truncated?)", request.what, values.size(),
                 *expected);
  if (values.size() % nc != 0)
    fail_in_text(buffer, offset_of(last), "{}: {} values is not a whole number of {}-component tuples", request.what,
                 values.size(), nc);
  return owned_array(std::move(values), request.components);
}

DataArray decode_ascii(const ArraySource& source, const ArrayRequest& request, const FileBuffer& buffer) {
  return dispatch_dtype(request.dtype,
                        [&](auto tag) { return decode_ascii_as<decltype(tag)>(source, request, buffer); });
}

// ---- Binary payloads -----------------------------------------------------------------

// The bytes of one binary payload, raw or base64-decoded, read front to back.
class PayloadReader {
 public:
  virtual ~PayloadReader() = default;
  /// Decodes or copies the next out.size() bytes.
  virtual void read(std::span<std::byte> out, std::string_view what) = 0;
  /// The next `count` bytes in place when they are raw file bytes; nullopt for base64.
  virtual std::optional<std::span<const std::byte>> view(std::uint64_t count, std::string_view what) = 0;
  /// An upper bound on the bytes that remain.
  virtual std::uint64_t max_remaining() const = 0;
  /// Byte offset in the file of the next byte, for messages.
  virtual std::uint64_t file_offset() const = 0;
};

class RawReader final : public PayloadReader {
 public:
  RawReader(const ArraySource& source, const std::string& name)
      : cursor_(source.bytes, name, source.file_offset), base_(source.file_offset) {}
  void read(std::span<std::byte> out, std::string_view what) override {
    parallel_copy(out, cursor_.take(out.size(), what));
  }
  std::optional<std::span<const std::byte>> view(std::uint64_t count, std::string_view what) override {
    return cursor_.take(count, what);
  }
  std::uint64_t max_remaining() const override { return cursor_.remaining(); }
  std::uint64_t file_offset() const override { return base_ + cursor_.offset(); }

 private:
  ByteCursor cursor_;
  std::uint64_t base_;
};

class Base64PayloadReader final : public PayloadReader {
 public:
  Base64PayloadReader(const ArraySource& source, const std::string& name)
      : reader_(std::string_view(reinterpret_cast<const char*>(source.bytes.data()), source.bytes.size()), name,
                source.file_offset) {}
  void read(std::span<std::byte> out, std::string_view what) override { reader_.read(out, what); }
  std::optional<std::span<const std::byte>> view(std::uint64_t, std::string_view) override { return std::nullopt; }
  std::uint64_t max_remaining() const override { return reader_.max_remaining(); }
  std::uint64_t file_offset() const override { return reader_.file_offset(); }

 private:
  Base64Reader reader_;
};

bool swaps_bytes(const VtkBinaryFormat& format) {
  return format.big_endian != (std::endian::native == std::endian::big);
}

std::uint64_t read_word(PayloadReader& in, const VtkBinaryFormat& format, std::string_view what) {
  std::byte raw[8] = {};
  const auto n = static_cast<std::size_t>(format.header_bytes);
  in.read(std::span<std::byte>(raw, n), what);
  if (swaps_bytes(format)) std::reverse(raw, raw + n);
  if (n == 4) {
    std::uint32_t word;
    std::memcpy(&word, raw, 4);
    return word;
  }
  std::uint64_t word;
  std::memcpy(&word, raw, 8);
  return word;
}

VtkBlockHeader read_block_header(PayloadReader& in, const VtkBinaryFormat& format, const std::string& what,
                                 const FileBuffer& buffer) {
  const std::string header_what = what + " compression header";
  VtkBlockHeader header;
  const std::uint64_t at = in.file_offset();
  header.block_count = read_word(in, format, header_what);
  header.block_size = read_word(in, format, header_what);
  header.last_block_size = read_word(in, format, header_what);
  if (header.block_count > in.max_remaining() / static_cast<std::uint64_t>(format.header_bytes))
    fail_in_bytes(buffer, at, "{}: compression header claims {} blocks but only {} bytes remain", what,
                  header.block_count, in.max_remaining());
  header.compressed_sizes.resize(static_cast<std::size_t>(header.block_count));
  for (auto& size : header.compressed_sizes) size = read_word(in, format, header_what);
  if (auto problem = header.check(in.max_remaining())) fail_in_bytes(buffer, at, "{}: {}", what, *problem);
  return header;
}

// An owned array of `count` tuples whose bytes `fill` writes.
template <class Fill>
DataArray filled_array(DType dtype, std::uint64_t count, int components, Fill&& fill) {
  std::span<std::byte> bytes;
  DataArray out = uninitialized_array(dtype, static_cast<std::size_t>(count), components, bytes);
  fill(bytes);
  return out;
}

DataArray view_array(DType dtype, const std::byte* data, std::uint64_t count, int components,
                     const std::shared_ptr<const FileBuffer>& buffer) {
  return dispatch_dtype(dtype, [&](auto tag) {
    using T = decltype(tag);
    return DataArray(ArrayView<T>(reinterpret_cast<const T*>(data), static_cast<std::size_t>(count), components),
                     buffer);
  });
}

// Compressed Int64 ids as Int32, each block converted as it is inflated (the 8-byte array is
// never made: a .vtm of 1.25M tets saved 40 MB of fresh memory and a pass over it per read).
// Nullopt when the request does not ask for it or some id does not fit: decode them as Int64.
template <class Fail>
std::optional<DataArray> inflate_narrowed(const ArrayRequest& request, const VtkBlockHeader& blocks,
                                          std::span<const std::byte> compressed, std::uint64_t count, bool swap,
                                          Fail&& fail_block) {
  constexpr std::uint64_t kMaxScratch = std::uint64_t{1} << 20;  // (VTK writes 32 KiB blocks)
  if (!request.narrow_ids || request.dtype != DType::Int64 || request.components != 1 || swap ||
      blocks.block_size % 8 != 0 || blocks.block_size > kMaxScratch ||
      count > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
    return std::nullopt;
  std::span<std::byte> bytes;
  DataArray out = uninitialized_array(DType::Int32, static_cast<std::size_t>(count), 1, bytes);
  auto* ids = reinterpret_cast<std::int32_t*>(bytes.data());
  std::atomic<bool> fits{true};
  const auto failure = inflate_vtk_blocks(blocks, compressed, [&](std::size_t b, std::span<const std::byte> block) {
    std::int32_t* first = ids + b * (blocks.block_size / 8);
    bool ok = true;
    for (std::size_t i = 0; i < block.size() / 8; ++i) {
      std::int64_t id;
      std::memcpy(&id, block.data() + i * 8, 8);
      ok &= std::in_range<std::int32_t>(id);
      first[i] = static_cast<std::int32_t>(id);
    }
    if (!ok) fits = false;
  });
  if (failure) fail_block(*failure);
  if (!fits) return std::nullopt;
  return out;
}

DataArray decode_binary(PayloadReader& in, const ArrayRequest& request, const VtkBinaryFormat& format,
                        const std::shared_ptr<const FileBuffer>& buffer) {
  const FileBuffer& file = *buffer;
  const std::uint64_t element = dtype_size(request.dtype);
  const std::uint64_t tuple_bytes = element * static_cast<std::uint64_t>(request.components);
  const std::uint64_t header_at = in.file_offset();
  std::optional<std::uint64_t> expected;
  if (request.tuples) {
    if (*request.tuples > std::numeric_limits<std::uint64_t>::max() / tuple_bytes)
      fail_in_bytes(file, header_at, "{}: {} tuples is absurdly many", request.what, *request.tuples);
    expected = *request.tuples * tuple_bytes;
  }

  VtkBlockHeader blocks;
  std::uint64_t bytes = 0;
  if (format.compressed) {
    blocks = read_block_header(in, format, request.what, file);
    bytes = blocks.total_uncompressed();
  } else {
    bytes = read_word(in, format, request.what + " header");
  }
  if (expected && bytes != *expected)
    fail_in_bytes(file, header_at, "{}: the data holds {} bytes, but {} tuples of {} x {} need {}", request.what, bytes,
                  *request.tuples, request.components, dtype_name(request.dtype), *expected);
  if (bytes % tuple_bytes != 0)
    fail_in_bytes(file, header_at, "{}: {} bytes is not a whole number of {}-byte tuples", request.what, bytes,
                  tuple_bytes);
  const std::uint64_t count = bytes / tuple_bytes;
  const bool swap = swaps_bytes(format);
  if (request.budget) {
    if (bytes > *request.budget)
      fail_in_bytes(file, header_at, "{}: {} bytes of data is more than the file can hold ({} bytes left)",
                    request.what, bytes, *request.budget);
    *request.budget -= bytes;
  }

  if (!format.compressed) {
    if (bytes > in.max_remaining())
      fail_in_bytes(file, in.file_offset(), "{}: needs {} bytes but only {} remain (truncated or corrupt file)",
                    request.what, bytes, in.max_remaining());
    if (auto span = in.view(bytes, request.what)) {
      const bool aligned = reinterpret_cast<std::uintptr_t>(span->data()) % element == 0;
      if (!swap && aligned) return view_array(request.dtype, span->data(), count, request.components, buffer);
      return filled_array(request.dtype, count, request.components, [&](std::span<std::byte> out) {
        parallel_copy(out, *span);
        if (swap) byteswap_elements(out, element);
      });
    }
    return filled_array(request.dtype, count, request.components, [&](std::span<std::byte> out) {
      in.read(out, request.what);
      if (swap) byteswap_elements(out, element);
    });
  }

  const std::uint64_t blocks_at = in.file_offset();
  std::vector<std::byte> scratch;
  std::span<const std::byte> compressed;
  const auto span = in.view(blocks.total_compressed(), request.what);
  if (span) {
    compressed = *span;
  } else {
    scratch.resize(static_cast<std::size_t>(blocks.total_compressed()));
    in.read(scratch, request.what);
    compressed = scratch;
  }
  const auto fail_block = [&](const BlockFailure& failure) {
    // For base64 the offset within the decoded bytes maps to about 4/3 as many characters.
    const std::uint64_t at = blocks_at + (span ? failure.offset : failure.offset / 3 * 4);
    fail_in_bytes(file, at, "{}: {}", request.what, failure.message);
  };
  if (auto narrowed = inflate_narrowed(request, blocks, compressed, count, swap, fail_block)) return *narrowed;
  return filled_array(request.dtype, count, request.components, [&](std::span<std::byte> out) {
    if (auto failure = decompress_vtk_blocks(blocks, compressed, out)) fail_block(*failure);
    if (swap) byteswap_elements(out, element);
  });
}

}  // namespace

std::uint64_t read_budget(std::uint64_t file_size) { return file_size * kMaxDeflateRatio + (std::uint64_t{1} << 20); }

DataArray decode_array(const ArraySource& source, const ArrayRequest& request, const VtkBinaryFormat& format,
                       const std::shared_ptr<const FileBuffer>& buffer) {
  switch (source.kind) {
    case ArraySource::Kind::Ascii:
      return decode_ascii(source, request, *buffer);
    case ArraySource::Kind::Base64: {
      Base64PayloadReader reader(source, buffer->name());
      return decode_binary(reader, request, format, buffer);
    }
    case ArraySource::Kind::Raw:
      break;
  }
  RawReader reader(source, buffer->name());
  return decode_binary(reader, request, format, buffer);
}

}  // namespace strata::io
