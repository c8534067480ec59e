// The C API's node half (strata.h): each function, NULL arguments, the error tiers at the
// boundary, messages that name the JSON position or the path, and zero copy through C.
#include "insitu/c_api.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "insitu/blueprint.hpp"
#include "strata/strata.h"

namespace strata::insitu {
namespace c_api_test {

using ::testing::HasSubstr;
using ::testing::StartsWith;

/// A node that destroys itself.
struct OwnedNode {
  strata_node* handle = strata_node_create();
  OwnedNode() = default;
  OwnedNode(const OwnedNode&) = delete;
  OwnedNode& operator=(const OwnedNode&) = delete;
  ~OwnedNode() { strata_node_destroy(handle); }
  operator strata_node*() const { return handle; }
};

/// The node as JSON on one line, through the C API.
std::string json_of(const strata_node* node) {
  char* text = strata_node_to_json(node, -1);
  if (text == nullptr) return std::string("(failed: ") + strata_last_error() + ")";
  std::string out(text);
  std::free(text);
  return out;
}

/// How a solver might store its points: array-of-structs.
struct SolverPoint {
  double x, y, z;
  float temperature;
  std::int32_t id;
};

/// Two tetrahedra over five points, every array the solver's own, set through the C API.
struct SolverMesh {
  std::vector<SolverPoint> points = {
      {0, 0, 0, 1, 10}, {1, 0, 0, 2, 11}, {0, 1, 0, 3, 12}, {0, 0, 1, 4, 13}, {1, 1, 1, 5, 14}};
  std::vector<std::int64_t> tets = {0, 1, 2, 3, 1, 2, 3, 4};
  std::vector<double> pressure = {0.5, 1.5};  // one per tet
  OwnedNode node;

  SolverMesh() {
    EXPECT_EQ(strata_node_parse_json(node, R"({
      "state": {"cycle": 7, "time": 0.25},
      "coordsets": {"coords": {"type": "explicit"}},
      "topologies": {"mesh": {"type": "unstructured", "coordset": "coords", "elements": {"shape": "tet"}}},
      "fields": {
        "temperature": {"association": "vertex", "topology": "mesh"},
        "id": {"association": "vertex", "topology": "mesh"},
        "pressure": {"association": "element", "topology": "mesh"}}})"),
              STRATA_OK)
        << strata_last_error();
    const std::size_t n = points.size(), stride = sizeof(SolverPoint);
    auto* base = reinterpret_cast<double*>(points.data());
    EXPECT_EQ(strata_node_set_path_external_float64_ptr_detailed(node, "coordsets/coords/values/x", base, n,
                                                                 offsetof(SolverPoint, x), stride),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_float64_ptr_detailed(node, "coordsets/coords/values/y", base, n,
                                                                 offsetof(SolverPoint, y), stride),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_float64_ptr_detailed(node, "coordsets/coords/values/z", base, n,
                                                                 offsetof(SolverPoint, z), stride),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_int64_ptr_detailed(node, "topologies/mesh/elements/connectivity",
                                                               tets.data(), tets.size(), 0, 0),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_float32_ptr_detailed(node, "fields/temperature/values",
                                                                 &points[0].temperature, n, 0, stride),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_int32_ptr_detailed(node, "fields/id/values", &points[0].id, n, 0, stride),
              STRATA_OK);
    EXPECT_EQ(strata_node_set_path_external_float64_ptr_detailed(node, "fields/pressure/values", pressure.data(),
                                                                 pressure.size(), 0, sizeof(double)),
              STRATA_OK);
  }
};

TEST(CApiNode, SetsLeavesAndReadsThemBack) {
  OwnedNode node;
  ASSERT_NE(node.handle, nullptr);
  EXPECT_EQ(json_of(node), "null");
  EXPECT_EQ(strata_node_set_path_char8_str(node, "coordsets/coords/type", "explicit"), STRATA_OK);
  EXPECT_EQ(strata_node_set_path_int32(node, "state/cycle", -12), STRATA_OK);
  EXPECT_EQ(strata_node_set_path_int64(node, "state/big", INT64_C(1) << 40), STRATA_OK);
  EXPECT_EQ(strata_node_set_path_float64(node, "state/time", 2.5), STRATA_OK);
  EXPECT_EQ(json_of(node), R"({"coordsets":{"coords":{"type":"explicit"}},"state":{"cycle":-12,"big":1099511627776,)"
                           R"("time":2.5}})");
  EXPECT_EQ(strata_node_has_path(node, "state/time"), 1);
  EXPECT_EQ(strata_node_has_path(node, "state/none"), 0);
  std::int64_t integer = 0;
  double number = 0;
  EXPECT_EQ(strata_node_fetch_path_as_int64(node, "state/cycle", &integer), STRATA_OK);
  EXPECT_EQ(integer, -12);
  EXPECT_EQ(strata_node_fetch_path_as_float64(node, "state/cycle", &number), STRATA_OK);
  EXPECT_EQ(number, -12.0);
  EXPECT_EQ(strata_node_fetch_path_as_float64(node, "state/time", &number), STRATA_OK);
  EXPECT_EQ(number, 2.5);
  EXPECT_STREQ(strata_node_fetch_path_as_char8_str(node, "coordsets/coords/type"), "explicit");
  // Setting again replaces the value, whatever its kind.
  EXPECT_EQ(strata_node_set_path_char8_str(node, "state/cycle", "twelve"), STRATA_OK);
  EXPECT_STREQ(strata_node_fetch_path_as_char8_str(node, "state/cycle"), "twelve");
  EXPECT_EQ(strata_node_remove_path(node, "state/big"), STRATA_OK);
  EXPECT_EQ(strata_node_remove_path(node, "state/big"), STRATA_OK);  // (already gone: still fine)
  EXPECT_EQ(strata_node_has_path(node, "state/big"), 0);
  // Indented JSON, and the same printed on stdout.
  char* indented = strata_node_to_json(node, 2);
  ASSERT_NE(indented, nullptr);
  const std::string expected = std::string(indented) + "\n";
  std::free(indented);
  EXPECT_THAT(expected, HasSubstr("\n  \"state\": {\n"));
  ::testing::internal::CaptureStdout();
  EXPECT_EQ(strata_node_print(node), STRATA_OK);
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), expected);
  strata_node_destroy(nullptr);  // (ignored, as free(NULL) is)
}

TEST(CApiNode, ParsesJsonReplacingTheContents) {
  OwnedNode node;
  ASSERT_EQ(strata_node_set_path_int64(node, "old", 1), STRATA_OK);
  ASSERT_EQ(strata_node_parse_json(node, R"({"state": {"cycle": 3}, "values": [1, 2.5]})"), STRATA_OK);
  EXPECT_EQ(strata_node_has_path(node, "old"), 0);
  EXPECT_EQ(json_of(node), R"({"state":{"cycle":3},"values":[1.0,2.5]})");
}

TEST(CApiNode, BadJsonNamesThePositionAndLeavesTheNodeUnchanged) {
  OwnedNode node;
  ASSERT_EQ(strata_node_set_path_int64(node, "kept", 1), STRATA_OK);
  EXPECT_EQ(strata_node_parse_json(node, "{\"a\": 1,\n \"b\": }"), STRATA_ERROR_INPUT);
  EXPECT_THAT(strata_last_error(), StartsWith("strata_node_parse_json: JSON: "));
  EXPECT_THAT(strata_last_error(), HasSubstr("line 2, column 7"));
  EXPECT_EQ(json_of(node), R"({"kept":1})");
  // JSON that parses but is not a node tree: the message names the path.
  EXPECT_EQ(strata_node_parse_json(node, R"({"fields": {"a": {"values": [1, 18446744073709551615]}}})"),
            STRATA_ERROR_INPUT);
  EXPECT_THAT(strata_last_error(), HasSubstr("fields/a/values: element 1 of the list does not fit an int64"));
}

TEST(CApiNode, AWrongTypeAtAPathIsAnInputErrorNamingThePath) {
  OwnedNode node;
  ASSERT_EQ(strata_node_set_path_int64(node, "state/cycle", 3), STRATA_OK);
  EXPECT_EQ(strata_node_set_path_float64(node, "state/cycle/x", 1.0), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_node_set_path_float64: state/cycle: a leaf (int64) has no child 'x'");
  EXPECT_EQ(strata_node_has_path(node, "state/cycle/x"), 0);
  ASSERT_EQ(strata_node_set_path_char8_str(node, "type", "explicit"), STRATA_OK);
  std::int64_t integer = 0;
  EXPECT_EQ(strata_node_fetch_path_as_int64(node, "type", &integer), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch_path_as_int64: type: expected an integer, got string");
  EXPECT_EQ(strata_node_fetch_path_as_char8_str(node, "state/cycle"), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch_path_as_char8_str: state/cycle: expected a string, got int64");
  EXPECT_EQ(strata_node_fetch_path_as_int64(node, "state/none", &integer), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch_path_as_int64: state/none: missing");
}

TEST(CApiNode, BuildsAnActionListWithAppendAndFetch) {
  OwnedNode actions;
  strata_node* add = strata_node_append(actions);
  ASSERT_NE(add, nullptr) << strata_last_error();
  EXPECT_EQ(strata_node_set_path_char8_str(add, "action", "add_scenes"), STRATA_OK);
  strata_node* plot = strata_node_fetch(add, "scenes/s1/plots/p1");
  ASSERT_NE(plot, nullptr) << strata_last_error();
  EXPECT_EQ(strata_node_set_path_char8_str(plot, "type", "pseudocolor"), STRATA_OK);
  EXPECT_EQ(strata_node_set_path_char8_str(plot, "field", "braid"), STRATA_OK);
  // fetch returns the existing child when there is one.
  EXPECT_EQ(strata_node_fetch(add, "scenes/s1/plots/p1"), plot);
  EXPECT_EQ(strata_node_fetch(add, ""), add);
  strata_node* execute = strata_node_append(actions);
  ASSERT_NE(execute, nullptr);
  EXPECT_EQ(strata_node_set_path_char8_str(execute, "action", "execute"), STRATA_OK);
  EXPECT_EQ(json_of(actions), R"([{"action":"add_scenes","scenes":{"s1":{"plots":{"p1":{"type":"pseudocolor",)"
                              R"("field":"braid"}}}}},{"action":"execute"}])");
  EXPECT_EQ(strata_node_number_of_children(actions), 2u);
  EXPECT_EQ(strata_node_number_of_children(plot), 2u);
  EXPECT_EQ(strata_node_number_of_children(strata_node_fetch(plot, "type")), 0u);
  EXPECT_STREQ(strata_last_error(), "");
  // Appending to an object, or fetching through a leaf or a list, is an input error naming the path.
  EXPECT_EQ(strata_node_append(plot), nullptr);
  EXPECT_STREQ(strata_last_error(),
               "strata_node_append: [0]/scenes/s1/plots/p1: cannot append to object (only to a list or an empty node)");
  EXPECT_EQ(strata_node_fetch(plot, "type/x"), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch: [0]/scenes/s1/plots/p1/type: a leaf (string) has no child 'x'");
  EXPECT_EQ(strata_node_fetch(actions, "x"), nullptr);
  EXPECT_THAT(strata_last_error(), StartsWith("strata_node_fetch: (root): a list has no child named 'x'"));
  // NULL arguments.
  EXPECT_EQ(strata_node_append(nullptr), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_append: node is NULL");
  EXPECT_EQ(strata_node_fetch(nullptr, "a"), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch: node is NULL");
  EXPECT_EQ(strata_node_fetch(actions, nullptr), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch: path is NULL");
  EXPECT_EQ(strata_node_number_of_children(nullptr), 0u);
  EXPECT_STREQ(strata_last_error(), "strata_node_number_of_children: node is NULL");
  // A JSON list of objects parses into the same tree.
  OwnedNode parsed;
  ASSERT_EQ(strata_node_parse_json(parsed, R"([{"action": "add_scenes", "on": true}, {"action": "execute"}])"),
            STRATA_OK);
  EXPECT_EQ(strata_node_number_of_children(parsed), 2u);
  EXPECT_EQ(json_of(parsed), R"([{"action":"add_scenes","on":"true"},{"action":"execute"}])");
}

TEST(CApiNode, NullArgumentsAreInvalidArguments) {
  OwnedNode node;
  double x[2] = {1, 2};
  auto expect_invalid = [](int status, const char* message) {
    EXPECT_EQ(status, STRATA_ERROR_INVALID_ARGUMENT) << message;
    EXPECT_STREQ(strata_last_error(), message);
  };
  expect_invalid(strata_node_parse_json(nullptr, "{}"), "strata_node_parse_json: node is NULL");
  expect_invalid(strata_node_parse_json(node, nullptr), "strata_node_parse_json: json_text is NULL");
  expect_invalid(strata_node_set_path_char8_str(nullptr, "a", "b"), "strata_node_set_path_char8_str: node is NULL");
  expect_invalid(strata_node_set_path_char8_str(node, nullptr, "b"), "strata_node_set_path_char8_str: path is NULL");
  expect_invalid(strata_node_set_path_char8_str(node, "a", nullptr), "strata_node_set_path_char8_str: value is NULL");
  expect_invalid(strata_node_set_path_int32(nullptr, "a", 1), "strata_node_set_path_int32: node is NULL");
  expect_invalid(strata_node_set_path_int64(node, nullptr, 1), "strata_node_set_path_int64: path is NULL");
  expect_invalid(strata_node_set_path_float64(nullptr, "a", 1), "strata_node_set_path_float64: node is NULL");
  expect_invalid(strata_node_set_path_external_float64_ptr_detailed(nullptr, "x", x, 2, 0, 0),
                 "strata_node_set_path_external_float64_ptr_detailed: node is NULL");
  expect_invalid(strata_node_set_path_external_float32_ptr_detailed(node, nullptr, nullptr, 0, 0, 0),
                 "strata_node_set_path_external_float32_ptr_detailed: path is NULL");
  expect_invalid(strata_node_set_path_external_int32_ptr_detailed(node, "ids", nullptr, 3, 0, 0),
                 "strata_node_set_path_external_int32_ptr_detailed: ids: data is NULL for 3 elements");
  expect_invalid(strata_node_set_path_external_int64_ptr_detailed(nullptr, "ids", nullptr, 0, 0, 0),
                 "strata_node_set_path_external_int64_ptr_detailed: node is NULL");
  EXPECT_EQ(strata_node_has_path(nullptr, "a"), 0);  // (a query: 0, with the message)
  EXPECT_STREQ(strata_last_error(), "strata_node_has_path: node is NULL");
  expect_invalid(strata_node_remove_path(node, nullptr), "strata_node_remove_path: path is NULL");
  std::int64_t integer = 0;
  expect_invalid(strata_node_fetch_path_as_int64(node, nullptr, &integer),
                 "strata_node_fetch_path_as_int64: path is NULL");
  ASSERT_EQ(strata_node_set_path_float64(node, "t", 1.5), STRATA_OK);
  expect_invalid(strata_node_fetch_path_as_float64(node, "t", nullptr),
                 "strata_node_fetch_path_as_float64: value is NULL");
  expect_invalid(strata_node_print(nullptr), "strata_node_print: node is NULL");
  expect_invalid(strata_blueprint_verify(nullptr, nullptr), "strata_blueprint_verify: mesh is NULL");
  expect_invalid(strata_blueprint_verify_info(node, nullptr, nullptr), "strata_blueprint_verify_info: info is NULL");
  // Functions returning a pointer return NULL.
  EXPECT_EQ(strata_node_fetch_path_as_char8_str(nullptr, "a"), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_fetch_path_as_char8_str: node is NULL");
  EXPECT_EQ(strata_node_to_json(nullptr, 2), nullptr);
  EXPECT_STREQ(strata_last_error(), "strata_node_to_json: node is NULL");
  // None of the failures above left anything behind.
  EXPECT_EQ(json_of(node), R"({"t":1.5})");
  // A NULL array of no elements is an empty array.
  EXPECT_EQ(strata_node_set_path_external_float32_ptr_detailed(node, "empty", nullptr, 0, 0, 0), STRATA_OK);
  EXPECT_EQ(json_of(node), R"({"t":1.5,"empty":[]})");
}

TEST(CApiNode, AStringThatIsNotUtf8IsAnInputErrorWhenWritten) {
  OwnedNode node;
  ASSERT_EQ(strata_node_set_path_char8_str(node, "state/name", "\xff"), STRATA_OK);
  EXPECT_EQ(strata_node_print(node), STRATA_ERROR_INPUT);
  EXPECT_THAT(strata_last_error(), StartsWith("strata_node_print: state/name: cannot be written as JSON: "));
  EXPECT_EQ(strata_node_to_json(node, 2), nullptr);
  EXPECT_THAT(strata_last_error(), StartsWith("strata_node_to_json: state/name: "));
}

TEST(CApiNode, AStrideShorterThanAnElementIsAnInvalidArgument) {
  OwnedNode node;
  std::int64_t ids[3] = {1, 2, 3};
  EXPECT_EQ(strata_node_set_path_external_int64_ptr_detailed(node, "ids", ids, 3, 0, 4), STRATA_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(strata_last_error(),
               "strata_node_set_path_external_int64_ptr_detailed: ids: a stride of 4 bytes is less than one "
               "Int64 element (8 bytes)");
  EXPECT_EQ(strata_node_has_path(node, "ids"), 0);
  // Offset and stride pick every other element.
  EXPECT_EQ(strata_node_set_path_external_int64_ptr_detailed(node, "ids", ids, 1, 8, 16), STRATA_OK);
  EXPECT_EQ(json_of(node), R"({"ids":[2]})");
}

TEST(CApiNode, ASuccessClearsTheLastErrorAndEachThreadHasItsOwn) {
  OwnedNode node;
  EXPECT_EQ(strata_node_set_path_int64(node, nullptr, 1), STRATA_ERROR_INVALID_ARGUMENT);
  EXPECT_STRNE(strata_last_error(), "");
  std::string other_thread_before, other_thread_after;
  std::thread([&] {
    other_thread_before = strata_last_error();
    strata_node_parse_json(nullptr, "{}");
    other_thread_after = strata_last_error();
  }).join();
  EXPECT_EQ(other_thread_before, "");
  EXPECT_EQ(other_thread_after, "strata_node_parse_json: node is NULL");
  EXPECT_STREQ(strata_last_error(), "strata_node_set_path_int64: path is NULL");
  EXPECT_EQ(strata_node_set_path_int64(node, "a", 1), STRATA_OK);
  EXPECT_STREQ(strata_last_error(), "");
}

TEST(CApiErrors, TheBoundaryMapsEachTierToItsStatus) {
  EXPECT_EQ(c_api::guard("f", [] { throw c_api::InvalidArgument("x is NULL"); }), STRATA_ERROR_INVALID_ARGUMENT);
  EXPECT_STREQ(strata_last_error(), "f: x is NULL");
  EXPECT_EQ(c_api::guard("f", [] { fail("state/cycle: bad"); }), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "f: state/cycle: bad");
  EXPECT_EQ(c_api::guard("f", [] { throw std::bad_alloc(); }), STRATA_ERROR_OUT_OF_MEMORY);
  EXPECT_STREQ(strata_last_error(), "f: out of memory");
  EXPECT_EQ(c_api::guard("f", [] { throw std::logic_error("broken invariant"); }), STRATA_ERROR_INTERNAL);
  EXPECT_STREQ(strata_last_error(), "f: broken invariant");
  EXPECT_EQ(c_api::guard("f", [] { throw 42; }), STRATA_ERROR_INTERNAL);
  EXPECT_STREQ(strata_last_error(), "f: unknown exception");
  EXPECT_EQ(c_api::guard_value("g", -1, [] { return 5; }), 5);
  EXPECT_STREQ(strata_last_error(), "");
  EXPECT_EQ(c_api::guard_value("g", -1, []() -> int { throw std::bad_alloc(); }), -1);
  EXPECT_STREQ(strata_last_error(), "g: out of memory");
}

TEST(CApiErrors, StatusCodesHaveNames) {
  EXPECT_STREQ(strata_status_string(STRATA_OK), "STRATA_OK");
  EXPECT_STREQ(strata_status_string(STRATA_ERROR_INVALID_ARGUMENT), "STRATA_ERROR_INVALID_ARGUMENT");
  EXPECT_STREQ(strata_status_string(STRATA_ERROR_INPUT), "STRATA_ERROR_INPUT");
  EXPECT_STREQ(strata_status_string(STRATA_ERROR_OUT_OF_MEMORY), "STRATA_ERROR_OUT_OF_MEMORY");
  EXPECT_STREQ(strata_status_string(STRATA_ERROR_INTERNAL), "STRATA_ERROR_INTERNAL");
  EXPECT_STREQ(strata_status_string(99), "unknown status");
}

struct Reported {
  int calls = 0;
  int status = STRATA_OK;
  std::string message;
};

void record_error(void* user_data, int status, const char* message) {
  auto* reported = static_cast<Reported*>(user_data);
  ++reported->calls;
  reported->status = status;
  reported->message = message;
}

TEST(CApiErrors, TheErrorFunctionSeesEveryFailure) {
  Reported reported;
  strata_set_error_function(record_error, &reported);
  OwnedNode node;
  EXPECT_EQ(strata_node_set_path_int64(node, "a", 1), STRATA_OK);
  EXPECT_EQ(reported.calls, 0);
  EXPECT_EQ(strata_node_parse_json(node, "[1,"), STRATA_ERROR_INPUT);
  EXPECT_EQ(reported.calls, 1);
  EXPECT_EQ(reported.status, STRATA_ERROR_INPUT);
  EXPECT_EQ(reported.message, strata_last_error());
  strata_set_error_function(nullptr, nullptr);
  EXPECT_EQ(strata_node_parse_json(node, "[1,"), STRATA_ERROR_INPUT);
  EXPECT_EQ(reported.calls, 1);
}

TEST(CApiBlueprint, AMeshOverTheCallersArraysVerifiesAndIsNotCopied) {
  SolverMesh solver;
  EXPECT_EQ(strata_blueprint_verify(solver.node, nullptr), STRATA_OK) << strata_last_error();
  EXPECT_STREQ(strata_last_error(), "");
  EXPECT_EQ(strata_blueprint_verify(solver.node, "mesh"), STRATA_OK) << strata_last_error();
  OwnedNode info;
  EXPECT_EQ(strata_blueprint_verify_info(solver.node, nullptr, info), STRATA_OK);
  EXPECT_EQ(json_of(info), R"({"valid":1,"message":"topology 'mesh': unstructured mesh, 5 points, 2 cells, )"
                           R"(3 fields, zero copy"})");
  // The handle is the Node: the mesh made from it views the solver's memory.
  const Published step = from_blueprint(c_api::node_of(solver.node.handle));
  EXPECT_TRUE(step.copies.empty());
  EXPECT_EQ(step.cycle, 7);
  EXPECT_EQ(step.mesh.cell_count(), 2u);
  solver.points[4].x = 3;
  EXPECT_EQ(step.mesh.bounds().hi.x, 3);
}

TEST(CApiBlueprint, AFieldWithTooFewValuesIsReportedByPath) {
  SolverMesh solver;
  ASSERT_EQ(strata_node_set_path_external_float32_ptr_detailed(
                solver.node, "fields/temperature/values", &solver.points[0].temperature, 4, 0, sizeof(SolverPoint)),
            STRATA_OK);
  EXPECT_EQ(strata_blueprint_verify(solver.node, nullptr), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_blueprint_verify: fields/temperature/values: 4 values for 5 vertices");
  OwnedNode info;
  EXPECT_EQ(strata_blueprint_verify_info(solver.node, nullptr, info), STRATA_OK);
  EXPECT_EQ(json_of(info), R"({"valid":0,"message":"fields/temperature/values: 4 values for 5 vertices"})");
}

TEST(CApiBlueprint, WrongTypesAndMissingTopologiesNameThePath) {
  SolverMesh solver;
  EXPECT_EQ(strata_blueprint_verify(solver.node, "volume"), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_blueprint_verify: topologies: no topology 'volume' (have: mesh)");
  ASSERT_EQ(strata_node_set_path_char8_str(solver.node, "state/cycle", "seven"), STRATA_OK);
  EXPECT_EQ(strata_blueprint_verify(solver.node, nullptr), STRATA_ERROR_INPUT);
  EXPECT_STREQ(strata_last_error(), "strata_blueprint_verify: state/cycle: expected an integer, got string");
  OwnedNode empty;
  EXPECT_EQ(strata_blueprint_verify(empty, nullptr), STRATA_ERROR_INPUT);
  EXPECT_THAT(strata_last_error(), HasSubstr("topologies: missing"));
}

}  // namespace c_api_test
}  // namespace strata::insitu
