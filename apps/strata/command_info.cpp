// strata info FILE [--json]: what a mesh file holds.
#include <nlohmann/json.hpp>

#include "apps/strata/commands.hpp"
#include "apps/strata/read_options.hpp"
#include "io/mesh_io.hpp"

namespace strata::cli {
namespace {

struct InfoOptions {
  std::string file;
  bool json = false;
  io::ReadOptions read;
};

nlohmann::json describe(const mesh::Mesh& m) {
  nlohmann::json out;
  out["kind"] = m.kind_name();
  out["cells"] = m.cell_count();
  out["points"] = m.point_count();
  nlohmann::json shapes = nlohmann::json::object();
  const auto counts = m.shape_counts();
  for (mesh::CellShape shape : mesh::all_shapes())
    if (const auto n = counts[static_cast<int>(shape)]) shapes[std::string(mesh::shape_info(shape).name)] = n;
  out["shapes"] = shapes;
  nlohmann::json fields = nlohmann::json::array();
  for (const auto& f : m.fields().all()) {
    const auto [lo, hi] = mesh::value_range(f.data, -1);
    nlohmann::json range = f.data.empty() ? nlohmann::json::array() : nlohmann::json::array({lo, hi});
    fields.push_back({{"name", f.name},
                      {"association", mesh::association_name(f.association)},
                      {"components", f.data.components()},
                      {"tuples", f.data.size()},
                      {"type", dtype_name(f.data.dtype())},
                      {"range", range}});
  }
  out["fields"] = fields;
  nlohmann::json set_aside = nlohmann::json::array();
  for (const auto& a : m.fields().set_aside())
    set_aside.push_back({{"name", a.name},
                         {"association", mesh::association_name(a.association)},
                         {"components", a.components},
                         {"type", a.type},
                         {"reason", a.reason}});
  out["set_aside"] = set_aside;
  const Aabb box = m.bounds();
  out["bounds"] = box.empty() ? nlohmann::json::array()
                              : nlohmann::json::array({box.lo.x, box.hi.x, box.lo.y, box.hi.y, box.lo.z, box.hi.z});
  const auto memory = m.memory();
  out["memory"] = {{"owned_bytes", memory.owned}, {"viewed_bytes", memory.viewed}};
  return out;
}

std::string mib(std::size_t bytes) { return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20)); }

void print_text(const std::string& file, const nlohmann::json& j) {
  fmt::print("{}: {} mesh\n", file, j["kind"].get<std::string>());
  fmt::print("  cells:  {}\n", j["cells"].get<std::size_t>());
  for (const auto& [name, n] : j["shapes"].items()) fmt::print("    {:<11} {}\n", name, n.get<std::size_t>());
  fmt::print("  points: {}\n", j["points"].get<std::size_t>());
  if (!j["bounds"].empty()) {
    const auto& b = j["bounds"];
    fmt::print("  bounds: x [{:.6g}, {:.6g}]  y [{:.6g}, {:.6g}]  z [{:.6g}, {:.6g}]\n", b[0].get<double>(),
               b[1].get<double>(), b[2].get<double>(), b[3].get<double>(), b[4].get<double>(), b[5].get<double>());
  }
  fmt::print("  fields: {}\n", j["fields"].size());
  for (const auto& f : j["fields"]) {
    std::string range = "(empty)";
    if (!f["range"].empty()) range = fmt::format("[{:.6g}, {:.6g}]", f["range"][0].get<double>(), f["range"][1].get<double>());
    fmt::print("    {:<20} {:<6} {} x {:<7} {}\n", f["name"].get<std::string>(), f["association"].get<std::string>(),
               f["components"].get<int>(), f["type"].get<std::string>(), range);
  }
  if (!j["set_aside"].empty()) {
    fmt::print("  read past (not drawable): {}\n", j["set_aside"].size());
    for (const auto& a : j["set_aside"])
      fmt::print("    {:<20} {:<6} {} x {:<7} {}\n", a["name"].get<std::string>(), a["association"].get<std::string>(),
                 a["components"].get<std::uint64_t>(), a["type"].get<std::string>(), a["reason"].get<std::string>());
  }
  if (j.contains("times")) {
    const auto& times = j["times"];
    std::string list;
    for (std::size_t i = 0; i < times.size() && i < 8; ++i) list += fmt::format("{}{:.6g}", i ? ", " : "", times[i].get<double>());
    if (times.size() > 8) list += fmt::format(", ... {:.6g}", times.back().get<double>());
    fmt::print("  times:  {} step{}: {} (the fields are step {}'s)\n", times.size(), times.size() == 1 ? "" : "s", list,
               j.value("step", std::size_t{0}));
  }
  if (j.contains("sets")) {
    fmt::print("  sets:   {} (read as cells with --node-sets / --side-sets)\n", j["sets"].size());
    for (const auto& set : j["sets"]) {
      const std::string name = set["name"].get<std::string>();
      const bool nodes = set["kind"].get<std::string>() == "node set";
      fmt::print("    {} {}{}: {} {}\n", set["kind"].get<std::string>(), set["id"].get<std::int64_t>(),
                 name.empty() ? "" : fmt::format(" '{}'", name), set["entries"].get<std::int64_t>(),
                 nodes ? "nodes" : "sides");
    }
  }
  fmt::print("  memory: {} owned, {} viewed\n", mib(j["memory"]["owned_bytes"].get<std::size_t>()),
             mib(j["memory"]["viewed_bytes"].get<std::size_t>()));
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* cmd = app.add_subcommand("info", "Print cells by shape, points, fields, bounds and memory of a mesh file");
  cmd->add_option("file", options->file, "Mesh file (any format docs/io.md lists)")->required();
  cmd->add_flag("--json", options->json, "Print one JSON object instead of text");
  add_read_options(cmd, options->read);
  cmd->callback([options] {
    const mesh::Mesh m = io::read_mesh(options->file, options->read);
    nlohmann::json j = describe(m);
    if (const std::vector<double> times = io::read_times(options->file); !times.empty()) {
      j["times"] = times;
      j["step"] = io::select_time_step(options->file, times, options->read);
    }
    nlohmann::json sets = nlohmann::json::array();
    for (const io::ExodusSet& set : io::read_sets(options->file))
      sets.push_back({{"kind", set.kind}, {"id", set.id}, {"name", set.name}, {"entries", set.entries}});
    if (!sets.empty()) j["sets"] = sets;
    if (options->json) fmt::print("{}\n", j.dump());
    else print_text(options->file, j);
  });
}

}  // namespace strata::cli
