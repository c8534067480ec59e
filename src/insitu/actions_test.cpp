// Actions: Ascent action lists parsed into structs, the example in docs/actions.md, Ascent's
// spellings, and errors that name the key path for each kind of mistake.
#include "insitu/actions.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "insitu/action_scenes.hpp"
#include "insitu/insitu_test_support.hpp"

namespace strata::insitu {
namespace actions_test {

using ::testing::HasSubstr;

using insitu::testing::error_of;

Actions parse(std::string_view json) { return parse_actions(Node::parse_json(json)); }
std::string parse_error(std::string_view json) {
  return error_of([&] { (void)parse(json); });
}

/// The first ```json block of a docs page.
std::string first_json_block(const std::string& page) {
  std::ifstream in(std::string(STRATA_SOURCE_DIR) + "/docs/" + page);
  std::stringstream text;
  text << in.rdbuf();
  const std::string all = text.str();
  const std::size_t open = all.find("\n```json\n");
  if (open == std::string::npos) return "";
  const std::size_t start = open + 9;
  return all.substr(start, all.find("\n```", start) - start);
}

TEST(Actions, TheDocsExampleParses) {
  const std::string json = first_json_block("actions.md");
  ASSERT_FALSE(json.empty());
  const Actions a = parse(json);
  ASSERT_EQ(a.pipelines.size(), 2u);
  const PipelineAction& pl1 = a.pipelines[0];
  EXPECT_EQ(pl1.name, "pl1");
  EXPECT_EQ(pl1.path, "actions[0]/pipelines/pl1");
  ASSERT_EQ(pl1.filters.size(), 2u);
  EXPECT_EQ(pl1.filters[0].type, FilterStep::Type::Contour);
  EXPECT_EQ(pl1.filters[0].field, "temperature");
  EXPECT_EQ(pl1.filters[0].iso_values, (std::vector<double>{0.25, 0.75}));
  EXPECT_EQ(pl1.filters[1].type, FilterStep::Type::Clip);
  EXPECT_EQ(pl1.filters[1].normal, (Vec3d{1, 0, 0}));
  EXPECT_FALSE(pl1.filters[1].invert);
  EXPECT_EQ(a.pipelines[1].filters[0].type, FilterStep::Type::ThreeSlice);
  EXPECT_EQ(a.pipelines[1].filters[0].offsets, (Vec3d{0.5, 0, 0}));

  ASSERT_EQ(a.scenes.size(), 2u);
  const SceneAction& s1 = a.scenes[0];
  ASSERT_EQ(s1.plots.size(), 2u);
  EXPECT_EQ(s1.plots[0].pipeline, "pl1");
  EXPECT_EQ(s1.plots[0].color_table.name, "viridis");
  EXPECT_EQ(s1.plots[0].color_table.min, 0.0);
  EXPECT_EQ(s1.plots[0].color_table.max, 1.0);
  EXPECT_EQ(s1.plots[1].type, PlotAction::Type::Mesh);
  ASSERT_EQ(s1.renders.size(), 1u);
  const RenderAction& r1 = s1.renders[0];
  EXPECT_EQ(r1.path, "actions[1]/scenes/s1/renders/r1");
  EXPECT_EQ(render_image_file(r1, 42), "out/contour_000042.png");
  EXPECT_EQ(r1.width, 800);
  EXPECT_EQ(r1.height, 600);
  EXPECT_EQ(r1.camera.azimuth, 30);
  EXPECT_EQ(r1.camera.elevation, 15);
  EXPECT_EQ(r1.camera.zoom, 1.5);
  EXPECT_FALSE(r1.camera.position.has_value());
  EXPECT_EQ(r1.bg_color, (Rgb{1, 1, 1}));
  EXPECT_EQ(r1.fg_color, (Rgb{0, 0, 0}));
  EXPECT_TRUE(r1.annotations);
  // A scene without renders: one default render, 1024x1024, from the scene's prefix.
  ASSERT_EQ(a.scenes[1].renders.size(), 1u);
  EXPECT_EQ(a.scenes[1].renders[0].name, "default");
  EXPECT_EQ(a.scenes[1].renders[0].width, 1024);
  EXPECT_EQ(render_image_file(a.scenes[1].renders[0], 7), "out/slices_7.png");

  ASSERT_EQ(a.extracts.size(), 1u);
  EXPECT_EQ(a.extracts[0].output_path, "out/iso");
  EXPECT_EQ(a.extracts[0].protocol, "vtp");
  EXPECT_EQ(a.extracts[0].format, "vtp");
  EXPECT_EQ(a.extracts[0].fields, (std::vector<std::string>{"temperature"}));

  ASSERT_EQ(a.triggers.size(), 1u);
  const TriggerAction& t1 = a.triggers[0];
  ASSERT_NE(t1.expression, nullptr);
  EXPECT_EQ(t1.expression->fields(), (std::vector<std::string>{"pressure"}));
  ExpressionContext context;
  context.cycle = 200;
  context.reduce = [](std::string_view, Reduction) { return 3.0; };
  EXPECT_TRUE(t1.expression->evaluate(context));
  ASSERT_NE(t1.actions, nullptr);
  ASSERT_EQ(t1.actions->extracts.size(), 1u);
  EXPECT_EQ(t1.actions->extracts[0].path, "actions[3]/triggers/t1/params/actions[0]/extracts/dump");
  EXPECT_EQ(t1.actions->extracts[0].protocol, "blueprint/mesh/hdf5");  // (Ascent's default, written as .vtu)
  EXPECT_EQ(t1.actions->extracts[0].format, "vtu");
  EXPECT_FALSE(a.execute);
}

TEST(Actions, AscentsSpellingsAndDefaults) {
  const Actions a = parse(R"([
    {"action": "add_pipelines", "pipelines": {
      "base": {"f1": {"type": "threshold", "params": {"field": "p", "min_value": -1, "max_value": 2, "invert": "true"}}},
      "chain": {"pipeline": "base",
                "f1": {"type": "exaslice", "params": {"point": {"x_offset": 0.5, "y_offset": 0, "z_offset": -1},
                                                      "normal": {"x": 0, "y": 0, "z": 1}, "topology": "mesh"}},
                "f2": {"type": "contour", "params": {"field": "p", "iso_values": 0.5}},
                "f3": {"type": "contour", "params": {"field": "p", "levels": 3}},
                "f4": {"type": "three_slice"}}}},
    {"action": "add_scenes", "scenes": {
      "s": {"plots": {"p": {"type": "pseudocolor", "params": {"field": "p"}},
                      "scene": {"type": "strata_scene", "params": {"scene": {"camera": {"fov": 30}}}},
                      "file": {"type": "strata_scene", "params": {"file": "view.json"}}},
            "renders": {"r": {"image_name": "fixed", "camera": {"position": [1, 2, 3], "look_at": [0, 0, 0],
                                                                "up": [0, 0, 1], "fov": 45}, "annotations": "false"}}},
      "plain": {"plots": {"p": {"type": "mesh"}}}}},
    {"action": "add_extracts", "extracts": {"e": {"type": "relay", "params": {"path": "x", "protocol": "hdf5", "fields": []}}}},
    {"action": "execute"},
    {"action": "reset"}
  ])");
  const PipelineAction& base = a.pipelines[0];
  EXPECT_EQ(base.filters[0].min_value, -1);
  EXPECT_EQ(base.filters[0].max_value, 2);
  EXPECT_TRUE(base.filters[0].invert);
  const PipelineAction& chain = a.pipelines[1];
  EXPECT_EQ(chain.input, "base");
  ASSERT_EQ(chain.filters.size(), 4u);
  EXPECT_EQ(chain.filters[0].type, FilterStep::Type::Slice);
  EXPECT_EQ(chain.filters[0].name, "f1");
  EXPECT_TRUE(chain.filters[0].point_offsets);
  EXPECT_EQ(chain.filters[0].offsets, (Vec3d{0.5, 0, -1}));
  EXPECT_EQ(chain.filters[0].topology, "mesh");
  EXPECT_EQ(chain.filters[1].iso_values, (std::vector<double>{0.5}));
  EXPECT_EQ(chain.filters[2].levels, 3);
  EXPECT_EQ(chain.filters[3].type, FilterStep::Type::ThreeSlice);
  EXPECT_EQ(chain.filters[3].offsets, (Vec3d{0, 0, 0}));
  EXPECT_EQ(filter_type_name(chain.filters[3].type), "3slice");
  const SceneAction& s = a.scenes[0];
  EXPECT_EQ(s.plots[0].field, "p");
  EXPECT_EQ(s.plots[0].color_table.name, "cool to warm");
  EXPECT_EQ(s.plots[1].scene_json, R"({"camera":{"fov":30}})");
  EXPECT_EQ(s.plots[2].scene_file, "view.json");
  const RenderAction& r = s.renders[0];
  EXPECT_EQ(render_image_file(r, 5), "fixed.png");
  EXPECT_EQ(r.camera.position, (Vec3d{1, 2, 3}));
  EXPECT_EQ(r.camera.up, (Vec3d{0, 0, 1}));
  EXPECT_EQ(r.camera.fov, 45.0);
  EXPECT_FALSE(r.annotations);
  EXPECT_FALSE(r.bg_color.has_value());
  EXPECT_EQ(render_image_file(a.scenes[1].renders[0], 3), "plain_3.png");  // no prefix: the scene's name
  EXPECT_EQ(a.extracts[0].format, "vtu");
  EXPECT_TRUE(a.extracts[0].fields.empty());
  EXPECT_TRUE(a.execute);
  EXPECT_TRUE(a.reset);
  EXPECT_TRUE(parse("[]").pipelines.empty());
  EXPECT_TRUE(parse_actions(Node()).scenes.empty());
}

TEST(Actions, ANodeBuiltWithAppendNamesItsOwnPath) {
  Node root;
  Node& add = root["actions"].append();
  add["action"] = "add_scenes";
  add["scenes/s1/plots/p1/type"] = "volume";
  EXPECT_EQ(error_of([&] { (void)parse_actions(*root.find("actions")); }),
            "actions[0]/scenes/s1/plots/p1/type: plot type 'volume' is not supported by strata (it draws pseudocolor, "
            "mesh and strata_scene)");
}

TEST(Actions, ErrorsNameTheKeyPath) {
  EXPECT_EQ(parse_error(R"([{"action": "add_pipelines", "pipelines": {"pl1": {"f1": {"type": "contour",
                           "params": {"field": "p", "iso_values": "x"}}}}}])"),
            "actions[0]/pipelines/pl1/f1/params/iso_values: expected a number or a list of numbers, got string \"x\"");
  EXPECT_EQ(parse_error(R"([{"action": "execute"}, {"action": "add_scenes", "scenes": {"s1": {"plots":
                           {"p1": {"typ": "mesh"}}}}}])"),
            "actions[1]/scenes/s1/plots/p1/typ: unknown key (expected 'type', 'pipeline', 'field', 'topology', "
            "'color_table', 'min_value', 'max_value', 'params')");
  EXPECT_EQ(parse_error(R"([{"action": "add_queries", "queries": {}}])"),
            "actions[0]/action: Ascent's 'add_queries' is not supported by strata");
  EXPECT_THAT(parse_error(R"([{"action": "add_scene"}])"), HasSubstr("actions[0]/action: unknown action 'add_scene'"));
  EXPECT_EQ(parse_error(R"([{"scenes": {}}])"), "actions[0]: missing 'action'");
  EXPECT_EQ(parse_error(R"({"action": "execute"})"), "actions: expected a list of actions, got an object");
  EXPECT_EQ(parse_error(R"([{"action": "execute", "now": 1}])"), "actions[0]/now: unknown key (expected 'action')");
  EXPECT_EQ(parse_error(R"([{"action": "add_scenes"}])"), "actions[0]: missing 'scenes'");
  EXPECT_EQ(parse_error(R"([{"action": "add_scenes", "scenes": [1]}])"),
            "actions[0]/scenes: expected an object of named scenes, got a list of 1 numbers");
}

/// One filter's error: the pipeline pl/f with this type and params.
std::string filter_error(std::string_view type, std::string_view params) {
  return parse_error(fmt::format(R"([{{"action": "add_pipelines", "pipelines": {{"pl": {{"f": {{"type": "{}",
                                    "params": {}}}}}}}}}])",
                                 type, params));
}

TEST(Actions, FilterErrors) {
  EXPECT_EQ(filter_error("contour", R"({"field": "p"})"),
            "actions[0]/pipelines/pl/f/params: missing 'iso_values' or 'levels'");
  EXPECT_EQ(filter_error("contour", R"({"field": "p", "levels": 2, "iso_values": 1})"),
            "actions[0]/pipelines/pl/f/params: give 'iso_values' or 'levels', not both");
  EXPECT_EQ(filter_error("contour", R"({"field": "p", "levels": 2.5})"),
            "actions[0]/pipelines/pl/f/params/levels: expected an integer, got number 2.5");
  EXPECT_EQ(filter_error("contour", R"({"field": 3, "levels": 2})"),
            "actions[0]/pipelines/pl/f/params/field: expected a string, got number 3");
  EXPECT_EQ(
      filter_error("contour", R"({"field": "p", "levels": 2, "use_contour_tree": "true"})"),
      "actions[0]/pipelines/pl/f/params/use_contour_tree: Ascent's 'use_contour_tree' is not supported by strata");
  EXPECT_EQ(filter_error("slice", R"({"point": {"x": 0, "y": 0}, "normal": {"x": 0, "y": 0, "z": 1}})"),
            "actions[0]/pipelines/pl/f/params/point: missing 'z'");
  EXPECT_EQ(filter_error("slice", R"({"point": {"x": 0, "y": 0, "z": 0}, "normal": {"x": 0, "y": 0, "z": 0}})"),
            "actions[0]/pipelines/pl/f/params/normal: the normal is zero");
  EXPECT_EQ(filter_error("3slice", R"({"x_offset": 2})"),
            "actions[0]/pipelines/pl/f/params/x_offset: 2 is outside [-1, 1]");
  EXPECT_EQ(filter_error("threshold", R"({"field": "p", "min_value": 2, "max_value": 1})"),
            "actions[0]/pipelines/pl/f/params: min_value 2 is above max_value 1");
  EXPECT_EQ(filter_error("threshold", R"({"field": "p", "min_value": 0, "max_value": 1, "invert": "yes"})"),
            "actions[0]/pipelines/pl/f/params/invert: expected \"true\" or \"false\", got string \"yes\"");
  EXPECT_EQ(filter_error("clip", R"({"sphere": {"radius": 1}})"),
            "actions[0]/pipelines/pl/f/params/sphere: Ascent's 'sphere' is not supported by strata (strata's clip cuts "
            "by a plane: use 'plane')");
  EXPECT_EQ(filter_error("clip", R"({})"),
            "actions[0]/pipelines/pl/f/params: missing 'plane' (strata clips by a plane)");
  EXPECT_EQ(filter_error("clip", R"({"plane": {"point": {"x": 0, "y": 0, "z": 0}, "normal": [1, 0, 0]}})"),
            "actions[0]/pipelines/pl/f/params/plane/normal: expected an object, got a list of 3 numbers");
  EXPECT_EQ(filter_error("isovolume", R"({})"),
            "actions[0]/pipelines/pl/f/type: filter type 'isovolume' is not supported by strata (it runs contour, "
            "slice, 3slice, threshold, clip, recenter, vector_magnitude, composite_vector, calculator, warp and glyph)");
  EXPECT_EQ(filter_error("recenter", R"({"field": "p", "association": "cell"})"),
            "actions[0]/pipelines/pl/f/params/association: 'cell' is not vertex or element");
  EXPECT_EQ(filter_error("composite_vector", R"({"field1": "a", "output_name": "v"})"),
            "actions[0]/pipelines/pl/f/params: composite_vector needs field1 and field2 (and field3)");
  EXPECT_EQ(filter_error("warp", R"({"scale": 2})"), "actions[0]/pipelines/pl/f/params: missing 'field'");
  EXPECT_EQ(
      parse_error(R"([{"action": "add_pipelines", "pipelines": {"pl": {"type": "contour"}}}])"),
      "actions[0]/pipelines/pl/type: a filter's 'type' goes inside a named filter (actions[0]/pipelines/pl/f1/type)");
  EXPECT_EQ(parse_error(R"([{"action": "add_pipelines", "pipelines": {"pl": {}}}])"),
            "actions[0]/pipelines/pl: the pipeline has no filters");
}

TEST(Actions, FieldFiltersBecomePipelineSteps) {
  const Actions a = parse(R"json([{"action": "add_pipelines", "pipelines": {"pl": {
      "f1": {"type": "recenter", "params": {"field": "material", "association": "vertex"}},
      "f2": {"type": "vector_magnitude", "params": {"field": "velocity"}},
      "f3": {"type": "composite_vector", "params": {"field1": "u", "field2": "v", "field3": "w",
                                                    "output_name": "uvw"}},
      "f4": {"type": "calculator", "params": {"expression": ["coordsX", "0", "sqrt(T)"], "output_name": "d",
                                              "association": "element"}},
      "f5": {"type": "warp", "params": {"field": "d", "scale": 0.5}}}}}])json");
  const auto steps = pipeline_steps(a, "pl");
  ASSERT_EQ(steps.size(), 5u);
  using Kind = PipelineStep::Kind;
  EXPECT_EQ(steps[0].kind, Kind::Recenter);
  EXPECT_EQ(steps[0].association, mesh::Association::Point);
  EXPECT_EQ(steps[1].kind, Kind::Calculator);
  EXPECT_EQ(steps[1].expressions, (std::vector<std::string>{"mag(\"velocity\")"}));
  EXPECT_EQ(steps[1].output_name, "velocity_magnitude");
  EXPECT_EQ(steps[2].expressions, (std::vector<std::string>{"\"u\"", "\"v\"", "\"w\""}));
  EXPECT_EQ(steps[3].expressions, (std::vector<std::string>{"coordsX", "0", "sqrt(T)"}));
  EXPECT_EQ(steps[3].association, mesh::Association::Cell);
  EXPECT_EQ(steps[4].kind, Kind::Warp);
  EXPECT_EQ(steps[4].field, "d");
  EXPECT_EQ(steps[4].scale, 0.5);
}

/// One render's error: scene s with a mesh plot and render r.
std::string render_error(std::string_view render) {
  return parse_error(fmt::format(R"([{{"action": "add_scenes", "scenes": {{"s": {{"plots": {{"p": {{"type": "mesh"}}}},
                                    "renders": {{"r": {}}}}}}}}}])",
                                 render));
}

TEST(Actions, SceneErrors) {
  EXPECT_EQ(render_error(R"({"image_width": 10})"),
            "actions[0]/scenes/s/renders/r: missing 'image_prefix' or 'image_name'");
  EXPECT_EQ(render_error(R"({"image_prefix": "a_%s"})"),
            "actions[0]/scenes/s/renders/r/image_prefix: image name 'a_%s': '%s' is not an integer conversion (use %d, "
            "%06d or %%)");
  EXPECT_EQ(render_error(R"({"image_name": "a", "image_width": 0})"),
            "actions[0]/scenes/s/renders/r/image_width: 0 is outside [1, 16384]");
  EXPECT_EQ(render_error(R"({"image_name": "a", "bg_color": [1, 2, 0]})"),
            "actions[0]/scenes/s/renders/r/bg_color: component 1 is 2, outside [0, 1]");
  EXPECT_EQ(render_error(R"({"image_name": "a", "camera": {"position": [1, 2]}})"),
            "actions[0]/scenes/s/renders/r/camera/position: expected a list of 3 numbers, got a list of 2 numbers");
  EXPECT_EQ(render_error(R"({"image_name": "a", "camera": {"zoom": 0}})"),
            "actions[0]/scenes/s/renders/r/camera/zoom: the zoom must be above 0, got 0");
  EXPECT_EQ(render_error(R"({"image_name": "a", "camera": {"xpan": 1}})"),
            "actions[0]/scenes/s/renders/r/camera/xpan: Ascent's 'xpan' is not supported by strata");
  EXPECT_EQ(render_error(R"({"image_name": "a", "type": "cinema"})"),
            "actions[0]/scenes/s/renders/r/type: Ascent's 'type' is not supported by strata");
  EXPECT_EQ(render_error(R"({"image_name": "a", "annotations": 1})"),
            "actions[0]/scenes/s/renders/r/annotations: expected \"true\" or \"false\", got number 1");
  const auto plot_error = [](std::string_view plot) {
    return parse_error(
        fmt::format(R"([{{"action": "add_scenes", "scenes": {{"s": {{"plots": {{"p": {}}}}}}}}}])", plot));
  };
  EXPECT_EQ(plot_error(R"({"type": "pseudocolor"})"),
            "actions[0]/scenes/s/plots/p: missing 'field' (a pseudocolor plot colors by a field)");
  EXPECT_EQ(plot_error(R"({"type": "pseudocolor", "field": "a", "params": {"field": "b"}})"),
            "actions[0]/scenes/s/plots/p: the field is given twice (field and params/field)");
  EXPECT_EQ(plot_error(R"({"type": "mesh", "field": "a"})"),
            "actions[0]/scenes/s/plots/p: a mesh plot draws the mesh's edges and takes no field");
  EXPECT_EQ(plot_error(R"({"type": "strata_scene"})"),
            "actions[0]/scenes/s/plots/p/params: a strata_scene plot needs one of 'scene' (a scene object) and 'file' "
            "(a scene file)");
  EXPECT_EQ(
      plot_error(R"({"type": "pseudocolor", "field": "a", "color_table": {"control_points": []}})"),
      "actions[0]/scenes/s/plots/p/color_table/control_points: Ascent's 'control_points' is not supported by strata");
  EXPECT_EQ(plot_error(R"({"type": "pseudocolor", "field": "a", "min_value": 3, "max_value": 1})"),
            "actions[0]/scenes/s/plots/p: min_value 3 is above max_value 1");
  EXPECT_EQ(parse_error(R"([{"action": "add_scenes", "scenes": {"s": {"renders": {}}}}])"),
            "actions[0]/scenes/s: missing 'plots' (a scene draws at least one plot)");
}

TEST(Actions, ExtractAndTriggerErrors) {
  EXPECT_EQ(parse_error(R"([{"action": "add_extracts", "extracts": {"e": {"type": "conduit"}}}])"),
            "actions[0]/extracts/e/type: extract type 'conduit' is not supported by strata (it writes relay extracts)");
  EXPECT_EQ(parse_error(R"([{"action": "add_extracts", "extracts": {"e": {"type": "relay", "params": {}}}}])"),
            "actions[0]/extracts/e/params: missing 'path'");
  EXPECT_THAT(parse_error(R"([{"action": "add_extracts", "extracts": {"e": {"type": "relay",
                             "params": {"path": "x", "protocol": "netcdf"}}}}])"),
              HasSubstr("actions[0]/extracts/e/params/protocol: unknown protocol 'netcdf' (strata writes VTK"));
  EXPECT_EQ(parse_error(R"([{"action": "add_extracts", "extracts": {"e": {"type": "relay",
                           "params": {"path": "x", "fields": ["a", 3]}}}}])"),
            "actions[0]/extracts/e/params/fields[1]: expected a string, got number 3");
  EXPECT_EQ(parse_error(R"([{"action": "add_extracts", "extracts": {"e": {"type": "relay",
                           "params": {"path": "x", "num_files": 2}}}}])"),
            "actions[0]/extracts/e/params/num_files: Ascent's 'num_files' is not supported by strata");
  const auto trigger_error = [](std::string_view params) {
    return parse_error(fmt::format(R"([{{"action": "add_triggers", "triggers": {{"t": {{"params": {}}}}}}}])", params));
  };
  EXPECT_EQ(trigger_error(R"({"condition": "(cycle() > 2", "actions_file": "a.json"})"),
            "actions[0]/triggers/t/params/condition: column 13: expected ')', got the end");
  EXPECT_EQ(trigger_error(R"j({"condition": "cycle()", "actions_file": "a.json"})j"),
            "actions[0]/triggers/t/params/condition: column 1: the condition must be true or false, got an integer "
            "(compare it: cycle() % 10 == 0)");
  EXPECT_EQ(trigger_error(R"({"condition": "True"})"),
            "actions[0]/triggers/t/params: a trigger needs one of 'actions' (a list) and 'actions_file' (a file)");
  EXPECT_EQ(trigger_error(R"({"condition": "True", "actions": [{"action": "add_scenes", "scenes": {"s": {"plots":
                             {"p": {"type": "pseudocolor", "field": "f", "pipeline": "outer"}}}}}]})"),
            "actions[0]/triggers/t/params/actions[0]/scenes/s/plots/p/pipeline: no pipeline 'outer' (this action list "
            "adds no pipelines)");
  const Actions a = parse(R"([{"action": "add_triggers", "triggers": {"t": {"params": {"condition": "True",
                              "actions_file": "more.json"}}}}])");
  EXPECT_EQ(a.triggers[0].actions_file, "more.json");
  EXPECT_EQ(a.triggers[0].actions, nullptr);
}

TEST(Actions, CrossReferencesAreChecked) {
  const std::string pipelines =
      R"({"action": "add_pipelines", "pipelines": {"pl1": {"f": {"type": "3slice"}}, "pl2": {"f": {"type": "3slice"}}}})";
  EXPECT_EQ(parse_error("[" + pipelines + R"(, {"action": "add_scenes", "scenes": {"s": {"plots": {"p": {"type": "mesh",
                                          "pipeline": "pl3"}}}}}])"),
            "actions[1]/scenes/s/plots/p/pipeline: no pipeline 'pl3' (this action list adds 'pl1', 'pl2')");
  EXPECT_EQ(parse_error("[" + pipelines + R"(, {"action": "add_extracts", "extracts": {"e": {"type": "relay",
                                          "pipeline": "x", "params": {"path": "p"}}}}])"),
            "actions[1]/extracts/e/pipeline: no pipeline 'x' (this action list adds 'pl1', 'pl2')");
  EXPECT_EQ(parse_error("[" + pipelines + "," + pipelines + "]"),
            "actions[1]/pipelines/pl1: a second pipeline named 'pl1' (the first is actions[0]/pipelines/pl1)");
  EXPECT_EQ(parse_error(R"([{"action": "add_pipelines", "pipelines": {
                           "a": {"pipeline": "b", "f": {"type": "3slice"}},
                           "b": {"pipeline": "a", "f": {"type": "3slice"}}}}])"),
            "actions[0]/pipelines/a/pipeline: the pipeline's input leads back to itself");
  // References may point forward: the order of the actions does not matter.
  const Actions a =
      parse(R"([{"action": "add_scenes", "scenes": {"s": {"plots": {"p": {"type": "mesh", "pipeline": "pl1"}}}}},
                              )" +
            pipelines + "]");
  EXPECT_EQ(a.scenes[0].plots[0].pipeline, "pl1");
  EXPECT_NE(a.find_pipeline("pl2"), nullptr);
  EXPECT_EQ(a.find_pipeline("pl3"), nullptr);
}

TEST(Actions, ExpandImageName) {
  EXPECT_EQ(expand_image_name("out_%06d", 42), "out_000042.png");
  EXPECT_EQ(expand_image_name("out_%d", 42), "out_42.png");
  EXPECT_EQ(expand_image_name("out_%4d", 42), "out_  42.png");
  EXPECT_EQ(expand_image_name("out_%04i.jpg", 7), "out_0007.jpg");
  EXPECT_EQ(expand_image_name("out_", 12), "out_12.png");  // (Ascent appends the cycle)
  EXPECT_EQ(expand_image_name("run.1/img_", 3), "run.1/img_3.png");
  EXPECT_EQ(expand_image_name("100%%_%d", 5), "100%_5.png");
  EXPECT_THAT(error_of([] { (void)expand_image_name("a_%s", 1); }), HasSubstr("'%s' is not an integer conversion"));
  EXPECT_THAT(error_of([] { (void)expand_image_name("a_%.3f", 1); }), HasSubstr("'%.' is not an integer conversion"));
  EXPECT_THAT(error_of([] { (void)expand_image_name("a_%", 1); }), HasSubstr("'%' is not an integer conversion"));
  EXPECT_THAT(error_of([] { (void)expand_image_name("%d_%d", 1); }), HasSubstr("more than one conversion"));
}

TEST(Actions, ReadActionsFile) {
  const std::string dir = ::testing::TempDir();
  const std::string good = dir + "/actions_test_good.json";
  std::ofstream(good) << R"([{"action": "add_scenes", "scenes": {"s": {"plots": {"p": {"type": "mesh"}}}}}])";
  EXPECT_EQ(read_actions_file(good).scenes.size(), 1u);
  const std::string bad = dir + "/actions_test_bad.json";
  std::ofstream(bad) << R"([{"action": "add_scenes", "scenes": {"s": {"plots": {"p": {"type": "mesh", "x": 1}}}}}])";
  EXPECT_THAT(error_of([&] { (void)read_actions_file(bad); }),
              HasSubstr(bad + ": actions[0]/scenes/s/plots/p/x: unknown key"));
  const std::string broken = dir + "/actions_test_broken.json";
  std::ofstream(broken) << "[{";
  EXPECT_THAT(error_of([&] { (void)read_actions_file(broken); }), HasSubstr(broken + ": JSON: "));
  EXPECT_THAT(error_of([] { (void)read_actions_file("ascent_actions.yaml"); }),
              HasSubstr("ascent_actions.yaml: YAML actions files are not supported"));
  EXPECT_THAT(error_of([&] { (void)read_actions_file(dir + "/actions_test_missing.json"); }),
              HasSubstr("cannot open the actions file"));
  std::remove(good.c_str());
  std::remove(bad.c_str());
  std::remove(broken.c_str());
}

}  // namespace actions_test
}  // namespace strata::insitu
