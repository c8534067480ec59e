// Exodus' side numbering (exodus_sets.hpp) checked on the elements themselves: every side of
// every 3D shape is a face of the element turned outwards, and the sides together close it.
#include "io/exodus_sets.hpp"

#include <gtest/gtest.h>

#include <map>
#include <utility>
#include <vector>

#include "core/math.hpp"

namespace strata::io {
namespace exodus_sets_test {

using exodus::element_side;
using exodus::side_count;

// Unit elements in Exodus' node order (the wedge's first triangle counter-clockwise seen from
// the second, as Exodus writes it).
const std::map<std::string, std::vector<Vec3d>> kElements = {
    {"HEX8", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}},
    {"TETRA4", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}},
    {"WEDGE6", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}},
    {"PYRAMID5", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}},
};

TEST(ExodusSides, EverySideOfASolidFacesOutwardsAndTheSidesCloseIt) {
  for (const auto& [type, nodes] : kElements) {
    Vec3d centre{};
    for (const Vec3d& p : nodes) centre = centre + p * (1.0 / static_cast<double>(nodes.size()));
    std::map<std::pair<int, int>, int> edges;  // directed edge -> uses
    const int count = side_count(type, 3);
    ASSERT_GT(count, 0) << type;
    for (int s = 1; s <= count; ++s) {
      const auto side = element_side(type, 3, s);
      ASSERT_TRUE(side) << type << " side " << s;
      Vec3d normal{}, middle{};
      for (int k = 0; k < side->count; ++k) {
        const Vec3d& a = nodes[side->nodes[static_cast<std::size_t>(k)]];
        const Vec3d& b = nodes[side->nodes[static_cast<std::size_t>((k + 1) % side->count)]];
        normal = normal + cross(a, b);
        middle = middle + a * (1.0 / side->count);
        ++edges[{side->nodes[static_cast<std::size_t>(k)], side->nodes[static_cast<std::size_t>((k + 1) % side->count)]}];
      }
      EXPECT_GT(dot(normal, middle - centre), 0) << type << " side " << s << " faces inwards";
    }
    // Closed and consistently turned: each directed edge once, and its reverse once.
    for (const auto& [edge, uses] : edges) {
      EXPECT_EQ(uses, 1) << type;
      EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << type << " edge " << edge.first << "-" << edge.second;
    }
    EXPECT_FALSE(element_side(type, 3, 0));
    EXPECT_FALSE(element_side(type, 3, count + 1));
  }
}

TEST(ExodusSides, PlanarAndShellElementsHaveEdgesAndFacesByExodusNumbering) {
  // A 2D quad's and triangle's sides are their edges; a shell's are its two faces, then edges.
  EXPECT_EQ(side_count("QUAD4", 2), 4);
  EXPECT_EQ(element_side("QUAD4", 2, 4)->shape, mesh::CellShape::Line);
  EXPECT_EQ(element_side("QUAD4", 2, 4)->nodes[0], 3);
  EXPECT_EQ(element_side("QUAD4", 2, 4)->nodes[1], 0);
  EXPECT_EQ(side_count("TRI3", 2), 3);
  EXPECT_EQ(element_side("TRI", 2, 3)->nodes[0], 2);
  EXPECT_EQ(side_count("SHELL4", 3), 6);
  EXPECT_EQ(element_side("SHELL4", 3, 2)->shape, mesh::CellShape::Quad);
  EXPECT_EQ(element_side("SHELL4", 3, 2)->nodes[1], 3);  // the face turned over: 1 4 3 2
  EXPECT_EQ(element_side("SHELL4", 3, 3)->shape, mesh::CellShape::Line);
  EXPECT_EQ(side_count("TRI3", 3), 5);  // a triangle in 3D is a shell
  EXPECT_EQ(side_count("TRISHELL3", 3), 5);
  EXPECT_EQ(side_count("BEAM2", 3), 2);
  EXPECT_EQ(element_side("HEX20", 3, 6)->nodes[3], 7);  // quadratic: the corner face
  EXPECT_EQ(side_count("SUPERTET", 3), 0);
  EXPECT_FALSE(element_side("SUPERTET", 3, 1));
}

}  // namespace exodus_sets_test
}  // namespace strata::io
