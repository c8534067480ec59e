// VtkXmlWriter: builds a VTK XML document — nested elements and <DataArray>s whose values
// go inline (ascii or base64) or into the appended section, as the options say.
//
// Appended arrays are placed so that each one's data (after its header) starts at a
// multiple of 8 bytes from the start of the file: a reader that maps the file, strata's
// among them, can then use the arrays in place.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/data_array.hpp"
#include "io/vtk_xml_arrays.hpp"
#include "io/vtu_writer.hpp"
#include "mesh/field.hpp"

namespace strata::io {

class VtkXmlWriter {
 public:
  using Attributes = std::initializer_list<std::pair<std::string_view, std::string>>;

  /// Starts <VTKFile type="`dataset_type`" ...>.
  VtkXmlWriter(std::string_view dataset_type, const VtuWriteOptions& options);

  void open(std::string_view element, Attributes attributes = {});
  void close();
  /// An element without content: <`element` .../>.
  void leaf(std::string_view element, Attributes attributes);
  /// A <DataArray Name="`name`">; field data arrays also say their NumberOfTuples.
  void data_array(std::string_view name, const DataArray& data, bool number_of_tuples = false);

  /// Writes the finished document to `path`; throws strata::Error when it cannot.
  void write_file(const std::string& path);
  /// The finished document.
  std::string to_string();

 private:
  void indent();
  void finish();  // closes the open elements and starts the appended section

  VtuWriteOptions options_;
  std::string xml_;
  std::vector<std::string> open_;
  std::vector<BinaryPayload> appended_;
  std::vector<std::size_t> padding_;  // zero bytes before each appended payload
  std::size_t appended_size_ = 0;
  bool finished_ = false;
};

/// <FieldData> with the mesh's global fields, if it has any.
void write_field_data(VtkXmlWriter& writer, const mesh::FieldSet& fields);

}  // namespace strata::io
