#include "parallel/sort_middle.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include <zlib.h>

#include "core/fault_injection.hpp"
#include "core/timer.hpp"
#include "render/geometry_stage.hpp"

namespace strata::parallel {
namespace {

using render::PreparedDrawable;

/// Appends plain data to a message.
struct BandWriter {
  std::vector<std::byte>& out;
  template <class T>
  void put(const T* data, std::size_t n) {
    if (n == 0) return;
    const auto* p = reinterpret_cast<const std::byte*>(data);
    out.insert(out.end(), p, p + n * sizeof(T));
  }
  template <class T>
  void put(const T& value) {
    put(&value, 1);
  }
};

/// Reads it back, refusing to run past the end (a malformed message is an error, not a crash).
struct BandReader {
  std::span<const std::byte> in;
  int from;
  std::size_t at = 0;
  template <class T>
  void get(T* data, std::size_t n) {
    if (n == 0) return;  // (data may be null then, which memcpy must not see)
    if (in.size() - at < n * sizeof(T)) fail("sort-middle: the message from rank {} is truncated", from);
    std::memcpy(data, in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  template <class T>
  T get() {
    T v;
    get(&v, 1);
    return v;
  }
  bool done() const { return at == in.size(); }
};

/// One drawable's primitives for one owner.
struct PieceHeader {
  std::uint32_t drawable, triangles, points, segments, line_points;
  std::uint8_t normals, scalars;  ///< scalars: 0 none, 1 per point, 2 per triangle
  std::uint8_t pad[2];
};

/// A drawable's primitives as the band owner assembles them from every rank.
struct Assembled {
  std::vector<float> points, normals, scalars, line_points;
  std::vector<std::int32_t> triangles, segments;
  bool has_normals = false;
  int scalar_kind = 0;
};

/// Owners of the tile rows lo..hi, each once, into `owners`.
void owners_of_rows(int lo, int hi, int ranks, std::vector<int>& owners) {
  owners.clear();
  if (hi - lo + 1 >= ranks) {
    for (int r = 0; r < ranks; ++r) owners.push_back(r);
    return;
  }
  for (int row = lo; row <= hi; ++row) owners.push_back(row % ranks);
}

/// Sorts one drawable's triangles into the owners' lists (ascending triangle order).
void sort_triangles(const PreparedDrawable& d, const render::FrameTransform& frame, int tile_rows, int ranks,
                    render::ScreenVertices& sv, std::vector<std::vector<std::uint32_t>>& lists) {
  render::transform_vertices(d, frame, sv);
  std::vector<int> owners;
  constexpr int kRowShift = render::kSubpixelBits + render::kTileShift;
  for (std::uint32_t t = 0; t < d.triangle_count; ++t) {
    const std::uint32_t* v = d.triangles + 3 * t;
    const std::uint8_t all = sv.code[v[0]] & sv.code[v[1]] & sv.code[v[2]];
    const std::uint8_t any = sv.code[v[0]] | sv.code[v[1]] | sv.code[v[2]];
    if (all & render::kOutReject) continue;  // wholly outside one plane: no rank draws it
    int lo = 0, hi = tile_rows - 1;
    if (!(any & render::kOutClip)) {
      const std::int32_t y0 = std::min({sv.v[v[0]].y, sv.v[v[1]].y, sv.v[v[2]].y});
      const std::int32_t y1 = std::max({sv.v[v[0]].y, sv.v[v[1]].y, sv.v[v[2]].y});
      lo = std::clamp(y0 >> kRowShift, 0, tile_rows - 1);
      hi = std::clamp(y1 >> kRowShift, 0, tile_rows - 1);
    }
    owners_of_rows(lo, hi, ranks, owners);
    for (int o : owners) lists[static_cast<std::size_t>(o)].push_back(t);
  }
}

/// The same for line segments, from the endpoints' projected rows widened by the line's
/// width (conservative: the owner rasterizes exactly).
void sort_segments(const PreparedDrawable& d, const render::FrameTransform& frame, int tile_rows, int ranks,
                   std::vector<std::vector<std::uint32_t>>& lists) {
  std::vector<int> owners;
  const double margin = 2 + d.source.line_width * frame.line_scale;
  auto row_of = [&](const float* p, bool& clipped) {
    const float* m = frame.mvp;
    const double y = m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7];
    const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
    if (!(w > 1e-12)) {
      clipped = true;
      return 0.0;
    }
    return (1 - y / w) * 0.5 * frame.height;  // pixels, y down
  };
  for (std::uint32_t s = 0; s < d.line_count; ++s) {
    bool clipped = false;
    const double ya = row_of(d.line_points + 3 * d.lines[2 * s], clipped);
    const double yb = row_of(d.line_points + 3 * d.lines[2 * s + 1], clipped);
    int lo = 0, hi = tile_rows - 1;
    if (!clipped) {
      const double y0 = std::min(ya, yb) - margin, y1 = std::max(ya, yb) + margin;
      if (y1 < 0 || y0 >= frame.height) continue;
      lo = std::clamp(static_cast<int>(std::floor(y0)) >> render::kTileShift, 0, tile_rows - 1);
      hi = std::clamp(static_cast<int>(std::floor(y1)) >> render::kTileShift, 0, tile_rows - 1);
    }
    owners_of_rows(lo, hi, ranks, owners);
    for (int o : owners) lists[static_cast<std::size_t>(o)].push_back(s);
  }
}

/// Packs one drawable's triangles `tris` and segments `segs` for an owner.
void pack_piece(const PreparedDrawable& d, std::uint32_t k, const std::vector<std::uint32_t>& tris,
                const std::vector<std::uint32_t>& segs, std::vector<std::uint32_t>& remap, std::vector<int>& stamp,
                int owner, std::vector<std::byte>& out) {
  if (tris.empty() && segs.empty()) return;
  // Compact vertex numbering, in first-use order; `stamp` marks which owner numbered a vertex.
  std::vector<std::uint32_t> used;
  std::vector<std::int32_t> corners;
  corners.reserve(3 * tris.size());
  for (std::uint32_t t : tris)
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t v = d.triangles[3 * t + j];
      if (stamp[v] != owner) {
        stamp[v] = owner;
        remap[v] = static_cast<std::uint32_t>(used.size());
        used.push_back(v);
      }
      corners.push_back(static_cast<std::int32_t>(remap[v]));
    }
  // Line points are numbered separately (they may be the edges mesh's own points).
  std::vector<std::uint32_t> line_used;
  std::vector<std::int32_t> ends;
  std::unordered_map<std::uint32_t, std::uint32_t> line_remap;
  for (std::uint32_t s : segs)
    for (int j = 0; j < 2; ++j) {
      const std::uint32_t v = d.lines[2 * s + j];
      auto [it, fresh] = line_remap.try_emplace(v, static_cast<std::uint32_t>(line_used.size()));
      if (fresh) line_used.push_back(v);
      ends.push_back(static_cast<std::int32_t>(it->second));
    }
  PieceHeader h{};
  h.drawable = k;
  h.triangles = static_cast<std::uint32_t>(tris.size());
  h.points = static_cast<std::uint32_t>(used.size());
  h.segments = static_cast<std::uint32_t>(segs.size());
  h.line_points = static_cast<std::uint32_t>(line_used.size());
  h.normals = d.normals != nullptr;
  h.scalars = d.scalars == nullptr ? 0 : (d.cell_scalars ? 2 : 1);
  BandWriter w{out};
  w.put(h);
  for (std::uint32_t v : used) w.put(d.points + 3 * v, 3);
  if (h.normals)
    for (std::uint32_t v : used) w.put(d.normals + 3 * v, 3);
  if (h.scalars == 1)
    for (std::uint32_t v : used) w.put(d.scalars[v]);
  if (h.scalars == 2)
    for (std::uint32_t t : tris) w.put(d.scalars[t]);
  w.put(corners.data(), corners.size());
  for (std::uint32_t v : line_used) w.put(d.line_points + 3 * v, 3);
  w.put(ends.data(), ends.size());
}

/// Appends a received piece to its drawable's assembly.
void unpack_piece(BandReader& r, std::vector<Assembled>& drawables) {
  const auto h = r.get<PieceHeader>();
  if (h.drawable >= drawables.size())
    fail("sort-middle: rank {} sent drawable {} of {}", r.from, h.drawable, drawables.size());
  Assembled& a = drawables[h.drawable];
  const auto base = static_cast<std::int32_t>(a.points.size() / 3);
  const auto line_base = static_cast<std::int32_t>(a.line_points.size() / 3);
  auto grow = [&](std::vector<float>& v, std::size_t n) {
    v.resize(v.size() + n);
    r.get(v.data() + v.size() - n, n);
  };
  grow(a.points, 3 * std::size_t{h.points});
  if (h.normals) grow(a.normals, 3 * std::size_t{h.points});
  a.has_normals |= h.normals != 0;
  if (h.scalars == 1) grow(a.scalars, h.points);
  if (h.scalars == 2) grow(a.scalars, h.triangles);
  a.scalar_kind = std::max<int>(a.scalar_kind, h.scalars);
  const std::size_t first = a.triangles.size();
  a.triangles.resize(first + 3 * std::size_t{h.triangles});
  r.get(a.triangles.data() + first, 3 * std::size_t{h.triangles});
  for (std::size_t i = first; i < a.triangles.size(); ++i) {
    if (a.triangles[i] < 0 || a.triangles[i] >= static_cast<std::int32_t>(h.points))
      fail("sort-middle: rank {} sent a corner {} of {} points", r.from, a.triangles[i], h.points);
    a.triangles[i] += base;
  }
  grow(a.line_points, 3 * std::size_t{h.line_points});
  const std::size_t first_end = a.segments.size();
  a.segments.resize(first_end + 2 * std::size_t{h.segments});
  r.get(a.segments.data() + first_end, 2 * std::size_t{h.segments});
  for (std::size_t i = first_end; i < a.segments.size(); ++i) {
    if (a.segments[i] < 0 || a.segments[i] >= static_cast<std::int32_t>(h.line_points))
      fail("sort-middle: rank {} sent a line end {} of {} points", r.from, a.segments[i], h.line_points);
    a.segments[i] += line_base;
  }
}

/// How `source` is drawn, without its geometry (the owner supplies that). A copy, so that
/// every style field travels; the mesh's arrays are shared, not copied, and then dropped.
render::Drawable style_of(const render::Drawable& source) {
  render::Drawable d = source;
  d.mesh = {};
  d.edges.reset();
  d.texture_slice.reset();
  d.component = 0;  // the scalars travel as the one component drawn
  return d;
}

mesh::Mesh cells_mesh(std::vector<float> points, mesh::CellShape shape, std::vector<std::int32_t> ids) {
  return mesh::Mesh(
      mesh::UnstructuredMesh(DataArray::owned(std::move(points), 3), shape, DataArray::owned(std::move(ids))));
}

/// The band owner's scene: drawable k of every rank's scene becomes drawable k here.
render::Scene band_scene(const render::Scene& scene, std::vector<Assembled>& parts) {
  render::Scene band;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const PreparedDrawable& p = scene.drawables()[k];
    Assembled& a = parts[k];
    render::Drawable d = style_of(p.source);
    if (!p.draws_surface() && p.draws_lines() && p.source.mode == render::DrawMode::Surface) {
      d.mesh = cells_mesh(std::move(a.line_points), mesh::CellShape::Line, std::move(a.segments));  // lines alone
    } else {
      const std::size_t points = a.points.size() / 3;
      d.mesh = cells_mesh(std::move(a.points), mesh::CellShape::Triangle, std::move(a.triangles));
      if (a.has_normals)
        d.mesh.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(a.normals), 3)});
      if (a.scalar_kind != 0 && !d.color_by.empty())
        d.mesh.add_field({d.color_by, a.scalar_kind == 1 ? mesh::Association::Point : mesh::Association::Cell,
                          DataArray::owned(std::move(a.scalars))});
      else
        d.color_by.clear();
      (void)points;
      if (p.source.mode != render::DrawMode::Surface)
        d.edges = cells_mesh(std::move(a.line_points), mesh::CellShape::Line, std::move(a.segments));
    }
    band.add(std::move(d));
  }
  return band;
}

/// This rank's rows of `image`, colour (and depth), zlib-compressed.
std::vector<std::byte> pack_band(const render::Framebuffer& image, const std::vector<std::uint8_t>& rows, bool depth) {
  std::vector<std::byte> raw;
  BandWriter w{raw};
  const auto width = static_cast<std::size_t>(image.width());
  for (std::size_t row = 0; row < rows.size(); ++row) {
    if (!rows[row]) continue;
    const int y0 = static_cast<int>(row) * render::kTileSize, y1 = std::min(image.height(), y0 + render::kTileSize);
    for (int y = y0; y < y1; ++y) w.put(image.color() + static_cast<std::size_t>(y) * width * 4, width * 4);
    if (depth)
      for (int y = y0; y < y1; ++y) w.put(image.depth() + static_cast<std::size_t>(y) * width, width);
  }
  uLongf size = compressBound(raw.size());
  std::vector<std::byte> packed(sizeof(std::uint64_t) + size);
  const std::uint64_t n = raw.size();
  std::memcpy(packed.data(), &n, sizeof n);
  if (compress2(reinterpret_cast<Bytef*>(packed.data() + sizeof n), &size, reinterpret_cast<const Bytef*>(raw.data()),
                raw.size(), 1) != Z_OK)
    fail("sort-middle: zlib could not compress the band");
  packed.resize(sizeof n + size);
  return packed;
}

/// Places rank `from`'s compressed rows into `image`.
void unpack_band(std::span<const std::byte> packed, int from, const std::vector<std::uint8_t>& rows, bool depth,
                 render::Framebuffer& image) {
  std::uint64_t n = 0;
  if (packed.size() < sizeof n) fail("sort-middle: rank {} sent no band", from);
  std::memcpy(&n, packed.data(), sizeof n);
  std::vector<std::byte> raw(n);
  uLongf size = n;
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(packed.data() + sizeof n),
                 packed.size() - sizeof n) != Z_OK ||
      size != n)
    fail("sort-middle: rank {}'s band does not decompress", from);
  BandReader r{raw, from};
  const auto width = static_cast<std::size_t>(image.width());
  for (std::size_t row = 0; row < rows.size(); ++row) {
    if (!rows[row]) continue;
    const int y0 = static_cast<int>(row) * render::kTileSize, y1 = std::min(image.height(), y0 + render::kTileSize);
    for (int y = y0; y < y1; ++y) r.get(image.color() + static_cast<std::size_t>(y) * width * 4, width * 4);
    if (depth)
      for (int y = y0; y < y1; ++y) r.get(image.depth() + static_cast<std::size_t>(y) * width, width);
  }
  if (!r.done()) fail("sort-middle: rank {}'s band has {} bytes too many", from, raw.size() - r.at);
}

}  // namespace

std::vector<std::uint8_t> band_rows(int tile_rows, int ranks, int rank) {
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(tile_rows));
  for (int r = 0; r < tile_rows; ++r) rows[r] = r % ranks == rank;
  return rows;
}

void render_sort_middle(const Communicator& comm, const render::Scene& scene, const render::Camera& camera,
                        const render::RenderOptions& options, render::Framebuffer& image, bool depth,
                        SortMiddleStats* stats) {
  Stopwatch frame_clock, clock;
  SortMiddleStats s;
  const int p = comm.size(), scale = options.ssaa ? 2 : 1;
  const int width = options.width * scale, height = options.height * scale;
  const int tile_rows = (height + render::kTileSize - 1) / render::kTileSize;
  render::FrameTransform frame(camera, width, height);
  frame.line_scale = scale;

  // Geometry stage: every drawable's primitives into the owners' lists, then packed.
  const auto& drawables = scene.drawables();
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  render::ScreenVertices sv;
  double pack_s = 0;
  // Each local stage runs inside the fault agreement, so that a rank failing in it stops
  // every rank before the next exchange instead of leaving them waiting for its messages.
  collectively(comm, [&] {
    for (std::size_t k = 0; k < drawables.size(); ++k) {
      const PreparedDrawable& d = drawables[k];
      if (d.texture) fail("sort-middle: texture-mapped slices cannot travel to band owners (render them sort-last)");
      std::vector<std::vector<std::uint32_t>> tris(static_cast<std::size_t>(p)), segs(static_cast<std::size_t>(p));
      if (d.draws_surface()) sort_triangles(d, frame, tile_rows, p, sv, tris);
      if (d.draws_lines() && d.line_count > 0) sort_segments(d, frame, tile_rows, p, segs);
      Stopwatch pack_clock;
      std::vector<std::uint32_t> remap(d.point_count);
      std::vector<int> stamp(d.point_count, -1);
      for (int o = 0; o < p; ++o) {
        pack_piece(d, static_cast<std::uint32_t>(k), tris[o], segs[o], remap, stamp, o, out[o]);
        if (o != comm.rank()) s.triangles_sent += tris[o].size();
      }
      pack_s += pack_clock.seconds();
    }
    inject_fault("sort_middle");
  });
  for (int o = 0; o < p; ++o)
    if (o != comm.rank()) s.bytes_sent += out[o].size();
  s.geometry_s = clock.seconds() - pack_s;

  clock.restart();
  const auto in = comm.exchange(out);
  s.exchange_s = clock.seconds() + pack_s;

  // The band: every rank's primitives for these rows, in rank order, rasterized.
  clock.restart();
  render::RenderOptions band_options = options;
  band_options.resolve_ssaa = false;
  band_options.tile_rows = band_rows(tile_rows, p, comm.rank());
  std::vector<std::byte> mine;
  collectively(comm, [&] {
    std::vector<Assembled> parts(drawables.size());
    for (int r = 0; r < p; ++r) {
      BandReader reader{in[r], r};
      while (!reader.done()) unpack_piece(reader, parts);
    }
    const render::Scene band = band_scene(scene, parts);
    render::Renderer renderer;
    image = renderer.render(band, camera, band_options, &s.render);
    // Bands to rank 0, compressed by their owners in parallel.
    if (p > 1 && !comm.is_root()) mine = pack_band(image, band_options.tile_rows, depth);
  });
  s.raster_s = clock.seconds();

  clock.restart();
  if (p > 1) {
    s.band_bytes = mine.size();
    const auto bands = comm.gather(mine);
    collectively(comm, [&] {
      if (comm.is_root())
        for (int r = 1; r < p; ++r) unpack_band(bands[r], r, band_rows(tile_rows, p, r), depth, image);
    });
  }
  s.gather_s = clock.seconds();
  s.seconds = frame_clock.seconds();
  if (stats) *stats = s;
}

}  // namespace strata::parallel
