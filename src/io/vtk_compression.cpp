#include "io/vtk_compression.hpp"

#include <libdeflate.h>
#include <zlib.h>

#include <atomic>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/parallel.hpp"

namespace strata::io {
namespace {

template <class Word>
void put_words(std::vector<std::byte>& out, std::span<const std::uint64_t> words) {
  out.resize(words.size() * sizeof(Word));
  for (std::size_t i = 0; i < words.size(); ++i) {
    const auto w = static_cast<Word>(words[i]);
    std::memcpy(out.data() + i * sizeof(Word), &w, sizeof(Word));
  }
}

// One libdeflate decompressor per thread (it holds about 32 KiB of tables; made once).
struct DecompressorFree {
  void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
};

libdeflate_decompressor* thread_decompressor() {
  thread_local std::unique_ptr<libdeflate_decompressor, DecompressorFree> decompressor(libdeflate_alloc_decompressor());
  if (!decompressor) throw std::bad_alloc();
  return decompressor.get();
}

const char* inflate_error(libdeflate_result result) {
  switch (result) {
    case LIBDEFLATE_BAD_DATA:
      return "zlib error: invalid or corrupt data";
    case LIBDEFLATE_INSUFFICIENT_SPACE:
      return "inflates to more bytes than stated";
    default:
      return "zlib error";
  }
}

}  // namespace

std::uint64_t VtkBlockHeader::total_uncompressed() const {
  if (block_count == 0) return 0;
  return (block_count - 1) * block_size + uncompressed_size(block_count - 1);
}

std::uint64_t VtkBlockHeader::total_compressed() const {
  std::uint64_t total = 0;
  for (auto size : compressed_sizes) total += size;
  return total;
}

std::optional<std::string> VtkBlockHeader::check(std::uint64_t available) const {
  if (block_count == 0) return std::nullopt;
  if (block_size == 0 || block_size > kMaxVtkBlockSize)
    return fmt::format("compression header claims blocks of {} bytes (must be 1 to {})", block_size, kMaxVtkBlockSize);
  if (last_block_size > block_size)
    return fmt::format("compression header's last block ({} bytes) is larger than its block size ({})", last_block_size,
                       block_size);
  if (compressed_sizes.size() != block_count) return "compression header lists the wrong number of blocks";
  std::uint64_t compressed = 0;
  for (std::uint64_t i = 0; i < block_count; ++i) {
    const std::uint64_t size = compressed_sizes[i];
    if (size > available - compressed)
      return fmt::format("compressed block {} of {} ({} bytes) runs past the end of the data ({} bytes remain)", i,
                         block_count, size, available - compressed);
    if (uncompressed_size(i) > size * kMaxDeflateRatio + 64)
      return fmt::format("compressed block {} claims to inflate from {} to {} bytes, more than zlib can", i, size,
                         uncompressed_size(i));
    compressed += size;
  }
  return std::nullopt;
}

CompressedBlocks compress_vtk_blocks(std::span<const std::byte> data, bool header64, int level) {
  const std::size_t block_count = (data.size() + kVtkBlockSize - 1) / kVtkBlockSize;
  std::vector<std::vector<std::byte>> blocks(block_count);
  std::atomic<bool> failed{false};
  for_each(
      IndexRange{0, block_count},
      [&](std::size_t b) {
        const auto input = data.subspan(b * kVtkBlockSize, std::min(kVtkBlockSize, data.size() - b * kVtkBlockSize));
        uLongf size = compressBound(static_cast<uLong>(input.size()));
        blocks[b].resize(size);
        if (compress2(reinterpret_cast<Bytef*>(blocks[b].data()), &size, reinterpret_cast<const Bytef*>(input.data()),
                      static_cast<uLong>(input.size()), level) != Z_OK)
          failed = true;
        blocks[b].resize(size);
      },
      4);
  if (failed) fail("zlib compression failed");

  std::vector<std::uint64_t> words = {block_count, kVtkBlockSize, data.size() % kVtkBlockSize};
  std::size_t total = 0;
  for (const auto& block : blocks) {
    words.push_back(block.size());
    total += block.size();
  }
  CompressedBlocks out;
  if (header64) {
    put_words<std::uint64_t>(out.header, words);
  } else {
    put_words<std::uint32_t>(out.header, words);
  }
  out.blocks.resize(total);
  std::size_t at = 0;
  for (const auto& block : blocks) {
    std::memcpy(out.blocks.data() + at, block.data(), block.size());
    at += block.size();
  }
  return out;
}

namespace {

// Inflates every block in parallel: block b into target(b) (its uncompressed size), then
// done(b, the inflated bytes). The lowest failing block is the one reported.
template <class Target, class Done>
std::optional<BlockFailure> inflate_blocks(const VtkBlockHeader& header, std::span<const std::byte> compressed,
                                           Target&& target, Done&& done) {
  const auto count = static_cast<std::size_t>(header.block_count);
  std::vector<std::uint64_t> starts(count + 1, 0);
  for (std::size_t b = 0; b < count; ++b) starts[b + 1] = starts[b] + header.compressed_sizes[b];

  std::atomic<std::size_t> first_bad{count};
  std::mutex mutex;
  std::string reason;
  for_each(
      IndexRange{0, count},
      [&](std::size_t b) {
        // libdeflate, not zlib: each block's inflated size is known, so the whole-buffer
        // inflater applies, 2-3x faster than zlib's streaming one (docs/PERFORMANCE.md).
        const std::uint64_t expected = header.uncompressed_size(b);
        std::byte* const out = target(b);
        std::size_t produced = 0;
        const libdeflate_result result =
            libdeflate_zlib_decompress(thread_decompressor(), compressed.data() + starts[b],
                                       static_cast<std::size_t>(header.compressed_sizes[b]), out,
                                       static_cast<std::size_t>(expected), &produced);
        if (result == LIBDEFLATE_SUCCESS && produced == expected) {
          done(b, std::span<const std::byte>(out, produced));
          return;
        }
        const std::string why = result != LIBDEFLATE_SUCCESS ? std::string(inflate_error(result))
                                                             : fmt::format("inflates to {} bytes, expected {}", produced, expected);
        std::lock_guard lock(mutex);
        if (b < first_bad) {
          first_bad = b;
          reason = why;
        }
      },
      1);
  if (first_bad == count) return std::nullopt;
  const std::size_t b = first_bad;
  return BlockFailure{b, starts[b], fmt::format("compressed block {} of {}: {}", b, count, reason)};
}

}  // namespace

std::optional<BlockFailure> decompress_vtk_blocks(const VtkBlockHeader& header, std::span<const std::byte> compressed,
                                                  std::span<std::byte> out) {
  return inflate_blocks(
      header, compressed, [&](std::size_t b) { return out.data() + b * header.block_size; },
      [](std::size_t, std::span<const std::byte>) {});
}

std::optional<BlockFailure> inflate_vtk_blocks(const VtkBlockHeader& header, std::span<const std::byte> compressed,
                                               FunctionRef<void(std::size_t, std::span<const std::byte>)> consume) {
  return inflate_blocks(
      header, compressed,
      [&](std::size_t) {
        thread_local std::vector<std::byte> scratch;  // (blocks are at most kMaxVtkBlockSize: checked)
        if (scratch.size() < header.block_size) scratch.resize(static_cast<std::size_t>(header.block_size));
        return scratch.data();
      },
      [&](std::size_t b, std::span<const std::byte> bytes) { consume(b, bytes); });
}

}  // namespace strata::io
