// Scene: what to draw — a list of drawables, each a triangle (and/or line) mesh with how to
// colour and light it — prepared once so that every frame only transforms and rasterizes.
//
// Adding a drawable resolves its mesh into flat arrays the rasterizer reads directly:
// 32-bit triangle ids (the mesh's own memory when it is a Float32/Int32 triangle mesh, the
// filters' output, else a copy with quads split), Float32 points, the "Normals" field if
// present, the colouring scalar as Float32 and, for edge modes, the unique edges as line
// segments. Bad input (missing field, 3D cells, ids out of range) is a strata::Error.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/math.hpp"
#include "core/name_table.hpp"
#include "mesh/mesh.hpp"
#include "render/color_map.hpp"
#include "render/framebuffer.hpp"
#include "render/texture_slice.hpp"

namespace strata::render {

enum class DrawMode : std::uint8_t {
  Surface,           ///< filled triangles
  SurfaceWithEdges,  ///< filled triangles with their edges drawn over them
  Wireframe,         ///< only the edges, as lines
};

enum class Shading : std::uint8_t {
  Phong,    ///< normals interpolated and lit per pixel
  Gouraud,  ///< lit per vertex, intensities interpolated
};
inline constexpr NameTable<Shading, 2> kShadingNames{{{{Shading::Phong, "phong"}, {Shading::Gouraud, "gouraud"}}}};

/// Headlight lighting, VTK's vtkProperty terms: colour = ambient * c + diffuse * |n.l| * c
/// + specular * |n.h|^power (white), two-sided (|.|: back faces are lit like front faces).
/// The defaults are ParaView's (ambient 0, diffuse 1, specular 0, power 100): a surface
/// facing the camera shows exactly its colour-map colour, the one the scalar bar shows.
struct Material {
  double ambient = 0;
  double diffuse = 1;
  double specular = 0;
  double specular_power = 100;

  /// No lighting (ParaView's "Interpolation: Flat" with lighting off): every pixel its colour.
  static Material unlit() { return {1, 0, 0, 100}; }
};

struct Drawable {
  mesh::Mesh mesh{};       ///< triangles and/or quads (surface), and/or lines
  std::string color_by{};  ///< point or cell field to colour by; empty: solid colour
  int component = 0;       ///< component of a vector field; -1 for the magnitude
  ColorMap color_map = ColorMap::builtin("viridis");
  std::optional<std::pair<double, double>> range{};  ///< scalar range; default the field's
  Rgba8 color{255, 255, 255, 255};                   ///< solid colour (no color_by)
  DrawMode mode = DrawMode::Surface;
  Rgba8 edge_color{0, 0, 0, 255};
  float line_width = 1;  ///< pixels, 1 to 3
  /// Lines to draw as edges; when absent, the unique edges of the triangles (or the mesh's
  /// own line cells) are used.
  std::optional<mesh::Mesh> edges{};
  Material material{};
  Shading shading = Shading::Phong;
  bool cull_back_faces = false;  ///< skip triangles facing away (counter-clockwise is front)
  /// In (0, 1]; below 1 the surface is composited order-independently over what is behind
  /// it (transparency.hpp); its lines stay opaque.
  float opacity = 1;
  /// Set: this drawable is a texture-mapped slice of the plane through texture_slice->source
  /// (texture_slice.hpp), coloured by the point field color_by; `mesh` is then ignored.
  std::optional<TextureSlice> texture_slice{};
};

/// A drawable resolved to flat arrays (see the file comment). The pointers view either the
/// drawable's own mesh (kept alive here) or the owned_* copies.
struct PreparedDrawable {
  Drawable source;
  std::size_t triangle_count = 0, point_count = 0, line_count = 0;
  const std::uint32_t* triangles = nullptr;  ///< 3 per triangle
  const float* points = nullptr;             ///< 3 per point
  const float* normals = nullptr;            ///< 3 per point, or null (flat shading)
  const float* scalars = nullptr;            ///< per point or per triangle, or null
  bool cell_scalars = false;
  std::vector<std::uint32_t> lines;    ///< 2 per segment, ids into line_points
  const float* line_points = nullptr;  ///< 3 per point: `points`, or the edges mesh's
  Aabb bounds;
  ColorLut lut;
  std::uint32_t solid = 0, edge = 0;  ///< packed RGBA8
  /// |n.z| of the view-space normal -> (ambient + diffuse term, specular term), sampled.
  static constexpr int kLightSize = 512;
  std::vector<float> light_diffuse, light_specular;

  std::shared_ptr<const TextureSliceData> texture;  ///< texture slices only

  std::vector<std::uint32_t> owned_triangles;
  std::vector<float> owned_points, owned_normals, owned_scalars, owned_line_points;

  PreparedDrawable() = default;
  PreparedDrawable(PreparedDrawable&&) = default;
  PreparedDrawable& operator=(PreparedDrawable&&) = default;
  PreparedDrawable(const PreparedDrawable&) = delete;  // the pointers view owned_* buffers
  PreparedDrawable& operator=(const PreparedDrawable&) = delete;

  bool draws_surface() const { return source.mode != DrawMode::Wireframe && triangle_count > 0; }
  bool draws_lines() const { return source.mode != DrawMode::Surface || (triangle_count == 0 && line_count > 0); }
};

class Scene {
 public:
  /// Prepares and appends a drawable; returns its index.
  std::size_t add(Drawable drawable);
  const std::vector<PreparedDrawable>& drawables() const { return drawables_; }
  /// Bounds of everything drawn (the camera fits these).
  Aabb bounds() const;
  std::size_t triangle_count() const;

 private:
  std::vector<PreparedDrawable> drawables_;
};

}  // namespace strata::render
