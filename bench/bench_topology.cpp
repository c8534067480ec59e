// bench_topology FILE [RUNS]: time unique faces + boundary and unique edges of a mesh.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "bench_common.hpp"
#include "io/mesh_io.hpp"
#include "mesh/topology.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: bench_topology FILE [RUNS]\n");
    return argc < 2 ? 2 : 0;
  }
  const std::string file = argv[1];
  const int runs = argc > 2 ? std::stoi(argv[2]) : 5;
  const strata::mesh::Mesh mesh = strata::io::read_mesh(file);
  std::size_t faces = 0, boundary = 0, edges = 0;
  const auto tf = strata::bench::time_runs(runs, [&] {
    const auto topology = strata::mesh::unique_faces(mesh);
    faces = topology.size();
    boundary = strata::mesh::boundary_faces(topology).size();
  });
  const auto te = strata::bench::time_runs(runs, [&] { edges = strata::mesh::unique_edges(mesh).size(); });
  nlohmann::json j = {{"bench", "topology"}, {"file", file}, {"cells", mesh.cell_count()}, {"faces", faces},
                      {"boundary_faces", boundary}, {"edges", edges}, {"faces_and_boundary_s", tf.median},
                      {"edges_s", te.median}, {"target_s", 1.0}};
  std::printf("%s\n", j.dump().c_str());
}
