#include "io/legacy_vtk_reader.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "io/cell_arrays.hpp"
#include "io/cell_tessellation.hpp"
#include "io/hybrid_input.hpp"
#include "io/legacy_vtk_attributes.hpp"
#include "io/legacy_vtk_cells.hpp"
#include "io/legacy_vtk_values.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

using legacy::Section;

// Header: magic line, title line, ASCII|BINARY, DATASET UNSTRUCTURED_GRID.
void read_header(HybridInput& in) {
  constexpr std::string_view kMagic = "# vtk DataFile Version";
  if (!in.line().starts_with(kMagic))
    in.error_at(0, "not a legacy VTK file (the first line must start with '{}')", kMagic);
  in.line();  // the title, free text
  const std::size_t format_pos = in.token_start();
  const std::string_view format = in.token();
  if (keyword_equals(format, "BINARY")) {
    in.set_binary(true);
  } else if (!keyword_equals(format, "ASCII")) {
    if (format.empty()) in.error_at(format_pos, "unexpected end of file: expected ASCII or BINARY");
    in.error_at(format_pos, "expected ASCII or BINARY on the third line, found '{}'", format.substr(0, 40));
  }
  const std::size_t dataset_pos = in.token_start();
  if (!keyword_equals(in.token(), "DATASET")) in.error_at(dataset_pos, "expected the DATASET line");
  const std::size_t type_pos = in.token_start();
  const std::string_view type = in.token();
  if (!keyword_equals(type, "UNSTRUCTURED_GRID"))
    in.error_at(type_pos, "DATASET {} is not supported: strata reads legacy files holding an UNSTRUCTURED_GRID",
                type.empty() ? std::string_view("(missing)") : type.substr(0, 40));
}

// POINTS n type: coordinates must be finite; float and double are kept, others widened.
DataArray read_points(HybridInput& in) {
  const auto n = in.number<std::uint64_t>("the point count of POINTS");
  const legacy::ValueType type = legacy::read_value_type(in, "POINTS");
  if (type.string || type.bit) in.error("POINTS cannot be of type {}", type.name);
  legacy::start_binary_block(in);
  in.check_count(n, 3, "POINTS");
  auto read = [&](auto tag) {
    using Real = decltype(tag);
    std::vector<Real> coordinates;
    legacy::for_each_value(in, type, 3 * n, "POINTS", [&](std::uint64_t i, auto v, std::size_t pos) {
      if (!std::isfinite(static_cast<double>(v)))
        in.error_at(pos, "point {} has a coordinate that is not finite ({})", i / 3, static_cast<double>(v));
      if (i == 0) coordinates.resize(3 * n);  // only once the count has been checked
      coordinates[i] = static_cast<Real>(v);
    });
    return owned_array(std::move(coordinates), 3);
  };
  DataArray points = type.file == DType::Float32 ? read(float{}) : read(double{});
  legacy::skip_metadata(in, 3);
  return points;
}

class LegacyVtkParser {
 public:
  LegacyVtkParser(const FileBuffer& buffer, const ReadOptions& options) : in_(buffer), options_(options) {}

  mesh::Mesh parse() {
    read_header(in_);
    while (!in_.at_end()) read_keyword();
    return build();
  }

 private:
  void read_keyword() {
    const std::size_t pos = in_.token_start();
    const std::string_view keyword = in_.token();
    const auto is = [&](std::string_view name) { return keyword_equals(keyword, name); };
    if (is("POINTS")) {
      if (points_) in_.error_at(pos, "a second POINTS section");
      points_ = read_points(in_);
    } else if (is("CELLS")) {
      if (!points_) in_.error_at(pos, "CELLS before POINTS");
      legacy::read_cells(in_, points_->size(), cells_);
    } else if (is("CELL_TYPES")) {
      legacy::read_cell_types(in_, cells_);
    } else if (is("POINT_DATA") || is("CELL_DATA")) {
      start_section(is("POINT_DATA") ? mesh::Association::Point : mesh::Association::Cell);
    } else if (is("FIELD") && !section_) {
      legacy::read_field_block(in_, std::nullopt, fields_);
    } else if (is("METADATA")) {
      in_.seek(pos);
      legacy::skip_metadata(in_, 1);
    } else if (!section_ || !legacy::read_attribute(in_, keyword, *section_, fields_)) {
      in_.error_at(pos, "unexpected keyword '{}'", keyword.substr(0, 40));
    }
  }

  // POINT_DATA n / CELL_DATA n: n must be the number of points or cells.
  void start_section(mesh::Association association) {
    const std::size_t pos = in_.token_start();
    const auto n = in_.number<std::uint64_t>("the tuple count of a data section");
    const bool points = association == mesh::Association::Point;
    const std::uint64_t expected = points ? (points_ ? points_->size() : 0) : cells_.offsets.size() - 1;
    if (n != expected)
      in_.error_at(pos, "{} {} does not match the {} {}s", points ? "POINT_DATA" : "CELL_DATA", n, expected,
                   points ? "point" : "cell");
    section_ = Section{association, n};
  }

  mesh::Mesh build() {
    if (cells_.shapes.size() + 1 != cells_.offsets.size())
      in_.error("the file ends without the CELL_TYPES of its {} cells", cells_.offsets.size() - 1);
    DataArray points = points_ ? *points_ : owned_array(std::vector<float>{}, 3);
    if (has_nonlinear_cells(cells_.shapes)) return tessellated(std::move(points));
    mesh::UnstructuredMesh geometry = make_unstructured(std::move(points), std::move(cells_));
    geometry.verify(in_.name());
    mesh::Mesh mesh(std::move(geometry));
    for (auto& field : fields_) mesh.add_field(std::move(field));
    return mesh;
  }

  // Quadratic cells and prisms (read with their VTK codes by read_cell_types) made linear.
  mesh::Mesh tessellated(DataArray points) {
    Tessellation linear = tessellate_cells(std::move(points), std::move(cells_), {}, std::move(fields_),
                                           options_.subdivision, in_.name());
    mesh::Mesh mesh(std::move(linear.cells));
    for (auto& field : linear.fields) mesh.add_field(std::move(field));
    report_warning(options_,
                   tessellation_warning(in_.name(), linear.split_cells, linear.linear_cells, options_.subdivision));
    return mesh;
  }

  HybridInput in_;
  const ReadOptions& options_;
  std::optional<DataArray> points_;
  CellArrays cells_;
  std::optional<Section> section_;
  std::vector<mesh::Field> fields_;
};

}  // namespace

mesh::Mesh read_legacy_vtk(const std::string& path, const ReadOptions& options) {
  return read_legacy_vtk_buffer(FileBuffer::read(path), options);
}

mesh::Mesh read_legacy_vtk_buffer(std::shared_ptr<const FileBuffer> buffer, const ReadOptions& options) {
  return LegacyVtkParser(*buffer, options).parse();
}

}  // namespace strata::io
