#include "io/gmsh_reader.hpp"

#include <string>

#include "io/gmsh_sections.hpp"
#include "io/gmsh_v2_sections.hpp"
#include "io/hybrid_input.hpp"
#include "io/owned_array.hpp"

namespace strata::io {
namespace {

using gmsh::MshFormat;
using gmsh::MshValues;

class GmshParser {
 public:
  explicit GmshParser(const FileBuffer& buffer) : in_(buffer) {}

  mesh::Mesh parse() {
    read_format();
    while (!in_.at_end()) read_section();
    return build();
  }

 private:
  // $MeshFormat: "4.1 file-type data-size" (or "2.2 ..."), then in binary files the int 1
  // in the writer's byte order.
  void read_format() {
    const std::size_t start = in_.token_start();
    if (in_.token() != "$MeshFormat") in_.error_at(start, "not a Gmsh MSH file (it must start with $MeshFormat)");
    const std::size_t version_pos = in_.token_start();
    const std::string_view version = in_.token();
    if (version == "2" || version == "2.0" || version == "2.1" || version == "2.2")
      format_.major = 2;
    else if (version != "4.1")
      in_.error_at(version_pos,
                   "MSH version {} is not supported: strata reads MSH 4.1 and 2.2 (gmsh -format msh41 or msh22)",
                   version.substr(0, 20));
    const std::size_t type_pos = in_.token_start();
    const auto file_type = in_.number<int>("the file type of $MeshFormat");
    if (file_type != 0 && file_type != 1) in_.error_at(type_pos, "file type must be 0 (ASCII) or 1 (binary)");
    const std::size_t size_pos = in_.token_start();
    format_.size_bytes = in_.number<int>("the data size of $MeshFormat");
    if (format_.size_bytes != 4 && format_.size_bytes != 8)
      in_.error_at(size_pos, "data size must be 4 or 8 (bytes of a size_t), not {}", format_.size_bytes);
    if (file_type == 1) read_byte_order();
    expect_end("MeshFormat");
  }

  void read_byte_order() {
    format_.binary = true;
    in_.set_binary(true);
    in_.line();
    ByteCursor cursor = in_.cursor();
    const std::size_t pos = cursor.offset();
    const auto one = cursor.read<std::uint32_t>("the byte order check of $MeshFormat");
    if (one != 1 && ByteCursor::byteswap_value(one) != 1)
      in_.error_at(pos, "the byte order check of $MeshFormat reads {}, not 1", one);
    format_.big_endian = one != 1;  // `one` was read as little-endian
    in_.resume(cursor);
  }

  void read_section() {
    const std::size_t pos = in_.token_start();
    const std::string_view token = in_.token();
    if (!token.starts_with('$') || token.starts_with("$End"))
      in_.error_at(pos, "expected a section such as $Nodes, found '{}'", token.substr(0, 40));
    const std::string name(token.substr(1));
    MshValues values(in_, format_);
    if (name == "Entities") {
      values.begin();
      gmsh::read_entities(values, physical_);
      values.end();
    } else if (name == "PartitionedEntities") {
      values.begin();
      gmsh::read_partitioned_entities(values, physical_);
      values.end();
    } else if (name == "Nodes") {
      if (nodes_.read) in_.error_at(pos, "a second $Nodes section");
      if (format_.major == 2) {
        gmsh::read_nodes_v2(values, nodes_);  // (its count line comes first, also in binary)
      } else {
        values.begin();
        gmsh::read_nodes(values, nodes_);
      }
      values.end();
    } else if (name == "Elements") {
      if (!nodes_.read) in_.error_at(pos, "$Elements before $Nodes");
      if (elements_.read) in_.error_at(pos, "a second $Elements section");
      if (format_.major == 2) {
        gmsh::read_elements_v2(values, nodes_, elements_);
      } else {
        values.begin();
        gmsh::read_elements(values, nodes_, physical_, elements_);
      }
      values.end();
    } else if (name == "PhysicalNames") {
      skip_physical_names();
    } else if (name == "MeshFormat") {
      in_.error_at(pos, "a second $MeshFormat section");
    } else {
      skip_section(name, pos);
      return;
    }
    expect_end(name);
  }

  // $PhysicalNames is text in binary files too: a count, then "dimension tag "name"" lines.
  void skip_physical_names() {
    const auto count = in_.number<std::uint64_t>("the count of $PhysicalNames");
    in_.check_count(count, 6, "$PhysicalNames");
    for (std::uint64_t k = 0; k < count; ++k) {
      in_.number<int>("a physical group's dimension");
      in_.number<std::int32_t>("a physical group's tag");
      const std::size_t pos = in_.token_start();
      const std::string_view name = in_.line();
      if (name.size() < 2 || name.front() != '"' || name.find('"', 1) == std::string_view::npos)
        in_.error_at(pos, "a physical group's name must be quoted");
    }
  }

  // Sections strata does not use ($Periodic, $NodeData, ...): lines up to their $End line.
  void skip_section(const std::string& name, std::size_t pos) {
    const std::string end = "$End" + name;
    in_.line();
    while (in_.remaining() > 0) {
      std::string_view line = in_.line();
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.remove_suffix(1);
      if (line == end) return;
    }
    in_.error_at(pos, "section ${} has no {} line", name, end);
  }

  void expect_end(const std::string& name) {
    const std::size_t pos = in_.token_start();
    const std::string_view token = in_.token();
    if (token.size() != name.size() + 4 || !token.starts_with("$End") || token.substr(4) != name)
      in_.error_at(pos, "expected $End{}, found '{}'", name, token.substr(0, 40));
  }

  mesh::Mesh build() {
    if (!nodes_.read) in_.error("the file has no $Nodes section");
    mesh::UnstructuredMesh geometry =
        make_unstructured(owned_array(std::move(nodes_.coordinates), 3), std::move(elements_.cells));
    geometry.verify(in_.name());
    mesh::Mesh mesh(std::move(geometry));
    mesh.add_field(mesh::Field{"gmsh:physical", mesh::Association::Cell, owned_array(std::move(elements_.physical))});
    mesh.add_field(
        mesh::Field{"gmsh:geometrical", mesh::Association::Cell, owned_array(std::move(elements_.geometrical))});
    return mesh;
  }

  HybridInput in_;
  MshFormat format_;
  gmsh::PhysicalTags physical_;
  gmsh::Nodes nodes_;
  gmsh::Elements elements_;
};

}  // namespace

mesh::Mesh read_gmsh(const std::string& path) { return read_gmsh_buffer(FileBuffer::read(path)); }

mesh::Mesh read_gmsh_buffer(std::shared_ptr<const FileBuffer> buffer) { return GmshParser(*buffer).parse(); }

}  // namespace strata::io
