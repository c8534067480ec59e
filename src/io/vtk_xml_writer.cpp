#include "io/vtk_xml_writer.hpp"

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include <fmt/format.h>

namespace strata::io {
namespace {

constexpr std::size_t kDataAlignment = 8;
constexpr std::string_view kAppendedStart = "<AppendedData encoding=\"raw\">\n   _";
constexpr std::string_view kAppendedTail = "\n  </AppendedData>\n</VTKFile>\n";

void append_escaped(std::string_view value, std::string& out) {
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
}

void append_attribute(std::string_view name, std::string_view value, std::string& out) {
  out += ' ';
  out += name;
  out += "=\"";
  append_escaped(value, out);
  out += '"';
}

std::size_t padding_for(std::size_t position, std::size_t header_bytes) {
  return (kDataAlignment - (position + header_bytes) % kDataAlignment) % kDataAlignment;
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

VtkXmlWriter::VtkXmlWriter(std::string_view dataset_type, const VtuWriteOptions& options) : options_(options) {
  if (options_.encoding == VtuWriteOptions::Encoding::Ascii) options_.compress = false;
  xml_ = "<?xml version=\"1.0\"?>\n<VTKFile";
  append_attribute("type", dataset_type, xml_);
  append_attribute("version", "1.0", xml_);
  append_attribute("byte_order", std::endian::native == std::endian::big ? "BigEndian" : "LittleEndian", xml_);
  append_attribute("header_type", options_.header64 ? "UInt64" : "UInt32", xml_);
  if (options_.compress) append_attribute("compressor", "vtkZLibDataCompressor", xml_);
  xml_ += ">\n";
  open_.emplace_back("VTKFile");
}

void VtkXmlWriter::indent() { xml_.append(2 * open_.size(), ' '); }

void VtkXmlWriter::open(std::string_view element, Attributes attributes) {
  indent();
  xml_ += '<';
  xml_ += element;
  for (const auto& [name, value] : attributes) append_attribute(name, value, xml_);
  xml_ += ">\n";
  open_.emplace_back(element);
}

void VtkXmlWriter::leaf(std::string_view element, Attributes attributes) {
  indent();
  xml_ += '<';
  xml_ += element;
  for (const auto& [name, value] : attributes) append_attribute(name, value, xml_);
  xml_ += "/>\n";
}

void VtkXmlWriter::close() {
  const std::string element = std::move(open_.back());
  open_.pop_back();
  indent();
  xml_ += fmt::format("</{}>\n", element);
}

void VtkXmlWriter::data_array(std::string_view name, const DataArray& data, bool number_of_tuples) {
  indent();
  xml_ += "<DataArray";
  append_attribute("type", dtype_name(data.dtype()), xml_);
  append_attribute("Name", name, xml_);
  if (data.components() > 1) append_attribute("NumberOfComponents", std::to_string(data.components()), xml_);
  if (number_of_tuples) append_attribute("NumberOfTuples", std::to_string(data.size()), xml_);
  const std::string inner_indent(2 * open_.size() + 2, ' ');
  switch (options_.encoding) {
    case VtuWriteOptions::Encoding::Ascii:
      append_attribute("format", "ascii", xml_);
      xml_ += ">\n";
      append_ascii(data, inner_indent, xml_);
      break;
    case VtuWriteOptions::Encoding::Binary: {
      append_attribute("format", "binary", xml_);
      xml_ += ">\n" + inner_indent;
      append_base64(make_payload(data, options_.compress, options_.header64), options_.compress, xml_);
      xml_ += '\n';
      break;
    }
    case VtuWriteOptions::Encoding::Appended: {
      BinaryPayload payload = make_payload(data, options_.compress, options_.header64);
      const std::size_t pad = padding_for(appended_size_, payload.header.size());
      append_attribute("format", "appended", xml_);
      append_attribute("offset", std::to_string(appended_size_ + pad), xml_);
      xml_ += "/>\n";
      appended_size_ += pad + payload.size();
      padding_.push_back(pad);
      appended_.push_back(std::move(payload));
      return;
    }
  }
  indent();
  xml_ += "</DataArray>\n";
}

void VtkXmlWriter::finish() {
  if (finished_) return;
  finished_ = true;
  while (open_.size() > 1) close();
  if (appended_.empty()) {
    xml_ += "</VTKFile>\n";
    return;
  }
  // Spaces before the tag put the first data byte at a multiple of 8 in the file.
  const std::size_t start = xml_.size() + 2 + kAppendedStart.size();
  xml_.append(2 + (kDataAlignment - start % kDataAlignment) % kDataAlignment, ' ');
  xml_ += kAppendedStart;
}

std::string VtkXmlWriter::to_string() {
  finish();
  std::string out = xml_;
  if (appended_.empty()) return out;
  out.reserve(out.size() + appended_size_ + kAppendedTail.size());
  for (std::size_t i = 0; i < appended_.size(); ++i) {
    out.append(padding_[i], '\0');
    // std::string::append(nullptr, 0) is fine; the buffers here may be empty.
    out.append(reinterpret_cast<const char*>(appended_[i].header.data()), appended_[i].header.size());
    out.append(reinterpret_cast<const char*>(appended_[i].body.data()), appended_[i].body.size());
  }
  out += kAppendedTail;
  return out;
}

namespace {

// fwrite with an empty span may get a null pointer, which fwrite's contract
// forbids even for zero bytes (UBSan: nonnull-attribute).
bool write_bytes(std::FILE* file, const void* data, std::size_t size) {
  return size == 0 || std::fwrite(data, 1, size, file) == size;
}

}  // namespace

void VtkXmlWriter::write_file(const std::string& path) {
  finish();
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) fail("{}: cannot write: {}", path, std::strerror(errno));
  bool ok = write_bytes(file.get(), xml_.data(), xml_.size());
  const char zeros[kDataAlignment] = {};
  for (std::size_t i = 0; ok && i < appended_.size(); ++i) {
    const auto& payload = appended_[i];
    ok = write_bytes(file.get(), zeros, padding_[i]) &&
         write_bytes(file.get(), payload.header.data(), payload.header.size()) &&
         write_bytes(file.get(), payload.body.data(), payload.body.size());
  }
  if (ok && !appended_.empty()) ok = write_bytes(file.get(), kAppendedTail.data(), kAppendedTail.size());
  if (!ok || std::fclose(file.release()) != 0) fail("{}: write failed: {}", path, std::strerror(errno));
}

void write_field_data(VtkXmlWriter& writer, const mesh::FieldSet& fields) {
  bool any = false;
  for (const auto& field : fields.all()) any |= field.association == mesh::Association::Global;
  if (!any) return;
  writer.open("FieldData");
  for (const auto& field : fields.all())
    if (field.association == mesh::Association::Global) writer.data_array(field.name, field.data, true);
  writer.close();
}

}  // namespace strata::io
