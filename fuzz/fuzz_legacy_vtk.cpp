// libFuzzer target for the legacy .vtk reader: any input must either read or throw strata::Error
// (no crash, no hang, no leak, no huge allocation: the sanitizers and libFuzzer's limits
// catch those).
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "io/file_buffer.hpp"
#include "io/legacy_vtk_reader.hpp"

// One thread: the inputs are small, and waking workers for each would dominate the time.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  static strata::ThreadLimit one_thread(1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto bytes = std::as_bytes(std::span<const std::uint8_t>(data, size));
  try {
    const strata::mesh::Mesh mesh =
        strata::io::read_legacy_vtk_buffer(strata::io::FileBuffer::external(bytes, "fuzz.vtk"));
    // Touch what was read, so that a mesh the reader let through but cannot be used shows up.
    (void)mesh.bounds();
    (void)mesh.shape_counts();
    for (const auto& field : mesh.fields().all()) (void)strata::mesh::value_range(field.data, -1);
  } catch (const strata::Error&) {
  }
  return 0;
}
