/* A solver in C without MPI, instrumented with strata: one process owns the whole box and
 * opens its session without a communicator, the way a serial code (or a strata built with
 * STRATA_MPI=OFF) does. Three steps of a moving temperature field, an image each step; then
 * the image must be there. With --expect-no-mpi it also checks that a session given a
 * communicator (mpi_comm) is refused by a strata built without MPI, with that message.
 * Run: serial_session_example OUT_DIR [--expect-no-mpi] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strata/strata.h"

#define N 12 /* points per side */

#define CHECK(call)                                                    \
  do {                                                                 \
    if ((call) != STRATA_OK) {                                         \
      fprintf(stderr, "%s failed: %s\n", #call, strata_last_error()); \
      return 1;                                                        \
    }                                                                  \
  } while (0)

static const char* actions_json =
    "[{\"action\": \"add_scenes\", \"scenes\": {\"s1\": {\"plots\": {"
    "   \"p1\": {\"type\": \"pseudocolor\", \"field\": \"temperature\"}},"
    "   \"renders\": {\"r1\": {\"image_prefix\": \"serial_%02d\", \"image_width\": 160, \"image_height\": 120}}}}}]";

/* A session given a communicator: refused without MPI, through the error status. */
static int expect_no_mpi(void) {
  strata_node* options = strata_node_create();
  CHECK(strata_node_set_path_int64(options, "mpi_comm", 0));
  strata_session* session = NULL;
  const int status = strata_open(&session, options);
  const char* expected = "mpi_comm: strata was built without MPI (STRATA_MPI=OFF)";
  const int refused = status != STRATA_OK && session == NULL && strstr(strata_last_error(), expected) != NULL;
  if (!refused)
    fprintf(stderr, "mpi_comm: expected status != 0 and \"%s\", got %d: %s\n", expected, status, strata_last_error());
  strata_node_destroy(options); /* (after reading the error: every call but strata_last_error resets it) */
  return refused ? 0 : 1;
}

int main(int argc, char** argv) {
  const char* out_dir = argc > 1 ? argv[1] : "serial_out";
  if (argc > 2 && strcmp(argv[2], "--expect-no-mpi") == 0 && expect_no_mpi() != 0) return 1;

  double* t = calloc((size_t)N * N * N, sizeof(double));
  strata_node* mesh = strata_node_create();
  CHECK(strata_node_set_path_char8_str(mesh, "coordsets/coords/type", "uniform"));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/i", N));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/j", N));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/k", N));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/type", "uniform"));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/coordset", "coords"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/association", "vertex"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/topology", "mesh"));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "fields/temperature/values", t, (size_t)N * N * N, 0,
                                                           0));
  strata_node* options = strata_node_create();
  CHECK(strata_node_set_path_char8_str(options, "default_dir", out_dir));
  strata_node* actions = strata_node_create();
  CHECK(strata_node_parse_json(actions, actions_json));
  strata_session* session = NULL;
  CHECK(strata_open(&session, options));
  for (int cycle = 0; cycle < 3; ++cycle) {
    for (int i = 0; i < N * N * N; ++i) t[i] = sin(0.2 * i + cycle); /* "advance" */
    CHECK(strata_node_set_path_int64(mesh, "state/cycle", cycle));
    CHECK(strata_publish(session, mesh));
    CHECK(strata_execute(session, actions));
  }
  CHECK(strata_close(session));
  strata_node_destroy(actions);
  strata_node_destroy(options);
  strata_node_destroy(mesh);
  free(t);

  char image[4096];
  snprintf(image, sizeof image, "%s/serial_02.png", out_dir);
  FILE* f = fopen(image, "rb");
  if (!f || fgetc(f) == EOF) {
    fprintf(stderr, "no image %s\n", image);
    if (f) fclose(f);
    return 1;
  }
  fclose(f);
  printf("serial: 3 steps visualized in %s\n", out_dir);
  return 0;
}
