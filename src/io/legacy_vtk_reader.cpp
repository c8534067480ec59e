#include "io/legacy_vtk_reader.hpp"

#include <cmath>
#include <optional>
#include <vector>

#include "io/cell_arrays.hpp"
#include "io/cell_tessellation.hpp"
#include "io/hybrid_input.hpp"
#include "io/legacy_vtk_attributes.hpp"
#include "io/legacy_vtk_cells.hpp"
#include "io/legacy_vtk_datasets.hpp"
#include "io/legacy_vtk_values.hpp"
#include "io/array_ops.hpp"
#include "io/owned_array.hpp"
#include "io/vtk_xml_arrays.hpp"

namespace strata::io {
namespace {

using legacy::Dataset;
using legacy::Section;

// Header: magic line, title line, ASCII|BINARY, DATASET and its type.
legacy::Dataset read_header(HybridInput& in) {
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
  const auto dataset = legacy::find_dataset(type);
  if (!dataset)
    in.error_at(type_pos,
                "DATASET {} is not supported: strata reads UNSTRUCTURED_GRID, STRUCTURED_POINTS, STRUCTURED_GRID, "
                "RECTILINEAR_GRID and POLYDATA",
                type.empty() ? std::string_view("(missing)") : type.substr(0, 40));
  return *dataset;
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
  LegacyVtkParser(const FileBuffer& buffer, const ReadOptions& options)
      : in_(buffer), options_(options), file_bytes_(buffer.size()) {}

  mesh::Mesh parse() {
    dataset_ = read_header(in_);
    while (!in_.at_end()) read_keyword();
    return build();
  }

 private:
  void read_keyword() {
    const std::size_t pos = in_.token_start();
    const std::string_view keyword = in_.token();
    const auto is = [&](std::string_view name) { return keyword_equals(keyword, name); };
    if (read_structure(keyword, pos)) return;
    if (is("POINTS")) {
      if (points_) in_.error_at(pos, "a second POINTS section");
      points_ = read_points(in_);
    } else if (is("CELLS") && dataset_ == Dataset::UnstructuredGrid) {
      if (!points_) in_.error_at(pos, "CELLS before POINTS");
      legacy::read_cells(in_, points_->size(), cells_);
    } else if (is("CELL_TYPES") && dataset_ == Dataset::UnstructuredGrid) {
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

  // The keywords of the structured datasets and PolyData; false for any other keyword.
  bool read_structure(std::string_view keyword, std::size_t pos) {
    const auto is = [&](std::string_view name) { return keyword_equals(keyword, name); };
    const bool structured = dataset_ == Dataset::StructuredPoints || dataset_ == Dataset::StructuredGrid ||
                            dataset_ == Dataset::RectilinearGrid;
    if (structured && is("DIMENSIONS")) {
      if (dims_) in_.error_at(pos, "a second DIMENSIONS line");
      dims_ = legacy::read_dimensions(in_);
    } else if (dataset_ == Dataset::StructuredPoints && is("ORIGIN")) {
      origin_ = legacy::read_triple(in_, "ORIGIN");
    } else if (dataset_ == Dataset::StructuredPoints && (is("SPACING") || is("ASPECT_RATIO"))) {
      spacing_ = legacy::read_triple(in_, "SPACING");
    } else if (dataset_ == Dataset::RectilinearGrid && (is("X_COORDINATES") || is("Y_COORDINATES") || is("Z_COORDINATES"))) {
      const std::size_t axis = is("X_COORDINATES") ? 0 : is("Y_COORDINATES") ? 1 : 2;
      if (!dims_) in_.error_at(pos, "{} before DIMENSIONS", keyword);
      axes_[axis] = legacy::read_coordinates(in_, keyword);
      if (axes_[axis]->size() != static_cast<std::size_t>((*dims_)[axis]))
        in_.error_at(pos, "{} has {} values but DIMENSIONS gives that axis {} points", keyword, axes_[axis]->size(),
                     (*dims_)[axis]);
    } else if (const auto section = legacy::find_poly_section(keyword); section && dataset_ == Dataset::PolyData) {
      if (!points_) in_.error_at(pos, "{} before POINTS", keyword);
      legacy::read_cells(in_, points_->size(), poly_[static_cast<std::size_t>(*section)]);
    } else {
      return false;
    }
    return true;
  }

  // The cells the dataset has so far (CELL_DATA must match it).
  std::uint64_t cell_count() const {
    if (dataset_ == Dataset::UnstructuredGrid) return cells_.offsets.size() - 1;
    if (dataset_ == Dataset::PolyData) {
      std::uint64_t n = 0;
      for (const auto& section : poly_) n += section.offsets.size() - 1;
      return n;
    }
    if (!dims_) return 0;
    std::uint64_t n = 1;
    for (const std::int64_t d : *dims_) n *= static_cast<std::uint64_t>(std::max<std::int64_t>(d - 1, 1));
    return n;
  }

  std::uint64_t point_count() const {
    if (dataset_ == Dataset::StructuredPoints || dataset_ == Dataset::RectilinearGrid)
      return dims_ ? static_cast<std::uint64_t>((*dims_)[0] * (*dims_)[1] * (*dims_)[2]) : 0;
    return points_ ? points_->size() : 0;
  }

  // POINT_DATA n / CELL_DATA n: n must be the number of points or cells.
  void start_section(mesh::Association association) {
    const std::size_t pos = in_.token_start();
    const auto n = in_.number<std::uint64_t>("the tuple count of a data section");
    const bool points = association == mesh::Association::Point;
    const std::uint64_t expected = points ? point_count() : cell_count();
    if (n != expected)
      in_.error_at(pos, "{} {} does not match the {} {}s", points ? "POINT_DATA" : "CELL_DATA", n, expected,
                   points ? "point" : "cell");
    section_ = Section{association, n};
  }

  mesh::Mesh build() {
    if (dataset_ == Dataset::UnstructuredGrid) {
      if (cells_.shapes.size() + 1 != cells_.offsets.size())
        in_.error("the file ends without the CELL_TYPES of its {} cells", cells_.offsets.size() - 1);
      if (has_nonlinear_cells(cells_.shapes))
        return tessellated(points_ ? *points_ : owned_array(std::vector<float>{}, 3));
    }
    mesh::Geometry grid;
    try {
      grid = geometry();
    } catch (const Error& e) {
      if (e.where()) throw;
      in_.error("{}", e.message());  // the grid's own checks ("too large") name no file
    }
    mesh::Mesh mesh(std::move(grid));
    for (auto& field : fields_) {
      // PolyData cells that were split share their PolyData cell's values.
      if (field.association == mesh::Association::Cell && !poly_origin_.empty() &&
          poly_origin_.size() != field.data.size())
        field.data = gather_tuples(field.data, poly_origin_);
      mesh.add_field(std::move(field));
    }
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

  // Points made explicit from DIMENSIONS alone are bounded by what the file could hold, so
  // that a short file cannot ask for terabytes.
  void check_expansion() {
    const std::uint64_t points = point_count();
    if (points > read_budget(file_bytes_))
      in_.error("DIMENSIONS {} {} {} ask for {} points, more than the file's {} bytes can describe", (*dims_)[0],
                (*dims_)[1], (*dims_)[2], points, file_bytes_);
  }

  mesh::Geometry geometry() {
    const bool structured = dataset_ == Dataset::StructuredPoints || dataset_ == Dataset::StructuredGrid ||
                            dataset_ == Dataset::RectilinearGrid;
    if (structured && !dims_) in_.error("the file ends without the DIMENSIONS of its grid");
    switch (dataset_) {
      case Dataset::StructuredPoints: {
        const auto& d = *dims_;
        // A flat or mirrored image keeps implicit cells over explicit points.
        if (d[0] > 1 && d[1] > 1 && d[2] > 1 && spacing_.x > 0 && spacing_.y > 0 && spacing_.z > 0)
          return mesh::UniformGrid(origin_, spacing_, d);
        check_expansion();
        return mesh::image_grid(origin_, spacing_, d);
      }
      case Dataset::StructuredGrid: {
        const std::uint64_t expected = static_cast<std::uint64_t>((*dims_)[0] * (*dims_)[1] * (*dims_)[2]);
        if (!points_ || points_->size() != expected)
          in_.error("DIMENSIONS {} {} {} needs {} POINTS, the file has {}", (*dims_)[0], (*dims_)[1], (*dims_)[2],
                    expected, points_ ? points_->size() : 0);
        return mesh::StructuredGrid(*points_, *dims_);
      }
      case Dataset::RectilinearGrid:
        for (std::size_t a = 0; a < 3; ++a)
          if (!axes_[a]) in_.error("the file ends without {}_COORDINATES", "XYZ"[a]);
        check_expansion();
        return mesh::rectilinear_grid(*axes_[0], *axes_[1], *axes_[2]);
      case Dataset::PolyData: {
        CellArrays cells;
        legacy::split_poly_cells(in_, poly_, cells, poly_origin_);
        DataArray points = points_ ? *points_ : owned_array(std::vector<float>{}, 3);
        return make_unstructured(std::move(points), std::move(cells));
      }
      default: {
        if (cells_.shapes.size() + 1 != cells_.offsets.size())
          in_.error("the file ends without the CELL_TYPES of its {} cells", cells_.offsets.size() - 1);
        DataArray points = points_ ? *points_ : owned_array(std::vector<float>{}, 3);
        mesh::UnstructuredMesh geometry = make_unstructured(std::move(points), std::move(cells_));
        geometry.verify(in_.name());
        return geometry;
      }
    }
  }

  HybridInput in_;
  const ReadOptions& options_;
  std::uint64_t file_bytes_;
  Dataset dataset_ = Dataset::UnstructuredGrid;
  std::optional<std::array<std::int64_t, 3>> dims_;  // the structured datasets
  Vec3d origin_{0, 0, 0}, spacing_{1, 1, 1};        // STRUCTURED_POINTS
  std::array<std::optional<DataArray>, 3> axes_;    // RECTILINEAR_GRID
  std::array<CellArrays, 4> poly_;                  // POLYDATA, by PolySection
  std::vector<std::size_t> poly_origin_;            // the PolyData cell of each strata cell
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
