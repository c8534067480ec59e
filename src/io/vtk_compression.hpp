// VTK's zlib block layout ("vtkZLibDataCompressor") for binary XML arrays.
//
// The uncompressed bytes are cut into blocks of kVtkBlockSize bytes (the last one may be
// shorter) and each block is deflated on its own, which lets both sides work on blocks in
// parallel. The header before the blocks is a list of header_type words:
//   [block count, block size, size of the last block (0 when it is full), compressed size of each block].
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/function_ref.hpp"

namespace strata::io {

inline constexpr std::size_t kVtkBlockSize = 32768;
/// The largest block a reader accepts: a header claiming more is treated as corrupt.
inline constexpr std::uint64_t kMaxVtkBlockSize = std::uint64_t{1} << 30;
/// Deflate cannot expand data by more than about 1032:1, so a block claiming more than this
/// per compressed byte (plus some slack) cannot be genuine.
inline constexpr std::uint64_t kMaxDeflateRatio = 1032;

/// The words of a compression header.
struct VtkBlockHeader {
  std::uint64_t block_count = 0;
  std::uint64_t block_size = 0;
  std::uint64_t last_block_size = 0;  ///< as stored: 0 means the last block is full
  std::vector<std::uint64_t> compressed_sizes;

  /// Uncompressed size of block `i`.
  std::uint64_t uncompressed_size(std::uint64_t i) const {
    return i + 1 == block_count && last_block_size != 0 ? last_block_size : block_size;
  }
  std::uint64_t total_uncompressed() const;
  std::uint64_t total_compressed() const;
  /// Why these words cannot describe genuine zlib blocks in `available` bytes, or nullopt
  /// when they can. Bounds every size before anything is allocated.
  std::optional<std::string> check(std::uint64_t available) const;
};

/// Compressed data: the header words (encoded in header_type) and the blocks back to back.
struct CompressedBlocks {
  std::vector<std::byte> header;
  std::vector<std::byte> blocks;
};

/// Deflates `data` in VTK's layout; header words are UInt64 when `header64`, else UInt32.
CompressedBlocks compress_vtk_blocks(std::span<const std::byte> data, bool header64, int level = 5);

/// A block that failed to inflate: which one, its byte offset within the compressed data, why.
struct BlockFailure {
  std::uint64_t block = 0;
  std::uint64_t offset = 0;
  std::string message;
};

/// Inflates `compressed` (the blocks described by `header`) into `out`, whose size must be
/// header.total_uncompressed(). Each block must inflate to exactly its stated size.
std::optional<BlockFailure> decompress_vtk_blocks(const VtkBlockHeader& header, std::span<const std::byte> compressed,
                                                  std::span<std::byte> out);

/// Like decompress_vtk_blocks, but each block is inflated into a scratch buffer of its thread
/// and handed to `consume(block, bytes)` (in parallel, in any order), for a reader that
/// converts the values as they come instead of keeping the inflated array.
std::optional<BlockFailure> inflate_vtk_blocks(const VtkBlockHeader& header, std::span<const std::byte> compressed,
                                               FunctionRef<void(std::size_t, std::span<const std::byte>)> consume);

}  // namespace strata::io
