// strata partition IN -n P -o OUT.pvtu [--method auto|metis|shell|blocks] [--weights FIELD] [--json]
//
// Partitions a mesh into P parts (METIS k-way over the dual graph; a shell by its diamonds
// and radial slabs) and writes them as ParaView's parallel .pvtu: OUT.pvtu lists
// OUT/OUT_0.vtu ... OUT/OUT_{P-1}.vtu, each piece carrying the cell field "PartitionId".
// `mpiexec -n P strata render OUT.pvtu` then reads one piece per rank and keeps the partition.
#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/read_options.hpp"
#include "core/timer.hpp"
#include "io/mesh_io.hpp"
#include "io/pvtu.hpp"
#include "parallel/distribute.hpp"
#include "parallel/partition.hpp"

namespace strata::cli {
namespace {

struct PartitionCommand {
  std::string input, output, method = "auto", weights;
  int parts = 0;
  bool json = false;
  io::ReadOptions read;
};

void run(const PartitionCommand& o) {
  if (!o.output.ends_with(".pvtu")) fail("-o: '{}' must end in .pvtu", o.output);
  const Stopwatch total;
  Stopwatch clock;
  const mesh::Mesh whole = io::read_mesh(o.input, o.read);
  const double read_s = clock.seconds();
  parallel::PartitionOptions options;
  options.parts = o.parts;
  options.method = parallel::partition_method_from_name(o.method);
  options.weight_field = o.weights;
  const parallel::Partition partition = parallel::partition_mesh(whole, options);
  clock.restart();
  std::vector<mesh::Mesh> pieces;
  std::vector<std::size_t> cells;
  for (int part = 0; part < o.parts; ++part) {
    parallel::LocalPiece piece = parallel::extract_piece(whole, partition, part);
    piece.mesh.add_field({"PartitionId", mesh::Association::Cell,
                          DataArray::owned(std::vector<std::int32_t>(piece.mesh.cell_count(), part))});
    cells.push_back(piece.mesh.cell_count());
    pieces.push_back(std::move(piece.mesh));
  }
  io::write_pvtu(pieces, o.output, {});
  const double write_s = clock.seconds();
  if (o.json) {
    nlohmann::json j = {{"parts", o.parts},
                        {"method", partition.method},
                        {"edge_cut", partition.edge_cut},
                        {"imbalance", partition.imbalance},
                        {"cells", whole.cell_count()},
                        {"points", whole.point_count()},
                        {"cells_per_part", cells},
                        {"read_s", read_s},
                        {"partition_s", partition.seconds},
                        {"write_s", write_s},
                        {"total_s", total.seconds()}};
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{} cells into {} parts ({}): edge cut {}, imbalance {:.3f}, {:.3f} s -> {}\n", whole.cell_count(),
             o.parts, partition.method, partition.edge_cut, partition.imbalance, partition.seconds, o.output);
}

}  // namespace

void add_partition_command(CLI::App& app) {
  auto o = std::make_shared<PartitionCommand>();
  CLI::App* cmd = app.add_subcommand("partition", "Partition a mesh into P pieces and write them as a .pvtu");
  cmd->add_option("input", o->input, "Input mesh (any format docs/io.md lists)")->required();
  add_read_options(cmd, o->read);
  cmd->add_option("-n,--parts", o->parts, "Number of parts")->required()->check(CLI::Range(1, 1 << 20));
  cmd->add_option("-o,--output", o->output, "Output .pvtu (pieces go to a folder of the same name)")->required();
  cmd->add_option("--method", o->method, "metis (dual graph, k-way), shell (diamonds and radial slabs), blocks "
                                         "(cell-order runs), or auto")
      ->check(CLI::IsMember({"auto", "metis", "shell", "blocks"}))
      ->capture_default_str();
  cmd->add_option("--weights", o->weights, "Cell field of weights (cell cost) to balance instead of cell counts");
  cmd->add_flag("--json", o->json, "Print one JSON object: edge cut, imbalance, cells per part, times");
  cmd->callback([o] { run(*o); });
}

}  // namespace strata::cli
