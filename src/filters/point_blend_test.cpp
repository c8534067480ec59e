#include "filters/point_blend.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "filters/clip.hpp"
#include "filters/contour.hpp"
#include "filters/slice.hpp"
#include "mesh/generate.hpp"

namespace strata::filters {
namespace point_blend_test {

using mesh::Mesh;

/// The blend a filter reported, applied to the input's field, gives the field it carried,
/// to the bit.
void expect_blend_remakes(const Mesh& input, const Mesh& output, const FilterReport& report, const std::string& field,
                          bool same_type = false) {
  ASSERT_TRUE(report.blend.has_value());
  ASSERT_EQ(report.blend->size(), output.point_count());
  EXPECT_EQ(apply(*report.blend, input.fields().get(field).data, same_type).to_vector<double>(),
            output.fields().get(field).data.to_vector<double>())
      << field;
}

TEST(PointBlend, ContourSliceAndClipBlendsRemakeTheirFields) {
  mesh::BoxOptions box;
  box.shape = mesh::BoxShape::Mixed;  // hexahedra too: their vertices blend cell centres (8 terms)
  box.n = 10;
  for (const Mesh& input : {mesh::generate_box(box), mesh::generate_shell(10, 5, 0.5, 1.0)}) {
    const bool shell = !input.fields().find("gauss");
    ContourOptions c;
    c.field = shell ? "radius" : "gauss";
    c.values = {shell ? 0.7 : 0.5};
    c.report_blend = true;
    FilterReport contoured;
    const Mesh surface = contour(input, c, &contoured);
    ASSERT_GT(surface.point_count(), 0u);
    for (const auto& f : input.fields().all())
      if (f.association == mesh::Association::Point) expect_blend_remakes(input, surface, contoured, f.name);

    SliceOptions s;
    s.planes = {{{0.1, 0.2, 0.3}, {0, 0, 1}}, {{0.4, 0.5, 0.1}, {1, 1, 0}}};
    s.report_blend = true;
    FilterReport sliced;
    const Mesh slices = slice(input, s, &sliced);
    for (const auto& f : input.fields().all())
      if (f.association == mesh::Association::Point) expect_blend_remakes(input, slices, sliced, f.name);

    // The clip of the contour blends the contour's points (same type, as the clip keeps it).
    ClipOptions k;
    k.planes = {{{0.5, 0.5, 0.5}, {1, 0, 0}}, {{0.45, 0.5, 0.5}, {0, 1, 0.2}}};
    k.inside_out = true;
    k.report_blend = true;
    FilterReport clipped;
    const Mesh cut = clip(surface, k, &clipped);
    ASSERT_GT(cut.point_count(), 0u);
    std::size_t made = 0;  // points on the cuts: blends of two or three
    for (std::size_t p = 0; p < clipped.blend->size(); ++p) made += clipped.blend->offsets[p + 1] - clipped.blend->offsets[p] > 1;
    EXPECT_GT(made, 10u);
    expect_blend_remakes(surface, cut, clipped, c.field, true);
  }
}

TEST(PointBlend, AFieldOfAnotherSizeIsAnError) {
  PointBlend b;
  b.input_points = 3;
  b.add(0, 0.5), b.add(2, 0.5), b.end_point();
  const std::vector<double> three = {1, 2, 4}, four = {1, 2, 3, 4};
  EXPECT_EQ(apply(b, DataArray::owned(three)).to_vector<float>(), std::vector<float>{2.5f});
  EXPECT_THROW(apply(b, DataArray::owned(four)), Error);
}

}  // namespace point_blend_test
}  // namespace strata::filters
