#include "render/geometry_stage.hpp"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "core/parallel.hpp"

namespace strata::render {
namespace {

/// Round to nearest (one instruction where SSE is there).
inline std::int32_t round_to_int(float v) {
#if defined(__SSE2__)
  return _mm_cvt_ss2si(_mm_set_ss(v));
#else
  return static_cast<std::int32_t>(std::lrintf(v));
#endif
}

inline void to_clip(const float* m, const float* p, float c[4]) {
  for (int r = 0; r < 4; ++r) c[r] = m[4 * r] * p[0] + m[4 * r + 1] * p[1] + m[4 * r + 2] * p[2] + m[4 * r + 3];
}

inline std::uint8_t outcode(const float c[4], float gx, float gy) {
  const float x = c[0], y = c[1], z = c[2], w = c[3];
  std::uint8_t code = 0;
  code |= x < -w ? kOutLeft : 0;
  code |= x > w ? kOutRight : 0;
  code |= y < -w ? kOutBottom : 0;
  code |= y > w ? kOutTop : 0;
  code |= z < -w ? kOutNear : 0;
  code |= z > w ? kOutFar : 0;
  code |= (std::abs(x) > gx * w || std::abs(y) > gy * w) ? kOutGuard : 0;
  // A non-finite vertex sends its triangles to the clipper, which drops them.
  if (!std::isfinite(x + y + z + w)) code |= kOutNear;
  return code;
}

/// Screen-space position of a clip-space point with w > 0.
struct ScreenPoint {
  std::int32_t x, y;
  float z, inv_w;
};

inline ScreenPoint to_screen(double x, double y, double z, double w, const FrameTransform& f) {
  const double inv_w = 1 / w;
  const double hx = f.width * 0.5 * kSubpixel, hy = f.height * 0.5 * kSubpixel;
  return {static_cast<std::int32_t>(std::lround(x * inv_w * hx + hx)),
          static_cast<std::int32_t>(std::lround(hy - y * inv_w * hy)), static_cast<float>(z * inv_w * 0.5 + 0.5),
          static_cast<float>(inv_w)};
}

/// A polygon vertex during clipping.
struct ClipVertex {
  double c[4];
  double bary[3];
  int original;  ///< 0..2 for an original vertex, -1 for a new one
};

inline double plane_distance(const ClipVertex& v, int plane, const FrameTransform& f) {
  const double x = v.c[0], y = v.c[1], z = v.c[2], w = v.c[3];
  switch (plane) {
    case 0:
      return z + w;  // near
    case 1:
      return w - z;  // far
    case 2:
      return f.guard_x * w - x;
    case 3:
      return f.guard_x * w + x;
    case 4:
      return f.guard_y * w - y;
    default:
      return f.guard_y * w + y;
  }
}

/// One Sutherland-Hodgman pass; returns the new vertex count.
int clip_polygon(const ClipVertex* in, int n, ClipVertex* out, int plane, const FrameTransform& f) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % n];
    const double da = plane_distance(a, plane, f), db = plane_distance(b, plane, f);
    const bool a_in = da >= 0, b_in = db >= 0;
    if (a_in) out[m++] = a;
    if (a_in != b_in) {
      // From the inside vertex towards the outside one, whichever order the edge comes in.
      const ClipVertex& p = a_in ? a : b;
      const ClipVertex& q = a_in ? b : a;
      const double dp = a_in ? da : db, dq = a_in ? db : da;
      const double t = dp / (dp - dq);
      ClipVertex v;
      for (int k = 0; k < 4; ++k) v.c[k] = p.c[k] + t * (q.c[k] - p.c[k]);
      for (int k = 0; k < 3; ++k) v.bary[k] = p.bary[k] + t * (q.bary[k] - p.bary[k]);
      v.original = -1;
      out[m++] = v;
    }
  }
  return m;
}

}  // namespace

FrameTransform::FrameTransform(const Camera& camera, int raster_width, int raster_height)
    : width(raster_width), height(raster_height) {
  view = camera.view_matrix();
  projection = camera.projection_matrix(static_cast<double>(raster_width) / raster_height);
  const Mat4 m = projection * view;
  for (int i = 0; i < 16; ++i) mvp[i] = static_cast<float>(m.m[i]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rotation[3 * r + c] = static_cast<float>(view(r, c));
  guard_x = 1 + 2 * kGuardPixels / raster_width;
  guard_y = 1 + 2 * kGuardPixels / raster_height;
}

void ScreenVertices::resize(std::size_t n, bool gouraud) {
  // Grow only: the buffers are reused frame after frame and fully overwritten.
  if (v.size() < n) {
    v.resize(n);
    code.resize(n);
  }
  if (gouraud && light_diffuse.size() < n) {
    light_diffuse.resize(n);
    light_specular.resize(n);
  }
}

void transform_vertices(const PreparedDrawable& d, const FrameTransform& f, ScreenVertices& out) {
  const bool gouraud = d.source.shading == Shading::Gouraud && d.normals;
  out.resize(d.point_count, gouraud);
  const float gx = static_cast<float>(f.guard_x), gy = static_cast<float>(f.guard_y);
  const float hx = f.width * 0.5f * kSubpixel, hy = f.height * 0.5f * kSubpixel;
  const float* m = f.mvp;
  const float* points = d.points;
  for_each_chunk(
      IndexRange{0, d.point_count},
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          float c[4];
          to_clip(m, points + 3 * i, c);
          const std::uint8_t code = outcode(c, gx, gy);
          out.code[i] = code;
          const float inv_w = 1.0f / c[3];
          // Vertices outside the near, far or guard planes are only used by the clipper,
          // which recomputes them; their screen values are never read.
          const bool ok = !(code & kOutClip);
          out.v[i] = {ok ? round_to_int(c[0] * inv_w * hx + hx) : 0, ok ? round_to_int(hy - c[1] * inv_w * hy) : 0,
                      c[2] * inv_w * 0.5f + 0.5f, inv_w};
        }
        if (!gouraud) return;
        const float* r = f.rotation;
        const int top = PreparedDrawable::kLightSize;
        for (std::size_t i = begin; i < end; ++i) {
          const float* n = d.normals + 3 * i;
          const float nx = r[0] * n[0] + r[1] * n[1] + r[2] * n[2];
          const float ny = r[3] * n[0] + r[4] * n[1] + r[5] * n[2];
          const float nz = r[6] * n[0] + r[7] * n[1] + r[8] * n[2];
          const float len2 = nx * nx + ny * ny + nz * nz;
          const float cz = len2 > 0 ? std::abs(nz) / std::sqrt(len2) : 1.0f;
          const int k = std::min(top, static_cast<int>(cz * top + 0.5f));
          out.light_diffuse[i] = d.light_diffuse[k];
          out.light_specular[i] = d.light_specular[k];
        }
      },
      8192);
}

int clip_triangle(const PreparedDrawable& d, std::uint32_t local, std::uint32_t global, const ScreenVertices& sv,
                  const FrameTransform& f, std::vector<ExplicitTriangle>& out) {
  const std::uint32_t* ids = d.triangles + 3 * static_cast<std::size_t>(local);
  ClipVertex a[9], b[9];
  std::uint8_t any = 0;
  for (int k = 0; k < 3; ++k) {
    float c[4];
    to_clip(f.mvp, d.points + 3 * static_cast<std::size_t>(ids[k]), c);
    for (int j = 0; j < 4; ++j) a[k].c[j] = c[j];
    for (int j = 0; j < 3; ++j) a[k].bary[j] = j == k ? 1 : 0;
    a[k].original = k;
    any |= sv.code[ids[k]];
    if (!std::isfinite(c[0] + c[1] + c[2] + c[3])) return 0;
  }
  int n = 3;
  ClipVertex* in = a;
  ClipVertex* tmp = b;
  for (int plane = 0; plane < 6 && n > 0; ++plane) {
    const bool needed = plane == 0 ? (any & kOutNear) : plane == 1 ? (any & kOutFar) : (any & kOutGuard);
    if (!needed) continue;
    n = clip_polygon(in, n, tmp, plane, f);
    std::swap(in, tmp);
  }
  if (n < 3) return 0;
  ScreenPoint s[9];
  for (int k = 0; k < n; ++k) {
    if (in[k].original >= 0) {
      const std::uint32_t id = ids[in[k].original];
      s[k] = {sv.v[id].x, sv.v[id].y, sv.v[id].z, sv.v[id].inv_w};
    } else {
      s[k] = to_screen(in[k].c[0], in[k].c[1], in[k].c[2], in[k].c[3], f);
    }
  }
  int pieces = 0;
  for (int k = 1; k + 1 < n; ++k) {
    ExplicitTriangle t;
    const int v[3] = {0, k, k + 1};
    for (int j = 0; j < 3; ++j) {
      t.x[j] = s[v[j]].x;
      t.y[j] = s[v[j]].y;
      t.z[j] = s[v[j]].z;
      t.inv_w[j] = s[v[j]].inv_w;
      for (int q = 0; q < 3; ++q) t.bary[j][q] = static_cast<float>(in[v[j]].bary[q]);
    }
    t.source = global;
    t.kind = ExplicitKind::ClippedTriangle;
    t.polygon_offset = f.polygon_offset;
    out.push_back(t);
    ++pieces;
  }
  return pieces;
}

void line_quad(const PreparedDrawable& d, std::size_t segment, std::uint32_t drawable, const FrameTransform& f,
               std::vector<ExplicitTriangle>& out) {
  const std::uint32_t ia = d.lines[2 * segment], ib = d.lines[2 * segment + 1];
  float ca[4], cb[4];
  to_clip(f.mvp, d.line_points + 3 * static_cast<std::size_t>(ia), ca);
  to_clip(f.mvp, d.line_points + 3 * static_cast<std::size_t>(ib), cb);
  if (!std::isfinite(ca[0] + ca[1] + ca[2] + ca[3] + cb[0] + cb[1] + cb[2] + cb[3])) return;
  if ((outcode(ca, 1, 1) & outcode(cb, 1, 1) & kOutReject) != 0) return;
  // Parametric clipping against near, far and the guard band: keep t in [t0, t1].
  ClipVertex p{{ca[0], ca[1], ca[2], ca[3]}, {1, 0, 0}, 0};
  ClipVertex q{{cb[0], cb[1], cb[2], cb[3]}, {0, 1, 0}, 1};
  double t0 = 0, t1 = 1;
  for (int plane = 0; plane < 6; ++plane) {
    const double dp = plane_distance(p, plane, f), dq = plane_distance(q, plane, f);
    if (dp < 0 && dq < 0) return;
    if (dp < 0) t0 = std::max(t0, dp / (dp - dq));
    if (dq < 0) t1 = std::min(t1, dp / (dp - dq));
  }
  if (t0 > t1) return;
  double e[2][4];
  for (int k = 0; k < 4; ++k) {
    e[0][k] = p.c[k] + t0 * (q.c[k] - p.c[k]);
    e[1][k] = p.c[k] + t1 * (q.c[k] - p.c[k]);
  }
  // Endpoints in pixels, then a quad of the line's width, extended by half the width at
  // both ends so that consecutive segments join without gaps.
  double sx[2], sy[2];
  float sz[2];
  for (int k = 0; k < 2; ++k) {
    const double inv_w = 1 / e[k][3];
    sx[k] = (e[k][0] * inv_w * 0.5 + 0.5) * f.width;
    sy[k] = (0.5 - e[k][1] * inv_w * 0.5) * f.height;
    sz[k] = static_cast<float>(e[k][2] * inv_w * 0.5 + 0.5);
  }
  double dx = sx[1] - sx[0], dy = sy[1] - sy[0];
  const double len = std::sqrt(dx * dx + dy * dy);
  if (len > 0) {
    dx /= len;
    dy /= len;
  } else {
    dx = 1;
    dy = 0;
  }
  const double h = d.source.line_width * f.line_scale * 0.5;
  const double px = -dy * h, py = dx * h;
  const double corner_x[4] = {sx[0] - dx * h - px, sx[0] - dx * h + px, sx[1] + dx * h + px, sx[1] + dx * h - px};
  const double corner_y[4] = {sy[0] - dy * h - py, sy[0] - dy * h + py, sy[1] + dy * h + py, sy[1] + dy * h - py};
  const float corner_z[4] = {sz[0], sz[0], sz[1], sz[1]};
  const int tris[2][3] = {{0, 1, 2}, {0, 2, 3}};
  for (const auto& tri : tris) {
    ExplicitTriangle t{};
    for (int j = 0; j < 3; ++j) {
      t.x[j] = static_cast<std::int32_t>(std::lround(corner_x[tri[j]] * kSubpixel));
      t.y[j] = static_cast<std::int32_t>(std::lround(corner_y[tri[j]] * kSubpixel));
      t.z[j] = corner_z[tri[j]];
      t.inv_w[j] = 1;
    }
    t.source = drawable;
    t.kind = ExplicitKind::LineQuad;
    t.polygon_offset = false;
    out.push_back(t);
  }
}

}  // namespace strata::render
