/* A small solver in C, instrumented with strata: explicit heat diffusion on a box, split in
 * slabs over the MPI ranks (each rank owns n x n x m points and exchanges one plane of halo
 * with each neighbour). Every step it publishes its slab — the temperature array is read in
 * place, never copied — and executes Ascent actions: an isosurface image every step, a
 * VTK extract every 5 steps through a trigger. Run: mpiexec -n 2 session_example OUT_DIR */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <mpi.h>

#include "strata/strata.h"

#define N 17 /* points per side of the whole box */

#define CHECK(call)                                                                  \
  do {                                                                               \
    if ((call) != STRATA_OK) {                                                       \
      fprintf(stderr, "rank %d: %s failed: %s\n", rank, #call, strata_last_error()); \
      MPI_Abort(MPI_COMM_WORLD, 1);                                                  \
    }                                                                                \
  } while (0)

static const char* actions_json =
    "[{\"action\": \"add_pipelines\", \"pipelines\": {\"iso\": {\"f1\": {\"type\": \"contour\","
    "   \"params\": {\"field\": \"temperature\", \"iso_values\": [0.25, 0.5]}}}}},"
    " {\"action\": \"add_scenes\", \"scenes\": {\"s1\": {\"plots\": {"
    "   \"p1\": {\"type\": \"pseudocolor\", \"pipeline\": \"iso\", \"field\": \"temperature\"}},"
    "   \"renders\": {\"r1\": {\"image_prefix\": \"heat_%04d\", \"image_width\": 320, \"image_height\": 240,"
    "     \"camera\": {\"azimuth\": 30, \"elevation\": 25}}}}}},"
    " {\"action\": \"add_triggers\", \"triggers\": {\"every5\": {\"params\": {"
    "   \"condition\": \"cycle() % 5 == 0\","
    "   \"actions\": [{\"action\": \"add_extracts\", \"extracts\": {\"e1\": {\"type\": \"relay\","
    "     \"params\": {\"path\": \"heat\", \"protocol\": \"vtk\"}}}}]}}}}]";

int main(int argc, char** argv) {
  int rank = 0, ranks = 1;
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const char* out_dir = argc > 1 ? argv[1] : "heat_out";

  /* This rank's slab: point layers k0..k1 of the whole box, plus one halo layer each side. */
  const int k0 = (N - 1) * rank / ranks, k1 = (N - 1) * (rank + 1) / ranks, m = k1 - k0 + 1;
  const double h = 1.0 / (N - 1);
  double* t = calloc((size_t)N * N * (m + 2), sizeof(double)); /* layers -1 .. m */
  double* next = calloc((size_t)N * N * (m + 2), sizeof(double));
  double* own = t + N * N; /* layer 0: the first owned (published) layer */

  /* The mesh: a uniform coordset of this slab and the temperature, by reference. */
  strata_node* mesh = strata_node_create();
  CHECK(strata_node_set_path_char8_str(mesh, "coordsets/coords/type", "uniform"));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/i", N));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/j", N));
  CHECK(strata_node_set_path_int64(mesh, "coordsets/coords/dims/k", m));
  CHECK(strata_node_set_path_float64(mesh, "coordsets/coords/origin/z", k0 * h));
  CHECK(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dx", h));
  CHECK(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dy", h));
  CHECK(strata_node_set_path_float64(mesh, "coordsets/coords/spacing/dz", h));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/type", "uniform"));
  CHECK(strata_node_set_path_char8_str(mesh, "topologies/mesh/coordset", "coords"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/association", "vertex"));
  CHECK(strata_node_set_path_char8_str(mesh, "fields/temperature/topology", "mesh"));
  CHECK(strata_node_set_path_external_float64_ptr_detailed(mesh, "fields/temperature/values", own, (size_t)N * N * m, 0,
                                                           0));

  /* The session: the solver's communicator (as its Fortran handle), an output folder, and
   * the actions, parsed once. */
  strata_node* options = strata_node_create();
  CHECK(strata_node_set_path_int64(options, "mpi_comm", MPI_Comm_c2f(MPI_COMM_WORLD)));
  CHECK(strata_node_set_path_char8_str(options, "default_dir", out_dir));
  CHECK(strata_node_set_path_char8_str(options, "static_topology", "true"));
  strata_node* actions = strata_node_create();
  CHECK(strata_node_parse_json(actions, actions_json));
  strata_session* session = NULL;
  CHECK(strata_open(&session, options));

  /* A hot spot held at 1 near one corner; the walls are held at 0. */
  const double dt = 0.15 * h * h;
  for (int cycle = 1; cycle <= 10; ++cycle) {
    for (int sub = 0; sub < 20; ++sub) {
      /* Halo exchange. Neighbours share their boundary plane of points (both own it and
       * compute it alike), so the halo is the layer next to it: my second and second-last. */
      const int below = rank > 0 ? rank - 1 : MPI_PROC_NULL, above = rank < ranks - 1 ? rank + 1 : MPI_PROC_NULL;
      MPI_Sendrecv(t + N * N * 2, N * N, MPI_DOUBLE, below, 0, t + N * N * (m + 1), N * N, MPI_DOUBLE, above, 0,
                   MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      MPI_Sendrecv(t + N * N * (m - 1), N * N, MPI_DOUBLE, above, 1, t, N * N, MPI_DOUBLE, below, 1, MPI_COMM_WORLD,
                   MPI_STATUS_IGNORE);
      for (int k = 1; k <= m; ++k)
        for (int j = 0; j < N; ++j)
          for (int i = 0; i < N; ++i) {
            const int at = (k * N + j) * N + i, gk = k0 + k - 1;
            const double x = i * h, y = j * h, z = gk * h;
            if (i == 0 || j == 0 || gk == 0 || i == N - 1 || j == N - 1 || gk == N - 1) {
              next[at] = 0;
            } else if ((x - 0.3) * (x - 0.3) + (y - 0.4) * (y - 0.4) + (z - 0.35) * (z - 0.35) < 0.01) {
              next[at] = 1;
            } else {
              const double lap =
                  t[at - 1] + t[at + 1] + t[at - N] + t[at + N] + t[at - N * N] + t[at + N * N] - 6 * t[at];
              next[at] = t[at] + dt * lap / (h * h);
            }
          }
      memcpy(t + N * N, next + N * N, sizeof(double) * N * N * m);
    }
    /* Visualize this step: publish (nothing is copied) and execute the actions. */
    CHECK(strata_node_set_path_int64(mesh, "state/cycle", cycle));
    CHECK(strata_node_set_path_float64(mesh, "state/time", cycle * 20 * dt));
    CHECK(strata_publish(session, mesh));
    CHECK(strata_execute(session, actions));
  }
  CHECK(strata_close(session));
  strata_node_destroy(actions);
  strata_node_destroy(options);
  strata_node_destroy(mesh);
  free(t);
  free(next);
  if (rank == 0) printf("heat: 10 steps visualized in %s\n", out_dir);
  MPI_Finalize();
  return 0;
}
