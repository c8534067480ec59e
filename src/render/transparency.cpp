#include "render/transparency.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <tbb/enumerable_thread_specific.h>

#include "render/shading.hpp"

namespace strata::render {
namespace {

}  // namespace

void composite_fragments(const ShadedFragment* s, int n, const float* opacity, std::uint8_t* under) {
  float acc[3] = {0, 0, 0};
  float t = 1;  // transmittance of the layers so far
  for (int j = 0; j < n; ++j) {
    const float a = opacity[s[j].drawable];
    for (int c = 0; c < 3; ++c) acc[c] += t * a * static_cast<float>((s[j].rgba >> (8 * c)) & 0xffu);
    t *= 1 - a;
  }
  for (int c = 0; c < 3; ++c) {
    const float v = acc[c] + t * static_cast<float>(under[c]);
    under[c] = static_cast<std::uint8_t>(std::min(255.0f, v + 0.5f));
  }
  under[3] = 255;
}

KBuffer::KBuffer(int layers)
    : layers_(layers),
      slots_(static_cast<std::size_t>(kTileSize) * kTileSize * layers),
      count_(static_cast<std::size_t>(kTileSize) * kTileSize, 0) {}

void KBuffer::clear() { std::fill(count_.begin(), count_.end(), std::uint8_t{0}); }

std::size_t KBuffer::kept() const {
  std::size_t n = 0;
  for (std::uint8_t c : count_) n += c;
  return n;
}

std::size_t KBuffer::bytes(int layers) {
  return static_cast<std::size_t>(kTileSize) * kTileSize * (sizeof(Fragment) * layers + 1);
}

struct TransparentPass::PerThread {
  KBuffer fragments{1};
  TileBuffer scratch;  // the opaque rasterizer's own depth test, unused here
  std::vector<ShadedFragment> shaded;
  std::size_t kept = 0, dropped = 0;
};

struct TransparentPass::Captured {
  std::vector<std::uint32_t> pixel;  ///< image pixel index, ascending
  std::vector<std::uint8_t> count;   ///< its fragments
  std::vector<ShadedFragment> fragments;
};

struct TransparentPass::Threads {
  tbb::enumerable_thread_specific<PerThread> local;
};

TransparentPass::TransparentPass() : threads_(std::make_unique<Threads>()) {}
TransparentPass::~TransparentPass() = default;

TransparentPass::PerThread& TransparentPass::local() {
  PerThread& p = threads_->local.local();
  if (p.fragments.layers() != layers_) p.fragments = KBuffer(layers_);
  return p;
}

void TransparentPass::begin_frame(const std::vector<FrameDrawable>& draws, const FrameTransform& frame,
                                  const TileGrid& grid, int layers, bool capture) {
  layers_ = layers;
  binner_.build(draws, frame, grid);
  opacity_.resize(draws.size());
  for (std::size_t k = 0; k < draws.size(); ++k) opacity_[k] = draws[k].prepared->source.opacity;
  capture_ = capture;
  if (capture) {
    captured_.resize(static_cast<std::size_t>(grid.count()));
    for (Captured& c : captured_) {
      c.pixel.clear();
      c.count.clear();
      c.fragments.clear();
    }
  }
  for (PerThread& p : threads_->local) p.kept = p.dropped = 0;
}

void TransparentPass::composite_tile(int tile, const TileGrid& grid, const std::vector<FrameDrawable>& draws,
                                     const RasterSettings& opaque_settings, const TileBuffer& opaque,
                                     const FrameTransform& frame, Framebuffer& target) {
  if (binner_.tile_begin(tile) == binner_.tile_begin(tile + 1)) return;
  PerThread& p = local();
  KBuffer& kb = p.fragments;
  kb.clear();
  const std::size_t dropped_before = kb.dropped();
  const int x0 = opaque.x0, y0 = opaque.y0;
  const FragmentLists lists{&kb, &opaque, &binner_.explicit_triangles()};
  rasterize_tile(tile, grid, binner_, draws, opaque_settings, p.scratch, lists);

  std::vector<ShadedFragment>& shaded = p.shaded;
  Captured* captured = capture_ ? &captured_[static_cast<std::size_t>(tile)] : nullptr;
  shaded.resize(static_cast<std::size_t>(kb.layers()));
  const int width = target.width();
  for (int y = 0; y < opaque.height; ++y) {
    std::uint8_t* row = target.color() + (static_cast<std::size_t>(y0 + y) * width + x0) * 4;
    for (int x = 0; x < opaque.width; ++x) {
      const int i = y * kTileSize + x;
      const int n = kb.count(i);
      if (n == 0) continue;
      const Fragment* f = kb.fragments(i);
      for (int j = 0; j < n; ++j) {
        shaded[j] = {f[j].depth, static_cast<std::uint32_t>(drawable_index(draws, f[j].triangle)),
                     shade_fragment(f[j].primitive, x0 + x, y0 + y, draws, binner_, frame)};
        // Already in depth order: this only reorders fragments tied in depth.
        for (int k = j; k > 0 && composites_before(shaded[k], shaded[k - 1]); --k) std::swap(shaded[k], shaded[k - 1]);
      }
      if (captured) {
        captured->pixel.push_back(static_cast<std::uint32_t>(static_cast<std::size_t>(y0 + y) * width + x0 + x));
        captured->count.push_back(static_cast<std::uint8_t>(n));
        captured->fragments.insert(captured->fragments.end(), shaded.begin(), shaded.begin() + n);
      } else {
        composite_fragments(shaded.data(), n, opacity_.data(), row + 4 * x);
      }
      p.kept += static_cast<std::size_t>(n);
    }
  }
  p.dropped += kb.dropped() - dropped_before;
}

void TransparentPass::collect(const TileGrid& grid, TransparentFragments& out) const {
  out.width = grid.width;
  out.height = grid.height;
  out.opacity = opacity_;
  out.fragments.clear();
  out.offsets.clear();
  std::size_t total = 0;
  for (const Captured& c : captured_) total += c.fragments.size();
  if (!capture_ || total == 0) return;
  // Counts, then their running sum; tiles own disjoint pixels, so each copies on its own.
  const std::size_t pixels = static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height);
  out.offsets.assign(pixels + 1, 0);
  for (const Captured& c : captured_)
    for (std::size_t k = 0; k < c.pixel.size(); ++k) out.offsets[c.pixel[k] + 1] = c.count[k];
  for (std::size_t i = 0; i < pixels; ++i) out.offsets[i + 1] += out.offsets[i];
  out.fragments.resize(total);
  for_each_task(captured_.size(), [&](std::size_t t) {
    const Captured& c = captured_[t];
    const ShadedFragment* from = c.fragments.data();
    for (std::size_t k = 0; k < c.pixel.size(); ++k) {
      std::copy(from, from + c.count[k], out.fragments.begin() + out.offsets[c.pixel[k]]);
      from += c.count[k];
    }
  });
}

std::size_t TransparentPass::kept() const {
  std::size_t n = 0;
  for (const PerThread& p : threads_->local) n += p.kept;
  return n;
}

std::size_t TransparentPass::dropped() const {
  std::size_t n = 0;
  for (const PerThread& p : threads_->local) n += p.dropped;
  return n;
}

bool split_transparent(std::vector<FrameDrawable>& draws, std::vector<FrameDrawable>& transparent) {
  bool any = false;
  transparent = draws;
  for (std::size_t k = 0; k < draws.size(); ++k) {
    const bool see_through = draws[k].draw_surface && draws[k].prepared->source.opacity < 1;
    transparent[k].draw_lines = false;
    transparent[k].draw_surface = see_through;
    if (see_through) draws[k].draw_surface = false;
    any |= see_through;
  }
  return any;
}

}  // namespace strata::render
