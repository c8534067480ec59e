// VtkXmlParser: the arrays and points of a parsed VTK XML document, read as the .vtu
// reader reads them (every encoding, one decode budget for the whole file), for the other
// XML readers (.vti/.vts/.vtr). The .vtu reader implements it; only the io layer uses it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <pugixml.hpp>

#include "io/vtk_xml_document.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

class VtkXmlParser {
 public:
  explicit VtkXmlParser(const VtkXmlDocument& document) : doc_(document) {}
  virtual ~VtkXmlParser() = default;
  VtkXmlParser(const VtkXmlParser&) = delete;
  VtkXmlParser& operator=(const VtkXmlParser&) = delete;

  /// The <DataArray>s of `section` as fields of `tuples` tuples each (any count for nullopt);
  /// text and too-wide arrays are set aside.
  virtual std::vector<mesh::Field> fields(pugi::xml_node section, mesh::Association association,
                                          std::optional<std::uint64_t> tuples) const = 0;
  /// The arrays of every section read so far that strata cannot hold (see fields()).
  virtual const std::vector<mesh::SetAsideArray>& set_aside() const = 0;
  /// One array's values, or nullopt for a String array.
  virtual std::optional<DataArray> array(pugi::xml_node node, std::optional<std::uint64_t> tuples) const = 0;
  /// The <Points> of `piece`: `count` Float32 or Float64 triples (other types widened).
  virtual DataArray points(pugi::xml_node piece, std::uint64_t count) const = 0;
  const VtkXmlDocument& document() const { return doc_; }

 private:
  const VtkXmlDocument& doc_;
};

/// The parser of `document`, which must outlive it.
std::unique_ptr<VtkXmlParser> make_xml_parser(const VtkXmlDocument& document);

}  // namespace strata::io
