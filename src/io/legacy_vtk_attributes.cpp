#include "io/legacy_vtk_attributes.hpp"

#include <string>

#include "io/legacy_vtk_values.hpp"

namespace strata::io::legacy {
namespace {

std::string read_name(HybridInput& in, std::string_view what) {
  const std::size_t pos = in.token_start();
  const std::string_view name = in.token();
  if (name.empty()) in.error_at(pos, "unexpected end of file while reading the name of {}", what);
  return decode_name(name);
}

int read_components(HybridInput& in, std::string_view what, int max_components = kMaxComponents) {
  const std::size_t pos = in.token_start();
  const auto components = in.number<std::int64_t>(what);
  if (components < 1 || components > max_components)
    in.error_at(pos, "{} has {} components; strata arrays have 1 to {}", what, components, max_components);
  return static_cast<int>(components);
}

// tuples x components, failing unless that many values could fit in the rest of the file
// (bits are the densest, 8 to a byte); this keeps the product from overflowing.
std::uint64_t value_count(HybridInput& in, std::uint64_t tuples, std::uint64_t components, std::string_view what) {
  if (components == 0 || tuples > (in.remaining() + 1) * 8 / components)
    in.error("{} claims {} x {} values, more than the {} bytes left in the file can hold", what, tuples, components,
             in.remaining());
  return tuples * components;
}

// Reads the values of one attribute array and its METADATA; string arrays are read past.
void read_values(HybridInput& in, const ValueType& type, std::string name, const Section& section, int components,
                 std::vector<mesh::Field>& out) {
  if (type.string) {
    skip_strings(in, value_count(in, section.tuples, static_cast<std::uint64_t>(components), name), name);
    return;
  }
  start_binary_block(in);
  DataArray data = read_array(in, type, section.tuples, components, name);
  skip_metadata(in, components);
  out.push_back(mesh::Field{std::move(name), section.association, std::move(data)});
}

// SCALARS name type [components] / LOOKUP_TABLE table / values.
void read_scalars(HybridInput& in, const Section& section, std::vector<mesh::Field>& out) {
  std::string name = read_name(in, "SCALARS");
  const ValueType type = read_value_type(in, name);
  int components = 1;
  if (!keyword_equals(in.peek_token(), "LOOKUP_TABLE")) components = read_components(in, name, 4);
  const std::size_t pos = in.token_start();
  if (!keyword_equals(in.token(), "LOOKUP_TABLE"))
    in.error_at(pos, "SCALARS {} must be followed by LOOKUP_TABLE (use 'LOOKUP_TABLE default')", name);
  read_name(in, "LOOKUP_TABLE");
  read_values(in, type, std::move(name), section, components, out);
}

// COLOR_SCALARS name components: unsigned bytes in binary files, floats in [0, 1] in ASCII.
void read_color_scalars(HybridInput& in, const Section& section, std::vector<mesh::Field>& out) {
  std::string name = read_name(in, "COLOR_SCALARS");
  const int components = read_components(in, name);
  const auto type = find_value_type(in.binary() ? "unsigned_char" : "float");
  read_values(in, *type, std::move(name), section, components, out);
}

// LOOKUP_TABLE name size: a color table of RGBA entries, not kept.
void skip_lookup_table(HybridInput& in) {
  read_name(in, "LOOKUP_TABLE");
  const auto entries = in.number<std::uint64_t>("the size of LOOKUP_TABLE");
  in.check_count(entries, 4, "LOOKUP_TABLE");
  start_binary_block(in);
  const auto type = find_value_type(in.binary() ? "unsigned_char" : "float");
  for_each_value(in, *type, entries * 4, "LOOKUP_TABLE", [](std::uint64_t, auto, std::size_t) {});
}

// KEYWORD name type, with a fixed number of components.
void read_fixed(HybridInput& in, std::string_view keyword, int components, const Section& section,
                std::vector<mesh::Field>& out) {
  std::string name = read_name(in, keyword);
  const ValueType type = read_value_type(in, name);
  read_values(in, type, std::move(name), section, components, out);
}

// TEXTURE_COORDINATES name dimension type.
void read_texture_coordinates(HybridInput& in, const Section& section, std::vector<mesh::Field>& out) {
  std::string name = read_name(in, "TEXTURE_COORDINATES");
  const int components = read_components(in, name, 3);
  const ValueType type = read_value_type(in, name);
  read_values(in, type, std::move(name), section, components, out);
}

}  // namespace

bool read_attribute(HybridInput& in, std::string_view keyword, const Section& section, std::vector<mesh::Field>& out) {
  const auto is = [&](std::string_view name) { return keyword_equals(keyword, name); };
  if (is("SCALARS")) {
    read_scalars(in, section, out);
  } else if (is("COLOR_SCALARS")) {
    read_color_scalars(in, section, out);
  } else if (is("LOOKUP_TABLE")) {
    skip_lookup_table(in);
  } else if (is("VECTORS") || is("NORMALS")) {
    read_fixed(in, keyword, 3, section, out);
  } else if (is("TENSORS")) {
    read_fixed(in, keyword, 9, section, out);
  } else if (is("TENSORS6")) {
    read_fixed(in, keyword, 6, section, out);
  } else if (is("GLOBAL_IDS") || is("PEDIGREE_IDS") || is("EDGE_FLAGS")) {
    read_fixed(in, keyword, 1, section, out);
  } else if (is("TEXTURE_COORDINATES")) {
    read_texture_coordinates(in, section, out);
  } else if (is("FIELD")) {
    read_field_block(in, section, out);
  } else {
    return false;
  }
  return true;
}

void read_field_block(HybridInput& in, const std::optional<Section>& section, std::vector<mesh::Field>& out) {
  read_name(in, "FIELD");
  const auto arrays = in.number<std::uint64_t>("the array count of FIELD");
  in.check_count(arrays, 8, "FIELD");  // "a 1 1 int" at the least
  for (std::uint64_t a = 0; a < arrays; ++a) {
    std::string name = read_name(in, "a FIELD array");
    if (name == "NULL_ARRAY") continue;  // VTK's placeholder for an absent array
    const std::size_t components_pos = in.token_start();
    const auto wide = in.number<std::uint64_t>("the component count of " + name);
    const std::size_t tuples_pos = in.token_start();
    const auto tuples = in.number<std::uint64_t>("the tuple count of " + name);
    const ValueType type = read_value_type(in, name);
    Section array_section{mesh::Association::Global, tuples};
    if (section) {
      if (tuples != section->tuples)
        in.error_at(tuples_pos, "FIELD array {} has {} tuples but its section has {}", name, tuples, section->tuples);
      array_section.association = section->association;
    }
    if (wide == 0) in.error_at(components_pos, "{} has 0 components", name);
    const std::uint64_t count = value_count(in, tuples, wide, name);
    int components = wide <= kMaxComponents ? static_cast<int>(wide) : 0;
    if (!section && (components == 0 || type.string)) {
      // Global arrays may be wider than strata's tuples (and strings need no tuples):
      // keep their values flat.
      array_section.tuples = count;
      components = 1;
    }
    if (components == 0)
      in.error_at(components_pos, "{} has {} components; strata arrays have 1 to {}", name, wide, kMaxComponents);
    read_values(in, type, std::move(name), array_section, components, out);
  }
}

}  // namespace strata::io::legacy
