#include "mesh/cell_bins.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "core/error.hpp"
#include "core/parallel.hpp"
#include "mesh/cell_geometry.hpp"
#include "mesh/parametric_inverse.hpp"

namespace strata::mesh {
namespace {

/// Bin counts per axis: about `cells` bins in all, shaped like the box.
std::array<int, 3> bin_dims(const Aabb& box, std::size_t cells) {
  const Vec3d e = box.extent();
  const double longest = std::max({e.x, e.y, e.z, 1e-300});
  // Degenerate (flat) axes get one bin; the others share the count by their lengths.
  const double rx = std::max(e.x / longest, 1e-3), ry = std::max(e.y / longest, 1e-3),
               rz = std::max(e.z / longest, 1e-3);
  const double scale = std::cbrt(static_cast<double>(std::max<std::size_t>(cells, 1)) / (rx * ry * rz));
  auto axis = [&](double r) { return static_cast<int>(std::clamp(std::round(r * scale), 1.0, 1024.0)); };
  return {axis(rx), axis(ry), axis(rz)};
}

float down(double v) {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, -INFINITY) : f;
}
float up(double v) {
  const auto f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, INFINITY) : f;
}

}  // namespace

CellBins::CellBins(const UnstructuredMesh& mesh)
    : mesh_(mesh), sources_(mesh_.visit_cells([](const auto& source) { return Sources(source); })) {
  const std::size_t n = mesh_.cell_count();
  if (n >= std::numeric_limits<std::uint32_t>::max()) fail("point locator: {} cells is more than 2^32 - 1", n);
  std::visit(
      [&](const auto& source) {
        // Boxes of the 3D cells (others get an empty box and are never found).
        boxes_.resize(6 * n);
        for_each(IndexRange{0, n}, [&](std::size_t c) {
          CellIds ids;
          source.get(c, ids);
          Aabb b;
          if (shape_info(ids.shape).dimension == 3)
            for (int k = 0; k < ids.count; ++k) b.add(source.point(ids.ids[k]));
          float* out = &boxes_[6 * c];
          if (b.empty()) {
            std::fill(out, out + 3, INFINITY);
            std::fill(out + 3, out + 6, -INFINITY);
            return;
          }
          out[0] = down(b.lo.x), out[1] = down(b.lo.y), out[2] = down(b.lo.z);
          out[3] = up(b.hi.x), out[4] = up(b.hi.y), out[5] = up(b.hi.z);
        });
        bounds_ = reduce(
            IndexRange{0, n}, Aabb{},
            [&](std::size_t b, std::size_t e) {
              Aabb box;
              for (std::size_t c = b; c < e; ++c) {
                const float* f = &boxes_[6 * c];
                if (f[0] > f[3]) continue;
                box.add(Vec3d{f[0], f[1], f[2]});
                box.add(Vec3d{f[3], f[4], f[5]});
              }
              return box;
            },
            [](Aabb a, const Aabb& b) {
              if (!b.empty()) a.add(b);
              return a;
            });
      },
      sources_);
  if (bounds_.empty()) fail("point locator: the mesh has no 3D cells");
  // One bin per two cells: finer bins list each cell in more of them (a tetrahedron's box spans
  // ~2.4 bins per axis here, ~13 entries), and the build's time goes into writing those.
  dims_ = bin_dims(bounds_, std::max<std::size_t>(n / 2, 1));
  const Vec3d e = bounds_.extent();
  inv_size_ = {e.x > 0 ? dims_[0] / e.x : 0, e.y > 0 ? dims_[1] / e.y : 0, e.z > 0 ? dims_[2] / e.z : 0};
  const std::size_t bins = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];

  // The bins a cell's box overlaps, as a loop the three passes share.
  auto for_bins = [&](std::size_t c, auto&& f) {
    const float* b = &boxes_[6 * c];
    if (b[0] > b[3]) return;
    const auto lo = bin_of({b[0], b[1], b[2]}), hi = bin_of({b[3], b[4], b[5]});
    for (int k = lo[2]; k <= hi[2]; ++k)
      for (int j = lo[1]; j <= hi[1]; ++j)
        for (int i = lo[0]; i <= hi[0]; ++i) f(flat(i, j, k));
  };
  std::vector<std::atomic<std::uint32_t>> counts(bins);
  for_each(IndexRange{0, n}, [&](std::size_t c) {
    for_bins(c, [&](std::size_t b) { counts[b].fetch_add(1, std::memory_order_relaxed); });
  });
  begin_.resize(bins + 1);
  std::size_t total = 0;
  for (std::size_t b = 0; b < bins; ++b) {
    begin_[b] = static_cast<std::uint32_t>(total);
    total += counts[b].load(std::memory_order_relaxed);
    if (total >= std::numeric_limits<std::uint32_t>::max()) fail("point locator: more than 2^32 bin entries");
    counts[b].store(begin_[b], std::memory_order_relaxed);  // now the fill cursor
  }
  begin_[bins] = static_cast<std::uint32_t>(total);
  cells_.resize(total);
  for_each(IndexRange{0, n}, [&](std::size_t c) {
    for_bins(c, [&](std::size_t b) {
      cells_[counts[b].fetch_add(1, std::memory_order_relaxed)] = static_cast<std::uint32_t>(c);
    });
  });
  for_each(
      IndexRange{0, bins}, [&](std::size_t b) { std::sort(cells_.data() + begin_[b], cells_.data() + begin_[b + 1]); },
      256);
}

std::array<int, 3> CellBins::bin_of(const Vec3d& p) const {
  auto axis = [](double v, double lo, double inv, int n) {
    return std::clamp(static_cast<int>(std::floor((v - lo) * inv)), 0, n - 1);
  };
  return {axis(p.x, bounds_.lo.x, inv_size_.x, dims_[0]), axis(p.y, bounds_.lo.y, inv_size_.y, dims_[1]),
          axis(p.z, bounds_.lo.z, inv_size_.z, dims_[2])};
}

bool CellBins::locate(const Vec3d& p, Location& out) const {
  const std::int64_t hint = out.cell;
  out.cell = -1;
  if (!bounds_.contains(p)) return false;  // also NaN
  return std::visit(
      [&](const auto& source) {
        Cell cell;
        Vec3d pc;
        auto try_cell = [&](std::uint32_t c) {
          const float* box = &boxes_[6 * static_cast<std::size_t>(c)];
          if (p.x < box[0] || p.y < box[1] || p.z < box[2] || p.x > box[3] || p.y > box[4] || p.z > box[5])
            return false;
          load_cell(source, c, cell);
          if (!parametric_inverse(cell.shape, cell.coordinates(), p, pc)) return false;
          out.cell = c;
          out.count = cell.count;
          out.ids = cell.ids;
          interpolation_weights(cell.shape, pc, out.weights);
          return true;
        };
        // Coherent queries (neighbouring pixels) mostly land in the previous answer's cell.
        if (hint >= 0 && static_cast<std::size_t>(hint) < mesh_.cell_count() &&
            try_cell(static_cast<std::uint32_t>(hint)))
          return true;
        const auto ijk = bin_of(p);
        const std::size_t b = flat(ijk[0], ijk[1], ijk[2]);
        for (std::uint32_t e = begin_[b]; e < begin_[b + 1]; ++e)
          if (try_cell(cells_[e])) return true;
        return false;
      },
      sources_);
}

}  // namespace strata::mesh
