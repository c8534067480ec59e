#include "parallel/distributed_png.hpp"

#include <cstring>

namespace strata::parallel {
namespace {

constexpr int kRowsTag = 3000;  // (compositing uses 1000 and up, one a round)

/// Rank r's rows: its share of the bands, [first, end).
std::pair<int, int> rows_of(int rank, int ranks, int height) {
  const int bands = (height + io::kPngBandRows - 1) / io::kPngBandRows;
  const int b0 = bands * rank / ranks, b1 = bands * (rank + 1) / ranks;
  return {std::min(height, b0 * io::kPngBandRows), std::min(height, b1 * io::kPngBandRows)};
}

/// Bands as one message: per band its raw size, Adler-32, deflated size, then its bytes.
std::vector<std::byte> pack(const std::vector<io::PngBand>& bands) {
  std::vector<std::byte> out;
  for (const io::PngBand& b : bands) {
    const std::uint64_t head[3] = {b.raw_bytes, b.adler, b.deflated.size()};
    const auto* h = reinterpret_cast<const std::byte*>(head);
    out.insert(out.end(), h, h + sizeof head);
    const auto* d = reinterpret_cast<const std::byte*>(b.deflated.data());
    out.insert(out.end(), d, d + b.deflated.size());
  }
  return out;
}

void unpack(std::span<const std::byte> bytes, std::vector<io::PngBand>& bands) {
  std::size_t at = 0;
  while (at < bytes.size()) {
    std::uint64_t head[3];
    if (bytes.size() - at < sizeof head) fail("png: a truncated band from another rank");
    std::memcpy(head, bytes.data() + at, sizeof head);
    at += sizeof head;
    if (bytes.size() - at < head[2]) fail("png: a truncated band from another rank");
    io::PngBand b;
    b.raw_bytes = head[0];
    b.adler = static_cast<std::uint32_t>(head[1]);
    const auto* d = reinterpret_cast<const std::uint8_t*>(bytes.data() + at);
    b.deflated.assign(d, d + head[2]);
    at += head[2];
    bands.push_back(std::move(b));
  }
}

}  // namespace

std::vector<std::uint8_t> encode_png_distributed(const Communicator& comm, const std::uint8_t* rgba, int width,
                                                 int height, const io::PngOptions& options) {
  if (comm.size() == 1) return io::encode_png(rgba, width, height, options);
  const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
  const std::pair<int, int> share = rows_of(comm.rank(), comm.size(), height);
  const int y0 = share.first, y1 = share.second;  // (not a structured binding: lambdas capture them below)
  // The root sends each rank its rows (every rank knows their size).
  std::vector<std::byte> mine;
  if (comm.is_root()) {
    for (int r = 1; r < comm.size(); ++r) {
      const auto [r0, r1] = rows_of(r, comm.size(), height);
      comm.send(r, kRowsTag, {reinterpret_cast<const std::byte*>(rgba) + static_cast<std::size_t>(r0) * row_bytes,
                              static_cast<std::size_t>(r1 - r0) * row_bytes});
    }
  } else {
    mine = comm.receive(0, kRowsTag);
  }
  const std::vector<std::byte> packed = collectively(comm, [&] {
    if (!comm.is_root() && mine.size() != static_cast<std::size_t>(y1 - y0) * row_bytes)
      fail("png: {} bytes of rows from the root, not {}", mine.size(), static_cast<std::size_t>(y1 - y0) * row_bytes);
    const auto* rows = comm.is_root() ? rgba : reinterpret_cast<const std::uint8_t*>(mine.data());
    return pack(io::encode_png_bands(rows, width, height, y0, y1, options));
  });
  const std::vector<std::vector<std::byte>> all = comm.gather(packed);
  return collectively(comm, [&] {
    if (!comm.is_root()) return std::vector<std::uint8_t>{};
    std::vector<io::PngBand> bands;
    for (const auto& part : all) unpack(part, bands);
    return io::join_png(bands, width, height, options);
  });
}

}  // namespace strata::parallel
