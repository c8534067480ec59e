// Scene files and build_scene: strict parsing with key paths, and the drawing modes.
#include <filesystem>
#include <fstream>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.hpp"
#include "filters/measure.hpp"
#include "insitu/scene_builder.hpp"
#include "insitu/scene_json.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"
#include "mesh/topology.hpp"

namespace strata::insitu {
namespace scene_test {

using namespace render;  // (only inside this test's namespace)

using namespace ::testing;

/// The message parse_scene_json throws for `text`, or "" when it parses.
std::string error_of(const std::string& text) {
  try {
    parse_scene_json(text, "scene.json");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(SceneJson, ReadsEveryKey) {
  const SceneSpec s = parse_scene_json(R"({
    "size": [320, 200], "background": "#102030", "ssaa": true, "scalar_bar": {"title": "T [K]"}, "axes": true,
    "bounding_box": true,
    "camera": {"position": [1, 2, 3], "focal_point": [0, 0, 0], "view_up": [0, 0, 1], "view_angle": 40,
               "parallel": true, "azimuth": 10, "elevation": -5, "zoom": 1.5},
    "objects": [
      {"input": "a.vtu", "contour": {"field": "T", "values": [0.2, 0.8]}, "color_by": "T", "component": -1,
       "colormap": "turbo", "range": [0, 1], "mode": "surface_with_edges", "edge_color": [1, 0, 0],
       "line_width": 2, "opacity": 0.25, "shading": "gouraud"},
      {"input": "/data/b.vtu", "slice": [[0, 0, 0, 0, 0, 2]], "clip": {"planes": [[0, 0, 0, 1, 0, 0]],
       "mode": "element", "inside_out": true}, "color": "0.5,0.5,0.5"},
      {"input": "a.vtu", "boundary": true, "mode": "shrink", "shrink_factor": 0.6},
      {"input": "a.vtu", "mode": "partition", "partition_field": "rank"}
    ]})",
                                       "scene.json", "/scenes");
  EXPECT_EQ(s.width, 320);
  EXPECT_EQ(s.height, 200);
  EXPECT_EQ(s.background, (Rgba8{16, 32, 48, 255}));
  EXPECT_TRUE(s.ssaa);
  EXPECT_TRUE(s.annotations.scalar_bar);
  EXPECT_EQ(s.annotations.scalar_bar_title, "T [K]");
  EXPECT_TRUE(s.annotations.axes);
  EXPECT_TRUE(s.bounding_box);
  EXPECT_EQ(s.camera.position->z, 3);
  EXPECT_EQ(s.camera.view_up->z, 1);
  EXPECT_EQ(*s.camera.view_angle, 40);
  EXPECT_TRUE(s.camera.parallel);
  EXPECT_EQ(s.camera.zoom, 1.5);
  ASSERT_EQ(s.objects.size(), 4u);
  const ObjectSpec& c = s.objects[0];
  EXPECT_EQ(c.name, "scene.json: objects[0]");
  EXPECT_EQ(c.input, "/scenes/a.vtu");  // relative to the scene's directory
  EXPECT_EQ(c.source, ObjectSpec::Source::Contour);
  EXPECT_EQ(c.contour_values, (std::vector<double>{0.2, 0.8}));
  EXPECT_EQ(c.component, -1);
  EXPECT_EQ(c.mode, ObjectMode::SurfaceWithEdges);
  EXPECT_EQ(c.edge_color, (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(c.shading, Shading::Gouraud);
  EXPECT_EQ(c.opacity, 0.25f);
  const ObjectSpec& sl = s.objects[1];
  EXPECT_EQ(sl.input, "/data/b.vtu");
  ASSERT_EQ(sl.slices.size(), 1u);
  EXPECT_EQ(sl.slices[0].normal.z, 1);  // unit length
  EXPECT_EQ(sl.clip_mode, filters::ClipOptions::Element);
  EXPECT_TRUE(sl.clip_inside_out);
  EXPECT_EQ(sl.color, (Rgba8{128, 128, 128, 255}));
  EXPECT_EQ(s.objects[2].mode, ObjectMode::Shrink);
  EXPECT_EQ(s.objects[2].shrink_factor, 0.6);
  EXPECT_EQ(s.objects[3].source, ObjectSpec::Source::Auto);
  EXPECT_EQ(s.objects[3].partition_field, "rank");
}

TEST(SceneJson, ReadsLightingOverParaViewsDefaults) {
  const SceneSpec s = parse_scene_json(R"({"objects": [
    {"input": "a.vtu"},
    {"input": "a.vtu", "specular": 0.3, "ambient": 0.1, "diffuse": 0.8, "specular_power": 20},
    {"input": "a.vtu", "lighting": false}]})",
                                       "scene.json");
  const Material& plain = s.objects[0].material;
  EXPECT_EQ(plain.ambient, 0);
  EXPECT_EQ(plain.diffuse, 1);
  EXPECT_EQ(plain.specular, 0);
  const Material& shiny = s.objects[1].material;
  EXPECT_EQ(shiny.specular, 0.3);
  EXPECT_EQ(shiny.ambient, 0.1);
  EXPECT_EQ(shiny.diffuse, 0.8);
  EXPECT_EQ(shiny.specular_power, 20);
  EXPECT_EQ(s.objects[2].material.ambient, 1);
  EXPECT_EQ(s.objects[2].material.diffuse, 0);
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "specular": 2}]})"),
              HasSubstr("objects[0].specular: 2 is not in 0..1"));
}

TEST(SceneJson, ReadsCssColoursAndTheFeatureAngle) {
  const SceneSpec s = parse_scene_json(
      R"({"background": "white", "objects": [{"input": "a.vtu", "color": "SteelBlue", "feature_angle": 45}]})",
      "scene.json");
  EXPECT_EQ(s.background, (Rgba8{255, 255, 255, 255}));
  EXPECT_EQ(s.objects[0].color, (Rgba8{70, 130, 180, 255}));
  EXPECT_EQ(s.objects[0].feature_angle, 45);
  EXPECT_EQ(parse_scene_json(R"({"objects": [{"input": "a.vtu"}]})", "scene.json").objects[0].feature_angle, 30);
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "feature_angle": 200}]})"),
              HasSubstr("objects[0].feature_angle: 200 is not in 0..180 degrees"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "color": "stelblue"}]})"), HasSubstr("did you mean 'steelblue'"));
}

TEST(SceneJson, ErrorsNameTheKeyPath) {
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a.vtu", "colour": "#fff"}]})"),
              HasSubstr("scene.json: objects[0].colour: unknown key (known: input,"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "contour": {"field": "T", "values": [1, "2"]}}]})"),
              HasSubstr("scene.json: objects[0].contour.values[1]: expected a number, got a string"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": 3}]})"),
              HasSubstr("objects[0].input: expected a string, got a number"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "mode": "solid"}]})"),
              HasSubstr("objects[0].mode: 'solid' is not one of surface, surface_with_edges"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "slice": [[0, 0, 0, 0, 0, 0]]}]})"),
              HasSubstr("objects[0].slice[0]: the plane's normal is zero"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "slice": [[0, 0, 1]]}]})"),
              HasSubstr("objects[0].slice[0]: expected 6 numbers, got 3"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "boundary": true, "slice": [[0, 0, 0, 0, 0, 1]]}]})"),
              HasSubstr("objects[0]: give at most one of"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "color": [1, 2, 0]}]})"),
              HasSubstr("objects[0].color: colour component 2 is not in 0..1"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "color": "#12"}]})"), HasSubstr("objects[0].color"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a", "opacity": 0}]})"),
              HasSubstr("objects[0].opacity: 0 is not in (0, 1]"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a"}], "camera": {"position": [1, 2, 3]}})"),
              HasSubstr("camera: \"position\" and \"focal_point\" go together"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a"}], "camera": {"zoom": -1}})"),
              HasSubstr("camera.zoom: -1 must be positive"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a"}], "size": [0, 10]})"), HasSubstr("size: [0, 10] is not"));
  EXPECT_THAT(error_of(R"({"objects": []})"), HasSubstr("objects: expected at least one object"));
  EXPECT_THAT(error_of(R"({"camera": {}})"), HasSubstr("needs \"objects\""));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a"}], "lights": 2})"), HasSubstr("lights: unknown key"));
  EXPECT_THAT(error_of(R"({"objects": [{"input": "a"}], "scalar_bar": {"titel": "x"}})"),
              HasSubstr("scalar_bar.titel: unknown key (known: title)"));
  EXPECT_THAT(error_of("[1, 2]"), HasSubstr("expected a JSON object at the top, got an array"));
  EXPECT_THAT(error_of("{\n  \"objects\": [\n    {\"input\": \"a\",}\n  ]\n}"),
              AllOf(HasSubstr("scene.json: not valid JSON"), HasSubstr("line 3")));
}

/// A temporary directory holding a generated box, removed afterwards.
class SceneBuild : public Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / fmt::format("strata_scene_{}", getpid());
    std::filesystem::create_directories(dir_);
    mesh::BoxOptions box;
    box.n = 6;
    mesh_ = mesh::generate_box(box);
    // Four partitions along x, as a partitioner would write them.
    std::vector<std::int32_t> part(mesh_.cell_count());
    for (std::size_t c = 0; c < part.size(); ++c) part[c] = static_cast<std::int32_t>(c * 4 / part.size());
    mesh_.add_field({"partition", mesh::Association::Cell, DataArray::owned(std::move(part))});
    path_ = (dir_ / "box.vtu").string();
    io::write_mesh(mesh_, path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  SceneSpec one(ObjectSpec o) const {
    o.input = path_;
    SceneSpec s;
    s.width = 64;
    s.height = 48;
    s.objects.push_back(std::move(o));
    return s;
  }

  std::filesystem::path dir_;
  std::string path_;
  mesh::Mesh mesh_;
};

TEST_F(SceneBuild, ShrinkDrawsEveryFaceOfEveryElement) {
  ObjectSpec o;
  o.mode = ObjectMode::Shrink;
  o.shrink_factor = 0.5;
  const BuiltScene b = build_scene(one(o));
  EXPECT_EQ(b.scene.triangle_count(), mesh_.cell_count() * 4);  // tetrahedra
  EXPECT_GT(b.filter_s, 0);
}

TEST_F(SceneBuild, ElementEdgesDrawEveryUniqueEdge) {
  ObjectSpec o;
  o.mode = ObjectMode::ElementEdges;
  const BuiltScene b = build_scene(one(o));
  ASSERT_EQ(b.scene.drawables().size(), 1u);
  EXPECT_EQ(b.scene.drawables()[0].line_count, mesh::unique_edges(mesh_).size());
  EXPECT_EQ(b.scene.drawables()[0].source.mode, DrawMode::Wireframe);
}

TEST_F(SceneBuild, PartitionModeGivesEachIdItsPaletteColour) {
  ObjectSpec o;
  o.mode = ObjectMode::Partition;
  const BuiltScene b = build_scene(one(o));
  const PreparedDrawable& d = b.scene.drawables()[0];
  EXPECT_TRUE(d.cell_scalars);
  const ColorMap palette = categorical_map(4);
  std::set<std::uint32_t> colours;
  for (int k = 0; k < 4; ++k) {
    const ColorPoint c = palette.at((k + 0.5) / 4);
    EXPECT_EQ(d.lut.lookup(static_cast<float>(k)), pack_rgba(c.r, c.g, c.b)) << k;
    colours.insert(d.lut.lookup(static_cast<float>(k)));
  }
  EXPECT_EQ(colours.size(), 4u);

  o.partition_field = "rank";
  EXPECT_THAT([&] { build_scene(one(o)); }, ThrowsMessage<Error>(HasSubstr("partition_field: no cell field 'rank'")));
}

TEST_F(SceneBuild, ClippingPlanesCutTheVolume) {
  ObjectSpec whole;
  const BuiltScene full = build_scene(one(whole));
  ObjectSpec half;
  half.clip = {filters::Plane{{0.45, 0.5, 0.5}, {1, 0, 0}}};  // between grid planes 1/3 and 1/2
  const BuiltScene cut = build_scene(one(half));
  // The kept half: the bounds stop at the plane (exactly, the cut is exact) ...
  EXPECT_NEAR(cut.scene.bounds().lo.x, 0.45, 1e-6);
  EXPECT_NEAR(cut.scene.bounds().hi.x, 1.0, 1e-6);
  // ... and the cap on the plane is part of the surface: the box x in [0.45, 1] of the unit
  // cube has four 0.55 x 1 sides and two unit squares.
  EXPECT_GT(cut.scene.triangle_count(), full.scene.triangle_count() / 3);
  EXPECT_NEAR(filters::surface_area(cut.scene.drawables()[0].source.mesh), 4 * 0.55 + 2, 1e-4);
  EXPECT_NEAR(filters::surface_area(full.scene.drawables()[0].source.mesh), 6, 1e-4);
  half.clip_mode = filters::ClipOptions::Element;
  const BuiltScene cells = build_scene(one(half));
  // Whole cells whose centroid is kept: some of the layer between 1/3 and 1/2 stick out.
  EXPECT_NEAR(cells.scene.bounds().lo.x, 1.0 / 3, 1e-6);
}

TEST_F(SceneBuild, ErrorsNameTheObject) {
  ObjectSpec o;
  o.name = "objects[0]";
  o.color_by = "nosuch";
  EXPECT_THAT([&] { build_scene(one(o)); },
              ThrowsMessage<Error>(AllOf(HasSubstr("objects[0]: color_by: no field 'nosuch'"), HasSubstr("gauss"))));
  SceneSpec flags = one(o);
  flags.syntax = SceneSpec::Syntax::Flags;
  EXPECT_THAT([&] { build_scene(flags); }, ThrowsMessage<Error>(HasSubstr("--color-by: no field 'nosuch'")));
  ObjectSpec missing;
  missing.name = "objects[0]";
  SceneSpec s = one(missing);
  s.objects[0].input = (dir_ / "none.vtu").string();
  EXPECT_THAT([&] { build_scene(s); }, ThrowsMessage<Error>(HasSubstr("none.vtu")));
}

TEST_F(SceneBuild, SceneFileBuildsLikeTheFlags) {
  const std::string scene = (dir_ / "scene.json").string();
  std::ofstream(scene) << R"({"size": [80, 60], "objects": [
      {"input": "box.vtu", "contour": {"field": "gauss", "values": [0.5]}, "color_by": "distance"}],
      "camera": {"azimuth": 30}})";
  const SceneSpec spec = read_scene_json(scene);
  EXPECT_EQ(spec.objects[0].input, path_);
  const BuiltScene b = build_scene(spec);
  EXPECT_GT(b.scene.triangle_count(), 0u);
  EXPECT_EQ(b.options.width, 80);
  Camera fitted = place_camera({}, b.scene.bounds(), 80, 60);
  fitted.azimuth(30);
  EXPECT_NEAR(b.camera.position.x, fitted.position.x, 1e-12);
}

}  // namespace scene_test
}  // namespace strata::insitu
