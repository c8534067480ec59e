// VtkXmlDocument: the XML structure of a VTK XML file, parsed without its binary data.
//
// An appended-data file is mostly bytes after an <AppendedData encoding="..."> tag and a
// '_'. Only the XML before that tag is handed to pugixml (closed with the tags it lacks);
// the data are found by offset in the file buffer, so a 1 GB file costs an XML parse of a
// few kilobytes. Files with inline data are parsed whole. Errors name the file, the line
// and byte offset, and the element.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <pugixml.hpp>

#include "core/error.hpp"
#include "io/file_buffer.hpp"
#include "io/vtk_xml_arrays.hpp"

namespace strata::io {

class VtkXmlDocument {
 public:
  /// Parses `buffer` as a <VTKFile type="`dataset_type`">; throws strata::Error otherwise.
  VtkXmlDocument(std::shared_ptr<const FileBuffer> buffer, std::string_view dataset_type);
  VtkXmlDocument(const VtkXmlDocument&) = delete;
  VtkXmlDocument& operator=(const VtkXmlDocument&) = delete;

  /// The dataset element (<UnstructuredGrid>, ...).
  pugi::xml_node dataset() const { return dataset_; }
  const VtkBinaryFormat& format() const { return format_; }
  const std::shared_ptr<const FileBuffer>& buffer() const { return buffer_; }

  /// Where `node` starts: file, line and byte offset.
  SourceLocation location(pugi::xml_node node) const;
  /// "<DataArray Name="T">" — the element as a message names it.
  static std::string describe(pugi::xml_node node);

  /// Throws strata::Error located at `node`, the message prefixed with the element.
  template <class... Args>
  [[noreturn]] void error(pugi::xml_node node, fmt::format_string<Args...> format, Args&&... args) const {
    fail_at(location(node), "{}: {}", describe(node), fmt::format(format, std::forward<Args>(args)...));
  }

  /// A non-negative integer attribute; `fallback` when it is absent (an error if none).
  std::uint64_t count_attribute(pugi::xml_node node, const char* name,
                                std::optional<std::uint64_t> fallback = std::nullopt) const;
  /// Where the values of a <DataArray> element are.
  ArraySource array_source(pugi::xml_node data_array) const;

 private:
  void parse_xml(std::string_view dataset_type);
  void read_file_attributes();

  std::shared_ptr<const FileBuffer> buffer_;
  std::string xml_;  // the XML part of the file: pugixml parses it in place
  pugi::xml_document document_;
  pugi::xml_node dataset_;
  VtkBinaryFormat format_;
  struct Appended {
    bool base64 = false;
    std::size_t begin = 0;  // file offset of the byte after '_'
    std::size_t end = 0;    // file offset of "</AppendedData>"
  };
  std::optional<Appended> appended_;
};

}  // namespace strata::io
