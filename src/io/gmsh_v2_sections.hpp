// The sections of a Gmsh MSH 2.2 file (gmsh -format msh22; most meshes in the wild): $Nodes
// as "tag x y z" records, $Elements as "tag type tag-count tags... nodes..." records (in a
// binary file, in blocks of one type that share a header), the first two tags being the
// element's physical group and its elementary (geometrical) entity. Same results as the
// MSH 4.1 sections (gmsh_sections.hpp): the same Nodes and Elements.
#pragma once

#include "io/gmsh_sections.hpp"

namespace strata::io::gmsh {

/// Each reads its section from the line after the section's name to before $End.
void read_nodes_v2(MshValues& values, Nodes& nodes);
void read_elements_v2(MshValues& values, const Nodes& nodes, Elements& elements);

}  // namespace strata::io::gmsh
