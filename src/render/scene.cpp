#include "render/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mesh/topology.hpp"
#include "render/field_values.hpp"

namespace strata::render {
namespace {

using mesh::CellShape;

/// Float32 xyz of every point: the mesh's own array when it is packed Float32.
const float* resolve_points(const mesh::Mesh& m, std::vector<float>& owned) {
  const auto* u = std::get_if<mesh::UnstructuredMesh>(&m.geometry());
  if (u && u->points().dtype() == DType::Float32 && u->points().components() == 3) {
    const auto view = u->points().view<float>();
    if (view.contiguous()) return view.data();
  }
  owned.resize(m.point_count() * 3);
  mesh::visit_cells(m, [&](const auto& source) {
    for_each(IndexRange{0, source.point_count()}, [&](std::size_t i) {
      const Vec3d p = source.point(static_cast<std::int64_t>(i));
      owned[3 * i] = static_cast<float>(p.x);
      owned[3 * i + 1] = static_cast<float>(p.y);
      owned[3 * i + 2] = static_cast<float>(p.z);
    });
  });
  return owned.data();
}

/// The mesh's cells as triangles (quads split along their 0-2 diagonal) and line segments;
/// `cell_of` gets the source cell of every triangle when the cells are not triangles 1:1.
void triangulate(const mesh::Mesh& m, std::vector<std::uint32_t>& triangles, std::vector<std::uint32_t>& lines,
                 std::vector<std::uint32_t>& cell_of) {
  if (m.dimension() == 3) fail("render: the mesh has 3D cells; draw its boundary, a contour or a slice instead");
  mesh::visit_cells(m, [&](const auto& source) {
    mesh::CellIds ids;
    for (std::size_t c = 0; c < source.cell_count(); ++c) {
      source.get(c, ids);
      auto id = [&](int k) { return static_cast<std::uint32_t>(ids.ids[k]); };
      switch (ids.shape) {
        case CellShape::Triangle:
          triangles.insert(triangles.end(), {id(0), id(1), id(2)});
          cell_of.push_back(static_cast<std::uint32_t>(c));
          break;
        case CellShape::Quad:
          triangles.insert(triangles.end(), {id(0), id(1), id(2), id(0), id(2), id(3)});
          cell_of.insert(cell_of.end(), {static_cast<std::uint32_t>(c), static_cast<std::uint32_t>(c)});
          break;
        case CellShape::Line:
          lines.insert(lines.end(), {id(0), id(1)});
          break;
        default:
          break;  // vertices are not drawn
      }
    }
  });
}

void check_ids(const std::uint32_t* ids, std::size_t n, std::size_t points, const char* what) {
  const std::uint32_t top = reduce(
      IndexRange{0, n}, std::uint32_t{0},
      [&](std::size_t b, std::size_t e) {
        std::uint32_t m = 0;
        for (std::size_t i = b; i < e; ++i) m = std::max(m, ids[i]);
        return m;
      },
      [](std::uint32_t a, std::uint32_t b) { return std::max(a, b); }, 1 << 16);
  if (n > 0 && top >= points) fail("render: {} refer to point {} of a mesh with {} points", what, top, points);
}

void build_lighting(PreparedDrawable& d) {
  const Material& m = d.source.material;
  if (!(m.ambient >= 0 && m.diffuse >= 0 && m.specular >= 0 && m.specular_power >= 0))
    fail("render: material coefficients must be non-negative");
  d.light_diffuse.resize(PreparedDrawable::kLightSize + 1);
  d.light_specular.resize(PreparedDrawable::kLightSize + 1);
  // The headlight shines along the view direction and the viewer is at infinity, so both
  // n.l and n.h are the z component of the unit view-space normal.
  for (int i = 0; i <= PreparedDrawable::kLightSize; ++i) {
    const double c = static_cast<double>(i) / PreparedDrawable::kLightSize;
    d.light_diffuse[i] = static_cast<float>(m.ambient + m.diffuse * c);
    d.light_specular[i] = static_cast<float>(m.specular * std::pow(c, m.specular_power) * 255.0);
  }
}

}  // namespace

std::size_t Scene::add(Drawable drawable) {
  PreparedDrawable d;
  d.source = std::move(drawable);
  if (d.source.texture_slice) prepare_texture_slice(d);  // replaces the mesh by the plane's polygon
  const mesh::Mesh& m = d.source.mesh;
  if (!(d.source.line_width >= 1 && d.source.line_width <= 3))
    fail("render: line width {} is not in 1..3 pixels", d.source.line_width);
  if (!(d.source.opacity > 0 && d.source.opacity <= 1))
    fail("render: opacity {} is not in (0, 1] (1 is opaque)", d.source.opacity);
  // The fragment lists keep no located scalar per fragment.
  if (d.source.texture_slice && d.source.opacity < 1) fail("render: texture slices are opaque (opacity {})", d.source.opacity);
  d.point_count = m.point_count();
  if (d.point_count >= (1ull << 32) - 1) fail("render: meshes of 2^32 points or more are not supported");

  // Triangles: the filters' output (one shape, packed Int32 ids) is used in place.
  std::vector<std::uint32_t> cell_of;
  const auto* u = std::get_if<mesh::UnstructuredMesh>(&m.geometry());
  const bool in_place = u && u->single_shape() == CellShape::Triangle && u->connectivity().dtype() == DType::Int32 &&
                        u->connectivity().view<std::int32_t>().contiguous();
  if (in_place) {
    d.triangles = reinterpret_cast<const std::uint32_t*>(u->connectivity().view<std::int32_t>().data());
    d.triangle_count = u->cell_count();
  } else {
    triangulate(m, d.owned_triangles, d.lines, cell_of);
    d.triangles = d.owned_triangles.data();
    d.triangle_count = d.owned_triangles.size() / 3;
  }
  check_ids(d.triangles, d.triangle_count * 3, d.point_count, "triangles");
  d.points = resolve_points(m, d.owned_points);
  d.bounds = m.bounds();

  // Normals, when the mesh has them (the filters add "Normals"); otherwise faces are flat.
  if (const mesh::Field* n = m.fields().find("Normals", mesh::Association::Point); n && n->data.components() == 3) {
    if (n->data.dtype() == DType::Float32 && n->data.view<float>().contiguous()) {
      d.normals = n->data.view<float>().data();
    } else {
      d.owned_normals = n->data.to_vector<float>();
      d.normals = d.owned_normals.data();
    }
  }

  // The colouring scalar, per point or per triangle.
  if (!d.source.color_by.empty() && !d.texture) {
    const mesh::Field* f = m.fields().find(d.source.color_by);
    if (!f) fail("color by '{}': no such field (present: {})", d.source.color_by, m.fields().describe());
    if (f->association == mesh::Association::Global)
      fail("color by '{}': a global field has no value per point or cell", d.source.color_by);
    std::vector<float> values = field_values(*f, d.source.component);
    if (f->association == mesh::Association::Cell) {
      d.cell_scalars = true;
      if (!in_place) {
        std::vector<float> per_triangle(cell_of.size());
        for (std::size_t t = 0; t < cell_of.size(); ++t) per_triangle[t] = values[cell_of[t]];
        values.swap(per_triangle);
      }
    }
    d.owned_scalars = std::move(values);
    d.scalars = d.owned_scalars.data();
    const auto [lo, hi] = d.source.range ? *d.source.range : finite_range(d.scalars, d.owned_scalars.size());
    d.lut = ColorLut(d.source.color_map, lo, hi);
  }

  // Edges, as segments over their own points.
  if (d.source.mode != DrawMode::Surface || (d.triangle_count == 0 && !d.lines.empty())) {
    if (d.source.edges) {
      std::vector<std::uint32_t> tris, cells;
      d.lines.clear();
      triangulate(*d.source.edges, tris, d.lines, cells);
      d.line_points = resolve_points(*d.source.edges, d.owned_line_points);
      check_ids(d.lines.data(), d.lines.size(), d.source.edges->point_count(), "edges");
      d.bounds.add(d.source.edges->bounds());
    } else {
      if (d.lines.empty()) {
        for (const auto& e : mesh::unique_edges(m)) d.lines.insert(d.lines.end(), {e[0], e[1]});
      }
      d.line_points = d.points;
      check_ids(d.lines.data(), d.lines.size(), d.point_count, "edges");
    }
  } else {
    d.lines.clear();
  }
  d.line_count = d.lines.size() / 2;
  d.solid = d.source.color.packed();
  d.edge = d.source.edge_color.packed();
  build_lighting(d);

  std::size_t total = triangle_count() + d.triangle_count;
  if (total >= (1ull << 31)) fail("render: a scene of 2^31 triangles or more is not supported");
  drawables_.push_back(std::move(d));
  return drawables_.size() - 1;
}

Aabb Scene::bounds() const {
  Aabb b;
  for (const auto& d : drawables_)
    if (!d.bounds.empty()) b.add(d.bounds);
  return b;
}

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const auto& d : drawables_) n += d.triangle_count;
  return n;
}

}  // namespace strata::render
