// Encoding arrays for the VTK XML writers: binary payloads, base64 and ascii text.
#include <cstring>
#include <limits>

#include <fmt/format.h>

#include "io/array_ops.hpp"
#include "io/base64.hpp"
#include "io/vtk_compression.hpp"
#include "io/vtk_xml_arrays.hpp"

namespace strata::io {
namespace {

std::vector<std::byte> header_word(std::uint64_t value, bool header64) {
  std::vector<std::byte> out(header64 ? 8 : 4);
  if (header64) {
    std::memcpy(out.data(), &value, 8);
  } else {
    if (value > std::numeric_limits<std::uint32_t>::max())
      fail("an array of {} bytes is too large for header_type UInt32 (write with header64)", value);
    const auto word = static_cast<std::uint32_t>(value);
    std::memcpy(out.data(), &word, 4);
  }
  return out;
}

// fmt prints signed and unsigned char as characters; VTK wants numbers.
template <class T>
auto printable(T value) {
  if constexpr (sizeof(T) == 1) {
    return static_cast<int>(value);
  } else {
    return value;
  }
}

}  // namespace

BinaryPayload make_payload(const DataArray& data, bool compress, bool header64) {
  std::vector<std::byte> packed = pack_array(data);
  BinaryPayload payload;
  if (!compress) {
    payload.header = header_word(packed.size(), header64);
    payload.body = std::move(packed);
    return payload;
  }
  CompressedBlocks blocks = compress_vtk_blocks(packed, header64);
  payload.header = std::move(blocks.header);
  payload.body = std::move(blocks.blocks);
  return payload;
}

void append_base64(const BinaryPayload& payload, bool compressed, std::string& out) {
  if (compressed) {
    // VTK encodes the compression header and the blocks as separate base64 runs.
    base64_append(payload.header, out);
    base64_append(payload.body, out);
    return;
  }
  out.reserve(out.size() + base64_encoded_size(payload.size()));
  Base64Encoder encoder(out);
  encoder.add(payload.header);
  encoder.add(payload.body);
  encoder.finish();
}

void append_ascii(const DataArray& data, std::string_view indent, std::string& out, int per_line) {
  data.visit([&](auto view) {
    const std::size_t values = view.size() * static_cast<std::size_t>(view.components());
    const auto nc = static_cast<std::size_t>(view.components());
    fmt::memory_buffer text;
    for (std::size_t k = 0; k < values; ++k) {
      if (k % static_cast<std::size_t>(per_line) == 0) {
        if (k > 0) text.push_back('\n');
        text.append(indent);
      } else {
        text.push_back(' ');
      }
      fmt::format_to(std::back_inserter(text), "{}", printable(view(k / nc, static_cast<int>(k % nc))));
    }
    if (values > 0) text.push_back('\n');
    out.append(text.data(), text.size());
  });
}

}  // namespace strata::io
