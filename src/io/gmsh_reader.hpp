// Reader for Gmsh MSH 4.1 and 2.2 meshes (.msh), ASCII and binary.
//
// Reads $Nodes (entity blocks in 4.1, "tag x y z" records in 2.2; sparse tags renumbered
// 0..n-1 in file order, parametric coordinates skipped), $Elements (points, lines, triangles,
// quadrangles, tetrahedra, hexahedra, prisms and pyramids, in VTK's vertex order), $Entities
// and $PartitionedEntities (4.1), and skips every other section. All elements are kept, so a
// volume mesh carries its boundary triangles too when the file has them. Two Int32 cell
// fields say where each element came from:
//   gmsh:physical     the first physical tag of the element's entity (0 when it has none);
//                     in 2.2, the element's first tag
//   gmsh:geometrical  the entity's tag; in 2.2, the element's second tag
// Bad input throws one strata::Error naming the file and the line (ASCII) or byte offset
// (binary).
#pragma once

#include <memory>
#include <string>

#include "io/file_buffer.hpp"
#include "mesh/mesh.hpp"

namespace strata::io {

mesh::Mesh read_gmsh(const std::string& path);
mesh::Mesh read_gmsh_buffer(std::shared_ptr<const FileBuffer> buffer);

}  // namespace strata::io
