// StepCache: what the surfaces of a source keep from one step to the next.
//
// A solver's cells mostly stay put while few of its arrays change: a slice of a static mesh
// crosses the same cells every step, and so does a contour of a field the solver does not
// touch (the radius of TERRA's shell). Without a cache each such surface scans every cell
// of the rank to find a few percent of them, every step. The cache keeps, per surface,
//   - the cells it crossed (filters::FilterReport::cut_cells), which the next contour or
//     slice of it visits alone, and
//   - the whole surface an object drew (clipped, its normals finished across ranks) with the
//     blends that remake its point fields from the source's (filters/point_blend.hpp), so
//     that the object only recolours it,
// each with the fingerprint (core/fingerprint.hpp) of the array that decided it: the points
// for a slice, the contoured field for a contour. While that fingerprint stays the same the
// kept data is used; a changed array, or new cells, means a full scan again: nothing stale
// is ever drawn.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "filters/point_blend.hpp"
#include "mesh/mesh.hpp"

namespace strata::insitu {

/// One surface of one source, and the array whose contents decide which cells it crosses.
struct SurfaceKey {
  std::string source;      ///< the source's name (ObjectSpec::input)
  std::string surface;     ///< the filter and its parameters, e.g. "contour radius:0 0.56"
  std::string decided_by;  ///< "points", or the name of the contoured point field
};

using CutCells = std::vector<std::vector<std::uint32_t>>;  ///< per surface, as FilterReport::cut_cells

/// A surface as an object drew it, and how to remake its point field `field` (the one it
/// is coloured by; empty: none) from the source's: the filters' blends, applied in turn.
struct KeptSurface {
  mesh::Mesh surface;
  std::string field;
  std::vector<filters::PointBlend> blends;
  std::vector<bool> same_type;  ///< per blend: apply()'s same_type (a clip keeps the type)
};

class StepCache {
 public:
  /// The cells kept for `key` when its deciding array in `mesh` (the source now) has the
  /// contents it had then; null otherwise (scan, then remember()).
  const CutCells* find_cells(const SurfaceKey& key, const mesh::Mesh& mesh);
  void remember_cells(const SurfaceKey& key, const mesh::Mesh& mesh, CutCells cells);
  /// The same for whole surfaces.
  const KeptSurface* find_surface(const SurfaceKey& key, const mesh::Mesh& mesh);
  void remember_surface(const SurfaceKey& key, const mesh::Mesh& mesh, KeptSurface surface);
  /// A new publish of `source`: its arrays may hold new values (fingerprints are taken
  /// again); with `same_cells` false its cells changed too, and all it kept is dropped.
  void published(const std::string& source, bool same_cells);

  /// Kept data used, and looked for in vain, since the start (for tests and benchmarks).
  int hits() const { return hits_; }
  int misses() const { return misses_; }

 private:
  struct Kept {
    std::uint64_t fingerprint = 0;
    CutCells cells;
    std::optional<KeptSurface> surface;
  };
  struct PerSource {
    std::map<std::string, std::uint64_t> fingerprints;  ///< this publish's, by array
    std::map<std::string, Kept> cells, surfaces;        ///< by SurfaceKey::surface
  };
  /// Memoised per publish; none for a field the mesh lacks.
  std::optional<std::uint64_t> fingerprint_of(PerSource& s, const std::string& array, const mesh::Mesh& mesh);
  const Kept* find(std::map<std::string, Kept> PerSource::*which, const SurfaceKey& key, const mesh::Mesh& mesh);
  Kept* slot(std::map<std::string, Kept> PerSource::*which, const SurfaceKey& key, const mesh::Mesh& mesh);

  std::map<std::string, PerSource> sources_;
  int hits_ = 0, misses_ = 0;
};

/// The point field `kept.field` of the source remade on the kept surface (a copy of it
/// that shares everything else); throws strata::Error when the source lacks the field.
mesh::Mesh recoloured(const KeptSurface& kept, const mesh::Mesh& source);

}  // namespace strata::insitu
