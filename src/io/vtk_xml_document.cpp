#include "io/vtk_xml_document.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

namespace strata::io {
namespace {

constexpr std::string_view kAppendedTag = "<AppendedData";
constexpr std::string_view kAppendedEnd = "</AppendedData>";

bool is_xml_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

std::uint64_t line_of(std::string_view text, std::size_t offset) {
  const auto prefix = text.substr(0, std::min(offset, text.size()));
  return 1 + static_cast<std::uint64_t>(std::count(prefix.begin(), prefix.end(), '\n'));
}

}  // namespace

VtkXmlDocument::VtkXmlDocument(std::shared_ptr<const FileBuffer> buffer, std::string_view dataset_type)
    : buffer_(std::move(buffer)) {
  parse_xml(dataset_type);
  read_file_attributes();
}

void VtkXmlDocument::parse_xml(std::string_view dataset_type) {
  const std::string_view text = buffer_->text();
  const std::string& name = buffer_->name();
  std::size_t start = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;
  while (start < text.size() && is_xml_space(text[start])) ++start;
  if (start >= text.size() || text[start] != '<')
    fail_at(SourceLocation{name, start, line_of(text, start)},
            "not a VTK XML file (expected '<?xml' or '<VTKFile' at the start)");

  // Cut the file before its binary section; pugixml sees the XML and closing tags only.
  const std::size_t marker = text.find(kAppendedTag);
  if (marker == std::string_view::npos) {
    xml_.assign(text);
  } else {
    if (text.substr(0, marker).find("<VTKFile") == std::string_view::npos)
      fail_at(SourceLocation{name, start, line_of(text, start)}, "not a VTK XML file (no <VTKFile> element)");
    const std::size_t tag_end = text.find('>', marker);
    if (tag_end == std::string_view::npos)
      fail_at(SourceLocation{name, text.size(), line_of(text, text.size())},
              "<AppendedData> tag is not closed (truncated file)");
    std::size_t data = tag_end + 1;
    while (data < text.size() && is_xml_space(text[data])) ++data;
    if (data >= text.size() || text[data] != '_')
      fail_at(SourceLocation{name, data, line_of(text, data)}, "<AppendedData>: expected '_' before the data");
    const std::size_t end = text.rfind(kAppendedEnd);
    if (end == std::string_view::npos || end <= data)
      fail_at(SourceLocation{name, text.size(), std::nullopt}, "<AppendedData> has no closing tag (truncated file)");
    appended_ = Appended{false, data + 1, end};
    xml_.reserve(tag_end + 1 + 32);
    xml_.assign(text.substr(0, tag_end + 1));
    xml_ += "</AppendedData></VTKFile>";
  }

  const auto result = document_.load_buffer_inplace(xml_.data(), xml_.size(), pugi::parse_minimal | pugi::parse_escapes,
                                                    pugi::encoding_utf8);
  if (!result) {
    const auto at = static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0));
    fail_at(SourceLocation{name, at, line_of(text, at)}, "XML parse error: {}", result.description());
  }
  const pugi::xml_node root = document_.document_element();
  if (std::strcmp(root.name(), "VTKFile") != 0)
    fail_at(location(root), "not a VTK XML file (the root element is <{}>, not <VTKFile>)", root.name());
  const std::string_view type = root.attribute("type").value();
  if (type != dataset_type) error(root, "this is a VTK '{}' file, expected '{}'", type, dataset_type);
  dataset_ = root.child(std::string(dataset_type).c_str());
  if (!dataset_) error(root, "no <{}> element", dataset_type);
  if (appended_) {
    const pugi::xml_node appended = root.child("AppendedData");
    const std::string_view encoding = appended.attribute("encoding").value();
    if (encoding != "raw" && encoding != "base64")
      error(appended, "unknown encoding '{}' (expected raw or base64)", encoding);
    appended_->base64 = encoding == "base64";
  }
}

void VtkXmlDocument::read_file_attributes() {
  const pugi::xml_node root = document_.document_element();
  const std::string_view order = root.attribute("byte_order").value();
  if (order == "BigEndian") {
    format_.big_endian = true;
  } else if (!order.empty() && order != "LittleEndian") {
    error(root, "unknown byte_order '{}'", order);
  }
  const std::string_view header = root.attribute("header_type").value();
  if (header == "UInt64") {
    format_.header_bytes = 8;
  } else if (!header.empty() && header != "UInt32") {
    error(root, "unknown header_type '{}' (expected UInt32 or UInt64)", header);
  }
  const std::string_view compressor = root.attribute("compressor").value();
  if (compressor == "vtkZLibDataCompressor") {
    format_.compressed = true;
  } else if (!compressor.empty()) {
    error(root, "compressor '{}' is not supported (only vtkZLibDataCompressor)", compressor);
  }
}

SourceLocation VtkXmlDocument::location(pugi::xml_node node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  if (offset < 0) return SourceLocation{buffer_->name(), std::nullopt, std::nullopt};
  const auto at = static_cast<std::size_t>(offset);
  return SourceLocation{buffer_->name(), at, line_of(buffer_->text(), at)};
}

std::string VtkXmlDocument::describe(pugi::xml_node node) {
  const std::string_view name = node.attribute("Name").value();
  if (name.empty()) return fmt::format("<{}>", node.name());
  return fmt::format("<{} Name=\"{}\">", node.name(), name.substr(0, 80));
}

std::uint64_t VtkXmlDocument::count_attribute(pugi::xml_node node, const char* name,
                                              std::optional<std::uint64_t> fallback) const {
  const pugi::xml_attribute attribute = node.attribute(name);
  if (!attribute) {
    if (fallback) return *fallback;
    error(node, "missing attribute {}", name);
  }
  std::string_view value = attribute.value();
  while (!value.empty() && is_xml_space(value.front())) value.remove_prefix(1);
  while (!value.empty() && is_xml_space(value.back())) value.remove_suffix(1);
  std::uint64_t count = 0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), count);
  if (value.empty() || ec != std::errc() || end != value.data() + value.size())
    error(node, "attribute {}=\"{}\" is not a non-negative integer", name, value.substr(0, 40));
  return count;
}

ArraySource VtkXmlDocument::array_source(pugi::xml_node data_array) const {
  const std::string_view format = data_array.attribute("format").value();
  const auto bytes = buffer_->bytes();
  ArraySource source;
  if (format == "ascii" || format == "binary") {
    source.kind = format == "ascii" ? ArraySource::Kind::Ascii : ArraySource::Kind::Base64;
    // The first text child; its position in xml_ is its position in the file, and the
    // original text runs to the next '<' (pugixml has written terminators into xml_).
    for (pugi::xml_node child : data_array.children()) {
      if (child.type() != pugi::node_pcdata) continue;
      const std::size_t begin = static_cast<std::size_t>(child.value() - xml_.data());
      std::size_t end = buffer_->text().find('<', begin);
      if (end == std::string_view::npos) end = buffer_->size();
      source.bytes = bytes.subspan(begin, end - begin);
      source.file_offset = begin;
      return source;
    }
    const std::ptrdiff_t at = data_array.offset_debug();
    source.file_offset = at < 0 ? 0 : static_cast<std::uint64_t>(at);
    return source;  // no text: an empty array
  }
  if (format != "appended") error(data_array, "unknown format '{}' (expected ascii, binary or appended)", format);
  if (!appended_) error(data_array, "format is appended but the file has no <AppendedData>");
  const std::uint64_t offset = count_attribute(data_array, "offset");
  const std::size_t available = appended_->end - appended_->begin;
  if (offset > available)
    error(data_array, "offset {} is past the end of the appended data ({} bytes)", offset, available);
  source.kind = appended_->base64 ? ArraySource::Kind::Base64 : ArraySource::Kind::Raw;
  source.file_offset = appended_->begin + offset;
  source.bytes = bytes.subspan(source.file_offset, available - static_cast<std::size_t>(offset));
  return source;
}

}  // namespace strata::io
