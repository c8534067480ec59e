// libFuzzer target for the .vtu reader: any input must either read or throw strata::Error.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "io/file_buffer.hpp"
#include "io/vtu_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = std::as_bytes(std::span<const std::uint8_t>(data, size));
  try {
    const strata::mesh::Mesh mesh = strata::io::read_vtu_buffer(strata::io::FileBuffer::external(bytes, "fuzz.vtu"));
    (void)mesh.bounds();
  } catch (const strata::Error&) {
  }
  return 0;
}
