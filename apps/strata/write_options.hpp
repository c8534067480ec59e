// The output options shared by commands that write meshes.
#pragma once

#include <cstdint>
#include <filesystem>

#include <CLI/CLI.hpp>

#include "io/pvtu.hpp"
#include "io/vtu_writer.hpp"

namespace strata::cli {

struct WriteOptions {
  std::string encoding = "appended";
  bool compress = false;
  bool header32 = false;

  io::VtuWriteOptions resolve() const {
    io::VtuWriteOptions o;
    o.encoding = encoding == "ascii"    ? io::VtuWriteOptions::Encoding::Ascii
                 : encoding == "binary" ? io::VtuWriteOptions::Encoding::Binary
                                        : io::VtuWriteOptions::Encoding::Appended;
    o.compress = compress;
    o.header64 = !header32;
    return o;
  }
};

inline void add_write_options(CLI::App* cmd, WriteOptions& o) {
  cmd->add_option("--encoding", o.encoding, "VTK XML data encoding: ascii, binary (base64) or appended (raw)")
      ->check(CLI::IsMember({"ascii", "binary", "appended"}))
      ->capture_default_str();
  cmd->add_flag("--compress", o.compress, "zlib-compress binary and appended arrays");
  cmd->add_flag("--header32", o.header32, "UInt32 block headers instead of UInt64");
}

/// The bytes a mesh file written at `path` takes: a .pvtu's index and all its pieces.
inline std::uintmax_t written_bytes(const std::string& path) {
  std::uintmax_t bytes = std::filesystem::file_size(path);
  if (path.ends_with(".pvtu"))
    for (const io::PvtuPiece& piece : io::read_pvtu_index(path).pieces) bytes += std::filesystem::file_size(piece.path);
  return bytes;
}

}  // namespace strata::cli
