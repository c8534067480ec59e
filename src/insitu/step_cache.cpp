#include "insitu/step_cache.hpp"

#include <type_traits>

#include "core/fingerprint.hpp"

namespace strata::insitu {
namespace {

/// The points of any geometry as a digest: the coordinates of explicit points, the
/// parameters of implicit ones (which give every point).
std::uint64_t points_fingerprint(const mesh::Mesh& m) {
  return std::visit(
      [](const auto& g) -> std::uint64_t {
        using G = std::decay_t<decltype(g)>;
        if constexpr (std::is_same_v<G, mesh::UnstructuredMesh> || std::is_same_v<G, mesh::StructuredGrid>) {
          return fingerprint(g.points());
        } else {
          std::vector<double> parameters;
          if constexpr (std::is_same_v<G, mesh::UniformGrid>)
            parameters = {g.origin().x,  g.origin().y,  g.origin().z,  g.spacing().x,         g.spacing().y,
                          g.spacing().z, 1.0 * g.dims()[0], 1.0 * g.dims()[1], 1.0 * g.dims()[2]};
          else
            parameters = {1.0 * g.mt(), 1.0 * g.nr(), g.r_inner(), g.r_outer()};
          return fingerprint(DataArray::owned(std::move(parameters)));
        }
      },
      m.geometry());
}

}  // namespace

std::optional<std::uint64_t> StepCache::fingerprint_of(PerSource& s, const std::string& array, const mesh::Mesh& mesh) {
  if (auto it = s.fingerprints.find(array); it != s.fingerprints.end()) return it->second;
  std::uint64_t f = 0;
  if (array == "points") {
    f = points_fingerprint(mesh);
  } else {
    const mesh::Field* field = mesh.fields().find(array, mesh::Association::Point);
    if (!field) return std::nullopt;  // the filter itself reports it
    f = fingerprint(field->data);
  }
  s.fingerprints.emplace(array, f);
  return f;
}

const StepCache::Kept* StepCache::find(std::map<std::string, Kept> PerSource::*which, const SurfaceKey& key,
                                       const mesh::Mesh& mesh) {
  PerSource& s = sources_[key.source];
  auto it = (s.*which).find(key.surface);
  if (it == (s.*which).end() || it->second.fingerprint != fingerprint_of(s, key.decided_by, mesh)) {
    ++misses_;
    return nullptr;
  }
  ++hits_;
  return &it->second;
}

StepCache::Kept* StepCache::slot(std::map<std::string, Kept> PerSource::*which, const SurfaceKey& key,
                                 const mesh::Mesh& mesh) {
  PerSource& s = sources_[key.source];
  const auto f = fingerprint_of(s, key.decided_by, mesh);
  if (!f) return nullptr;
  Kept& kept = (s.*which)[key.surface];
  kept = {};
  kept.fingerprint = *f;
  return &kept;
}

const CutCells* StepCache::find_cells(const SurfaceKey& key, const mesh::Mesh& mesh) {
  const Kept* k = find(&PerSource::cells, key, mesh);
  return k ? &k->cells : nullptr;
}

void StepCache::remember_cells(const SurfaceKey& key, const mesh::Mesh& mesh, CutCells cells) {
  if (Kept* k = slot(&PerSource::cells, key, mesh)) k->cells = std::move(cells);
}

const KeptSurface* StepCache::find_surface(const SurfaceKey& key, const mesh::Mesh& mesh) {
  const Kept* k = find(&PerSource::surfaces, key, mesh);
  return k && k->surface ? &*k->surface : nullptr;
}

void StepCache::remember_surface(const SurfaceKey& key, const mesh::Mesh& mesh, KeptSurface surface) {
  if (Kept* k = slot(&PerSource::surfaces, key, mesh)) k->surface = std::move(surface);
}

void StepCache::published(const std::string& source, bool same_cells) {
  auto it = sources_.find(source);
  if (it == sources_.end()) return;
  if (!same_cells) {
    sources_.erase(it);
    return;
  }
  it->second.fingerprints.clear();
}

mesh::Mesh recoloured(const KeptSurface& kept, const mesh::Mesh& source) {
  mesh::Mesh out = kept.surface;  // shares the arrays
  if (kept.field.empty()) return out;
  const mesh::Field* field = source.fields().find(kept.field, mesh::Association::Point);
  if (!field) fail("no point field '{}' (present: {})", kept.field, source.fields().describe());
  DataArray values = field->data;
  for (std::size_t k = 0; k < kept.blends.size(); ++k) values = filters::apply(kept.blends[k], values, kept.same_type[k]);
  out.add_field({kept.field, mesh::Association::Point, std::move(values)});
  return out;
}

}  // namespace strata::insitu
