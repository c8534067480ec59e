// A C++ program built against an installed strata (tests/package/install_test.sh): the C API
// from C++ (strata.h), and the Node of the internal headers that strata.hpp builds on, to
// show that the installed include directories (include/, include/strata/detail/) cover them.
// Returns 0 when a small mesh made both ways verifies.
#include <cstdio>
#include <cstring>

#include "insitu/node.hpp"
#include "strata/strata.h"

int main() {
  double x[4] = {0, 1, 0, 0}, y[4] = {0, 0, 1, 0}, z[4] = {0, 0, 0, 1};
  int tet[4] = {0, 1, 2, 3};
  strata_node* mesh = strata_node_create();
  if (mesh == nullptr) return 1;
  int status = strata_node_parse_json(mesh, R"({"coordsets": {"coords": {"type": "explicit"}},
      "topologies": {"mesh": {"type": "unstructured", "coordset": "coords", "elements": {"shape": "tet"}}}})");
  if (status == STRATA_OK)
    status = strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/x", x, 4, 0, 0);
  if (status == STRATA_OK)
    status = strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/y", y, 4, 0, 0);
  if (status == STRATA_OK)
    status = strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/z", z, 4, 0, 0);
  if (status == STRATA_OK)
    status =
        strata_node_set_path_external_int32_ptr_detailed(mesh, "topologies/mesh/elements/connectivity", tet, 4, 0, 0);
  if (status == STRATA_OK) status = strata_blueprint_verify(mesh, nullptr);
  strata_node_destroy(mesh);
  if (status != STRATA_OK) {
    std::fprintf(stderr, "C API: %s\n", strata_last_error());
    return 1;
  }

  strata::insitu::Node node;
  node["state/cycle"] = 7;
  node["coordsets/coords/type"] = "explicit";
  if (node.fetch("state/cycle").as_int64() != 7 || !node.has("coordsets/coords/type")) {
    std::fprintf(stderr, "insitu::Node does not read back\n");
    return 1;
  }
  std::printf("example.cpp: the C API and insitu::Node work from C++\n");
  return 0;
}
