#include "filters/glyph.hpp"

#include <cmath>
#include <numbers>

#include "core/timer.hpp"
#include "filters/surface_output.hpp"

namespace strata::filters {
namespace {

// The unit arrow along +x: shaft radius and length, tip radius (ParaView's arrow source).
constexpr double kShaftRadius = 0.03, kShaftLength = 0.65, kTipRadius = 0.1;

// One arrow's vertices in its own frame (x along the arrow), with normals, and triangles.
struct ArrowModel {
  std::vector<Vec3d> points, normals;
  std::vector<std::int32_t> triangles;

  explicit ArrowModel(int sides) {
    const double tip_slope = kTipRadius / (1 - kShaftLength);
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * std::numbers::pi * k / sides;
      const Vec3d radial{0, std::cos(a), std::sin(a)};
      // Shaft: a ring at each end, normals radial.
      points.push_back(radial * kShaftRadius);
      points.push_back(Vec3d{kShaftLength, 0, 0} + radial * kShaftRadius);
      normals.push_back(radial);
      normals.push_back(radial);
      // Cone: its base ring and the apex, normals across the cone's side.
      const Vec3d side = normalize(radial + Vec3d{tip_slope, 0, 0});
      points.push_back(Vec3d{kShaftLength, 0, 0} + radial * kTipRadius);
      points.push_back(Vec3d{1, 0, 0});
      normals.push_back(side);
      normals.push_back(side);
    }
    for (int k = 0; k < sides; ++k) {
      const int a = 4 * k, b = 4 * ((k + 1) % sides);
      triangles.insert(triangles.end(), {a, b, a + 1, a + 1, b, b + 1});  // shaft side
      triangles.insert(triangles.end(), {a + 2, b + 2, a + 3});          // cone side
    }
    // The cone's back and the shaft's end, as fans with normals along -x.
    const int back = static_cast<int>(points.size());
    for (int k = 0; k < sides; ++k) {
      points.push_back(points[static_cast<std::size_t>(4 * k + 2)]);
      normals.push_back({-1, 0, 0});
    }
    for (int k = 1; k + 1 < sides; ++k) triangles.insert(triangles.end(), {back, back + k + 1, back + k});
    const int end = static_cast<int>(points.size());
    for (int k = 0; k < sides; ++k) {
      points.push_back(points[static_cast<std::size_t>(4 * k)]);
      normals.push_back({-1, 0, 0});
    }
    for (int k = 1; k + 1 < sides; ++k) triangles.insert(triangles.end(), {end, end + k + 1, end + k});
  }
};

// An orthonormal frame whose first axis is `x`.
void frame(const Vec3d& x, Vec3d& y, Vec3d& z) {
  const Vec3d helper = std::abs(x.x) < 0.9 ? Vec3d{1, 0, 0} : Vec3d{0, 1, 0};
  y = normalize(cross(x, helper));
  z = cross(x, y);
}

}  // namespace

mesh::Mesh glyphs(const mesh::Mesh& input, const GlyphOptions& options, FilterReport* report) {
  Stopwatch clock;
  const mesh::Field* field = input.fields().find(options.vector, mesh::Association::Point);
  if (!field) fail("glyph: no point field named '{}' (fields present: {})", options.vector, input.fields().describe());
  const int nc = field->data.components();
  if (nc != 2 && nc != 3) fail("glyph: '{}' has {} components; glyphs need a vector of 2 or 3", options.vector, nc);
  if (options.sides < 3 || options.sides > 32) fail("glyph: {} sides (3 to 32)", options.sides);
  if (options.max_glyphs == 0) fail("glyph: at most 0 glyphs asked for");

  const std::size_t n = input.point_count();
  const std::size_t stride = std::max<std::size_t>(1, (n + options.max_glyphs - 1) / options.max_glyphs);
  const ArrowModel arrow(options.sides);
  std::vector<float> xyz, normals;
  std::vector<std::int32_t> triangles;
  std::vector<std::int64_t> source;  // the input point of every output vertex
  mesh::visit_cells(input, [&](const auto& cells) {
    for (std::size_t i = 0; i < n; i += stride) {
      Vec3d v{};
      for (int c = 0; c < nc; ++c) v[c] = field->data.as_double(i, c);
      const double length = std::sqrt(dot(v, v));
      if (!(length > 0) || !std::isfinite(length)) continue;
      const Vec3d x = v / length;
      Vec3d y, z;
      frame(x, y, z);
      const double size = options.scale * (options.scale_by_magnitude ? length : 1.0);
      const Vec3d at = cells.point(static_cast<std::int64_t>(i));
      const auto base = static_cast<std::int32_t>(source.size());
      for (std::size_t k = 0; k < arrow.points.size(); ++k) {
        const Vec3d& p = arrow.points[k];
        const Vec3d& q = arrow.normals[k];
        const Vec3d world = at + (x * p.x + y * p.y + z * p.z) * size;
        const Vec3d normal = x * q.x + y * q.y + z * q.z;
        for (int c = 0; c < 3; ++c) {
          xyz.push_back(static_cast<float>(world[c]));
          normals.push_back(static_cast<float>(normal[c]));
        }
        source.push_back(static_cast<std::int64_t>(i));
      }
      for (std::int32_t t : arrow.triangles) triangles.push_back(base + t);
    }
  });
  mesh::Mesh out(mesh::UnstructuredMesh(DataArray::owned(std::move(xyz), 3), mesh::CellShape::Triangle,
                                        DataArray::owned(std::move(triangles))));
  for (const auto& f : input.fields().all())
    if (f.association == mesh::Association::Point && f.name != "Normals")
      out.add_field({f.name, mesh::Association::Point, gather_tuples(f.data, source)});
  out.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(normals), 3)});
  if (report) {
    report->seconds = clock.seconds();
    report->cells_visited = 0;
  }
  return out;
}

}  // namespace strata::filters
