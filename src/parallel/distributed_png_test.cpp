#include "parallel/distributed_png.hpp"

#include <gtest/gtest.h>

#include "io/png_reader.hpp"

namespace strata::parallel {
namespace distributed_png_test {

/// A frame-like image: flat background, a gradient disc.
std::vector<std::uint8_t> image(int w, int h) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * w + x) * 4];
      const int dx = x - w / 2, dy = y - h / 2;
      const bool in = dx * dx + dy * dy < w * h / 6;
      p[0] = static_cast<std::uint8_t>(in ? x * 255 / w : 22);
      p[1] = static_cast<std::uint8_t>(in ? y * 255 / h : 26);
      p[2] = static_cast<std::uint8_t>(in ? (x ^ y) : 36);
      p[3] = 255;
    }
  return rgba;
}

TEST(DistributedPng, EveryRankEncodesItsBandsAndTheRootGetsTheSameBytes) {
  const auto comm = Communicator::world();
  // 200 rows: three whole bands and a part; 64 rows: one band, so most ranks have none.
  for (const auto& [w, h] : {std::pair{97, 200}, std::pair{50, 64}, std::pair{33, 1}}) {
    const std::vector<std::uint8_t> rgba = image(w, h);
    const std::vector<std::uint8_t> png = encode_png_distributed(comm, comm.is_root() ? rgba.data() : nullptr, w, h);
    if (!comm.is_root()) {
      EXPECT_TRUE(png.empty());
      continue;
    }
    EXPECT_EQ(png, io::encode_png(rgba.data(), w, h)) << w << "x" << h << " on " << comm.size() << " ranks";
    const io::RgbaImage back = io::decode_png(png.data(), png.size());
    EXPECT_EQ(back.rgba, rgba);
  }
}

TEST(DistributedPng, AnEmptyImageIsAnErrorOnEveryRank) {
  const auto comm = Communicator::world();
  EXPECT_THROW(encode_png_distributed(comm, nullptr, 0, 0), Error);
  EXPECT_EQ(comm.sum(std::int64_t{1}), comm.size());  // and the ranks still talk
}

}  // namespace distributed_png_test
}  // namespace strata::parallel
