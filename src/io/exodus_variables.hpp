// Exodus variables: their names grouped into fields as ParaView groups them, and their
// values at one time step read into point, cell and global fields.
#pragma once

#include <string>
#include <vector>

namespace strata::io::exodus {

/// A field made of one or more consecutive variables (0-based indices into the name list).
struct FieldGroup {
  std::string name;
  std::vector<int> variables;  ///< one per component
};

/// Groups `names` into fields: `dimension` consecutive names (2 or 3) that end x, y[, z] (either
/// case) after one common stem become one vector named for the stem, as VTK's Exodus reader
/// names it ("vel_x vel_y vel_z" -> "vel_", "DISPLX DISPLY" -> "DISPL" in 2D); every other name
/// is a scalar field of its own.
std::vector<FieldGroup> group_components(const std::vector<std::string>& names, int dimension);

}  // namespace strata::io::exodus

#if STRATA_EXODUS
#include "io/exodus_blocks.hpp"
#include "io/exodus_file.hpp"
#include "mesh/mesh.hpp"

namespace strata::io::exodus {

/// Adds the nodal, element and global variables at `step` (1-based, as the library counts)
/// to `mesh`, which holds the cells of `blocks` and `node_count` points.
void read_variables(const ExodusFile& file, int step, const Blocks& blocks, std::int64_t node_count,
                    int dimension, mesh::Mesh& mesh);

}  // namespace strata::io::exodus
#endif
