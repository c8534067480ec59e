// libFuzzer target for the Exodus II reader: any input must either read or throw
// strata::Error. The Exodus library opens files by name only, so each input is written to a
// file of this process's own first (slower than the in-memory readers' targets; a corpus of
// small files made by the io tests' writer is the place to start).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/exodus_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("strata_fuzz_exodus_" + std::to_string(getpid()) + ".e")).string();
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    const strata::mesh::Mesh mesh = strata::io::read_exodus(path);
    (void)mesh.bounds();
  } catch (const strata::Error&) {
  }
  // Again with the node and side sets (their lists, ids, elements and sides), as cells.
  try {
    strata::io::ReadOptions sets;
    sets.node_sets.emplace();
    sets.side_sets.emplace();
    (void)strata::io::exodus_sets(path);
    const strata::mesh::Mesh mesh = strata::io::read_exodus(path, sets);
    (void)mesh.bounds();
  } catch (const strata::Error&) {
  }
  return 0;
}
