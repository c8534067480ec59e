#include "io/cell_tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include <fmt/format.h>

#include "io/array_ops.hpp"
#include "io/owned_array.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::io {
// (a named namespace: unity builds join this layer's files, whose anonymous ones are one)
namespace cell_tessellation_detail {
namespace {

using mesh::CellShape;

// The points a tessellation adds: point k is added point added[k].k of the split
// added[k].split of input cell added[k].cell, a weighted sum of that cell's points. (A
// reference, not the sum's terms, so that a level-4 cell of 27 nodes costs its points 24
// bytes each rather than 27 weights.)
struct AddedPoint {
  const mesh::CellSplit* split;
  std::int64_t cell;
  std::int32_t k;
};

bool is_shared(const AddedPoint& point) {
  return point.split->shared.empty() || point.split->shared[static_cast<std::size_t>(point.k)] != 0;
}

// Added point `point`'s terms (input point id, weight). A point that other cells may add
// too gets them sorted by id: the same sum in the same order wherever the point is made,
// so that pieces of a .pvtu that add it on their shared wall get the very same
// coordinates (and weld).
void point_terms(const AddedPoint& point, const CellArrays& cells, std::vector<std::pair<std::int64_t, double>>& out,
                 bool sort = true) {
  out.clear();
  const mesh::CellSplit& split = *point.split;
  const std::int64_t* ids = cells.connectivity.data() + cells.offsets[static_cast<std::size_t>(point.cell)];
  const auto k = static_cast<std::size_t>(point.k);
  for (auto w = static_cast<std::size_t>(split.added_begin[k]); w < static_cast<std::size_t>(split.added_begin[k + 1]);
       ++w)
    if (split.weights[w] != 0) out.emplace_back(ids[split.nodes[w]], split.weights[w]);
  if (sort && is_shared(point)) std::sort(out.begin(), out.end());
}

// A hash of terms in any order (a sum of the terms' hashes).
std::uint64_t terms_hash(const std::vector<std::pair<std::int64_t, double>>& terms) {
  std::uint64_t h = terms.size();
  for (const auto& [id, weight] : terms) {
    std::uint64_t x = static_cast<std::uint64_t>(id) * 0x9e3779b97f4a7c15ULL ^ std::hash<double>()(weight);
    x ^= x >> 31, x *= 0xbf58476d1ce4e5b9ULL, x ^= x >> 27;
    h += x;
  }
  return h;
}

std::string_view type_name(std::uint8_t code) {
  if (const mesh::NonlinearType* type = mesh::nonlinear_type(code)) return type->name;
  return mesh::shape_info(static_cast<CellShape>(code)).name;
}

// The input's point coordinates as doubles, for choosing splits.
std::vector<Vec3d> coordinates(const DataArray& points) {
  std::vector<Vec3d> out(points.size());
  points.visit([&](auto view) {
    for (std::size_t i = 0; i < view.size(); ++i)
      out[i] = {static_cast<double>(view(i, 0)), static_cast<double>(view(i, 1)), static_cast<double>(view(i, 2))};
  });
  return out;
}

// `data` (one tuple per input point) followed by a tuple per added point, of the same
// element type: weighted sums, rounded for integer types.
DataArray extend(const DataArray& data, const std::vector<AddedPoint>& added, const CellArrays& cells) {
  return data.visit([&](auto view) {
    using T = typename decltype(view)::value_type;
    const auto nc = static_cast<std::size_t>(view.components());
    std::vector<T> out((view.size() + added.size()) * nc);
    for (std::size_t i = 0; i < view.size(); ++i)
      for (std::size_t c = 0; c < nc; ++c) out[i * nc + c] = view(i, static_cast<int>(c));
    std::vector<std::pair<std::int64_t, double>> terms;
    for (std::size_t k = 0; k < added.size(); ++k) {
      point_terms(added[k], cells, terms);
      for (std::size_t c = 0; c < nc; ++c) {
        double sum = 0;
        for (const auto& [id, weight] : terms)
          sum += weight * static_cast<double>(view(static_cast<std::size_t>(id), static_cast<int>(c)));
        if constexpr (std::is_integral_v<T>) sum = std::round(sum);
        out[(view.size() + k) * nc + c] = static_cast<T>(sum);
      }
    }
    return owned_array(std::move(out), static_cast<int>(nc));
  });
}

// The most linear cells one piece may become (its offsets and ids stay addressable, and a
// file of a few megabytes cannot ask for terabytes).
constexpr std::uint64_t kMaxLinearCells = std::uint64_t{1} << 31;
// The most one cell may become (its split table is built whole, once).
constexpr std::uint64_t kMaxCellSplit = std::uint64_t{1} << 24;

class Tessellator {
 public:
  Tessellator(const DataArray& points, const CellArrays& cells, const PolyhedronFaces& faces,
              const DataArray* degrees, int level, std::string_view context)
      : xyz_(coordinates(points)), cells_(cells), faces_(faces), degrees_(degrees), level_(level), context_(context) {}

  /// Adds the linear cells of input cell `cell` (VTK type `code`, point ids `ids`).
  void add(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids);
  /// Adds to `cells` and `ids` what add() will make of a cell (its split's cells and
  /// their vertices), or nothing where add() is to report a problem; a polyhedron counts
  /// as one tet a face.
  void count(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids, std::size_t& cells,
             std::size_t& ids_out);

  CellArrays out;
  std::vector<std::size_t> origin;  // per output cell: its input cell
  std::vector<AddedPoint> added;
  std::uint64_t split_cells = 0, linear_cells = 0;

 private:
  template <class... Args>
  [[noreturn]] void fail_cell(std::size_t cell, std::uint8_t code, fmt::format_string<Args...> format,
                              Args&&... args) const {
    fail("{}: cell {} ({}): {}", context_, cell, type_name(code), fmt::format(format, std::forward<Args>(args)...));
  }
  void check_ids(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids) const;
  std::span<const std::int32_t> local_faces(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids);
  mesh::LagrangeDegrees lagrange_degrees(std::size_t cell, std::uint8_t code, std::size_t nodes) const;
  std::string degrees_problem(std::size_t cell, std::uint8_t code, std::size_t nodes, mesh::LagrangeDegrees& out) const;
  std::int64_t added_point(const mesh::CellSplit& split, std::size_t cell, std::size_t k);

  std::vector<Vec3d> xyz_;
  const CellArrays& cells_;
  const PolyhedronFaces& faces_;
  const DataArray* degrees_;  // the cells' HigherOrderDegrees, or null
  int level_;
  std::string_view context_;
  mesh::CellSplit scratch_;
  std::deque<mesh::CellSplit> owned_;  // the splits made for one cell (polyhedra), which added points refer to
  std::vector<Vec3d> nodes_;
  std::vector<std::int32_t> local_;
  std::vector<std::pair<std::int64_t, double>> terms_, other_;
  // Added points that other cells may add too, by the hash of their terms.
  std::unordered_multimap<std::uint64_t, std::int64_t> merged_;
};

void Tessellator::count(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids, std::size_t& cells,
                        std::size_t& ids_out) {
  const mesh::NonlinearType* type = mesh::nonlinear_type(code);
  if (!type) {
    ++cells, ids_out += ids.size();
    return;
  }
  if (code == mesh::kVtkPolyhedron) {
    cells += ids.size(), ids_out += 5 * ids.size();
    return;
  }
  mesh::LagrangeDegrees degrees{};
  if (type->nodes < 0 && !degrees_problem(cell, code, ids.size(), degrees).empty()) return;
  if (type->nodes < 0 && level_ >= 1) {  // (its table is built below: not for a cell too fine to hold)
    const int dimension = mesh::shape_info(type->corner_shape).dimension;
    const std::uint64_t made = static_cast<std::uint64_t>(mesh::lagrange_sub_cell_count(code, degrees))
                               << (dimension * (std::min(level_, mesh::kMaxSubdivision) - 1));
    if (made > kMaxCellSplit)
      fail_cell(cell, code, "at subdivision level {} it would make {} linear cells (one cell makes {} at most)", level_,
                made, kMaxCellSplit);
  }
  if (type->nodes > 0 && static_cast<int>(ids.size()) != type->nodes) return;
  nodes_.clear();
  for (std::int64_t id : ids) {
    if (id < 0 || static_cast<std::size_t>(id) >= xyz_.size()) return;
    nodes_.push_back(xyz_[static_cast<std::size_t>(id)]);
  }
  const mesh::CellSplit& split = mesh::cell_split(*type, level_, nodes_, {}, degrees, scratch_);
  cells += split.cell_count(), ids_out += split.refs.size();
}

// A Lagrange cell's degrees, from the file's HigherOrderDegrees or its point count, or
// what is wrong with them.
std::string Tessellator::degrees_problem(std::size_t cell, std::uint8_t code, std::size_t nodes,
                                         mesh::LagrangeDegrees& out) const {
  std::array<double, 3> given{};
  if (degrees_) {
    degrees_->visit([&](auto view) {
      for (int c = 0; c < 3; ++c) given[static_cast<std::size_t>(c)] = static_cast<double>(view(cell, c));
    });
  }
  return mesh::lagrange_degrees(code, static_cast<std::int64_t>(nodes), degrees_ ? given.data() : nullptr, out);
}

mesh::LagrangeDegrees Tessellator::lagrange_degrees(std::size_t cell, std::uint8_t code, std::size_t nodes) const {
  mesh::LagrangeDegrees degrees{};
  if (const std::string problem = degrees_problem(cell, code, nodes, degrees); !problem.empty())
    fail_cell(cell, code, "{}", problem);
  return degrees;
}

void Tessellator::check_ids(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids) const {
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] < 0 || static_cast<std::size_t>(ids[k]) >= xyz_.size())
      fail_cell(cell, code, "its point {} is point id {}, but there are {} points", k, ids[k], xyz_.size());
}

// A polyhedron's faces with indices into its own point list, checked to close.
std::span<const std::int32_t> Tessellator::local_faces(std::size_t cell, std::uint8_t code,
                                                       std::span<const std::int64_t> ids) {
  if (faces_.begin.size() <= cell + 1 || faces_.begin[cell] == faces_.begin[cell + 1])
    fail_cell(cell, code, "it has no faces (a polyhedron needs its faces and faceoffsets arrays)");
  const auto first = static_cast<std::size_t>(faces_.begin[cell]);
  const auto last = static_cast<std::size_t>(faces_.begin[cell + 1]);
  local_.clear();
  for (std::size_t i = first; i < last; ++i) {
    const std::int64_t value = faces_.stream[i];
    // The stream alternates counts and ids; a count stays as it is, an id becomes its index.
    local_.push_back(static_cast<std::int32_t>(std::clamp<std::int64_t>(value, -1, 1 << 30)));
  }
  std::size_t at = 1;
  for (std::int64_t f = 0; f < faces_.stream[first] && at < local_.size(); ++f) {
    const auto n = static_cast<std::size_t>(std::max(local_[at], 0));
    for (std::size_t k = at + 1; k <= at + n && k < local_.size(); ++k) {
      const std::int64_t id = faces_.stream[first + k];
      const auto found = std::find(ids.begin(), ids.end(), id);
      if (found == ids.end())
        fail_cell(cell, code, "face {} names point {}, which is not among the cell's points", f, id);
      local_[k] = static_cast<std::int32_t>(found - ids.begin());
    }
    at += n + 1;
  }
  if (const std::string problem = mesh::polyhedron_problem(local_, ids); !problem.empty())
    fail_cell(cell, code, "{}", problem);
  return local_;
}

// The output point for added point k of `split` (input cell `cell`), merged with any
// earlier one made from the same input points with the same weights.
std::int64_t Tessellator::added_point(const mesh::CellSplit& split, std::size_t cell, std::size_t k) {
  const auto next = static_cast<std::int64_t>(xyz_.size() + added.size());
  const AddedPoint point{&split, static_cast<std::int64_t>(cell), static_cast<std::int32_t>(k)};
  if (!split.shared.empty() && split.shared[k] == 0) {  // inside the cell: no other cell adds it
    added.push_back(point);
    return next;
  }
  point_terms(point, cells_, terms_, false);  // (sorted only to compare with a candidate)
  const std::uint64_t hash = terms_hash(terms_);
  bool sorted = false;
  for (auto [at, end] = merged_.equal_range(hash); at != end; ++at) {
    if (!sorted) std::sort(terms_.begin(), terms_.end()), sorted = true;
    point_terms(added[static_cast<std::size_t>(at->second - static_cast<std::int64_t>(xyz_.size()))], cells_, other_);
    if (other_ == terms_) return at->second;
  }
  merged_.emplace(hash, next);
  added.push_back(point);
  return next;
}

void Tessellator::add(std::size_t cell, std::uint8_t code, std::span<const std::int64_t> ids) {
  const mesh::NonlinearType* type = mesh::nonlinear_type(code);
  if (!type) {
    if (!mesh::is_valid_shape(code) || code == static_cast<std::uint8_t>(CellShape::Octahedron))
      fail("{}: cell {} has VTK cell type {}, which strata does not read", context_, cell, code);
    const CellShape shape = static_cast<CellShape>(code);
    if (static_cast<int>(ids.size()) != mesh::vertex_count(shape))
      fail_cell(cell, code, "it has {} point ids (a {} has {})", ids.size(), type_name(code),
                mesh::vertex_count(shape));
    check_ids(cell, code, ids);
    out.add(shape, ids);
    origin.push_back(cell);
    return;
  }
  if (type->nodes > 0 && static_cast<int>(ids.size()) != type->nodes)
    fail_cell(cell, code, "it has {} point ids (a {} has {})", ids.size(), type->name, type->nodes);
  if (type->nodes == 0 && ids.size() < 4) fail_cell(cell, code, "it has {} points (4 at least)", ids.size());
  const mesh::LagrangeDegrees degrees =
      type->nodes < 0 ? lagrange_degrees(cell, code, ids.size()) : mesh::LagrangeDegrees{};
  check_ids(cell, code, ids);
  std::span<const std::int32_t> faces;
  if (code == mesh::kVtkPolyhedron) faces = local_faces(cell, code, ids);
  nodes_.clear();
  for (std::int64_t id : ids) nodes_.push_back(xyz_[static_cast<std::size_t>(id)]);
  const mesh::CellSplit* split = &mesh::cell_split(*type, level_, nodes_, faces, degrees, scratch_);
  if (split == &scratch_) {  // made for this cell: kept while added points refer to it
    owned_.push_back(std::move(scratch_));
    scratch_ = {};
    split = &owned_.back();
  }
  const auto node_count = static_cast<std::int32_t>(ids.size());
  std::vector<std::int64_t> added_ids(split->added_count());
  for (std::size_t k = 0; k < added_ids.size(); ++k) added_ids[k] = added_point(*split, cell, k);
  std::array<std::int64_t, mesh::kMaxCellVertices> vertices{};
  for (std::size_t c = 0; c < split->cell_count(); ++c) {
    const auto begin = static_cast<std::size_t>(split->ref_begin[c]);
    const auto count = static_cast<std::size_t>(split->ref_begin[c + 1]) - begin;
    for (std::size_t v = 0; v < count; ++v) {
      const std::int32_t ref = split->refs[begin + v];
      vertices[v] =
          ref < node_count ? ids[static_cast<std::size_t>(ref)] : added_ids[static_cast<std::size_t>(ref - node_count)];
    }
    out.add(split->shapes[c], std::span<const std::int64_t>(vertices.data(), count));
    origin.push_back(cell);
  }
  ++split_cells;
  linear_cells += split->cell_count();
}

}  // namespace
}  // namespace cell_tessellation_detail

bool has_nonlinear_cells(std::span<const std::uint8_t> vtk_types) {
  return std::any_of(vtk_types.begin(), vtk_types.end(),
                     [](std::uint8_t code) { return mesh::nonlinear_type(code) != nullptr; });
}

Tessellation tessellate_cells(DataArray points, CellArrays&& cells, const PolyhedronFaces& faces,
                              std::vector<mesh::Field> fields, int level, std::string_view context) {
  const DataArray* degrees = nullptr;  // VTK's HigherOrderDegrees cell array, when the file has one
  for (const mesh::Field& field : fields)
    if (field.association == mesh::Association::Cell && field.name == "HigherOrderDegrees" &&
        field.data.components() == 3 && field.data.size() == cells.size())
      degrees = &field.data;
  cell_tessellation_detail::Tessellator t(points, cells, faces, degrees, level, context);
  // The output's size first, so that its arrays are allocated once (a level-4 piece would
  // otherwise copy its ids several times as they grow).
  std::size_t out_cells = 0, out_ids = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto begin = static_cast<std::size_t>(cells.offsets[i]);
    const auto end = static_cast<std::size_t>(cells.offsets[i + 1]);
    t.count(i, cells.shapes[i], std::span<const std::int64_t>(cells.connectivity.data() + begin, end - begin),
            out_cells, out_ids);
  }
  if (out_cells > cell_tessellation_detail::kMaxLinearCells)
    fail("{}: at subdivision level {} its cells would make {} linear cells (a piece holds {} at most)", context, level,
         out_cells, cell_tessellation_detail::kMaxLinearCells);
  t.out.offsets.reserve(out_cells + 1);
  t.out.shapes.reserve(out_cells);
  t.out.connectivity.reserve(out_ids);
  t.origin.reserve(out_cells);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto begin = static_cast<std::size_t>(cells.offsets[i]);
    const auto end = static_cast<std::size_t>(cells.offsets[i + 1]);
    t.add(i, cells.shapes[i], std::span<const std::int64_t>(cells.connectivity.data() + begin, end - begin));
  }
  Tessellation result;
  result.split_cells = t.split_cells;
  result.linear_cells = t.linear_cells;
  const bool same_cells = t.origin.size() == cells.size();
  for (mesh::Field& field : fields) {
    if (&field.data == degrees) continue;  // (it describes cells that are no more)
    if (field.association == mesh::Association::Point)
      field.data = cell_tessellation_detail::extend(field.data, t.added, cells);
    if (field.association == mesh::Association::Cell && !same_cells) field.data = gather_tuples(field.data, t.origin);
    result.fields.push_back(std::move(field));
  }
  result.cells = make_unstructured(cell_tessellation_detail::extend(points, t.added, cells), std::move(t.out));
  result.cells.verify(context);
  return result;
}

std::string tessellation_warning(std::string_view file, std::uint64_t split, std::uint64_t produced, int level) {
  return fmt::format("{}: {} nonlinear or polyhedral cell{} tessellated into {} linear cells (subdivision level {})",
                     file, split, split == 1 ? "" : "s", produced, std::clamp(level, 0, mesh::kMaxSubdivision));
}

}  // namespace strata::io
