// Sort-last compositing at whatever rank count the test runs with (1 without MPI, 2..5 under
// mpiexec): synthetic images against a serial merge of every rank's image, recomputed
// locally from its seed, and real renders split by triangles against the one-rank render.
#include "parallel/composite.hpp"

#include <random>

#include <gtest/gtest.h>

#include "filters/boundary.hpp"
#include "mesh/generate.hpp"
#include "parallel/composite_schedule.hpp"
#include "parallel/rle.hpp"
#include "parallel/transparent_composite.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace strata::parallel {
namespace composite_test {

using render::Framebuffer;
using render::Rgba8;

constexpr Rgba8 kBackground{82, 87, 110, 255};

/// Rank r's synthetic image for test variant v: empty, one rectangle, an overlapping
/// rectangle, or noise over the whole image (~40% active); depths and colours from small
/// sets, so that equal depths with different colours occur.
Framebuffer synthetic(int width, int height, int rank, int variant) {
  Framebuffer fb(width, height);
  fb.clear(kBackground);
  std::mt19937 rng(static_cast<unsigned>(1000 * variant + rank));
  const int kind = (rank + variant) % 4;
  if (kind == 0) return fb;  // nothing drawn
  PixelRect r{0, 0, width, height};
  if (kind == 1) {  // a small rectangle of its own, disjoint from the other ranks' when they are few
    const int band = std::max(1, height / 6);
    r = {rank * 7 % width, (rank * band) % height, std::min(width, rank * 7 % width + width / 3),
         std::min(height, (rank * band) % height + band)};
  } else if (kind == 2) {  // a big rectangle that overlaps everyone's
    r = {width / 5, height / 4, width - width / 6, height - height / 5};
  }
  std::uniform_int_distribution<int> coin(0, 9), level(0, 15), shade(0, 3);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      if (kind == 3 && coin(rng) >= 4) continue;
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      fb.depth()[i] = static_cast<float>(level(rng)) / 16.0f;
      const auto c = static_cast<std::uint8_t>(60 * shade(rng));
      const std::uint8_t rgba[4] = {c, static_cast<std::uint8_t>(255 - c), static_cast<std::uint8_t>(rank * 40), 255};
      std::memcpy(fb.color() + 4 * i, rgba, 4);
    }
  return fb;
}

/// The serial reference: every image merged by the rule, in rank order.
Framebuffer serial_merge(const std::vector<Framebuffer>& images) {
  Framebuffer out = images.front();
  for (std::size_t k = 1; k < images.size(); ++k) decode_into(encode_rect(images[k], whole(images[k]), false), out);
  return out;
}

/// Pixels of `rect` that differ between a and b.
std::size_t differences(const Framebuffer& a, const Framebuffer& b, const PixelRect& rect) {
  std::size_t n = 0;
  for (int y = rect.y0; y < rect.y1; ++y)
    for (int x = rect.x0; x < rect.x1; ++x)
      n += !(a.pixel(x, y) == b.pixel(x, y)) || a.depth_at(x, y) != b.depth_at(x, y);
  return n;
}

std::vector<CompositeOptions> all_options() {
  std::vector<CompositeOptions> out;
  for (bool rle : {true, false})
    for (bool gather : {true, false}) {
      out.push_back({CompositeStrategy::DirectSend, 4, rle, gather});
      out.push_back({CompositeStrategy::BinarySwap, 4, rle, gather});
      for (int k : {2, 3, 4, 8}) out.push_back({CompositeStrategy::RadixK, k, rle, gather});
    }
  return out;
}

std::string describe(const CompositeOptions& o) {
  return fmt::format("{} k={} rle={} gather={}", to_string(o.strategy), o.radix_k, o.rle, o.gather);
}

TEST(CompositePieces, ActiveRectAndRleRoundTrip) {
  Framebuffer fb = synthetic(41, 23, 2, 3);
  const PixelRect a = active_rect(fb);
  for (int y = 0; y < fb.height(); ++y)
    for (int x = 0; x < fb.width(); ++x)
      if (fb.depth_at(x, y) < 1) {
        EXPECT_TRUE(a.contains(x, y));
      }
  Framebuffer empty(41, 23);
  empty.clear(kBackground);
  EXPECT_TRUE(active_rect(empty).empty());
  for (bool rle : {true, false}) {
    Framebuffer into(41, 23);
    into.clear(kBackground);
    const auto bytes = encode_rect(fb, a, rle);
    EXPECT_LE(bytes.size(), max_encoded_bytes(a, rle));
    EXPECT_EQ(decode_into(bytes, into), a);
    EXPECT_EQ(differences(into, fb, whole(fb)), 0u) << "rle " << rle;
  }
  EXPECT_EQ(radix_factors(12, 4), (std::vector<int>{3, 4}));
  EXPECT_EQ(radix_factors(8, 4), (std::vector<int>{4, 2}));
  EXPECT_EQ(radix_factors(5, 4), (std::vector<int>{5}));
  EXPECT_TRUE(radix_factors(1, 4).empty());
}

TEST(CompositeSchedule, RegionsTileTheImageAtManyRankCounts) {
  for (int p = 1; p <= 40; ++p)
    for (const CompositeOptions& o : all_options()) {
      const auto regions = composite_regions(p, 64, 50, o);
      ASSERT_EQ(static_cast<int>(regions.size()), p);
      std::vector<int> cover(64 * 50, 0);
      for (const PixelRect& r : regions)
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x) ++cover[static_cast<std::size_t>(y) * 64 + x];
      for (int c : cover) ASSERT_EQ(c, 1) << p << " ranks, " << describe(o);
    }
}

TEST(Composite, SyntheticImagesEqualTheSerialMerge) {
  const auto comm = Communicator::world();
  const int p = comm.size(), w = 97, h = 61;
  for (int variant = 0; variant < 4; ++variant) {
    std::vector<Framebuffer> all;
    for (int r = 0; r < p; ++r) all.push_back(synthetic(w, h, r, variant));
    const Framebuffer want = serial_merge(all);
    for (const CompositeOptions& o : all_options()) {
      Framebuffer image = all[static_cast<std::size_t>(comm.rank())];
      CompositeStats stats;
      const PixelRect region = composite(comm, image, o, &stats);
      const std::string what = fmt::format("variant {}, {} ranks, {}", variant, p, describe(o));
      if (o.gather) {
        EXPECT_EQ(region, comm.is_root() ? whole(image) : PixelRect{}) << what;
        if (comm.is_root()) {
          EXPECT_EQ(differences(image, want, whole(image)), 0u) << what;
        }
      } else {
        EXPECT_EQ(region, composite_regions(p, w, h, o)[static_cast<std::size_t>(comm.rank())]) << what;
        EXPECT_EQ(differences(image, want, region), 0u) << what;
        // The regions the ranks hold tile the image.
        const auto regions = comm.gather(std::as_bytes(std::span(&region, 1)));
        if (comm.is_root()) {
          std::size_t area = 0;
          std::vector<PixelRect> rs;
          for (const auto& bytes : regions) rs.push_back(from_bytes<PixelRect>(bytes).at(0));
          for (std::size_t a = 0; a < rs.size(); ++a) {
            area += rs[a].area();
            for (std::size_t b = a + 1; b < rs.size(); ++b) EXPECT_TRUE(intersect(rs[a], rs[b]).empty()) << what;
          }
          EXPECT_EQ(area, static_cast<std::size_t>(w) * h) << what;
        }
      }
      if (p == 1) {
        EXPECT_EQ(stats.messages, 0u);
      }
    }
  }
}

TEST(Composite, DirectSendSkipsDisjointRectangles) {
  const auto comm = Communicator::world();
  if (comm.size() < 2) GTEST_SKIP() << "needs 2 ranks";
  // Each rank draws only inside its own band: nothing needs to travel before the gather.
  const int w = 64, h = 40 * comm.size();
  Framebuffer image(w, h);
  image.clear(kBackground);
  const CompositeOptions o{CompositeStrategy::DirectSend, 4, true, false};
  const PixelRect mine = composite_regions(comm.size(), w, h, o)[static_cast<std::size_t>(comm.rank())];
  for (int y = mine.y0 + 1; y < mine.y1 - 1; ++y)
    for (int x = 3; x < 20; ++x) image.depth()[static_cast<std::size_t>(y) * w + x] = 0.5f;
  CompositeStats stats;
  composite(comm, image, o, &stats);
  EXPECT_EQ(stats.messages, 0u);
  EXPECT_EQ(stats.skipped, static_cast<std::size_t>(comm.size() - 1));
}

TEST(Composite, ImagesOfDifferentSizesFailOnEveryRank) {
  const auto comm = Communicator::world();
  if (comm.size() < 2) GTEST_SKIP() << "needs 2 ranks";
  Framebuffer image(32, comm.rank() == comm.size() - 1 ? 20 : 24);
  image.clear(kBackground);
  EXPECT_THROW(composite(comm, image, {}), Error);
  EXPECT_EQ(comm.sum(std::int64_t{1}), comm.size());  // and the ranks still talk
}

// ---- real renders ------------------------------------------------------------------------

/// Every `step`-th triangle of a triangle mesh from `first`, with all its points and point
/// fields (so the normals are the whole mesh's): a non-convex piece.
mesh::Mesh every_nth_triangle(const mesh::Mesh& m, int first, int step) {
  const auto& u = std::get<mesh::UnstructuredMesh>(m.geometry());
  const auto ids = u.connectivity().to_vector<std::int32_t>();
  std::vector<std::int32_t> mine;
  for (std::size_t t = static_cast<std::size_t>(first); 3 * t < ids.size(); t += static_cast<std::size_t>(step))
    mine.insert(mine.end(), ids.begin() + 3 * t, ids.begin() + 3 * t + 3);
  mesh::Mesh out(mesh::UnstructuredMesh(u.points(), mesh::CellShape::Triangle, DataArray::owned(std::move(mine))));
  for (const mesh::Field& f : m.fields().all())
    if (f.association == mesh::Association::Point) out.add_field(f);
  return out;
}

struct Shapes {
  std::vector<mesh::Mesh> meshes;
  std::vector<Rgba8> colors;
  std::vector<float> opacity;
};

/// Three spheres and the boundary of a box (filters::boundary, with normals), or, with
/// `transparent`, nested spheres at opacity 0.4 around an opaque core and the box.
Shapes shapes(bool transparent) {
  Shapes s;
  mesh::BoxOptions box;
  box.n = 3;
  mesh::Mesh cube = filters::boundary(mesh::generate_box(box));
  if (!transparent) {
    s.meshes = {render::testing::uv_sphere(0.3, 24, 32, {0.2, 0.3, 0.5}),
                render::testing::uv_sphere(0.25, 20, 28, {0.7, 0.6, 0.4}),
                render::testing::uv_sphere(0.35, 24, 32, {0.5, 0.5, 0.9}), std::move(cube)};
    s.colors = {{230, 80, 60, 255}, {60, 200, 90, 255}, {70, 90, 230, 255}, {200, 200, 200, 255}};
    s.opacity = {1, 1, 1, 1};
  } else {
    // An opaque core inside two spheres and the cube, all three at opacity 0.4 (up to six
    // layers a pixel, within the default K = 8), and an opaque sphere outside in front of part.
    s.meshes = {render::testing::uv_sphere(0.2, 20, 28, {0.5, 0.5, 0.5}),
                render::testing::uv_sphere(0.32, 24, 32, {0.5, 0.5, 0.5}),
                render::testing::uv_sphere(0.45, 28, 36, {0.5, 0.5, 0.5}), std::move(cube),
                render::testing::uv_sphere(0.25, 20, 28, {1.2, 0.9, 1.0})};
    s.colors = {{230, 80, 60, 255}, {60, 200, 90, 255}, {70, 90, 230, 255}, {200, 200, 200, 255}, {220, 200, 40, 255}};
    s.opacity = {1, 0.4f, 0.4f, 0.4f, 1};
  }
  return s;
}

render::Scene scene_of(const Shapes& s, int first, int step) {
  render::Scene scene;
  for (std::size_t k = 0; k < s.meshes.size(); ++k) {
    render::Drawable d;
    d.mesh = every_nth_triangle(s.meshes[k], first, step);
    d.color = s.colors[k];
    d.opacity = s.opacity[k];
    scene.add(std::move(d));
  }
  return scene;
}

render::Camera camera_for(const Shapes& s, int w, int h) {
  render::Camera c;
  c.position = {2.2, 1.4, 2.6};
  c.focal_point = {0.5, 0.5, 0.5};
  c.view_up = {0, 1, 0};
  return render::fit_camera(scene_of(s, 0, 1), w, h, c);
}

TEST(Composite, SplitRenderEqualsTheOneRankRender) {
  const auto comm = Communicator::world();
  const int p = comm.size(), w = 160, h = 120;
  const Shapes s = shapes(false);
  const render::Camera camera = camera_for(s, w, h);
  const render::RenderOptions ro{.width = w, .height = h};
  const Framebuffer want = render::Renderer().render(scene_of(s, 0, 1), camera, ro);
  ASSERT_GT(want.count_not(ro.background), 1000u);
  // Every p-th triangle per rank; then again with the last rank owning nothing (when there
  // are two or more) and the others sharing its triangles.
  for (bool idle_last : {false, true}) {
    if (idle_last && p < 2) continue;
    const int sharing = idle_last ? p - 1 : p;
    const bool idle = comm.rank() >= sharing;
    const Framebuffer mine =
        render::Renderer().render(scene_of(s, idle ? 1 << 30 : comm.rank(), idle ? 1 : sharing), camera, ro);
    if (idle) {
      EXPECT_TRUE(active_rect(mine).empty());
    }
    for (const CompositeOptions& o : all_options()) {
      if (!o.gather) continue;
      Framebuffer image = mine;
      composite(comm, image, o);
      if (comm.is_root()) {
        EXPECT_EQ(differences(image, want, whole(image)), 0u)
            << p << " ranks, " << describe(o) << ", idle last " << idle_last;
      }
    }
  }
}

/// The largest difference of any colour channel between a and b, and the pixels that differ.
std::pair<int, std::size_t> color_difference(const Framebuffer& a, const Framebuffer& b) {
  int most = 0;
  std::size_t pixels = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.color()[4 * i + c]) - int(b.color()[4 * i + c])));
    most = std::max(most, d);
    pixels += d > 0;
  }
  return {most, pixels};
}

/// Transparent nested surfaces split by triangles: equal to the one-rank render while no pixel
/// holds more than K fragments (K = 8: exact). With K = 3, below the six layers, both keep the
/// K nearest; measured exact too at 1-5 ranks (no ties in depth here), asserted within the
/// bound of what the dropped layers can change.
TEST(Composite, TransparentSplitRenderEqualsTheOneRankRender) {
  const auto comm = Communicator::world();
  const int p = comm.size(), w = 160, h = 120;
  const Shapes s = shapes(true);
  const render::Camera camera = camera_for(s, w, h);
  for (int layers : {8, 3}) {
    render::RenderOptions ro{.width = w, .height = h};
    ro.transparent_layers = layers;
    render::RenderStats serial_stats;
    const Framebuffer want = render::Renderer().render(scene_of(s, 0, 1), camera, ro, &serial_stats);
    ASSERT_GT(serial_stats.transparent_fragments, 5000u);
    render::TransparentFragments fragments;
    ro.transparent_out = &fragments;
    const Framebuffer mine = render::Renderer().render(scene_of(s, comm.rank(), p), camera, ro);
    for (const CompositeOptions& o : all_options()) {
      Framebuffer image = mine;
      CompositeStats stats;
      const PixelRect region = composite_transparent(comm, image, fragments, o, layers, &stats);
      if (!o.gather) {  // each rank's finished band
        std::size_t bad = 0;
        for (int y = region.y0; y < region.y1; ++y)
          for (int x = region.x0; x < region.x1; ++x) bad += !(image.pixel(x, y) == want.pixel(x, y));
        EXPECT_EQ(bad, 0u) << "K=" << layers << ", " << p << " ranks, " << describe(o) << ", rank " << comm.rank();
        continue;
      }
      const std::size_t dropped =
          static_cast<std::size_t>(comm.sum(static_cast<std::int64_t>(stats.fragments_dropped)));
      if (!comm.is_root()) continue;
      const auto [most, pixels] = color_difference(image, want);
      const std::string what =
          fmt::format("K={}, {} ranks, {}: {} pixels differ, by up to {}", layers, p, describe(o), pixels, most);
      if (layers == 8) {
        EXPECT_EQ(serial_stats.transparent_dropped, 0u);
        EXPECT_EQ(dropped, 0u);
        EXPECT_EQ(pixels, 0u) << what;
      } else {
        // Overflow: the same K nearest layers unless tied in depth; anything dropped lies
        // behind K layers of opacity 0.4, so it moves a pixel by at most 0.6^3 of full scale.
        EXPECT_GT(serial_stats.transparent_dropped, 0u);
        EXPECT_LE(most, 56) << what;
        if (o.strategy == CompositeStrategy::BinarySwap && o.rle) std::printf("[ measured ] %s\n", what.c_str());
      }
    }
  }
}

}  // namespace composite_test
}  // namespace strata::parallel
