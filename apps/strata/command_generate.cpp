// strata generate shell|box|spheres ... -o FILE [--json]: synthetic meshes with analytic fields.
#include <functional>

#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/write_options.hpp"
#include "core/timer.hpp"
#include "io/mesh_io.hpp"
#include "mesh/generate.hpp"

namespace strata::cli {
namespace {

struct GenerateOptions {
  std::string output;
  WriteOptions write;
  bool json = false;
  // shell
  int mt = 16, nr = 16;
  double r_inner = 0.55, r_outer = 1.0;
  // box and spheres
  std::string shape = "tet";
  int n = 10;
  double jitter = 0;
  int tets_per_hex = 5;
  bool double_points = false;
};

CLI::App* add_output(CLI::App* cmd, GenerateOptions& o) {
  cmd->add_option("-o,--output", o.output, "Output file (.vtu, or .vtp for surfaces)")->required();
  add_write_options(cmd, o.write);
  cmd->add_flag("--json", o.json, "Print one JSON object: cells, points, bytes written, times");
  return cmd;
}

/// Generates the mesh, writes it and, with --json, says what was written.
void generate_and_write(const GenerateOptions& o, const std::function<mesh::Mesh()>& generate) {
  const Stopwatch total;
  const mesh::Mesh m = generate();
  const double generate_s = total.seconds();
  const Stopwatch write_clock;
  io::write_mesh(m, o.output, o.write.resolve());
  const double write_s = write_clock.seconds();
  if (!o.json) return;
  const nlohmann::json j = {{"cells", m.cell_count()},         {"points", m.point_count()},
                            {"bytes", written_bytes(o.output)}, {"generate_s", generate_s},
                            {"write_s", write_s},               {"total_s", total.seconds()}};
  fmt::print("{}\n", j.dump());
}

}  // namespace

void add_generate_command(CLI::App& app) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate a mesh with analytic fields");
  cmd->require_subcommand(1);

  CLI::App* shell = add_output(
      cmd->add_subcommand("shell", "TERRA's icosahedral spherical shell (wedges) with a mantle-like `temperature`"), *o);
  shell->add_option("--mt", o->mt, "Lateral intervals per diamond edge")->capture_default_str()->check(CLI::Range(1, 4096));
  shell->add_option("--nr", o->nr, "Radial layers")->capture_default_str()->check(CLI::Range(1, 65536));
  shell->add_option("--r-inner", o->r_inner, "Inner (core-mantle boundary) radius")->capture_default_str();
  shell->add_option("--r-outer", o->r_outer, "Outer (surface) radius")->capture_default_str();
  shell->callback([o] {
    generate_and_write(*o, [&] { return mesh::generate_shell(o->mt, o->nr, o->r_inner, o->r_outer); });
  });

  CLI::App* box = add_output(
      cmd->add_subcommand("box", "The unit cube cut into cells, with point fields `gauss` and `distance`"), *o);
  box->add_option("--shape", o->shape, "Cell shape: tet, hex, wedge, pyramid or mixed")
      ->check(CLI::IsMember({"tet", "hex", "wedge", "pyramid", "mixed"}))
      ->capture_default_str();
  box->add_option("--n", o->n, "Cubes per axis before splitting")->capture_default_str()->check(CLI::Range(1, 1000));
  box->add_option("--jitter", o->jitter, "Move interior points by up to this fraction of the spacing")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.45));
  box->add_option("--tets-per-cube", o->tets_per_hex, "5 or 6 tetrahedra per cube (shape tet)")
      ->check(CLI::IsMember({5, 6}))
      ->capture_default_str();
  box->add_flag("--double", o->double_points, "Float64 coordinates (default Float32)");
  box->callback([o] {
    mesh::BoxOptions b;
    b.shape = mesh::box_shape_from_name(o->shape);
    b.n = o->n;
    b.jitter = o->jitter;
    b.tets_per_hex = o->tets_per_hex;
    b.double_points = o->double_points;
    generate_and_write(*o, [&] { return mesh::generate_box(b); });
  });

  CLI::App* spheres = add_output(
      cmd->add_subcommand("spheres", "Tetrahedral box around three spheres with a `material` cell field"), *o);
  spheres->add_option("--n", o->n, "Cubes per axis (6 tetrahedra each)")->capture_default_str()->check(CLI::Range(1, 1000));
  spheres->callback([o] { generate_and_write(*o, [&] { return mesh::generate_spheres(o->n); }); });
}

}  // namespace strata::cli
