#include "render/shading.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace strata::render {
namespace {

/// Perspective-correct barycentrics of the centre of pixel (px, py) in a screen triangle.
inline void barycentrics(const std::int32_t* x, const std::int32_t* y, const float* inv_w, int px, int py, float b[3]) {
  const std::int64_t cx = (static_cast<std::int64_t>(px) << kSubpixelBits) + kSubpixel / 2;
  const std::int64_t cy = (static_cast<std::int64_t>(py) << kSubpixelBits) + kSubpixel / 2;
  auto edge = [&](int a, int c) {
    return static_cast<double>((static_cast<std::int64_t>(x[c]) - x[a]) * (cy - y[a]) -
                               (static_cast<std::int64_t>(y[c]) - y[a]) * (cx - x[a]));
  };
  const double e0 = edge(1, 2), e1 = edge(2, 0), e2 = edge(0, 1);
  const double area = e0 + e1 + e2;
  if (area == 0) {
    b[0] = 1;
    b[1] = b[2] = 0;
    return;
  }
  // Clamped: a centre on an edge may read a hair outside. (One division for the area, one
  // for the sum: this runs for every shaded sample.)
  const double inv_area = 1.0 / area;
  const double q0 = std::max(0.0, e0 * inv_area) * inv_w[0], q1 = std::max(0.0, e1 * inv_area) * inv_w[1],
               q2 = std::max(0.0, e2 * inv_area) * inv_w[2];
  const double sum = q0 + q1 + q2;
  if (!(sum > 0)) {
    b[0] = 1;
    b[1] = b[2] = 0;
    return;
  }
  const double inv_sum = 1.0 / sum;
  b[0] = static_cast<float>(q0 * inv_sum);
  b[1] = static_cast<float>(q1 * inv_sum);
  b[2] = static_cast<float>(q2 * inv_sum);
}

inline std::uint32_t modulate(std::uint32_t rgba, float diffuse, float specular) {
  auto channel = [&](int shift) {
    const float v = static_cast<float>((rgba >> shift) & 0xffu) * diffuse + specular;
    return static_cast<std::uint32_t>(std::min(255.0f, v + 0.5f));
  };
  return channel(0) | channel(8) << 8 | channel(16) << 16 | 0xff000000u;
}

/// The colour of triangle `local` of drawable `fd` at barycentrics b.
inline std::uint32_t shade_triangle(const FrameDrawable& fd, std::uint32_t local, const float b[3],
                                    const FrameTransform& frame, float slice_value = 0) {
  const PreparedDrawable& d = *fd.prepared;
  const std::uint32_t* tri = d.triangles + 3 * static_cast<std::size_t>(local);
  const std::uint32_t i0 = tri[0], i1 = tri[1], i2 = tri[2];
  std::uint32_t base = d.solid;
  if (d.scalars) {
    const float s =
        d.cell_scalars ? d.scalars[local] : b[0] * d.scalars[i0] + b[1] * d.scalars[i1] + b[2] * d.scalars[i2];
    base = d.lut.lookup(s);
  } else if (fd.slice) {
    base = d.lut.lookup(slice_value);  // located and interpolated by the rasterizer
  }
  float diffuse, specular;
  const ScreenVertices& sv = *fd.screen;
  if (d.source.shading == Shading::Gouraud && d.normals) {
    diffuse = b[0] * sv.light_diffuse[i0] + b[1] * sv.light_diffuse[i1] + b[2] * sv.light_diffuse[i2];
    specular = b[0] * sv.light_specular[i0] + b[1] * sv.light_specular[i1] + b[2] * sv.light_specular[i2];
  } else {
    float n[3];
    if (d.normals) {
      const float* n0 = d.normals + 3 * static_cast<std::size_t>(i0);
      const float* n1 = d.normals + 3 * static_cast<std::size_t>(i1);
      const float* n2 = d.normals + 3 * static_cast<std::size_t>(i2);
      for (int k = 0; k < 3; ++k) n[k] = b[0] * n0[k] + b[1] * n1[k] + b[2] * n2[k];
    } else {
      // No normals: the face's own, which lights the triangle flat.
      const float* p0 = d.points + 3 * static_cast<std::size_t>(i0);
      const float* p1 = d.points + 3 * static_cast<std::size_t>(i1);
      const float* p2 = d.points + 3 * static_cast<std::size_t>(i2);
      const float u[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
      const float v[3] = {p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      n[0] = u[1] * v[2] - u[2] * v[1];
      n[1] = u[2] * v[0] - u[0] * v[2];
      n[2] = u[0] * v[1] - u[1] * v[0];
    }
    // The view rotation keeps lengths: only the normal's eye-space z is needed.
    const float* r = frame.rotation;
    const float nz = r[6] * n[0] + r[7] * n[1] + r[8] * n[2];
    const float len2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const float c = len2 > 0 ? std::abs(nz) / std::sqrt(len2) : 1.0f;
    const int k = std::min(PreparedDrawable::kLightSize, static_cast<int>(c * PreparedDrawable::kLightSize + 0.5f));
    diffuse = d.light_diffuse[k];
    specular = d.light_specular[k];
  }
  return modulate(base, diffuse, specular);
}

inline const FrameDrawable& drawable_of(const std::vector<FrameDrawable>& draws, std::uint32_t id) {
  return draws[drawable_index(draws, id)];
}

/// The colour of primitive `id` (not kNoPrimitive) at raster pixel (px, py); `slice_value`
/// points to the pixel's located scalar, read only when the primitive is a texture slice's
/// (elsewhere the tile never wrote it).
inline std::uint32_t shade_primitive(std::uint32_t id, int px, int py, const std::vector<FrameDrawable>& draws,
                                     const std::vector<ExplicitTriangle>& extra, const FrameTransform& frame,
                                     const float* slice_value = nullptr) {
  float b[3];
  if (id & kExplicitBit) {
    const ExplicitTriangle& t = extra[id & ~kExplicitBit];
    if (t.kind == ExplicitKind::LineQuad) return draws[t.source].prepared->edge | 0xff000000u;
    float piece[3];
    barycentrics(t.x, t.y, t.inv_w, px, py, piece);
    for (int k = 0; k < 3; ++k) b[k] = piece[0] * t.bary[0][k] + piece[1] * t.bary[1][k] + piece[2] * t.bary[2][k];
    const FrameDrawable& fd = drawable_of(draws, t.source);
    return shade_triangle(fd, t.source - fd.first_triangle, b, frame, fd.slice && slice_value ? *slice_value : 0.0f);
  }
  const FrameDrawable& fd = drawable_of(draws, id);
  const std::uint32_t local = id - fd.first_triangle;
  const std::uint32_t* tri = fd.prepared->triangles + 3 * static_cast<std::size_t>(local);
  const ScreenVertex* sv = fd.screen->v.data();
  const ScreenVertex &v0 = sv[tri[0]], &v1 = sv[tri[1]], &v2 = sv[tri[2]];
  const std::int32_t xs[3] = {v0.x, v1.x, v2.x};
  const std::int32_t ys[3] = {v0.y, v1.y, v2.y};
  const float ws[3] = {v0.inv_w, v1.inv_w, v2.inv_w};
  barycentrics(xs, ys, ws, px, py, b);
  return shade_triangle(fd, local, b, frame, fd.slice && slice_value ? *slice_value : 0.0f);
}

}  // namespace

void shade_tile(const TileBuffer& tile, const std::vector<FrameDrawable>& draws, const Binner& bins,
                const FrameTransform& frame, Rgba8 background, Framebuffer& target) {
  const std::uint32_t bg = background.packed();
  const std::vector<ExplicitTriangle>& extra = bins.explicit_triangles();
  const int width = target.width();
  for (int y = 0; y < tile.height; ++y) {
    const int py = tile.y0 + y;
    std::uint8_t* color_row = target.color() + (static_cast<std::size_t>(py) * width + tile.x0) * 4;
    float* depth_row = target.depth() + static_cast<std::size_t>(py) * width + tile.x0;
    for (int x = 0; x < tile.width; ++x) {
      const int i = y * kTileSize + x;
      const std::uint32_t id = tile.id[i];
      const std::uint32_t rgba =
          id == kNoPrimitive ? bg : shade_primitive(id, tile.x0 + x, py, draws, extra, frame, &tile.slice_value[i]);
      std::memcpy(color_row + 4 * x, &rgba, 4);
      depth_row[x] = tile.depth[i];
    }
  }
}

std::uint32_t shade_fragment(std::uint32_t id, int px, int py, const std::vector<FrameDrawable>& draws,
                             const Binner& bins, const FrameTransform& frame) {
  return shade_primitive(id, px, py, draws, bins.explicit_triangles(), frame);
}

}  // namespace strata::render
