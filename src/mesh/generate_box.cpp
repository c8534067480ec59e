#include "mesh/generate.hpp"

#include <array>
#include <vector>

#include "mesh/analytic_fields.hpp"
#include "mesh/cell_geometry.hpp"

namespace strata::mesh {
namespace {

using Tet = std::array<int, 4>;

// Local cube corners in VTK hexahedron order: 0=(000) 1=(100) 2=(110) 3=(010) 4=(001) ...
constexpr std::array<std::array<int, 3>, 8> kCorner = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// Five tetrahedra: four corner tets and a central one. Cubes alternate between the two
// parities so that neighbouring cubes split their shared face along the same diagonal.
constexpr std::array<Tet, 5> kFiveEven = {{{1, 0, 2, 5}, {3, 2, 0, 7}, {4, 5, 7, 0}, {6, 7, 5, 2}, {0, 2, 5, 7}}};
constexpr std::array<Tet, 5> kFiveOdd = {{{0, 1, 3, 4}, {2, 3, 1, 6}, {5, 4, 6, 1}, {7, 6, 4, 3}, {1, 3, 4, 6}}};
// Six tetrahedra around the main diagonal 0-6 (Kuhn): conforming without parity.
constexpr std::array<Tet, 6> kSix = {
    {{0, 1, 2, 6}, {0, 5, 1, 6}, {0, 4, 5, 6}, {0, 7, 4, 6}, {0, 3, 7, 6}, {0, 2, 3, 6}}};

struct Builder {
  int n;
  std::vector<double> xyz;  // point coordinates, 3 per point
  std::vector<std::uint8_t> shapes;
  std::vector<std::int32_t> offsets{0};
  std::vector<std::int32_t> connectivity;

  std::int32_t corner_id(int i, int j, int k) const { return i + (n + 1) * (j + (n + 1) * k); }
  Vec3d point(std::int32_t id) const { return {xyz[3 * id], xyz[3 * id + 1], xyz[3 * id + 2]}; }

  std::int32_t add_point(const Vec3d& p) {
    xyz.insert(xyz.end(), {p.x, p.y, p.z});
    return static_cast<std::int32_t>(xyz.size() / 3 - 1);
  }

  // Appends a cell, reordering it if needed so its volume is positive (VTK-valid).
  void add_cell(CellShape shape, std::array<std::int32_t, 8> ids) {
    const int count = vertex_count(shape);
    std::array<Vec3d, 8> p;
    for (int v = 0; v < count; ++v) p[v] = point(ids[v]);
    if (cell_measure(shape, {p.data(), static_cast<std::size_t>(count)}) < 0) {
      if (shape == CellShape::Tetra) std::swap(ids[1], ids[2]);
      if (shape == CellShape::Wedge) {
        std::swap(ids[1], ids[2]);
        std::swap(ids[4], ids[5]);
      }
      if (shape == CellShape::Pyramid) std::swap(ids[1], ids[3]);
    }
    shapes.push_back(static_cast<std::uint8_t>(shape));
    connectivity.insert(connectivity.end(), ids.begin(), ids.begin() + count);
    offsets.push_back(static_cast<std::int32_t>(connectivity.size()));
  }
};

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Uniform in [-1, 1), a pure function of (seed, index) so the grid is reproducible.
double random_unit(std::uint64_t seed, std::uint64_t index) {
  return static_cast<double>(splitmix(seed * 0x100000001b3ull + index) >> 11) * 0x1.0p-52 - 1.0;
}

void add_lattice_points(Builder& b, const BoxOptions& o) {
  const int n = o.n;
  const double h = 1.0 / n;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        Vec3d p{i * h, j * h, k * h};
        const int idx[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          if (o.jitter > 0 && idx[a] > 0 && idx[a] < n) {
            const std::uint64_t id = static_cast<std::uint64_t>(b.corner_id(i, j, k));
            p[a] += o.jitter * h * random_unit(o.seed, 3 * id + a);
          }
        }
        b.add_point(p);
      }
}

std::array<std::int32_t, 8> cube_corners(const Builder& b, int i, int j, int k) {
  std::array<std::int32_t, 8> c;
  for (int v = 0; v < 8; ++v) c[v] = b.corner_id(i + kCorner[v][0], j + kCorner[v][1], k + kCorner[v][2]);
  return c;
}

void add_tets(Builder& b, const std::array<std::int32_t, 8>& c, std::span<const Tet> tets) {
  for (const Tet& t : tets) b.add_cell(CellShape::Tetra, {c[t[0]], c[t[1]], c[t[2]], c[t[3]]});
}

void add_wedges(Builder& b, const std::array<std::int32_t, 8>& c) {
  b.add_cell(CellShape::Wedge, {c[0], c[1], c[3], c[4], c[5], c[7]});
  b.add_cell(CellShape::Wedge, {c[1], c[2], c[3], c[5], c[6], c[7]});
}

// Six pyramids on the cube's faces around its centre; `split(f)` says which faces are cut
// into two tetrahedra instead (along the diagonal through the face's smallest point id, a
// rule both cubes sharing the face agree on).
template <class Split>
void add_pyramids(Builder& b, const std::array<std::int32_t, 8>& c, Split split) {
  Vec3d center{};
  for (int v = 0; v < 8; ++v) center += b.point(c[v]);
  const std::int32_t apex = b.add_point(center / 8.0);
  const auto& hex = shape_info(CellShape::Hexahedron);
  for (int f = 0; f < 6; ++f) {
    const auto& face = hex.faces[f].vertices;  // outward; a pyramid's base faces its apex
    const std::array<std::int32_t, 4> q = {c[face[0]], c[face[3]], c[face[2]], c[face[1]]};
    if (!split(f)) {
      b.add_cell(CellShape::Pyramid, {q[0], q[1], q[2], q[3], apex});
      continue;
    }
    const int low = static_cast<int>(std::min_element(q.begin(), q.end()) - q.begin());
    const std::int32_t a = q[low], bb = q[(low + 1) % 4], cc = q[(low + 2) % 4], d = q[(low + 3) % 4];
    b.add_cell(CellShape::Tetra, {a, bb, cc, apex});
    b.add_cell(CellShape::Tetra, {a, cc, d, apex});
  }
}

enum class Region { Hex, Tet, Wedge };

Region mixed_region(int i, int n) { return 3 * i < n ? Region::Hex : (3 * i < 2 * n ? Region::Tet : Region::Wedge); }

void add_mixed_cube(Builder& b, const std::array<std::int32_t, 8>& c, int i, int j, int k) {
  const int n = b.n;
  switch (mixed_region(i, n)) {
    case Region::Hex: b.add_cell(CellShape::Hexahedron, c); return;
    case Region::Wedge: add_wedges(b, c); return;
    case Region::Tet: break;
  }
  // Hexahedron faces in order: -x, +x, -y, +y, -z, +z. A face is cut into tetrahedra unless
  // the cube across it is a hexahedron or a prism, whose face there is a quadrilateral.
  static constexpr std::array<std::array<int, 3>, 6> kAcross = {
      {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}}};
  add_pyramids(b, c, [&](int f) {
    const int ni = i + kAcross[f][0], nj = j + kAcross[f][1], nk = k + kAcross[f][2];
    const bool inside = ni >= 0 && ni < n && nj >= 0 && nj < n && nk >= 0 && nk < n;
    return !inside || mixed_region(ni, n) == Region::Tet;
  });
}

DataArray to_points(const std::vector<double>& xyz, bool double_points) {
  if (double_points) return DataArray::owned(std::vector<double>(xyz), 3);
  return DataArray::owned(std::vector<float>(xyz.begin(), xyz.end()), 3);
}

}  // namespace

BoxShape box_shape_from_name(std::string_view name) {
  if (name == "tet") return BoxShape::Tet;
  if (name == "hex") return BoxShape::Hex;
  if (name == "wedge") return BoxShape::Wedge;
  if (name == "pyramid") return BoxShape::Pyramid;
  if (name == "mixed") return BoxShape::Mixed;
  fail("unknown box shape '{}' (expected tet, hex, wedge, pyramid or mixed)", name);
}

Mesh generate_box(const BoxOptions& o) {
  if (o.n < 1 || o.n > 1000) fail("box: n = {} (must be 1 to 1000)", o.n);
  if (o.tets_per_hex != 5 && o.tets_per_hex != 6) fail("box: {} tets per cube (must be 5 or 6)", o.tets_per_hex);
  if (!(o.jitter >= 0 && o.jitter < 0.5)) fail("box: jitter {} (must be in [0, 0.5))", o.jitter);
  Builder b{o.n, {}, {}, {0}, {}};
  add_lattice_points(b, o);
  for (int k = 0; k < o.n; ++k)
    for (int j = 0; j < o.n; ++j)
      for (int i = 0; i < o.n; ++i) {
        const auto c = cube_corners(b, i, j, k);
        switch (o.shape) {
          case BoxShape::Hex: b.add_cell(CellShape::Hexahedron, c); break;
          case BoxShape::Wedge: add_wedges(b, c); break;
          case BoxShape::Pyramid: add_pyramids(b, c, [](int) { return false; }); break;
          case BoxShape::Mixed: add_mixed_cube(b, c, i, j, k); break;
          case BoxShape::Tet:
            if (o.tets_per_hex == 6) add_tets(b, c, kSix);
            else add_tets(b, c, (i + j + k) % 2 == 0 ? std::span<const Tet>(kFiveEven) : std::span<const Tet>(kFiveOdd));
            break;
        }
      }
  DataArray points = to_points(b.xyz, o.double_points);
  const bool single = o.shape == BoxShape::Tet || o.shape == BoxShape::Hex || o.shape == BoxShape::Wedge;
  Mesh mesh = single ? Mesh(UnstructuredMesh(points, static_cast<CellShape>(b.shapes[0]),
                                             DataArray::owned(std::move(b.connectivity))))
                     : Mesh(UnstructuredMesh(points, DataArray::owned(std::move(b.shapes)),
                                             DataArray::owned(std::move(b.offsets)),
                                             DataArray::owned(std::move(b.connectivity))));
  mesh.add_field({"gauss", Association::Point, sample_points(mesh, gauss_field)});
  mesh.add_field({"distance", Association::Point, sample_points(mesh, [](const Vec3d& p) { return distance_field(p); })});
  return mesh;
}

}  // namespace strata::mesh
