// The attribute part of a legacy VTK file: what follows POINT_DATA n or CELL_DATA n
// (SCALARS, VECTORS, NORMALS, TENSORS, ... and FIELD blocks), plus the dataset's own FIELD.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "io/hybrid_input.hpp"
#include "mesh/field.hpp"

namespace strata::io::legacy {

/// A POINT_DATA or CELL_DATA section: whose arrays they are and how many tuples each has.
struct Section {
  mesh::Association association = mesh::Association::Point;
  std::uint64_t tuples = 0;
};

/// Reads the attribute introduced by `keyword` (already consumed, found at `keyword_pos`) and
/// appends the field it holds to `out`. Returns false, reading nothing, when `keyword` is not
/// an attribute keyword. Lookup tables, string arrays and FIELD's NULL_ARRAY entries are read
/// past without producing a field.
bool read_attribute(HybridInput& in, std::string_view keyword, const Section& section, std::vector<mesh::Field>& out);

/// Reads a FIELD block (the FIELD keyword already consumed). Inside a section every array
/// must have section->tuples tuples; the dataset's own field data (no section) becomes
/// global fields of any length.
void read_field_block(HybridInput& in, const std::optional<Section>& section, std::vector<mesh::Field>& out);

}  // namespace strata::io::legacy
