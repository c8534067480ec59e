#include "io/pvtu.hpp"

#include <filesystem>
#include <string_view>
#include <system_error>

#include "core/array_view.hpp"
#include "io/piece_merge.hpp"
#include "io/vtk_cell_export.hpp"
#include "io/vtk_xml_document.hpp"
#include "io/vtk_xml_writer.hpp"
#include "io/vtu_reader.hpp"

namespace strata::io {
namespace {

namespace fs = std::filesystem;
using mesh::Association;

constexpr std::string_view kPvtuType = "PUnstructuredGrid";

// ---- Reading the index -------------------------------------------------------------------

PvtuArray parse_array(const VtkXmlDocument& doc, pugi::xml_node node) {
  PvtuArray array;
  array.name = node.attribute("Name").value();
  array.type = node.attribute("type").value();
  // Pieces are matched to declarations by name: an unnamed one could match nothing.
  if (array.name.empty()) doc.error(node, "has no Name attribute");
  if (array.type != "String" && !dtype_from_name(array.type)) doc.error(node, "unknown type '{}'", array.type);
  const std::uint64_t components = doc.count_attribute(node, "NumberOfComponents", 1);
  if (components < 1 || components > std::uint64_t{1} << 20) doc.error(node, "{} components", components);
  array.components = static_cast<int>(components);
  return array;
}

// Whether strata holds a declared array as a field: not text, nor wider than a DataArray
// (the pieces' readers set those aside).
bool held(const PvtuArray& array) { return array.type != "String" && array.components <= kMaxComponents; }

std::vector<PvtuArray> parse_arrays(const VtkXmlDocument& doc, pugi::xml_node section) {
  std::vector<PvtuArray> arrays;
  for (pugi::xml_node node : section.children("PDataArray")) arrays.push_back(parse_array(doc, node));
  return arrays;
}

// Sources are relative to the .pvtu's folder, not to the working directory.
std::string resolve_source(const std::string& pvtu_path, const std::string& source) {
  const fs::path path(source);
  if (path.is_absolute()) return source;
  return (fs::path(pvtu_path).parent_path() / path).string();
}

// ---- Checking a piece against the index --------------------------------------------------

[[noreturn]] void piece_fail(const PvtuIndex& index, std::size_t piece, std::string_view message) {
  const PvtuPiece& p = index.pieces[piece];
  fail_at(p.where, "piece {} ({}): {}", piece, p.source, message);
}

// The piece's field that `declared` names, checked against the declaration.
const mesh::Field& declared_field(const PvtuIndex& index, std::size_t piece, const mesh::Mesh& m,
                                  const PvtuArray& declared, Association association) {
  const mesh::Field* field = m.fields().find(declared.name, association);
  if (!field)
    piece_fail(index, piece,
               fmt::format("has no {} array '{}' (the .pvtu declares {} x {}; the piece has: {})",
                           mesh::association_name(association), declared.name, declared.type, declared.components,
                           m.fields().empty() ? std::string("no fields") : m.fields().describe()));
  const std::string_view type = dtype_name(field->data.dtype());
  if (type != declared.type || field->data.components() != declared.components)
    piece_fail(
        index, piece,
        fmt::format("{} array '{}' is {} x {} but the .pvtu declares {} x {}", mesh::association_name(association),
                    declared.name, type, field->data.components(), declared.type, declared.components));
  return *field;
}

void check_points(const PvtuIndex& index, std::size_t piece, const mesh::Mesh& m) {
  // Integer points are read as Float64, so only a declared floating type can be compared.
  if (index.points_type != "Float32" && index.points_type != "Float64") return;
  if (m.point_count() == 0) return;
  const auto& cells = std::get<mesh::UnstructuredMesh>(m.geometry());
  const std::string_view type = dtype_name(cells.points().dtype());
  if (type != index.points_type)
    piece_fail(index, piece, fmt::format("points are {} but the .pvtu declares {}", type, index.points_type));
}

// ---- Writing -----------------------------------------------------------------------------

std::vector<PvtuArray> declarations(const mesh::Mesh& m, Association association) {
  std::vector<PvtuArray> out;
  for (const auto& field : m.fields().all())
    if (field.association == association)
      out.push_back(PvtuArray{field.name, std::string(dtype_name(field.data.dtype())), field.data.components()});
  return out;
}

bool same_declarations(const std::vector<PvtuArray>& a, const std::vector<PvtuArray>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].components != b[i].components) return false;
  return true;
}

std::string describe(const std::vector<PvtuArray>& arrays) {
  if (arrays.empty()) return "none";
  std::string out;
  for (const auto& a : arrays)
    out += fmt::format("{}{} ({} x {})", out.empty() ? "" : ", ", a.name, a.type, a.components);
  return out;
}

void write_declarations(VtkXmlWriter& writer, std::string_view section, const std::vector<PvtuArray>& arrays) {
  writer.open(section);
  for (const auto& a : arrays)
    writer.leaf("PDataArray",
                {{"type", a.type}, {"Name", a.name}, {"NumberOfComponents", std::to_string(a.components)}});
  writer.close();
}

// `piece_file` as the .pvtu at `pvtu_path` must name it: relative to the .pvtu's folder.
std::string relative_to_index(const std::string& pvtu_path, const std::string& piece_file) {
  const fs::path folder = fs::absolute(fs::path(pvtu_path)).parent_path().lexically_normal();
  const fs::path file = fs::absolute(fs::path(piece_file)).lexically_normal();
  const fs::path relative = file.lexically_relative(folder);
  return (relative.empty() ? file : relative).generic_string();
}

// Every piece must declare what the index declares, or VTK's reader rejects the dataset.
void check_pieces_agree(const std::vector<mesh::Mesh>& pieces, const std::string& path, std::size_t prototype) {
  const auto points = declarations(pieces[prototype], Association::Point);
  const auto cells = declarations(pieces[prototype], Association::Cell);
  const DType point_type = exported_points_dtype(pieces[prototype]);
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    const auto mine = declarations(pieces[i], Association::Point);
    if (!same_declarations(mine, points))
      fail("{}: piece {} has the point fields {} but piece {} has {}", path, i, describe(mine), prototype,
           describe(points));
    const auto my_cells = declarations(pieces[i], Association::Cell);
    if (!same_declarations(my_cells, cells))
      fail("{}: piece {} has the cell fields {} but piece {} has {}", path, i, describe(my_cells), prototype,
           describe(cells));
    const DType my_points = exported_points_dtype(pieces[i]);
    if (pieces[i].point_count() > 0 && my_points != point_type)
      fail("{}: piece {} has {} points but piece {} has {}", path, i, dtype_name(my_points), prototype,
           dtype_name(point_type));
  }
}

}  // namespace

PvtuIndex read_pvtu_index(const std::string& path) {
  const VtkXmlDocument doc(FileBuffer::read(path), kPvtuType);
  const pugi::xml_node grid = doc.dataset();
  PvtuIndex index;
  index.path = path;
  if (const pugi::xml_node points = grid.child("PPoints").child("PDataArray")) {
    const PvtuArray array = parse_array(doc, points);
    if (array.components != 3) doc.error(points, "points must have 3 components, not {}", array.components);
    index.points_type = array.type;
  }
  index.point_arrays = parse_arrays(doc, grid.child("PPointData"));
  index.cell_arrays = parse_arrays(doc, grid.child("PCellData"));
  for (pugi::xml_node node : grid.children("Piece")) {
    const std::string source = node.attribute("Source").value();
    if (source.empty()) doc.error(node, "piece {} has no Source attribute", index.pieces.size());
    index.pieces.push_back(PvtuPiece{source, resolve_source(path, source), doc.location(node)});
  }
  if (index.pieces.empty()) doc.error(grid, "no <Piece> element");
  index.field_data = read_field_data(doc);
  return index;
}

mesh::Mesh read_pvtu_piece(const PvtuIndex& index, std::size_t piece, const ReadOptions& options) {
  if (piece >= index.pieces.size())
    fail("{}: piece {} does not exist (the file lists {})", index.path, piece, index.pieces.size());
  mesh::Mesh whole;
  try {
    whole = read_vtu(index.pieces[piece].path, options);
  } catch (const Error& e) {
    piece_fail(index, piece, e.what());
  }
  check_points(index, piece, whole);
  // Only the declared arrays, in the declared order, as VTK's reader gives them.
  mesh::Mesh out(whole.geometry());
  for (const auto& declared : index.point_arrays)
    if (held(declared)) out.add_field(declared_field(index, piece, whole, declared, Association::Point));
  for (const auto& declared : index.cell_arrays)
    if (held(declared)) out.add_field(declared_field(index, piece, whole, declared, Association::Cell));
  for (const auto& array : whole.fields().set_aside()) out.fields().set_aside(array);
  // VTK writes FieldData into the .pvtu and every piece; the .pvtu's wins.
  for (const auto& field : index.field_data) out.add_field(field);
  if (index.field_data.empty())
    for (const auto& field : whole.fields().all())
      if (field.association == Association::Global) out.add_field(field);
  return out;
}

mesh::Mesh read_pvtu(const std::string& path, const ReadOptions& options) {
  const PvtuIndex index = read_pvtu_index(path);
  return read_pvtu_pieces(index, 0, index.pieces.size(), options);
}

namespace {

/// An empty array of a declared VTK type ("Float32", ...) and components.
DataArray empty_array(const PvtuArray& a, const PvtuIndex& index) {
  const auto type = dtype_from_name(a.type);
  if (!type) fail("{}: array '{}' has the type {}, which has no values to read", index.path, a.name, a.type);
  return dispatch_dtype(*type, [&](auto zero) { return DataArray::owned(std::vector<decltype(zero)>{}, a.components); });
}

mesh::Mesh declared_but_empty(const PvtuIndex& index) {
  const std::string points = index.points_type.empty() ? "Float32" : index.points_type;
  mesh::Mesh m(mesh::UnstructuredMesh(empty_array({"Points", points, 3}, index), mesh::CellShape::Tetra,
                                      DataArray::owned(std::vector<std::int32_t>{})));
  for (const auto& a : index.point_arrays)
    if (held(a)) m.add_field({a.name, Association::Point, empty_array(a, index)});
  for (const auto& a : index.cell_arrays)
    if (held(a)) m.add_field({a.name, Association::Cell, empty_array(a, index)});
  for (const auto& f : index.field_data) m.add_field(f);
  return m;
}

}  // namespace

mesh::Mesh read_pvtu_pieces(const PvtuIndex& index, std::size_t first, std::size_t last, const ReadOptions& options) {
  if (first > last || last > index.pieces.size())
    fail("{}: pieces {}..{} asked for, of {}", index.path, first, last, index.pieces.size());
  if (first == last) return declared_but_empty(index);
  std::vector<MeshPiece> pieces;
  std::vector<mesh::Field> globals;
  std::vector<mesh::SetAsideArray> set_aside;
  for (std::size_t i = first; i < last; ++i) {
    const mesh::Mesh piece = read_pvtu_piece(index, i, options);
    for (const auto& array : piece.fields().set_aside()) set_aside.push_back(array);
    MeshPiece part{std::get<mesh::UnstructuredMesh>(piece.geometry()), {}, index.pieces[i].where};
    // Each piece has the dataset's FieldData (or none); the first piece that has any gives it.
    const bool take_globals = globals.empty();
    for (const auto& field : piece.fields().all()) {
      if (field.association != Association::Global)
        part.fields.push_back(field);
      else if (take_globals)
        globals.push_back(field);
    }
    pieces.push_back(std::move(part));
  }
  mesh::Mesh merged = merge_pieces(std::move(pieces));
  for (auto& field : globals) merged.add_field(std::move(field));
  for (auto& array : set_aside) merged.fields().set_aside(std::move(array));
  return merged;
}

std::string pvtu_piece_path(const std::string& pvtu_path, int piece) {
  if (piece < 0) fail("{}: piece number {} is negative", pvtu_path, piece);
  const fs::path path(pvtu_path);
  const std::string stem = path.stem().string();
  return (path.parent_path() / stem / fmt::format("{}_{}.vtu", stem, piece)).string();
}

void write_pvtu_piece(const mesh::Mesh& mesh, const std::string& pvtu_path, int piece, const VtuWriteOptions& options) {
  const std::string file = pvtu_piece_path(pvtu_path, piece);
  // Every rank may create the folder at once; one that exists already is no error.
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  if (ec) fail("{}: cannot create the folder for {}: {}", pvtu_path, file, ec.message());
  write_vtu(mesh, file, options);
}

void write_pvtu_index(const std::string& path, const std::vector<std::string>& piece_files,
                      const mesh::Mesh& prototype) {
  if (piece_files.empty()) fail("{}: a .pvtu needs at least one piece", path);
  // Ascii: the index has no arrays but FieldData, and stays readable text.
  VtkXmlWriter writer(kPvtuType, VtuWriteOptions{.encoding = VtuWriteOptions::Encoding::Ascii});
  writer.open(kPvtuType, {{"GhostLevel", "0"}});
  write_field_data(writer, prototype.fields());  // as VTK does; the pieces carry it too
  write_declarations(writer, "PPointData", declarations(prototype, Association::Point));
  write_declarations(writer, "PCellData", declarations(prototype, Association::Cell));
  writer.open("PPoints");
  writer.leaf("PDataArray", {{"type", std::string(dtype_name(exported_points_dtype(prototype)))},
                             {"Name", "Points"},
                             {"NumberOfComponents", "3"}});
  writer.close();
  for (const auto& file : piece_files) writer.leaf("Piece", {{"Source", relative_to_index(path, file)}});
  writer.write_file(path);
}

void write_pvtu(const std::vector<mesh::Mesh>& pieces, const std::string& path, const VtuWriteOptions& options) {
  if (pieces.empty()) fail("{}: a .pvtu needs at least one piece", path);
  // The point type comes from a piece that has points: an empty piece's says nothing.
  std::size_t prototype = 0;
  while (prototype + 1 < pieces.size() && pieces[prototype].point_count() == 0) ++prototype;
  if (pieces[prototype].point_count() == 0) prototype = 0;
  check_pieces_agree(pieces, path, prototype);
  std::vector<std::string> files;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    write_pvtu_piece(pieces[i], path, static_cast<int>(i), options);
    files.push_back(pvtu_piece_path(path, static_cast<int>(i)));
  }
  write_pvtu_index(path, files, pieces[prototype]);
}

}  // namespace strata::io
