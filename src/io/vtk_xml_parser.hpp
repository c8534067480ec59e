// VtkXmlParser: reads the arrays, points and cells of a parsed VTK XML document, one file's
// decode budget shared by all of them. The .vtu/.vtp reader and the structured readers
// (.vti/.vts/.vtr) share it; only the io layer uses it.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <pugixml.hpp>

#include "io/piece_merge.hpp"
#include "io/vtk_xml_document.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

class VtkXmlParser {
 public:
  explicit VtkXmlParser(const VtkXmlDocument& document)
      : doc_(document), budget_(read_budget(document.buffer()->size())) {}

  MeshPiece piece(pugi::xml_node element) const;
  MeshPiece poly_piece(pugi::xml_node element) const;
  /// The <DataArray>s of `section` as fields of `tuples` tuples each (any count for nullopt);
  /// text and too-wide arrays are set aside.
  std::vector<mesh::Field> fields(pugi::xml_node section, mesh::Association association,
                                  std::optional<std::uint64_t> tuples) const;
  /// The arrays of every section read so far that strata cannot hold (see fields()).
  const std::vector<mesh::SetAsideArray>& set_aside() const { return set_aside_; }
  /// The array's values, or nullopt for a String array (which strata has no use for).
  std::optional<DataArray> array(pugi::xml_node node, std::optional<std::uint64_t> tuples) const;
  /// The <Points> of `piece`: `count` Float32 or Float64 triples (other types widened).
  DataArray points(pugi::xml_node piece, std::uint64_t count) const;
  const VtkXmlDocument& document() const { return doc_; }

 private:
  DataArray integer_array(pugi::xml_node node, std::uint64_t tuples) const;
  mesh::UnstructuredMesh cells(pugi::xml_node piece, DataArray points, std::uint64_t count) const;
  std::optional<mesh::CellShape> check_types(pugi::xml_node node, const DataArray& types) const;
  mesh::UnstructuredMesh poly_cells(pugi::xml_node piece, DataArray points, std::vector<std::size_t>& origin,
                                    std::uint64_t& vtk_cells) const;

  const VtkXmlDocument& doc_;
  mutable std::uint64_t budget_;  // shared by every array of the file
  mutable std::vector<mesh::SetAsideArray> set_aside_;
};

}  // namespace strata::io
