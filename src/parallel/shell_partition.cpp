#include "parallel/shell_partition.hpp"

#include <algorithm>
#include <array>

#include "core/error.hpp"

namespace strata::parallel {
namespace {

// Pairs of lateral triangles sharing an edge: each edge of a closed triangulated sphere
// belongs to exactly two triangles. Found by sorting the edges, O(mt^2 log mt) on the
// lateral triangles only (no cells, no faces).
std::vector<std::array<std::int32_t, 2>> lateral_neighbours(const mesh::ShellGrid& grid) {
  struct Edge {
    std::int64_t a, b;
    std::int32_t triangle;
  };
  const std::int64_t n = grid.lateral_triangle_count();
  std::vector<Edge> edges;
  edges.reserve(static_cast<std::size_t>(3 * n));
  for (std::int64_t t = 0; t < n; ++t) {
    const auto v = grid.triangle(t);
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = v[k], b = v[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::int32_t>(t)});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& x, const Edge& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.triangle < y.triangle;
  });
  std::vector<std::array<std::int32_t, 2>> pairs;
  pairs.reserve(edges.size() / 2);
  for (std::size_t i = 0; i + 1 < edges.size(); ++i)
    if (edges[i].a == edges[i + 1].a && edges[i].b == edges[i + 1].b)
      pairs.push_back({edges[i].triangle, edges[i + 1].triangle});
  return pairs;
}

std::int32_t slab(int layer, int radial, int nr) {
  return static_cast<std::int32_t>(static_cast<std::int64_t>(layer) * radial / nr);
}

}  // namespace

std::vector<std::int32_t> shell_lateral_parts(const mesh::ShellGrid& grid, int lateral) {
  const std::int64_t n = grid.lateral_triangle_count();
  const std::int64_t per_diamond = 2 * static_cast<std::int64_t>(grid.mt()) * grid.mt();
  std::vector<std::int32_t> part(static_cast<std::size_t>(n));
  for (std::int64_t t = 0; t < n; ++t) {
    const int d = static_cast<int>(t / per_diamond);
    std::int32_t p;
    switch (lateral) {
      case 1:
        p = 0;
        break;
      case 2:
        p = d < 5 ? 0 : 1;
        break;
      case 5:
        p = d < 5 ? d : d - 5;
        break;  // a northern diamond and the southern one below it
      case 10:
        p = d;
        break;
      default:
        p = static_cast<std::int32_t>(t * lateral / n);
        break;
    }
    part[static_cast<std::size_t>(t)] = p;
  }
  return part;
}

ShellLayout choose_shell_layout(const mesh::ShellGrid& grid, int parts) {
  if (parts < 1) fail("partition: {} parts (need at least 1)", parts);
  const std::int64_t triangles = grid.lateral_triangle_count();
  const int nr = grid.nr();
  const auto neighbours = lateral_neighbours(grid);
  bool have = false;
  ShellLayout best;
  for (int lateral = 1; lateral <= parts; ++lateral) {
    if (parts % lateral) continue;
    const int radial = parts / lateral;
    ShellLayout layout{lateral, radial, 0, 1};
    // Balance: triangles per lateral part times layers per slab, over the mean.
    const auto lat = shell_lateral_parts(grid, lateral);
    std::vector<std::int64_t> tris(static_cast<std::size_t>(lateral), 0), layers(static_cast<std::size_t>(radial), 0);
    for (std::int32_t p : lat) ++tris[static_cast<std::size_t>(p)];
    for (int l = 0; l < nr; ++l) ++layers[static_cast<std::size_t>(slab(l, radial, nr))];
    const double heaviest = static_cast<double>(*std::max_element(tris.begin(), tris.end())) *
                            static_cast<double>(*std::max_element(layers.begin(), layers.end()));
    layout.imbalance = heaviest / (static_cast<double>(triangles) * nr / parts);
    // Interface: every cut lateral edge is a quad face in each layer, and every boundary
    // between two non-empty slabs is a layer of triangles.
    std::int64_t cut = 0;
    for (const auto& [a, b] : neighbours) cut += lat[static_cast<std::size_t>(a)] != lat[static_cast<std::size_t>(b)];
    const std::int64_t slabs = std::count_if(layers.begin(), layers.end(), [](std::int64_t k) { return k > 0; });
    layout.interface_faces = cut * nr + (slabs - 1) * triangles;
    const bool balanced = layout.imbalance <= 1.05 + 1e-12, best_balanced = best.imbalance <= 1.05 + 1e-12;
    const bool better =
        !have || (balanced && !best_balanced) ||
        (balanced == best_balanced &&
         (balanced ? layout.interface_faces < best.interface_faces
                   : layout.imbalance < best.imbalance ||
                         (layout.imbalance == best.imbalance && layout.interface_faces < best.interface_faces)));
    if (better) best = layout, have = true;
  }
  return best;
}

Partition partition_shell(const mesh::ShellGrid& grid, int parts) {
  const ShellLayout layout = choose_shell_layout(grid, parts);
  const auto lat = shell_lateral_parts(grid, layout.lateral);
  const int nr = grid.nr();
  Partition result;
  result.method = "shell";
  result.parts = parts;
  result.edge_cut = layout.interface_faces;
  result.part.resize(grid.cell_count());
  for (std::size_t t = 0; t < lat.size(); ++t)
    for (int l = 0; l < nr; ++l)
      result.part[t * static_cast<std::size_t>(nr) + static_cast<std::size_t>(l)] =
          lat[t] * layout.radial + slab(l, layout.radial, nr);
  return result;
}

}  // namespace strata::parallel
