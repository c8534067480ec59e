#include "insitu/extracts.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "io/pvtu.hpp"
#include "parallel/seam_normals.hpp"

namespace strata::insitu {
namespace {

/// Drops the fields not asked for, and the distributed pipeline's own helper fields.
void keep_fields(mesh::Mesh& m, const std::vector<std::string>& fields) {
  std::vector<std::pair<std::string, mesh::Association>> drop;
  for (const mesh::Field& f : m.fields().all()) {
    const bool helper = f.name == parallel::kGlobalPointIds || f.name == "EdgeEnds" || f.name == "NormalSums";
    const bool unwanted = !fields.empty() && std::find(fields.begin(), fields.end(), f.name) == fields.end();
    if (helper || unwanted) drop.emplace_back(f.name, f.association);
  }
  for (const auto& [name, association] : drop) m.fields().remove(name, association);
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string pvd_text(const std::vector<std::pair<double, std::string>>& steps) {
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& [time, file] : steps)
    xml += fmt::format("    <DataSet timestep=\"{:.17g}\" part=\"0\" file=\"{}\"/>\n", time, xml_escape(file));
  xml += "  </Collection>\n</VTKFile>\n";
  return xml;
}

std::string ExtractSeries::write(const parallel::Communicator& comm, mesh::Mesh piece, std::int64_t cycle, double time,
                                 const std::vector<std::string>& fields) {
  namespace fs = std::filesystem;
  keep_fields(piece, fields);
  const std::string pvtu = fmt::format("{}_{:06d}.pvtu", base_, cycle);
  parallel::collectively(comm, [&] {
    if (comm.is_root())
      fs::create_directories(fs::path(pvtu).parent_path().empty() ? "." : fs::path(pvtu).parent_path());
  });
  parallel::collectively(comm, [&] { io::write_pvtu_piece(piece, pvtu, comm.rank()); });
  parallel::collectively(comm, [&] {
    if (!comm.is_root()) return;
    std::vector<std::string> files;
    for (int r = 0; r < comm.size(); ++r) files.push_back(io::pvtu_piece_path(pvtu, r));
    io::write_pvtu_index(pvtu, files, piece);
    // The series: a cycle written again (a restarted run) replaces its entry.
    const std::string name = fs::path(pvtu).filename().string();
    std::erase_if(entries_, [&](const Entry& e) { return e.file == name; });
    entries_.push_back({time, name});
    std::vector<std::pair<double, std::string>> steps;
    for (const Entry& e : entries_) steps.emplace_back(e.time, e.file);
    const std::string pvd = base_ + ".pvd";
    std::ofstream out(pvd, std::ios::binary | std::ios::trunc);
    out << pvd_text(steps);
    if (!out) fail("{}: cannot write the series index", pvd);
  });
  return pvtu;
}

}  // namespace strata::insitu
