// build_scene: a SceneSpec made real — inputs read (each file once), filters run, drawables
// prepared, the camera placed — ready for Renderer::render.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "insitu/step_cache.hpp"
#include "insitu/scene_spec.hpp"
#include "mesh/topology.hpp"
#include "parallel/seam_normals.hpp"
#include "render/camera.hpp"
#include "render/renderer.hpp"
#include "render/scene.hpp"

namespace strata::insitu {

struct BuiltScene {
  render::Scene scene;
  render::Camera camera;
  render::RenderOptions options;
  render::Annotations annotations;    ///< to draw over the frame (draw_annotations)
  Aabb bounds;                        ///< of what is drawn, over every rank (the camera frames it)
  double read_s = 0, filter_s = 0;    ///< time reading inputs, and inside the filters
  std::vector<std::string> warnings;  ///< e.g. isovalues outside the field's range
};

using parallel::SurfaceOrigin;

/// How build_scene reaches its sources and the other ranks of a distributed scene. The
/// defaults read each file whole and see no other rank; Sources (sources.hpp) supplies a
/// context whose sources are this rank's cells and whose reductions span the job.
struct SceneContext {
  /// This rank's part of source `name` (ObjectSpec::input; asked once per name); default:
  /// the file of that name, read with io::read_mesh.
  std::function<mesh::Mesh(const std::string& name)> source{};
  /// In place: lo[i] becomes the minimum of lo[i] over the ranks, hi[i] the maximum. Field
  /// ranges, partition ids and the scene bounds go through it, so that every rank colours
  /// and frames alike. Default: nothing (one rank).
  std::function<void(std::span<double> lo, std::span<double> hi)> min_max{};
  /// Set: contours are extracted with seam keys (filters::ContourOptions::seam_keys) and every
  /// boundary or contour surface of input `path` passes through this before it is clipped,
  /// shrunk or drawn — to finish its normals across partition seams.
  std::function<void(mesh::Mesh& surface, SurfaceOrigin origin, const std::string& path)> finish_surface{};
  /// Set: per cell of input `path`, the faces (bit f: the shape's face f) shared with cells on
  /// other ranks, which the boundary must not show (filters::BoundaryOptions::interior_faces).
  std::function<std::span<const std::uint8_t>(const std::string& path)> interior_faces{};
  /// Set: a volume made on this rank by an object's pipeline from source `path` (the cells
  /// a clip or threshold kept) gets its own seams with the other ranks, as a source has;
  /// returns the name under which finish_surface and interior_faces then know it. Collective.
  std::function<std::string(mesh::Mesh& volume, const std::string& path)> adopt_volume{};
  /// Set: the faces of source `path`'s boundary (filters::boundary_faces with the interior
  /// faces above), kept by the context for as long as the source's cells stay the same, so
  /// that a boundary drawn every step does not match its faces every step.
  std::function<std::span<const mesh::CellFace>(const std::string& path)> boundary_faces{};
  /// Set (both): the cells a contour or slice of a source crossed at an earlier step, while
  /// what decided them keeps its contents (insitu/step_cache.hpp); null: unknown, scan every
  /// cell and remember what the scan found.
  std::function<const CutCells*(const SurfaceKey& key)> known_cut_cells{};
  std::function<void(const SurfaceKey& key, CutCells cells)> remember_cut_cells{};
  /// Set (both): likewise, the whole surface an object drew from a source, with the blends
  /// that recolour it. Every rank must take the same path (a miss finishes normals across
  /// ranks), so build_scene agrees on a hit through min_max.
  std::function<const KeptSurface*(const SurfaceKey& key)> known_surface{};
  std::function<void(const SurfaceKey& key, KeptSurface surface)> remember_surface{};
};

/// Throws strata::Error for unreadable inputs, missing fields (the message lists those
/// present) or an impossible camera; an object's errors start with its ObjectSpec::name.
BuiltScene build_scene(const SceneSpec& spec, const SceneContext& context = {});

/// The source after `steps` (what an extract writes); the filters' warnings are appended to
/// `warnings`. Collective on a distributed context, as build_scene is.
mesh::Mesh apply_pipeline(const mesh::Mesh& source, const std::vector<PipelineStep>& steps, const SceneContext& context,
                          std::vector<std::string>* warnings = nullptr);

/// The camera of `spec` for a scene with these bounds (see CameraSpec).
render::Camera place_camera(const CameraSpec& spec, const Aabb& bounds, int width, int height);

/// A categorical colour map for integer ids 0..count-1 over the range [-0.5, count - 0.5]:
/// one distinct colour per id (12 colours, repeating), for partition ids.
render::ColorMap categorical_map(int count);

}  // namespace strata::insitu
