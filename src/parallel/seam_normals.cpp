#include "parallel/seam_normals.hpp"

#include <algorithm>
#include <cstring>
#include <unordered_map>

#include "filters/surface_output.hpp"

namespace strata::parallel {
namespace {

/// A seam vertex, named the same on every rank: a boundary vertex by its global point id
/// (b = c = -1), a contour vertex by its edge's two global point ids and the isovalue's index.
struct EdgeKey {
  std::int64_t a, b, c;
  friend bool operator==(const EdgeKey&, const EdgeKey&) = default;
};

struct EdgeKeyHash {
  std::size_t operator()(const EdgeKey& k) const {
    // splitmix64 steps: the same on every rank, unlike std::hash's unspecified mixing.
    auto mix = [](std::uint64_t x) {
      x += 0x9e3779b97f4a7c15ull;
      x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
      x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
      return x ^ (x >> 31);
    };
    return static_cast<std::size_t>(mix(mix(mix(static_cast<std::uint64_t>(k.a)) ^ static_cast<std::uint64_t>(k.b)) ^
                                        static_cast<std::uint64_t>(k.c)));
  }
};

struct Partial {
  EdgeKey key;
  double n[3];
};

/// Replaces each sum by the sum over all ranks of the sums with the same key.
void exchange_sums(const Communicator& comm, const std::vector<EdgeKey>& keys, std::vector<Vec3d>& sums) {
  const int p = comm.size();
  std::vector<std::vector<Partial>> to(static_cast<std::size_t>(p));
  std::vector<std::vector<std::size_t>> origin(static_cast<std::size_t>(p));
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto home = EdgeKeyHash{}(keys[i]) % static_cast<std::size_t>(p);
    to[home].push_back({keys[i], {sums[i].x, sums[i].y, sums[i].z}});
    origin[home].push_back(i);
  }
  std::vector<std::vector<std::byte>> out(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) out[r].assign(as_bytes_of(to[r]).begin(), as_bytes_of(to[r]).end());
  const auto in = comm.alltoall(out);

  // At the home: totals, added in rank order (deterministic), then one reply per request.
  std::unordered_map<EdgeKey, Vec3d, EdgeKeyHash> total;
  std::vector<std::vector<Partial>> requests(static_cast<std::size_t>(p));
  for (int r = 0; r < p; ++r) {
    requests[r] = from_bytes<Partial>(in[r]);
    for (const Partial& q : requests[r]) total[q.key] += Vec3d{q.n[0], q.n[1], q.n[2]};
  }
  for (int r = 0; r < p; ++r) {
    for (Partial& q : requests[r]) {
      const Vec3d t = total[q.key];
      q.n[0] = t.x, q.n[1] = t.y, q.n[2] = t.z;
    }
    out[r].assign(as_bytes_of(requests[r]).begin(), as_bytes_of(requests[r]).end());
  }
  const auto back = comm.alltoall(out);
  for (int r = 0; r < p; ++r) {
    const auto replies = from_bytes<Partial>(back[r]);
    if (replies.size() != origin[r].size()) fail("seam normals: rank {} answered {} of {} vertices", r, replies.size(), origin[r].size());
    for (std::size_t j = 0; j < replies.size(); ++j) sums[origin[r][j]] = {replies[j].n[0], replies[j].n[1], replies[j].n[2]};
  }
}

/// The seam vertices of a boundary surface: those on shared points.
void boundary_seams(const mesh::Mesh& surface, const SeamPoints& seams, std::vector<std::size_t>& vertices,
                    std::vector<EdgeKey>& keys, std::vector<Vec3d>& sums) {
  const mesh::Field* ids = surface.fields().find(kGlobalPointIds, mesh::Association::Point);
  if (!ids) fail("seam normals: the boundary surface lacks '{}'", kGlobalPointIds);
  std::unordered_set<std::int64_t> shared;
  for (std::size_t i = 0; i < seams.global_points->size(); ++i)
    if ((*seams.interface_points)[i]) shared.insert((*seams.global_points)[i]);
  const std::vector<std::int64_t> gid = ids->data.to_vector<std::int64_t>();
  const std::vector<Vec3d> all = filters::vertex_normal_sums(surface);
  for (std::size_t v = 0; v < gid.size(); ++v) {
    if (!shared.count(gid[v])) continue;
    vertices.push_back(v);
    keys.push_back({gid[v], -1, -1});
    sums.push_back(all[v]);
  }
}

/// The seam vertices of a contour: those on edges between two shared points.
void contour_seams(const mesh::Mesh& surface, const SeamPoints& seams, std::vector<std::size_t>& vertices,
                   std::vector<EdgeKey>& keys, std::vector<Vec3d>& sums) {
  const mesh::Field* ends = surface.fields().find("EdgeEnds", mesh::Association::Point);
  const mesh::Field* partial = surface.fields().find("NormalSums", mesh::Association::Point);
  if (!ends || !partial) fail("seam normals: the contour was extracted without seam keys");
  const std::vector<std::int64_t> e = ends->data.to_vector<std::int64_t>();
  const std::vector<double> n = partial->data.to_vector<double>();
  const auto& gid = *seams.global_points;
  const auto& shared = *seams.interface_points;
  const auto local = static_cast<std::int64_t>(gid.size());
  for (std::size_t v = 0; 3 * v < e.size(); ++v) {
    const std::int64_t a = e[3 * v], b = e[3 * v + 1];
    // Ids past the points are cell centres (hexahedra), inside one cell: never on a seam.
    if (a >= local || b >= local || !shared[a] || !shared[b]) continue;
    vertices.push_back(v);
    keys.push_back({std::min(gid[a], gid[b]), std::max(gid[a], gid[b]), e[3 * v + 2]});  // either orientation
    sums.push_back({n[3 * v], n[3 * v + 1], n[3 * v + 2]});
  }
}

}  // namespace

void finish_seam_normals(const Communicator& comm, mesh::Mesh& surface, SurfaceOrigin origin,
                         const SeamPoints& seams) {
  std::vector<std::size_t> vertices;
  std::vector<EdgeKey> keys;
  std::vector<Vec3d> sums;
  if (surface.point_count() == 0)
    ;  // nothing here (a rank without cells may not even have the helper fields); still collective
  else if (origin == SurfaceOrigin::Boundary)
    boundary_seams(surface, seams, vertices, keys, sums);
  else
    contour_seams(surface, seams, vertices, keys, sums);
  exchange_sums(comm, keys, sums);

  if (const mesh::Field* n = surface.fields().find("Normals", mesh::Association::Point); n && !vertices.empty()) {
    std::vector<float> normals = n->data.to_vector<float>();
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Vec3d u = normalize(sums[i]);
      for (int c = 0; c < 3; ++c) normals[3 * vertices[i] + c] = static_cast<float>(u[c]);
    }
    surface.add_field({"Normals", mesh::Association::Point, DataArray::owned(std::move(normals), 3)});
  }
  for (const char* helper : {kGlobalPointIds, "EdgeEnds", "NormalSums"})
    surface.fields().remove(helper, mesh::Association::Point);
}

}  // namespace strata::parallel
