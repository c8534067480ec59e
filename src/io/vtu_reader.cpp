#include "io/vtu_reader.hpp"

#include <atomic>
#include <cstring>
#include <limits>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/cell_arrays.hpp"
#include "io/owned_array.hpp"
#include "io/piece_merge.hpp"
#include "io/vtk_xml_document.hpp"
#include "io/vtk_xml_parser.hpp"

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


}  // namespace

std::optional<DataArray> VtkXmlParser::array(pugi::xml_node node, std::optional<std::uint64_t> tuples) const {
  const std::string_view type = node.attribute("type").value();
  if (type == "String") return std::nullopt;
  const auto dtype = dtype_from_name(type);
  if (!dtype) doc_.error(node, "unknown type '{}'", type);
  const std::uint64_t components = doc_.count_attribute(node, "NumberOfComponents", 1);
  if (components < 1 || components > static_cast<std::uint64_t>(kMaxComponents))
    doc_.error(node, "{} components (strata reads 1 to {})", components, kMaxComponents);
  const ArrayRequest request{*dtype, static_cast<int>(components), tuples, VtkXmlDocument::describe(node), &budget_};
  return decode_array(doc_.array_source(node), request, doc_.format(), doc_.buffer());
}

DataArray VtkXmlParser::integer_array(pugi::xml_node node, std::uint64_t tuples) const {
  auto values = array(node, tuples);
  if (!values || !dtype_is_integer(values->dtype()) || values->components() != 1)
    doc_.error(node, "must be one integer per entry, not {}", node.attribute("type").value());
  return *values;
}

DataArray VtkXmlParser::points(pugi::xml_node piece, std::uint64_t count) const {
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


namespace {

template <class Id>
DataArray strata_offsets(const VtkXmlDocument& doc, pugi::xml_node node, const DataArray& vtk,
                         std::uint64_t connectivity_size) {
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
    doc.error(node, "cell {} ends at offset {}: offsets must not decrease and must stay within the {} ids", i,
               vtk.as_int64(i), connectivity_size);
  }
  return result;
}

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

}  // namespace

// Checks every type code; returns the shape when all cells have the same one.
std::optional<CellShape> VtkXmlParser::check_types(pugi::xml_node node, const DataArray& types) const {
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

mesh::UnstructuredMesh VtkXmlParser::cells(pugi::xml_node piece, DataArray points, std::uint64_t count) const {
  const pugi::xml_node cells = piece.child("Cells");
  const pugi::xml_node connectivity_node = named_array(cells, "connectivity");
  const pugi::xml_node offsets_node = named_array(cells, "offsets");
  const pugi::xml_node types_node = named_array(cells, "types");
  if (!connectivity_node || !offsets_node || !types_node) {
    if (count == 0)
      return mesh::UnstructuredMesh(std::move(points), DataArray::owned(std::vector<std::uint8_t>{}),
                                    DataArray::owned(std::vector<std::int64_t>{0}),
                                    DataArray::owned(std::vector<std::int64_t>{}));
    doc_.error(piece, "<Cells> needs connectivity, offsets and types arrays");
  }
  const DataArray vtk_offsets = integer_array(offsets_node, count);
  DataArray types = integer_array(types_node, count);
  const std::int64_t last = count == 0 ? 0 : vtk_offsets.as_int64(static_cast<std::size_t>(count - 1));
  if (last < 0) doc_.error(offsets_node, "the last offset is {}", last);
  DataArray connectivity = integer_array(connectivity_node, static_cast<std::uint64_t>(last));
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
  const std::optional<CellShape> single = check_types(types_node, types);
  // One shape whose cells lie back to back needs only the connectivity.
  if (single && regular_offsets(vtk_offsets, mesh::vertex_count(*single)))
    return mesh::UnstructuredMesh(std::move(points), *single, std::move(connectivity));
  const auto size = static_cast<std::uint64_t>(last);
  DataArray offsets = connectivity.dtype() == DType::Int32
                          ? strata_offsets<std::int32_t>(doc_, offsets_node, vtk_offsets, size)
                          : strata_offsets<std::int64_t>(doc_, offsets_node, vtk_offsets, size);
  return mesh::UnstructuredMesh(std::move(points), std::move(types), std::move(offsets), std::move(connectivity));
}

std::vector<mesh::Field> VtkXmlParser::fields(pugi::xml_node section, Association association,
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

MeshPiece VtkXmlParser::piece(pugi::xml_node element) const {
  const std::uint64_t point_count = doc_.count_attribute(element, "NumberOfPoints");
  const std::uint64_t cell_count = doc_.count_attribute(element, "NumberOfCells");
  MeshPiece piece;
  piece.where = doc_.location(element);
  try {
    piece.cells = cells(element, points(element, point_count), cell_count);
  } catch (const Error& e) {
    if (e.where()) throw;
    doc_.error(element, "{}", e.message());
  }
  try {
    piece.cells.verify(VtkXmlDocument::describe(element));
  } catch (const Error& e) {
    fail_at(piece.where, "{}", e.message());
  }
  piece.fields = fields(element.child("PointData"), Association::Point, point_count);
  auto cell_fields = fields(element.child("CellData"), Association::Cell, cell_count);
  for (auto& field : cell_fields) piece.fields.push_back(std::move(field));
  return piece;
}

namespace {

// PolyData's cell sections in VTK's order, which is also the order of its cell data.
constexpr std::array<const char*, 4> kPolySections = {"Verts", "Lines", "Polys", "Strips"};

}  // namespace

mesh::UnstructuredMesh VtkXmlParser::poly_cells(pugi::xml_node piece, DataArray points, std::vector<std::size_t>& origin,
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

MeshPiece VtkXmlParser::poly_piece(pugi::xml_node element) const {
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

namespace {

// Reads every <Piece> of a VTK XML dataset with `read_piece`, merges them, and adds FieldData.
mesh::Mesh read_xml_mesh(std::shared_ptr<const FileBuffer> buffer, std::string_view dataset_type,
                         MeshPiece (VtkXmlParser::*read_piece)(pugi::xml_node) const) {
  const VtkXmlDocument document(std::move(buffer), dataset_type);
  const VtkXmlParser parser(document);
  std::vector<MeshPiece> pieces;
  for (pugi::xml_node element : document.dataset().children("Piece")) pieces.push_back((parser.*read_piece)(element));
  if (pieces.empty()) document.error(document.dataset(), "no <Piece> element");
  mesh::Mesh mesh = merge_pieces(std::move(pieces));
  for (auto& field : parser.fields(document.dataset().child("FieldData"), Association::Global, std::nullopt))
    mesh.add_field(std::move(field));
  for (const auto& array : parser.set_aside()) mesh.fields().set_aside(array);
  return mesh;
}

}  // namespace

std::vector<mesh::Field> read_field_data(const VtkXmlDocument& document) {
  return VtkXmlParser(document).fields(document.dataset().child("FieldData"), Association::Global, std::nullopt);
}

mesh::Mesh read_vtu(const std::string& path) { return read_vtu_buffer(FileBuffer::read(path)); }

mesh::Mesh read_vtu_buffer(std::shared_ptr<const FileBuffer> buffer) {
  return read_xml_mesh(std::move(buffer), "UnstructuredGrid", &VtkXmlParser::piece);
}

mesh::Mesh read_vtp(const std::string& path) { return read_vtp_buffer(FileBuffer::read(path)); }

mesh::Mesh read_vtp_buffer(std::shared_ptr<const FileBuffer> buffer) {
  return read_xml_mesh(std::move(buffer), "PolyData", &VtkXmlParser::poly_piece);
}

}  // namespace strata::io
