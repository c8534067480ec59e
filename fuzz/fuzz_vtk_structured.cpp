// libFuzzer target for the structured VTK XML readers (.vti, .vts, .vtr): any input must
// either read or throw strata::Error. Each input is tried as all three datasets (a wrong
// type is refused by the XML header at once).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "io/file_buffer.hpp"
#include "io/vtk_structured_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using strata::io::StructuredKind;
  const auto bytes = std::as_bytes(std::span<const std::uint8_t>(data, size));
  for (const StructuredKind kind : {StructuredKind::Image, StructuredKind::Curvilinear, StructuredKind::Rectilinear}) {
    try {
      const strata::mesh::Mesh mesh =
          strata::io::read_structured_buffer(strata::io::FileBuffer::external(bytes, "fuzz.vti"), kind);
      (void)mesh.bounds();
    } catch (const strata::Error&) {
    }
  }
  return 0;
}
