/* A solver written in C publishes a small tetrahedral mesh through strata's C API: the
 * coordinates and a temperature field stay in the solver's array of structs (read in place
 * through offset and stride), the connectivity and a per-cell field in its own arrays.
 * strata_blueprint_verify checks the tree; a field with too few values is reported by path.
 * Prints what it finds; returns 0 when everything behaves as documented. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "strata/strata.h"

struct solver_point { /* the solver's own layout: array-of-structs */
  double x, y, z;
  float temperature;
};

#define CHECK(call)                                                   \
  do {                                                                \
    if ((call) != STRATA_OK) {                                        \
      fprintf(stderr, "%s failed: %s\n", #call, strata_last_error()); \
      return 1;                                                       \
    }                                                                 \
  } while (0)

int main(void) {
  struct solver_point points[5] = {{0, 0, 0, 1.0f}, {1, 0, 0, 2.0f}, {0, 1, 0, 3.0f}, {0, 0, 1, 4.0f}, {1, 1, 1, 5.0f}};
  int32_t tets[8] = {0, 1, 2, 3, 1, 2, 3, 4};
  double pressure[2] = {0.5, 1.5}; /* one value per tet */
  const size_t n = sizeof points / sizeof points[0];
  const size_t stride = sizeof(struct solver_point);
  double* base = &points[0].x;
  strata_node* info;
  strata_node* mesh = strata_node_create();
  if (mesh == NULL) return 1;

  CHECK(strata_node_set_path_int64(mesh, "state/cycle", 100));
  CHECK(strata_node_set_path_float64(mesh, "state/time", 2.5));
  CHECK(strata_node_set_path_char8_str(mesh, "coordsets/coords/type", "explicit"));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/x", base, n,
                                                           offsetof(struct solver_point, x), stride));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/y", base, n,
                                                           offsetof(struct solver_point, y), stride));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "coordsets/coords/values/z", base, n,
                                                           offsetof(struct solver_point, z), stride));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/type", "unstructured"));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/coordset", "coords"));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/elements/shape", "tet"));
  CHECK(strata_node_set_path_external_int32_ptr_detailed(mesh, "topologies/mesh/elements/connectivity", tets, 8, 0, 0));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/association", "vertex"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/topology", "mesh"));
  CHECK(strata_node_set_path_external_float32_ptr_detailed(mesh, "fields/temperature/values", &points[0].temperature, n,
                                                           0, stride));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/pressure/association", "element"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/pressure/topology", "mesh"));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "fields/pressure/values", pressure, 2, 0, 0));

  /* The mesh converts: verify it, and ask for the summary. */
  CHECK(strata_blueprint_verify(mesh, NULL));
  info = strata_node_create();
  if (info == NULL) return 1;
  CHECK(strata_blueprint_verify_info(mesh, NULL, info));
  printf("verified: %s\n", strata_node_fetch_path_as_char8_str(info, "message"));

  /* A field with too few values: the message names its path. */
  CHECK(strata_node_set_path_external_float32_ptr_detailed(mesh, "fields/temperature/values", &points[0].temperature,
                                                           n - 1, 0, stride));
  if (strata_blueprint_verify(mesh, NULL) != STRATA_ERROR_INPUT ||
      strstr(strata_last_error(), "fields/temperature/values: 4 values for 5 vertices") == NULL) {
    fprintf(stderr, "expected an error naming fields/temperature/values, got: %s\n", strata_last_error());
    return 1;
  }
  printf("rejected: %s\n", strata_last_error());

  strata_node_destroy(info);
  strata_node_destroy(mesh);
  return 0;
}
