#include "io/vtu_reader.hpp"

#include <atomic>
#include <cstring>
#include <limits>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/cell_arrays.hpp"
#include "io/cell_tessellation.hpp"
#include "io/owned_array.hpp"
#include "io/piece_merge.hpp"
#include "io/vtk_xml_document.hpp"
#include "io/vtk_xml_parser.hpp"
#include "mesh/nonlinear_cells.hpp"

namespace strata::io {
namespace {

using mesh::Association;
using mesh::CellShape;

// The smallest index any thread reported, so that errors do not depend on scheduling.
struct FirstIndex {
  std::atomic<std::size_t> index{SIZE_MAX};
  void record(std::size_t i) {
    std::size_t current = index.load();
    while (i < current && !index.compare_exchange_weak(current, i)) {
    }
  }
  bool any() const { return index.load() != SIZE_MAX; }
};

pugi::xml_node named_array(pugi::xml_node parent, const char* name) {
  for (pugi::xml_node node : parent.children("DataArray"))
    if (std::strcmp(node.attribute("Name").value(), name) == 0) return node;
  return {};
}

// A piece's cells as read: linear ones as a mesh, or, when some cell is nonlinear or a
// polyhedron, VTK's cells as they are for cell_tessellation (with the points, which grow).
struct VtuCells {
  mesh::UnstructuredMesh linear;
  std::optional<CellArrays> vtk;
  PolyhedronFaces faces;
  DataArray points;
};

constexpr std::uint8_t kVtuPixel = 8, kVtuVoxel = 11;

bool has_raster_cells(const DataArray& types) {
  const auto codes = types.view<std::uint8_t>();
  std::atomic<bool> found{false};
  for_each_chunk(IndexRange{0, codes.size()}, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (codes(i) == kVtuPixel || codes(i) == kVtuVoxel) {
        found = true;
        return;
      }
  });
  return found;
}

// A pixel's or voxel's vertices go in raster order; a quad's and hexahedron's around each
// face: swap 2 and 3 (and 6 and 7). Cells whose offsets are bad are left for the checks.
void reorder_raster_cells(std::vector<std::uint8_t>& codes, const DataArray& vtk_offsets,
                          std::vector<std::int64_t>& ids) {
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] != kVtuPixel && codes[i] != kVtuVoxel) continue;
    const bool voxel = codes[i] == kVtuVoxel;
    const std::int64_t end = vtk_offsets.as_int64(i), begin = end - (voxel ? 8 : 4);
    if (begin < 0 || end > static_cast<std::int64_t>(ids.size()) || (i > 0 && vtk_offsets.as_int64(i - 1) != begin))
      continue;
    codes[i] = static_cast<std::uint8_t>(voxel ? CellShape::Hexahedron : CellShape::Quad);
    std::int64_t* v = ids.data() + begin;
    std::swap(v[2], v[3]);
    if (voxel) std::swap(v[6], v[7]);
  }
}

bool any_nonlinear(const DataArray& types) {
  const auto codes = types.view<std::uint8_t>();
  for (std::size_t i = 0; i < codes.size(); ++i)
    if (mesh::nonlinear_type(codes(i))) return true;
  return false;
}

class VtuParser {
 public:
  explicit VtuParser(const VtkXmlDocument& document, int subdivision = 1)
      : doc_(document), budget_(read_budget(document.buffer()->size())), subdivision_(subdivision) {}

  MeshPiece piece(pugi::xml_node element) const;
  MeshPiece poly_piece(pugi::xml_node element) const;
  std::vector<mesh::Field> fields(pugi::xml_node section, Association association,
                                  std::optional<std::uint64_t> tuples) const;
  /// The arrays of every section read so far that strata cannot hold (see fields()).
  const std::vector<mesh::SetAsideArray>& set_aside() const { return set_aside_; }
  /// Nonlinear and polyhedral cells read so far, and the linear cells they became.
  std::uint64_t split_cells() const { return split_cells_; }
  std::uint64_t linear_cells() const { return linear_cells_; }
  /// The array's values, or nullopt for a String array (which strata has no use for);
  /// `narrow_ids`: see ArrayRequest.
  std::optional<DataArray> array(pugi::xml_node node, std::optional<std::uint64_t> tuples,
                                 bool narrow_ids = false) const;
  DataArray points(pugi::xml_node piece, std::uint64_t count) const;

 private:
  DataArray integer_array(pugi::xml_node node, std::uint64_t tuples, bool narrow_ids = false) const;
  VtuCells cells(pugi::xml_node piece, DataArray points, std::uint64_t count) const;
  VtuCells vtk_cells(pugi::xml_node cells, DataArray points, const DataArray& offsets, const DataArray& types,
                     const DataArray& connectivity, std::uint64_t count) const;
  template <class Id>
  DataArray strata_offsets(pugi::xml_node node, const DataArray& vtk, std::uint64_t connectivity_size) const;
  std::optional<CellShape> check_types(pugi::xml_node node, const DataArray& types) const;
  mesh::UnstructuredMesh poly_cells(pugi::xml_node piece, DataArray points, std::vector<std::size_t>& origin,
                                    std::uint64_t& vtk_cells) const;

  const VtkXmlDocument& doc_;
  mutable std::uint64_t budget_;  // shared by every array of the file
  mutable std::vector<mesh::SetAsideArray> set_aside_;
  int subdivision_;
  mutable std::uint64_t split_cells_ = 0, linear_cells_ = 0;
};

std::optional<DataArray> VtuParser::array(pugi::xml_node node, std::optional<std::uint64_t> tuples,
                                          bool narrow_ids) const {
  const std::string_view type = node.attribute("type").value();
  if (type == "String") return std::nullopt;
  const auto dtype = dtype_from_name(type);
  if (!dtype) doc_.error(node, "unknown type '{}'", type);
  const std::uint64_t components = doc_.count_attribute(node, "NumberOfComponents", 1);
  if (components < 1 || components > static_cast<std::uint64_t>(kMaxComponents))
    doc_.error(node, "{} components (strata reads 1 to {})", components, kMaxComponents);
  const ArrayRequest request{*dtype,   static_cast<int>(components), tuples, VtkXmlDocument::describe(node),
                             &budget_, narrow_ids};
  return decode_array(doc_.array_source(node), request, doc_.format(), doc_.buffer());
}

DataArray VtuParser::integer_array(pugi::xml_node node, std::uint64_t tuples, bool narrow_ids) const {
  auto values = array(node, tuples, narrow_ids);
  if (!values || !dtype_is_integer(values->dtype()) || values->components() != 1)
    doc_.error(node, "must be one integer per entry, not {}", node.attribute("type").value());
  return *values;
}

DataArray VtuParser::points(pugi::xml_node piece, std::uint64_t count) const {
  const pugi::xml_node node = piece.child("Points").child("DataArray");
  if (!node) {
    if (count == 0) return owned_array(std::vector<float>{}, 3);
    doc_.error(piece, "has {} points but no <Points> array", count);
  }
  auto values = array(node, count);
  if (!values || values->components() != 3) doc_.error(node, "points must have 3 components");
  if (values->dtype() == DType::Float32 || values->dtype() == DType::Float64) return *values;
  return convert_array(*values, DType::Float64);
}

template <class Id>
DataArray VtuParser::strata_offsets(pugi::xml_node node, const DataArray& vtk, std::uint64_t connectivity_size) const {
  // VTK stores where each cell ends; strata wants where each starts plus the end of the last.
  const std::size_t n = vtk.size();
  std::span<std::byte> bytes;
  DataArray result = uninitialized_array(dtype_v<Id>, n + 1, 1, bytes);
  Id* out = reinterpret_cast<Id*>(bytes.data());
  out[0] = 0;
  FirstIndex bad;
  const auto limit = static_cast<std::int64_t>(connectivity_size);
  vtk.visit([&](auto view) {
    for_each_chunk(IndexRange{0, n}, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const auto value = static_cast<std::int64_t>(view(i));
        const auto previous = i == 0 ? std::int64_t{0} : static_cast<std::int64_t>(view(i - 1));
        if (value < previous || value > limit) {
          bad.record(i);
          return;
        }
        out[i + 1] = static_cast<Id>(value);
      }
    });
  });
  if (bad.any()) {
    const std::size_t i = bad.index.load();
    doc_.error(node, "cell {} ends at offset {}: offsets must not decrease and must stay within the {} ids", i,
               vtk.as_int64(i), connectivity_size);
  }
  return result;
}

// True when cell i ends at (i + 1) * per_cell for every i: one shape's cells back to back.
bool regular_offsets(const DataArray& vtk, std::int64_t per_cell) {
  FirstIndex irregular;
  vtk.visit([&](auto view) {
    for_each_chunk(IndexRange{0, view.size()}, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (static_cast<std::int64_t>(view(i)) != static_cast<std::int64_t>(i + 1) * per_cell) {
          irregular.record(i);
          return;
        }
    });
  });
  return !irregular.any();
}

// Checks every type code; returns the shape when all cells have the same one.
std::optional<CellShape> VtuParser::check_types(pugi::xml_node node, const DataArray& types) const {
  const auto codes = types.view<std::uint8_t>();
  if (codes.empty()) return std::nullopt;
  FirstIndex bad;
  std::atomic<bool> mixed{false};
  const std::uint8_t first = codes(0);
  for_each_chunk(IndexRange{0, codes.size()}, [&](std::size_t begin, std::size_t end) {
    bool local_mixed = false;
    for (std::size_t i = begin; i < end; ++i) {
      const std::uint8_t code = codes(i);
      if (!mesh::is_valid_shape(code)) {
        bad.record(i);
        return;
      }
      local_mixed |= code != first;
    }
    if (local_mixed) mixed = true;
  });
  if (bad.any())
    doc_.error(node, "cell {} has unknown or unsupported cell type {}", bad.index.load(),
               types.as_int64(bad.index.load()));
  if (mixed) return std::nullopt;
  return static_cast<CellShape>(first);
}

// VTK's cells as they are, with a polyhedron's faces: `faces` holds each polyhedron's stream
// and `faceoffsets` where each cell's ends (-1 for cells that are no polyhedron).
VtuCells VtuParser::vtk_cells(pugi::xml_node cells, DataArray points, const DataArray& offsets, const DataArray& types,
                              const DataArray& connectivity, std::uint64_t count) const {
  VtuCells out;
  out.points = std::move(points);
  CellArrays& vtk = out.vtk.emplace();
  const auto codes = types.view<std::uint8_t>();
  vtk.shapes.reserve(count);
  vtk.connectivity = connectivity.to_vector<std::int64_t>();
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t end = offsets.as_int64(i);
    if (end < vtk.offsets.back() || end > static_cast<std::int64_t>(vtk.connectivity.size()))
      doc_.error(named_array(cells, "offsets"),
                 "cell {} ends at offset {}: offsets must not decrease and must stay within the {} ids", i, end,
                 vtk.connectivity.size());
    vtk.shapes.push_back(codes(i));
    vtk.offsets.push_back(end);
  }
  const pugi::xml_node faces_node = named_array(cells, "faces");
  const pugi::xml_node face_offsets_node = named_array(cells, "faceoffsets");
  if (!faces_node || !face_offsets_node) return out;
  const std::vector<std::int64_t> ends = integer_array(face_offsets_node, count).to_vector<std::int64_t>();
  std::int64_t size = 0;
  for (std::int64_t end : ends) size = std::max(size, end);
  out.faces.stream = integer_array(faces_node, static_cast<std::uint64_t>(size)).to_vector<std::int64_t>();
  // A cell's faces start where the previous polyhedron's end; cells that are no polyhedron
  // have none (VTK's faceoffsets give -1 for them).
  out.faces.begin.assign(1, 0);
  for (std::size_t i = 0; i < ends.size(); ++i) {
    const std::int64_t begin = out.faces.begin.back();
    const std::int64_t end = ends[i] < 0 ? begin : ends[i];
    if (end < begin)
      doc_.error(face_offsets_node, "cell {} ends at face offset {}, before its start {}", i, end, begin);
    out.faces.begin.push_back(end);
  }
  return out;
}

VtuCells VtuParser::cells(pugi::xml_node piece, DataArray points, std::uint64_t count) const {
  const pugi::xml_node cells = piece.child("Cells");
  const pugi::xml_node connectivity_node = named_array(cells, "connectivity");
  const pugi::xml_node offsets_node = named_array(cells, "offsets");
  const pugi::xml_node types_node = named_array(cells, "types");
  if (!connectivity_node || !offsets_node || !types_node) {
    if (count == 0)
      return {mesh::UnstructuredMesh(std::move(points), DataArray::owned(std::vector<std::uint8_t>{}),
                                     DataArray::owned(std::vector<std::int64_t>{0}),
                                     DataArray::owned(std::vector<std::int64_t>{})),
              {},
              {},
              {}};
    doc_.error(piece, "<Cells> needs connectivity, offsets and types arrays");
  }
  const DataArray vtk_offsets = integer_array(offsets_node, count);
  DataArray types = integer_array(types_node, count);
  const std::int64_t last = count == 0 ? 0 : vtk_offsets.as_int64(static_cast<std::size_t>(count - 1));
  if (last < 0) doc_.error(offsets_node, "the last offset is {}", last);
  DataArray connectivity = integer_array(connectivity_node, static_cast<std::uint64_t>(last), true);
  // Ids become Int32 whenever they fit (Int32 files are viewed as they are): that halves the
  // memory traffic of every filter pass. Otherwise, and when offsets would not fit, Int64.
  connectivity = narrow_ids(connectivity);
  if (types.dtype() != DType::UInt8) {
    // Codes that do not fit a byte are no cell type strata knows; make them 0 (invalid).
    types = types.visit([&](auto view) {
      std::vector<std::uint8_t> codes(view.size());
      for (std::size_t i = 0; i < view.size(); ++i) {
        const auto code = static_cast<std::int64_t>(view(i));
        codes[i] = code >= 0 && code < 256 ? static_cast<std::uint8_t>(code) : 0;
      }
      return DataArray::owned(std::move(codes));
    });
  }
  if (has_raster_cells(types)) {
    // Pixels and voxels are read as quads and hexahedra: their ids are reordered, so the
    // connectivity becomes an owned copy.
    std::vector<std::uint8_t> codes = types.to_vector<std::uint8_t>();
    std::vector<std::int64_t> ids = as_dtype(connectivity, DType::Int64).to_vector<std::int64_t>();
    reorder_raster_cells(codes, vtk_offsets, ids);
    types = DataArray::owned(std::move(codes));
    connectivity = narrow_ids(owned_array(std::move(ids)));
  }
  if (any_nonlinear(types)) return vtk_cells(cells, std::move(points), vtk_offsets, types, connectivity, count);
  const std::optional<CellShape> single = check_types(types_node, types);
  // One shape whose cells lie back to back needs only the connectivity.
  if (single && regular_offsets(vtk_offsets, mesh::vertex_count(*single)))
    return {mesh::UnstructuredMesh(std::move(points), *single, std::move(connectivity)), {}, {}, {}};
  const auto size = static_cast<std::uint64_t>(last);
  DataArray offsets = connectivity.dtype() == DType::Int32
                          ? strata_offsets<std::int32_t>(offsets_node, vtk_offsets, size)
                          : strata_offsets<std::int64_t>(offsets_node, vtk_offsets, size);
  return {mesh::UnstructuredMesh(std::move(points), std::move(types), std::move(offsets), std::move(connectivity)),
          {},
          {},
          {}};
}

std::vector<mesh::Field> VtuParser::fields(pugi::xml_node section, Association association,
                                           std::optional<std::uint64_t> tuples) const {
  std::vector<mesh::Field> out;
  int unnamed = 0;
  for (pugi::xml_node node : section.children("DataArray")) {
    std::string name = node.attribute("Name").value();
    if (name.empty()) name = fmt::format("array{}", unnamed++);
    // Text, and tuples wider than a DataArray holds, are noted and read past: a file is
    // never refused for what strata does not draw.
    const std::string_view type = node.attribute("type").value();
    const std::uint64_t components = doc_.count_attribute(node, "NumberOfComponents", 1);
    if (type == "String" || components > static_cast<std::uint64_t>(kMaxComponents)) {
      const std::string reason =
          type == "String" ? std::string("text")
                           : fmt::format("{} components (strata holds 1 to {})", components, kMaxComponents);
      set_aside_.push_back({name, association, std::string(type), components, reason});
      continue;
    }
    std::optional<std::uint64_t> count = tuples;
    if (association == Association::Global && node.attribute("NumberOfTuples"))
      count = doc_.count_attribute(node, "NumberOfTuples");
    auto values = array(node, count);
    if (!values) continue;
    out.push_back(mesh::Field{std::move(name), association, std::move(*values)});
  }
  return out;
}

MeshPiece VtuParser::piece(pugi::xml_node element) const {
  const std::uint64_t point_count = doc_.count_attribute(element, "NumberOfPoints");
  const std::uint64_t cell_count = doc_.count_attribute(element, "NumberOfCells");
  MeshPiece piece;
  piece.where = doc_.location(element);
  VtuCells read;
  try {
    read = cells(element, points(element, point_count), cell_count);
  } catch (const Error& e) {
    if (e.where()) throw;
    doc_.error(element, "{}", e.message());
  }
  if (!read.vtk) {
    piece.cells = std::move(read.linear);
    try {
      piece.cells.verify(VtkXmlDocument::describe(element));
    } catch (const Error& e) {
      fail_at(piece.where, "{}", e.message());
    }
  }
  piece.fields = fields(element.child("PointData"), Association::Point, point_count);
  auto cell_fields = fields(element.child("CellData"), Association::Cell, cell_count);
  for (auto& field : cell_fields) piece.fields.push_back(std::move(field));
  if (read.vtk) {
    Tessellation linear;
    try {
      linear = tessellate_cells(std::move(read.points), std::move(*read.vtk), read.faces, std::move(piece.fields),
                                subdivision_, VtkXmlDocument::describe(element));
    } catch (const Error& e) {
      fail_at(piece.where, "{}", e.message());
    }
    piece.cells = std::move(linear.cells);
    piece.fields = std::move(linear.fields);
    split_cells_ += linear.split_cells;
    linear_cells_ += linear.linear_cells;
  }
  return piece;
}

// PolyData's cell sections in VTK's order, which is also the order of its cell data.
constexpr std::array<const char*, 4> kPolySections = {"Verts", "Lines", "Polys", "Strips"};

mesh::UnstructuredMesh VtuParser::poly_cells(pugi::xml_node piece, DataArray points, std::vector<std::size_t>& origin,
                                             std::uint64_t& vtk_cells) const {
  CellArrays cells;
  std::size_t cell = 0;
  std::vector<std::int64_t> ids;
  for (int s = 0; s < static_cast<int>(kPolySections.size()); ++s) {
    const char* name = kPolySections[static_cast<std::size_t>(s)];
    const std::uint64_t count = doc_.count_attribute(piece, fmt::format("NumberOf{}", name).c_str(), 0);
    if (count == 0) continue;
    const pugi::xml_node section = piece.child(name);
    const pugi::xml_node connectivity_node = named_array(section, "connectivity");
    const pugi::xml_node offsets_node = named_array(section, "offsets");
    if (!connectivity_node || !offsets_node)
      doc_.error(piece, "has {} {} but no <{}> with connectivity and offsets arrays", count, name, name);
    const DataArray offsets = integer_array(offsets_node, count);
    const std::int64_t last = offsets.as_int64(static_cast<std::size_t>(count - 1));
    if (last < 0) doc_.error(offsets_node, "the last offset is {}", last);
    const DataArray connectivity = integer_array(connectivity_node, static_cast<std::uint64_t>(last));
    std::int64_t begin = 0;
    for (std::size_t i = 0; i < count; ++i, ++cell) {
      const std::int64_t end = offsets.as_int64(i);
      if (end < begin || end > last)
        doc_.error(offsets_node, "cell {} ends at offset {}: offsets must not decrease and must stay within the {} ids",
                   i, end, last);
      ids.clear();
      for (std::int64_t k = begin; k < end; ++k) ids.push_back(connectivity.as_int64(static_cast<std::size_t>(k)));
      if (!add_poly_cell(static_cast<PolySection>(s), ids, cell, cells, origin))
        doc_.error(offsets_node, "cell {} has {} points, too few for {}", i, ids.size(), name);
      begin = end;
    }
  }
  vtk_cells = cell;
  return make_unstructured(std::move(points), std::move(cells));
}

MeshPiece VtuParser::poly_piece(pugi::xml_node element) const {
  const std::uint64_t point_count = doc_.count_attribute(element, "NumberOfPoints");
  MeshPiece piece;
  piece.where = doc_.location(element);
  std::vector<std::size_t> origin;
  std::uint64_t vtk_cells = 0;
  try {
    piece.cells = poly_cells(element, points(element, point_count), origin, vtk_cells);
    piece.cells.verify(VtkXmlDocument::describe(element));
  } catch (const Error& e) {
    if (e.where()) throw;
    doc_.error(element, "{}", e.message());
  }
  piece.fields = fields(element.child("PointData"), Association::Point, point_count);
  for (auto& field : fields(element.child("CellData"), Association::Cell, vtk_cells)) {
    // Cells that were split share their PolyData cell's values.
    if (origin.size() != vtk_cells) field.data = gather_tuples(field.data, origin);
    piece.fields.push_back(std::move(field));
  }
  return piece;
}

// Reads every <Piece> of a VTK XML dataset with `read_piece`, merges them, and adds FieldData.
mesh::Mesh read_xml_mesh(std::shared_ptr<const FileBuffer> buffer, std::string_view dataset_type,
                         MeshPiece (VtuParser::*read_piece)(pugi::xml_node) const, const ReadOptions& options) {
  const std::string name = buffer->name();
  const VtkXmlDocument document(std::move(buffer), dataset_type);
  const VtuParser parser(document, options.subdivision);
  std::vector<MeshPiece> pieces;
  for (pugi::xml_node element : document.dataset().children("Piece")) pieces.push_back((parser.*read_piece)(element));
  if (pieces.empty()) document.error(document.dataset(), "no <Piece> element");
  mesh::Mesh mesh = merge_pieces(std::move(pieces));
  for (auto& field : parser.fields(document.dataset().child("FieldData"), Association::Global, std::nullopt))
    mesh.add_field(std::move(field));
  for (const auto& array : parser.set_aside()) mesh.fields().set_aside(array);
  if (parser.split_cells() > 0)
    report_warning(options,
                   tessellation_warning(name, parser.split_cells(), parser.linear_cells(), options.subdivision));
  return mesh;
}

// The structured readers' view of the parser (vtk_xml_parser.hpp).
class VtuArrayParser final : public VtkXmlParser {
 public:
  explicit VtuArrayParser(const VtkXmlDocument& document) : VtkXmlParser(document), parser_(document) {}
  std::vector<mesh::Field> fields(pugi::xml_node section, Association association,
                                  std::optional<std::uint64_t> tuples) const override {
    return parser_.fields(section, association, tuples);
  }
  const std::vector<mesh::SetAsideArray>& set_aside() const override { return parser_.set_aside(); }
  std::optional<DataArray> array(pugi::xml_node node, std::optional<std::uint64_t> tuples) const override {
    return parser_.array(node, tuples);
  }
  DataArray points(pugi::xml_node piece, std::uint64_t count) const override { return parser_.points(piece, count); }

 private:
  VtuParser parser_;
};

}  // namespace

std::unique_ptr<VtkXmlParser> make_xml_parser(const VtkXmlDocument& document) {
  return std::make_unique<VtuArrayParser>(document);
}

std::vector<mesh::Field> read_field_data(const VtkXmlDocument& document) {
  return VtuParser(document).fields(document.dataset().child("FieldData"), Association::Global, std::nullopt);
}

mesh::Mesh read_vtu(const std::string& path, const ReadOptions& options) {
  return read_vtu_buffer(FileBuffer::read(path), options);
}

mesh::Mesh read_vtu_buffer(std::shared_ptr<const FileBuffer> buffer, const ReadOptions& options) {
  return read_xml_mesh(std::move(buffer), "UnstructuredGrid", &VtuParser::piece, options);
}

mesh::Mesh read_vtp(const std::string& path) { return read_vtp_buffer(FileBuffer::read(path)); }

mesh::Mesh read_vtp_buffer(std::shared_ptr<const FileBuffer> buffer) {
  return read_xml_mesh(std::move(buffer), "PolyData", &VtuParser::poly_piece, {});
}

}  // namespace strata::io
