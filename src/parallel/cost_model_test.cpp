#include "parallel/cost_model.hpp"

#include <gtest/gtest.h>

namespace strata::parallel {
namespace cost_model_test {

FrameLoad frame(int ranks, std::int64_t triangles) {
  FrameLoad l;
  l.ranks = ranks;
  l.pixels = 1280 * 1024;
  l.active = 0.5;
  l.triangles = triangles;
  return l;
}

TEST(CostModel, OneRankCostsNothing) {
  const Prediction t = predict(frame(1, 1000000));
  EXPECT_EQ(t.binary_swap, 0);
  EXPECT_EQ(t.sort_middle, 0);
  EXPECT_EQ(choose_frame(frame(1, 10)).mode, FrameMode::SortLast);
}

TEST(CostModel, TransparentFramesOfFewTrianglesGoSortMiddleHeavyGeometryGoesSortLast) {
  // Sort-last pays for every transparent fragment; sort-middle for every triangle.
  FrameLoad light = frame(4, 40000);
  light.fragments = 4000000;
  EXPECT_EQ(choose_frame(light).mode, FrameMode::SortMiddle);
  FrameLoad heavy = light;
  heavy.triangles = 50000000;
  EXPECT_EQ(choose_frame(heavy).mode, FrameMode::SortLast);
  const FrameChoice c = choose_frame(light);
  EXPECT_NE(c.reason.find("sort-middle"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("40000 triangles"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("4000000 transparent fragments"), std::string::npos) << c.reason;
}

TEST(CostModel, OpaqueImagesOnSharedMemoryStaySortLast) {
  // What bench/parallel measured here: the band's compression outweighs the image exchange.
  EXPECT_EQ(choose_frame(frame(2, 63466)).mode, FrameMode::SortLast);
  EXPECT_EQ(choose_frame(frame(4, 63466)).mode, FrameMode::SortLast);
}

TEST(CostModel, TextureSlicesStaySortLastEvenWhenAsked) {
  FrameLoad l = frame(4, 1000);
  l.texture_slices = true;
  EXPECT_EQ(choose_frame(l).mode, FrameMode::SortLast);
  const FrameChoice forced = choose_frame(l, FrameMode::SortMiddle);
  EXPECT_EQ(forced.mode, FrameMode::SortLast);
  EXPECT_NE(forced.reason.find("texture"), std::string::npos);
}

TEST(CostModel, LatencyTermsGrowAsTheStrategiesSay) {
  // With bandwidth free, what is left is the latency: P - 1 messages for direct send,
  // log2 P for binary swap, (k - 1) log_k P for radix-k.
  NetworkModel m;
  m.bytes_per_s = 1e30;
  m.merge_pixel_s = 0;
  m.triangle_setup_s = 0;
  m.fragment_s = 0;
  const Prediction t = predict(frame(1024, 0), m, 4);
  const double gather = 1023 * m.latency_s;
  EXPECT_NEAR(t.direct_send - gather, 1023 * m.latency_s, 1e-12);
  EXPECT_NEAR(t.binary_swap - gather, 10 * m.latency_s, 1e-12);
  EXPECT_NEAR(t.radix_k - gather, 5 * 3 * m.latency_s, 1e-12);
}

TEST(CostModel, FoldingCostsNonPowersOfTwo) {
  EXPECT_GT(predict(frame(3, 0)).binary_swap, predict(frame(4, 0)).binary_swap);
}

}  // namespace cost_model_test
}  // namespace strata::parallel
