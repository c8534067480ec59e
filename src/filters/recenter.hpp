// Recentering fields between cells and points, as ParaView's "Cell Data to Point Data" and
// "Point Data to Cell Data" do (vtkCellDataToPointData, vtkPointDataToCellData):
//  - a point takes the plain average of the values of the cells that use it (each cell
//    once, however often it names the point); a point no cell uses gets 0;
//  - a cell takes the plain average of the values at its points.
// Element fields of FEM and CFD files become contourable and smoothly coloured this way.
// Results are Float64 for Float64 fields and Float32 otherwise (integer materials become
// fractions between regions, as in ParaView), with the field's components.
#pragma once

#include <string>
#include <vector>

#include "filters/filter_report.hpp"
#include "mesh/mesh.hpp"

namespace strata::filters {

struct RecenterOptions {
  std::vector<std::string> fields = {"*"};  ///< fields to recenter ({"*"}: every one of the source association)
  bool keep_source = false;                 ///< also keep the fields as they were (ParaView's "Pass ... Data")
};

/// The input with its cell fields made point fields of the same names.
mesh::Mesh cell_to_point(const mesh::Mesh& input, const RecenterOptions& options = {}, FilterReport* report = nullptr);

/// The input with its point fields made cell fields of the same names.
mesh::Mesh point_to_cell(const mesh::Mesh& input, const RecenterOptions& options = {}, FilterReport* report = nullptr);

/// One cell field averaged to the points (as cell_to_point does).
DataArray cell_values_at_points(const mesh::Mesh& mesh, const DataArray& cell_values);

/// One point field averaged to the cells (as point_to_cell does).
DataArray point_values_at_cells(const mesh::Mesh& mesh, const DataArray& point_values);

}  // namespace strata::filters
