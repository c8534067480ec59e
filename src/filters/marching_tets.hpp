// Marching tetrahedra: which edges of a tetrahedron an isosurface crosses.
//
// Case bits: bit i is set when vertex i lies above the isovalue. Edges are VTK's tetra
// edges: 0 (0,1), 1 (1,2), 2 (2,0), 3 (0,3), 4 (1,3), 5 (2,3). Each case lists 0, 3 or 4
// crossed edges in cyclic order (a quadrilateral is cut into two triangles). A case and its
// complement cross the same edges; triangles are oriented by the caller.
#pragma once

#include <array>
#include <cstdint>

namespace strata::filters {

inline constexpr std::array<std::array<std::uint8_t, 2>, 6> kTetEdges = {
    {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};

struct TetCase {
  std::uint8_t count;               // crossed edges: 0, 3 or 4
  std::array<std::uint8_t, 4> edges;
};

inline constexpr std::array<TetCase, 16> kTetCases = {{
    {0, {0, 0, 0, 0}},  // 0000
    {3, {0, 2, 3, 0}},  // vertex 0 alone
    {3, {0, 1, 4, 0}},  // vertex 1 alone
    {4, {2, 3, 4, 1}},  // {0,1} | {2,3}
    {3, {1, 2, 5, 0}},  // vertex 2 alone
    {4, {0, 1, 5, 3}},  // {0,2} | {1,3}
    {4, {0, 4, 5, 2}},  // {1,2} | {0,3}
    {3, {3, 4, 5, 0}},  // vertex 3 alone (below)
    {3, {3, 4, 5, 0}},  // vertex 3 alone (above)
    {4, {0, 4, 5, 2}},  // {0,3} | {1,2}
    {4, {0, 1, 5, 3}},  // {1,3} | {0,2}
    {3, {1, 2, 5, 0}},  // vertex 2 alone (below)
    {4, {2, 3, 4, 1}},  // {2,3} | {0,1}
    {3, {0, 1, 4, 0}},  // vertex 1 alone (below)
    {3, {0, 2, 3, 0}},  // vertex 0 alone (below)
    {0, {0, 0, 0, 0}},  // 1111
}};

}  // namespace strata::filters
