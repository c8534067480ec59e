// Node: paths, leaves and their conversions, external and owned arrays, copies, JSON.
#include "insitu/node.hpp"
#include "insitu/insitu_test_support.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <limits>

namespace strata::insitu {
namespace node_test {

using ::testing::HasSubstr;

using insitu::testing::error_of;

std::vector<std::string> names(const Node& node) {
  std::vector<std::string> out;
  for (const Node& child : node.children()) out.push_back(child.name());
  return out;
}

TEST(NodePaths, CreateObjectsOnTheWayAndKeepInsertionOrder) {
  Node root;
  root["coordsets/coords/type"] = "explicit";
  root["state/cycle"] = 12;
  root["coordsets/coords/values/x"] = 1.5;
  EXPECT_TRUE(root.is_object());
  EXPECT_EQ(names(root), (std::vector<std::string>{"coordsets", "state"}));
  EXPECT_EQ(names(*root.find("coordsets/coords")), (std::vector<std::string>{"type", "values"}));
  EXPECT_TRUE(root.has("coordsets/coords/values/x"));
  EXPECT_FALSE(root.has("coordsets/coords/values/y"));
  EXPECT_EQ(root.find("nothing/here"), nullptr);
  EXPECT_EQ(root.find("state/cycle")->as_int64(), 12);
  EXPECT_EQ(root.find("coordsets/coords/values/x")->path(), "coordsets/coords/values/x");
  EXPECT_EQ(root.fetch("coordsets")["coords"].find("type")->as_string(), "explicit");
  // Empty names are skipped: a leading, trailing or doubled '/' changes nothing.
  EXPECT_EQ(root.find("/state//cycle/"), root.find("state/cycle"));
  EXPECT_EQ(root.path(), "");
}

TEST(NodePaths, ReferencesStayValidWhenSiblingsAreAdded) {
  Node root;
  Node& first = root["first"];
  for (int i = 0; i < 100; ++i) root[fmt::format("sibling{}", i)] = i;
  first = "still here";
  EXPECT_EQ(root.find("first")->as_string(), "still here");
  EXPECT_EQ(root.child_count(), 101u);
}

TEST(NodePaths, PassingThroughALeafFailsNamingIt) {
  Node root;
  root["state/cycle"] = 3;
  EXPECT_THAT(error_of([&] { root["state/cycle/x"] = 1; }), HasSubstr("state/cycle: a leaf (int64) has no child 'x'"));
}

TEST(NodePaths, RemoveDropsAChild) {
  Node root;
  root["a/b"] = 1;
  root["a/c"] = 2;
  EXPECT_TRUE(root.remove("a/b"));
  EXPECT_FALSE(root.remove("a/b"));
  EXPECT_FALSE(root.remove("x/y"));
  EXPECT_EQ(names(*root.find("a")), (std::vector<std::string>{"c"}));
}

TEST(NodeLeaves, SettingReplacesTheKind) {
  Node node;
  EXPECT_TRUE(node.is_empty());
  node = "text";
  EXPECT_TRUE(node.is_string());
  node = std::int64_t{7};
  EXPECT_TRUE(node.is_int64());
  node = 2.5f;
  EXPECT_TRUE(node.is_double());
}

TEST(NodeLeaves, ConversionsBetweenIntegerAndDoubleOnlyWhereExact) {
  Node root;
  root["i"] = 42;
  root["d"] = 3.0;
  root["frac"] = 2.5;
  root["huge"] = (std::int64_t{1} << 60) + 1;
  root["s"] = "name";
  EXPECT_EQ(root.find("i")->as_double(), 42.0);
  EXPECT_EQ(root.find("d")->as_int64(), 3);
  EXPECT_THAT(error_of([&] { root.find("frac")->as_int64(); }), HasSubstr("frac: expected an integer, got 2.5"));
  EXPECT_THAT(error_of([&] { root.find("huge")->as_double(); }),
              HasSubstr("huge: 1152921504606846977 has no exact double"));
  EXPECT_THAT(error_of([&] { root.find("s")->as_double(); }), HasSubstr("s: expected a number, got string"));
  EXPECT_THAT(error_of([&] { root.find("i")->as_string(); }), HasSubstr("i: expected a string, got int64"));
  EXPECT_THAT(error_of([&] { root.find("i")->to_data_array(); }), HasSubstr("i: expected an array, got int64"));
  EXPECT_THAT(error_of([&] { root["u"] = std::numeric_limits<std::uint64_t>::max(); }),
              HasSubstr("u: 18446744073709551615 does not fit an int64"));
  EXPECT_THAT(error_of([] { Node().as_string(); }), HasSubstr("(root): expected a string, got empty"));
}

TEST(NodeArrays, ExternalArraysAreViewedNotCopied) {
  std::vector<double> x = {0, 1, 2, 3};
  Node node;
  node.set_external(x);
  const DataArray array = node.to_data_array();
  EXPECT_EQ(array.dtype(), DType::Float64);
  EXPECT_EQ(array.size(), 4u);
  EXPECT_EQ(reinterpret_cast<const double*>(array.layout().base[0]), x.data());
  EXPECT_FALSE(array.owns_memory());
  EXPECT_FALSE(node.owns_array());
  x[2] = 7;
  EXPECT_EQ(array.as_double(2), 7);
}

TEST(NodeArrays, OffsetAndStrideDescribeAnArrayOfStructs) {
  struct Record {
    double x;
    float temperature;
    std::int32_t id;
    std::int64_t global;
  };
  std::vector<Record> records = {{0.5, 10.f, 1, 100}, {1.5, 20.f, 2, 200}, {2.5, 30.f, 3, 300}};
  Node root;
  const auto* bytes = reinterpret_cast<const std::byte*>(records.data());
  root["t"].set_external(reinterpret_cast<const float*>(bytes), records.size(), offsetof(Record, temperature),
                         sizeof(Record));
  root["id"].set_external(&records[0].id, records.size(), 0, sizeof(Record));
  root["global"].set_external(&records[0].global, records.size(), 0, sizeof(Record));
  root["x"].set_external(&records[0].x, records.size(), 0, sizeof(Record));
  const DataArray t = root.find("t")->to_data_array();
  EXPECT_EQ(t.dtype(), DType::Float32);
  EXPECT_EQ(t.layout().base[0], reinterpret_cast<const std::byte*>(&records[0].temperature));
  EXPECT_EQ(t.layout().stride, static_cast<std::ptrdiff_t>(sizeof(Record)));
  EXPECT_EQ(root.find("t")->stride_bytes(), static_cast<std::ptrdiff_t>(sizeof(Record)));
  EXPECT_EQ(t.as_double(2), 30.0);
  EXPECT_EQ(root.find("id")->to_data_array().dtype(), DType::Int32);
  EXPECT_EQ(root.find("id")->to_data_array().as_int64(1), 2);
  EXPECT_EQ(root.find("global")->to_data_array().as_int64(2), 300);
  records[1].x = -4;
  EXPECT_EQ(root.find("x")->to_data_array().as_double(1), -4.0);
}

TEST(NodeArrays, BadDescriptionsFail) {
  Node root;
  EXPECT_THAT(error_of([&] { root["p"].set_external(static_cast<const double*>(nullptr), 3); }),
              HasSubstr("p: null pointer for an array of 3 elements"));
  double values[4] = {};
  EXPECT_THAT(error_of([&] { root["q"].set_external(values, 2, 0, 4); }),
              HasSubstr("q: stride of 4 bytes is less than one Float64 element"));
  root["empty"].set_external(static_cast<const float*>(nullptr), 0);
  EXPECT_EQ(root.find("empty")->to_data_array().size(), 0u);
}

TEST(NodeArrays, OwnedArraysOutliveTheNode) {
  DataArray array;
  {
    Node node;
    node.set(std::vector<std::int64_t>{5, 6, 7});
    EXPECT_TRUE(node.owns_array());
    array = node.to_data_array();
  }
  EXPECT_TRUE(array.owns_memory());
  EXPECT_EQ(array.dtype(), DType::Int64);
  EXPECT_EQ(array.as_int64(2), 7);
}

TEST(NodeCopies, CopiesTheTreeAndSharesTheArrays) {
  std::vector<float> external = {1, 2, 3};
  Node a;
  a["x"] = 1;
  a["values/external"].set_external(external);
  a["values/owned"] = std::vector<double>{4, 5};
  Node b = a;
  b["x"] = 2;
  EXPECT_EQ(a.find("x")->as_int64(), 1);
  EXPECT_EQ(b.find("x")->as_int64(), 2);
  EXPECT_EQ(b.find("values/owned")->path(), "values/owned");
  EXPECT_EQ(b.find("values/external")->to_data_array().layout().base[0],
            a.find("values/external")->to_data_array().layout().base[0]);
  EXPECT_EQ(b.find("values/owned")->to_data_array().layout().base[0],
            a.find("values/owned")->to_data_array().layout().base[0]);

  // Assigning into a tree keeps the target's name and place.
  Node tree;
  tree["meshes/one"] = a;
  EXPECT_EQ(tree.find("meshes/one/values/owned")->path(), "meshes/one/values/owned");
  // Assigning a node its own descendant works too.
  tree["meshes"] = *tree.find("meshes/one/values");
  EXPECT_EQ(names(*tree.find("meshes")), (std::vector<std::string>{"external", "owned"}));

  Node moved = std::move(tree);
  EXPECT_EQ(moved.find("meshes/owned")->path(), "meshes/owned");
  EXPECT_TRUE(tree.is_empty());
}

TEST(NodeJson, ParsesTheTreeKeepingKeyOrder) {
  const Node root = Node::parse_json(R"({
    "state": {"time": 0.5, "cycle": 3},
    "ids": [3, 1, 2],
    "reals": [1, 2.5],
    "none": [],
    "name": "mesh",
    "nothing": null
  })");
  EXPECT_EQ(names(root), (std::vector<std::string>{"state", "ids", "reals", "none", "name", "nothing"}));
  EXPECT_EQ(names(*root.find("state")), (std::vector<std::string>{"time", "cycle"}));
  EXPECT_EQ(root.find("state/cycle")->as_int64(), 3);
  EXPECT_EQ(root.find("state/time")->as_double(), 0.5);
  EXPECT_EQ(root.find("ids")->dtype(), DType::Int64);
  EXPECT_EQ(root.find("ids")->to_data_array().as_int64(0), 3);
  EXPECT_EQ(root.find("reals")->dtype(), DType::Float64);
  EXPECT_EQ(root.find("reals")->to_data_array().as_double(1), 2.5);
  EXPECT_EQ(root.find("none")->array_size(), 0u);
  EXPECT_TRUE(root.find("nothing")->is_empty());
  EXPECT_TRUE(root.find("ids")->owns_array());
}

TEST(NodeJson, RoundTrips) {
  const std::string text = R"({"b":{"s":"x","i":-3,"d":0.25},"a":[1,2,3],"f":[0.5,1.5],"e":null})";
  EXPECT_EQ(Node::parse_json(text).to_json(-1), text);
  std::vector<float> xs = {1.5f, 2.5f};
  Node node;
  node["x"].set_external(xs);
  EXPECT_EQ(node.to_json(-1), R"({"x":[1.5,2.5]})");
}

TEST(NodeJson, ErrorsNameThePath) {
  auto parse_error = [](std::string_view text) { return error_of([&] { Node::parse_json(text); }); };
  EXPECT_THAT(parse_error(R"({"a/b": 1})"), HasSubstr("(root): key 'a/b' cannot be a node name"));
  EXPECT_THAT(parse_error(R"({"list": [{"ok": 1}, {"a/b": 1}]})"),
              HasSubstr("list[1]: key 'a/b' cannot be a node name"));
  EXPECT_THAT(parse_error(R"({"big": [1, 18446744073709551615]})"),
              HasSubstr("big: element 1 of the list does not fit an int64"));
  EXPECT_THAT(parse_error(R"({"a": )"), HasSubstr("JSON: "));
}

TEST(NodeJson, BooleansBecomeTheStringsTrueAndFalse) {
  const Node root = Node::parse_json(R"({"on": true, "off": false, "flags": [true, "false"]})");
  EXPECT_EQ(root.find("on")->as_string(), "true");
  EXPECT_EQ(root.find("off")->as_string(), "false");
  EXPECT_TRUE(root.find("flags")->is_list());
  EXPECT_EQ(root.find("flags")->child_at(0).as_string(), "true");
  EXPECT_EQ(root.to_json(-1), R"({"on":"true","off":"false","flags":["true","false"]})");
}

TEST(NodeJson, AListOfAnythingButNumbersIsAListNode) {
  const Node root = Node::parse_json(R"([
    {"action": "add_scenes", "scenes": {"s1": {"plots": {"p1": {"type": "mesh"}}}}},
    {"action": "execute"},
    "text", [1, 2], [[1], "x"], null, 3
  ])");
  ASSERT_TRUE(root.is_list());
  EXPECT_EQ(root.kind_name(), "list");
  ASSERT_EQ(root.child_count(), 7u);
  EXPECT_EQ(root.child_at(0).find("scenes/s1/plots/p1/type")->as_string(), "mesh");
  EXPECT_EQ(root.child_at(0).find("scenes/s1/plots/p1/type")->path(), "[0]/scenes/s1/plots/p1/type");
  EXPECT_EQ(root.child_at(1).find("action")->as_string(), "execute");
  EXPECT_EQ(root.child_at(2).as_string(), "text");
  EXPECT_TRUE(root.child_at(3).is_array());  // a list of numbers stays an owned array
  EXPECT_EQ(root.child_at(3).dtype(), DType::Int64);
  EXPECT_TRUE(root.child_at(4).is_list());
  EXPECT_TRUE(root.child_at(4).child_at(0).is_array());
  EXPECT_EQ(root.child_at(4).child_at(1).path(), "[4][1]");
  EXPECT_TRUE(root.child_at(5).is_empty());
  EXPECT_EQ(root.child_at(6).as_int64(), 3);
  std::vector<std::string> kinds;
  for (const Node& child : root.children()) kinds.emplace_back(child.kind_name());
  EXPECT_EQ(kinds, (std::vector<std::string>{"object", "object", "string", "array", "list", "empty", "int64"}));
  EXPECT_EQ(root.child_at(0).name(), "");
  EXPECT_THAT(error_of([&] { (void)root.child_at(7); }), HasSubstr("(root): no child 7 (list has 7 children)"));
}

TEST(NodeJson, ListsRoundTrip) {
  const std::string text = R"({"actions":[{"action":"add_pipelines","values":[0.5,1.5]},{"action":"execute"}],)"
                           R"("names":["a","b"],"empty":[]})";
  EXPECT_EQ(Node::parse_json(text).to_json(-1), text);
}

TEST(NodeList, AppendBuildsAListInOrder) {
  Node root;
  Node& actions = root["actions"];
  Node& first = actions.append();
  first["action"] = "add_pipelines";
  for (int i = 0; i < 50; ++i) actions.append()["action"] = "execute";
  first["pipelines/pl1/f1/type"] = "contour";  // (earlier references stay valid)
  EXPECT_TRUE(actions.is_list());
  EXPECT_EQ(actions.child_count(), 51u);
  EXPECT_EQ(actions.child_at(0).find("pipelines/pl1/f1/type")->path(), "actions[0]/pipelines/pl1/f1/type");
  EXPECT_EQ(actions.child_at(50).find("action")->path(), "actions[50]/action");
  EXPECT_EQ(root.find("actions")->child_count(), 51u);
  // Copies keep the order and the places.
  const Node copy = root;
  EXPECT_EQ(copy.find("actions")->child_at(0).find("pipelines/pl1/f1/type")->as_string(), "contour");
  EXPECT_EQ(copy.find("actions")->child_at(1).find("action")->path(), "actions[1]/action");
  // A list child may itself be a list.
  Node& nested = actions.append().append();
  nested = 7;
  EXPECT_EQ(nested.path(), "actions[51][0]");
}

TEST(NodeList, AppendAndPathsRefuseTheWrongKind) {
  Node root;
  root["leaf"] = 1;
  root["object/a"] = 1;
  EXPECT_THAT(error_of([&] { root["leaf"].append(); }), HasSubstr("leaf: cannot append to int64"));
  EXPECT_THAT(error_of([&] { root["object"].append(); }), HasSubstr("object: cannot append to object"));
  Node& list = root["list"];
  list.append() = "x";
  EXPECT_THAT(error_of([&] { list["name"] = 1; }), HasSubstr("list: a list has no child named 'name'"));
  EXPECT_EQ(root.find("list/x"), nullptr);
  EXPECT_FALSE(root.remove("list/"));
  EXPECT_EQ(list.child_count(), 1u);
  // Setting a value replaces the list; set_list empties it.
  list.set_list();
  EXPECT_TRUE(list.is_list());
  EXPECT_EQ(list.child_count(), 0u);
  list = 2.5;
  EXPECT_TRUE(list.is_double());
}

TEST(NodeJson, WritingAStringThatIsNotUtf8NamesItsPath) {
  Node root;
  root["fields/a/name"] = "ok";
  root["fields/b/name"] = "\xff\xfe";
  EXPECT_THAT(error_of([&] { (void)root.to_json(); }),
              HasSubstr("fields/b/name: cannot be written as JSON: [json.exception.type_error.316] invalid UTF-8"));
}

}  // namespace node_test
}  // namespace strata::insitu
