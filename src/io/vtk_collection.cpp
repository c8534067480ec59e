#include "io/vtk_collection.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

#include "io/block_join.hpp"
#include "io/mesh_io.hpp"
#include "io/vtk_xml_document.hpp"

namespace strata::io {
namespace {

namespace fs = std::filesystem;

// A leaf a collection names: the file resolved against the collection's folder.
struct CollectionEntry {
  std::string file;    // as the collection gives it
  std::string path;    // resolved
  double time = 0;     // .pvd timestep
  SourceLocation where;
};

CollectionEntry entry_of(const VtkXmlDocument& doc, pugi::xml_node node, const std::string& collection) {
  CollectionEntry entry;
  entry.file = node.attribute("file").value();
  const fs::path file(entry.file);
  entry.path = file.is_absolute() ? entry.file : (fs::path(collection).parent_path() / file).string();
  entry.where = doc.location(node);
  std::error_code ec;
  if (!fs::is_regular_file(entry.path, ec)) doc.error(node, "names the file '{}', which does not exist", entry.file);
  return entry;
}

// Reads a leaf with the collection's options (subdivision, warnings), not its time step.
mesh::Mesh read_entry(const CollectionEntry& entry, ReadOptions options) {
  options.step.reset();
  options.time.reset();
  try {
    return read_mesh(entry.path, options);
  } catch (const Error& e) {
    fail_at(entry.where, "{}: {}", entry.file, e.what());
  }
}

// The leaves under `node` in document order: DataSets with a file, inside Blocks and Pieces
// nested to any depth (a DataSet without a file is an empty leaf, as VTK writes it).
void collect_leaves(const VtkXmlDocument& doc, pugi::xml_node node, const std::string& path,
                    std::vector<CollectionEntry>& out) {
  for (pugi::xml_node child : node.children()) {
    const std::string_view name = child.name();
    if (name == "Block" || name == "Piece") {
      collect_leaves(doc, child, path, out);
    } else if (name == "DataSet" && *child.attribute("file").value() != '\0') {
      out.push_back(entry_of(doc, child, path));
    }
  }
}

std::vector<CollectionEntry> pvd_entries(const VtkXmlDocument& doc, const std::string& path) {
  std::vector<CollectionEntry> entries;
  for (pugi::xml_node node : doc.dataset().children("DataSet")) {
    if (*node.attribute("file").value() == '\0') doc.error(node, "has no file attribute");
    CollectionEntry entry = entry_of(doc, node, path);
    if (const pugi::xml_attribute t = node.attribute("timestep")) {
      const std::string_view text = t.value();
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), entry.time);
      if (ec != std::errc{} || end != text.data() + text.size() || !std::isfinite(entry.time))
        doc.error(node, "timestep=\"{}\" is not a number", text);
    }
    entries.push_back(std::move(entry));
  }
  if (entries.empty()) doc.error(doc.dataset(), "has no <DataSet> entries");
  return entries;
}

std::vector<double> distinct_times(const std::vector<CollectionEntry>& entries) {
  std::vector<double> times;
  for (const auto& entry : entries) times.push_back(entry.time);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

}  // namespace

mesh::Mesh read_vtm(const std::string& path, const ReadOptions& options) {
  const VtkXmlDocument doc(FileBuffer::read(path), "vtkMultiBlockDataSet");
  std::vector<CollectionEntry> leaves;
  collect_leaves(doc, doc.dataset(), path, leaves);
  if (leaves.empty()) doc.error(doc.dataset(), "has no <DataSet> with a file");
  std::vector<mesh::Mesh> blocks;
  for (const auto& leaf : leaves) blocks.push_back(read_entry(leaf, options));
  return join_blocks(blocks);
}

mesh::Mesh read_pvd(const std::string& path, const ReadOptions& options) {
  const VtkXmlDocument doc(FileBuffer::read(path), "Collection");
  const std::vector<CollectionEntry> entries = pvd_entries(doc, path);
  const std::vector<double> times = distinct_times(entries);
  const double time = times[select_time_step(path, times, options)];
  std::vector<mesh::Mesh> parts;
  for (const auto& entry : entries)
    if (entry.time == time) parts.push_back(read_entry(entry, options));
  if (parts.size() == 1) return std::move(parts[0]);
  return join_blocks(parts);
}

std::vector<double> pvd_times(const std::string& path) {
  const VtkXmlDocument doc(FileBuffer::read(path), "Collection");
  return distinct_times(pvd_entries(doc, path));
}

}  // namespace strata::io
