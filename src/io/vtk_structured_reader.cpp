#include "io/vtk_structured_reader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "core/parallel.hpp"
#include "io/array_ops.hpp"
#include "io/structured_extent.hpp"
#include "io/vtk_xml_document.hpp"
#include "io/vtk_xml_parser.hpp"
#include "io/vtu_reader.hpp"

namespace strata::io {
namespace {

using mesh::Association;

struct StructuredNames {
  std::string_view dataset, parallel;
};

StructuredNames structured_names(StructuredKind kind) {
  switch (kind) {
    case StructuredKind::Image:
      return {"ImageData", "PImageData"};
    case StructuredKind::Curvilinear:
      return {"StructuredGrid", "PStructuredGrid"};
    default:
      return {"RectilinearGrid", "PRectilinearGrid"};
  }
}

// What one <Piece> holds, before the pieces are placed into the whole grid.
struct StructuredPiece {
  Extent extent;
  std::vector<mesh::Field> fields;  // point fields, then cell fields
  std::optional<DataArray> points;  // StructuredGrid
  std::array<DataArray, 3> axes;    // RectilinearGrid: x, y and z coordinates
  SourceLocation where;
  std::string name;  // "piece 2" or "piece 2 (grid/grid_2.vts)", for messages
};

// Where an image's points are: origin + direction * (index * spacing).
struct ImageFrame {
  Vec3d origin{0, 0, 0}, spacing{1, 1, 1};
  std::array<double, 9> direction{1, 0, 0, 0, 1, 0, 0, 0, 1};
  bool axis_aligned() const { return direction == std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}; }
};

struct StructuredDataset {
  StructuredKind kind = StructuredKind::Image;
  std::string file;
  Extent whole;
  ImageFrame frame;
  std::vector<StructuredPiece> pieces;
  std::vector<mesh::Field> globals;
  std::vector<mesh::SetAsideArray> set_aside;
  std::uint64_t file_bytes = 0;  // of every file read, for check_size
};

// Memory a grid needs beyond its files' arrays (expanded points, the coverage map) is
// bounded by what the files could decode into, so that an extent alone cannot ask for
// terabytes: `count` items of `what` may not exceed read_budget of the files' bytes.
void check_size(const StructuredDataset& d, std::uint64_t count, std::string_view what) {
  const std::uint64_t limit = read_budget(d.file_bytes);
  if (count > limit)
    fail("{}: the WholeExtent asks for {} {}, more than the file's {} bytes can describe", d.file, count, what,
         d.file_bytes);
}

Extent extent_attribute(const VtkXmlDocument& doc, pugi::xml_node node, const char* name) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) doc.error(node, "has no {} attribute", name);
  const auto extent = parse_extent(attribute.value());
  if (!extent) doc.error(node, "{}=\"{}\" is not six integers, low and high per axis", name, attribute.value());
  return *extent;
}

// `n` finite numbers from attribute `name`, or `fallback` when it is absent.
template <std::size_t N>
std::array<double, N> numbers_attribute(const VtkXmlDocument& doc, pugi::xml_node node, const char* name,
                                        const std::array<double, N>& fallback) {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) return fallback;
  const std::string_view text = attribute.value();
  std::array<double, N> out{};
  const char* at = text.data();
  const char* end = text.data() + text.size();
  for (double& value : out) {
    while (at < end && std::isspace(static_cast<unsigned char>(*at))) ++at;
    const auto [next, ec] = std::from_chars(at, end, value);
    if (ec != std::errc{} || !std::isfinite(value)) doc.error(node, "{}=\"{}\" is not {} numbers", name, text, N);
    at = next;
  }
  return out;
}

ImageFrame read_frame(const VtkXmlDocument& doc, pugi::xml_node node) {
  ImageFrame frame;
  const auto origin = numbers_attribute<3>(doc, node, "Origin", {0, 0, 0});
  const auto spacing = numbers_attribute<3>(doc, node, "Spacing", {1, 1, 1});
  frame.origin = {origin[0], origin[1], origin[2]};
  frame.spacing = {spacing[0], spacing[1], spacing[2]};
  frame.direction = numbers_attribute<9>(doc, node, "Direction", frame.direction);
  return frame;
}

// A RectilinearGrid piece's <Coordinates>: three one-component arrays of the axes' lengths.
void read_axes(const VtkXmlParser& parser, pugi::xml_node element, StructuredPiece& piece) {
  const VtkXmlDocument& doc = parser.document();
  const pugi::xml_node coordinates = element.child("Coordinates");
  std::vector<pugi::xml_node> nodes;
  for (pugi::xml_node node : coordinates.children("DataArray")) nodes.push_back(node);
  if (nodes.size() != 3) doc.error(element, "needs <Coordinates> with three DataArrays (x, y, z), has {}", nodes.size());
  const auto dims = piece.extent.point_dims();
  for (std::size_t a = 0; a < 3; ++a) {
    auto values = parser.array(nodes[a], static_cast<std::uint64_t>(dims[a]));
    if (!values || values->components() != 1) doc.error(nodes[a], "an axis needs one number per point");
    piece.axes[a] = values->dtype() == DType::Float32 ? *values : as_dtype(*values, DType::Float64);
  }
}

StructuredPiece read_piece(const VtkXmlParser& parser, pugi::xml_node element, StructuredKind kind,
                           const Extent& whole) {
  const VtkXmlDocument& doc = parser.document();
  StructuredPiece piece;
  piece.extent = extent_attribute(doc, element, "Extent");
  piece.where = doc.location(element);
  if (!whole.contains(piece.extent))
    doc.error(element, "Extent=\"{}\" lies outside the WholeExtent", element.attribute("Extent").value());
  const std::uint64_t points = product(piece.extent.point_dims());
  const std::uint64_t cells = product(piece.extent.cell_dims(whole));
  if (kind == StructuredKind::Curvilinear) piece.points = parser.points(element, points);
  if (kind == StructuredKind::Rectilinear) read_axes(parser, element, piece);
  piece.fields = parser.fields(element.child("PointData"), Association::Point, points);
  for (auto& field : parser.fields(element.child("CellData"), Association::Cell, cells))
    piece.fields.push_back(std::move(field));
  return piece;
}

// One array of the whole grid from the pieces' arrays that `pick` selects (null: the piece
// lacks it), placed by extent. A single piece covering the grid is used as it is (zero copy).
template <class Pick>
DataArray join_tuples(const StructuredDataset& d, bool cells, std::string_view what, const Pick& pick) {
  const Extent& whole = d.whole;
  const DataArray* first = pick(d.pieces[0]);
  if (d.pieces.size() == 1 && d.pieces[0].extent == whole) return *first;
  const auto whole_dims = cells ? whole.cell_dims(whole) : whole.point_dims();
  const DType type = first->dtype();
  const int components = first->components();
  const std::size_t tuple_bytes = dtype_size(type) * static_cast<std::size_t>(components);
  std::span<std::byte> bytes;
  DataArray out = uninitialized_array(type, product(whole_dims), components, bytes);
  for (const StructuredPiece& piece : d.pieces) {
    const DataArray* part = pick(piece);
    if (!part) fail_at(piece.where, "{} has no {} (the first piece has)", piece.name, what);
    if (part->components() != components)
      fail_at(piece.where, "{}: {} has {} components but the first piece's has {}", piece.name, what,
              part->components(), components);
    const std::vector<std::byte> packed = pack_array(as_dtype(*part, type));
    const std::array<std::int64_t, 3> offset{piece.extent.lo(0) - whole.lo(0), piece.extent.lo(1) - whole.lo(1),
                                             piece.extent.lo(2) - whole.lo(2)};
    place_block(bytes, whole_dims, packed, cells ? piece.extent.cell_dims(whole) : piece.extent.point_dims(), offset,
                tuple_bytes);
  }
  return out;
}

// Pieces share boundary points; they may overlap (VTK's writers repeat the whole extent in
// every piece of an unsplit source, and the last piece wins, as in VTK's reader), but
// together they must cover every cell, or some values would be missing.
void check_coverage(const StructuredDataset& d) {
  if (d.pieces.size() == 1 && d.pieces[0].extent == d.whole) return;
  const auto whole_dims = d.whole.cell_dims(d.whole);
  check_size(d, product(whole_dims), "cells");
  std::vector<std::byte> covered(product(whole_dims), std::byte{0});
  for (const auto& piece : d.pieces) {
    const auto dims = piece.extent.cell_dims(d.whole);
    const std::vector<std::byte> ones(product(dims), std::byte{1});
    place_block(covered, whole_dims, ones, dims,
                {piece.extent.lo(0) - d.whole.lo(0), piece.extent.lo(1) - d.whole.lo(1), piece.extent.lo(2) - d.whole.lo(2)},
                1);
  }
  const auto gap = std::find(covered.begin(), covered.end(), std::byte{0});
  if (gap != covered.end())
    fail("{}: cell {} of the WholeExtent lies in no piece (the pieces leave gaps)", d.file, gap - covered.begin());
}

mesh::Geometry image_geometry(const StructuredDataset& d) {
  const ImageFrame& f = d.frame;
  const auto dims = d.whole.point_dims();
  const bool flat = dims[0] < 2 || dims[1] < 2 || dims[2] < 2;
  const bool positive = f.spacing.x > 0 && f.spacing.y > 0 && f.spacing.z > 0;
  // The extent's first point: index (lo) in the image's index space.
  const Vec3d start{static_cast<double>(d.whole.lo(0)) * f.spacing.x, static_cast<double>(d.whole.lo(1)) * f.spacing.y,
                    static_cast<double>(d.whole.lo(2)) * f.spacing.z};
  if (!flat && positive && f.axis_aligned()) return mesh::UniformGrid(f.origin + start, f.spacing, dims);
  // A flat, mirrored or rotated image: its points made explicit, its cells still implicit.
  check_size(d, product(dims), "points");
  const auto& m = f.direction;
  const Vec3d origin = f.origin + Vec3d{m[0] * start.x + m[1] * start.y + m[2] * start.z,
                                        m[3] * start.x + m[4] * start.y + m[5] * start.z,
                                        m[6] * start.x + m[7] * start.y + m[8] * start.z};
  return mesh::image_grid(origin, f.spacing, dims, f.direction);
}

mesh::Geometry rectilinear_geometry(const StructuredDataset& d) {
  std::array<DataArray, 3> axes;
  for (std::size_t a = 0; a < 3; ++a) {
    // Each axis is joined like a one-dimensional grid of its own.
    StructuredDataset axis;
    axis.file = d.file;
    axis.whole.bounds = {d.whole.lo(static_cast<int>(a)), d.whole.hi(static_cast<int>(a)), 0, 0, 0, 0};
    for (const auto& piece : d.pieces) {
      StructuredPiece p;
      p.extent.bounds = {piece.extent.lo(static_cast<int>(a)), piece.extent.hi(static_cast<int>(a)), 0, 0, 0, 0};
      p.axes[0] = piece.axes[a];
      p.where = piece.where;
      p.name = piece.name;
      axis.pieces.push_back(std::move(p));
    }
    axes[a] = join_tuples(axis, false, "coordinates", [](const StructuredPiece& p) { return &p.axes[0]; });
  }
  check_size(d, product(d.whole.point_dims()), "points");
  return mesh::rectilinear_grid(axes[0], axes[1], axes[2]);
}

mesh::Geometry geometry_of(const StructuredDataset& d) {
  switch (d.kind) {
    case StructuredKind::Image:
      return image_geometry(d);
    case StructuredKind::Curvilinear:
      return mesh::StructuredGrid(
          join_tuples(d, false, "<Points>", [](const StructuredPiece& p) { return p.points ? &*p.points : nullptr; }),
          d.whole.point_dims());
    default:
      return rectilinear_geometry(d);
  }
}

mesh::Mesh build_mesh(StructuredDataset&& d) {
  if (d.pieces.empty()) fail("{}: no <Piece> element", d.file);
  check_coverage(d);
  mesh::Geometry geometry;
  try {
    geometry = geometry_of(d);
  } catch (const Error& e) {
    if (e.where()) throw;
    fail("{}: {}", d.file, e.message());  // the grid's own checks ("too large") name no file
  }
  mesh::Mesh mesh(std::move(geometry));
  for (const mesh::Field& field : d.pieces[0].fields) {
    const bool cells = field.association == Association::Cell;
    const std::string what = fmt::format("{} array '{}'", mesh::association_name(field.association), field.name);
    auto pick = [&](const StructuredPiece& p) -> const DataArray* {
      for (const auto& f : p.fields)
        if (f.name == field.name && f.association == field.association) return &f.data;
      return nullptr;
    };
    mesh.add_field({field.name, field.association, join_tuples(d, cells, what, pick)});
  }
  for (auto& field : d.globals) mesh.add_field(std::move(field));
  for (auto& array : d.set_aside) mesh.fields().set_aside(std::move(array));
  return mesh;
}

// Reads every <Piece> of one serial document into `d`, checked against d.whole.
void read_document_pieces(const VtkXmlDocument& doc, StructuredDataset& d, std::string_view label) {
  const std::unique_ptr<VtkXmlParser> parsed = make_xml_parser(doc);
  const VtkXmlParser& parser = *parsed;
  for (pugi::xml_node element : doc.dataset().children("Piece")) {
    StructuredPiece piece = read_piece(parser, element, d.kind, d.whole);
    piece.name = label.empty() ? fmt::format("piece {}", d.pieces.size()) : std::string(label);
    d.pieces.push_back(std::move(piece));
  }
  if (d.globals.empty()) d.globals = parser.fields(doc.dataset().child("FieldData"), Association::Global, std::nullopt);
  for (const auto& array : parser.set_aside()) d.set_aside.push_back(array);
}

}  // namespace

mesh::Mesh read_structured(const std::string& path, StructuredKind kind) {
  return read_structured_buffer(FileBuffer::read(path), kind);
}

mesh::Mesh read_structured_buffer(std::shared_ptr<const FileBuffer> buffer, StructuredKind kind) {
  const VtkXmlDocument doc(std::move(buffer), structured_names(kind).dataset);
  StructuredDataset d;
  d.kind = kind;
  d.file = doc.buffer()->name();
  d.file_bytes = doc.buffer()->size();
  d.whole = extent_attribute(doc, doc.dataset(), "WholeExtent");
  if (kind == StructuredKind::Image) d.frame = read_frame(doc, doc.dataset());
  read_document_pieces(doc, d, "");
  if (d.pieces.empty()) doc.error(doc.dataset(), "no <Piece> element");
  return build_mesh(std::move(d));
}

mesh::Mesh read_pstructured(const std::string& path, StructuredKind kind) {
  const StructuredNames names = structured_names(kind);
  const VtkXmlDocument index(FileBuffer::read(path), names.parallel);
  StructuredDataset d;
  d.kind = kind;
  d.file = path;
  d.file_bytes = index.buffer()->size();
  d.whole = extent_attribute(index, index.dataset(), "WholeExtent");
  if (kind == StructuredKind::Image) d.frame = read_frame(index, index.dataset());
  d.globals = read_field_data(index);
  std::size_t number = 0;
  for (pugi::xml_node node : index.dataset().children("Piece")) {
    const std::string source = node.attribute("Source").value();
    if (source.empty()) index.error(node, "piece {} has no Source attribute", number);
    const std::filesystem::path relative(source);
    const std::string file =
        relative.is_absolute() ? source : (std::filesystem::path(path).parent_path() / relative).string();
    const std::string label = fmt::format("piece {} ({})", number, source);
    try {
      const VtkXmlDocument doc(FileBuffer::read(file), names.dataset);
      d.file_bytes += doc.buffer()->size();
      read_document_pieces(doc, d, label);
    } catch (const Error& e) {
      fail_at(index.location(node), "{}: {}", label, e.what());
    }
    ++number;
  }
  if (number == 0) index.error(index.dataset(), "no <Piece> element");
  return build_mesh(std::move(d));
}

}  // namespace strata::io
