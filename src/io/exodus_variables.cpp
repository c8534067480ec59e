#include "io/exodus_variables.hpp"

#include <cctype>
#include <limits>

#include <fmt/format.h>

#include "io/owned_array.hpp"

namespace strata::io::exodus {

std::vector<FieldGroup> group_components(const std::vector<std::string>& names, int dimension) {
  std::vector<FieldGroup> groups;
  const auto suffix = [](const std::string& name) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(name.back())));
  };
  const int count = static_cast<int>(names.size());
  for (int i = 0; i < count;) {
    bool vector = dimension >= 2 && i + dimension <= count;
    for (int k = 0; vector && k < dimension; ++k) {
      const std::string& name = names[static_cast<std::size_t>(i + k)];
      vector = name.size() >= 2 && suffix(name) == "xyz"[k] &&
               name.compare(0, name.size() - 1, names[static_cast<std::size_t>(i)], 0,
                            names[static_cast<std::size_t>(i)].size() - 1) == 0 &&
               name.size() == names[static_cast<std::size_t>(i)].size();
    }
    if (vector) {
      FieldGroup group{names[static_cast<std::size_t>(i)].substr(0, names[static_cast<std::size_t>(i)].size() - 1), {}};
      for (int k = 0; k < dimension; ++k) group.variables.push_back(i + k);
      groups.push_back(std::move(group));
      i += dimension;
    } else {
      groups.push_back(FieldGroup{names[static_cast<std::size_t>(i)], {i}});
      ++i;
    }
  }
  return groups;
}

#if STRATA_EXODUS
namespace {

int variable_count(const ExodusFile& file, ex_entity_type type, const char* label) {
  int count = 0;
  file.check(ex_get_variable_param(file.id(), type, &count), fmt::format("reading the number of {} variables", label));
  if (count < 0 || count > 100000) fail("{}: the file declares {} {} variables", file.path(), count, label);
  return count;
}

// The groups' components interleaved into one tuple per entry: values[v] holds variable v.
DataArray interleave(const FieldGroup& group, const std::vector<std::vector<double>>& values, std::size_t entries) {
  const std::size_t components = group.variables.size();
  std::vector<double> out(entries * components);
  for (std::size_t c = 0; c < components; ++c) {
    const std::vector<double>& source = values[static_cast<std::size_t>(group.variables[c])];
    for (std::size_t i = 0; i < entries; ++i) out[i * components + c] = source[i];
  }
  return owned_array(std::move(out), static_cast<int>(components));
}

void add_fields(mesh::Mesh& mesh, mesh::Association association, const std::vector<std::string>& names,
                const std::vector<std::vector<double>>& values, std::size_t entries, int dimension) {
  for (const FieldGroup& group : group_components(names, dimension))
    mesh.add_field(mesh::Field{group.name, association, interleave(group, values, entries)});
}

}  // namespace

void read_variables(const ExodusFile& file, int step, const Blocks& blocks, std::int64_t node_count, int dimension,
                    mesh::Mesh& mesh) {
  const int id = file.id();
  // Nodal variables: point fields.
  if (const int count = variable_count(file, EX_NODAL, "nodal"); count > 0) {
    const std::vector<std::string> names = file.variable_names(EX_NODAL, count);
    file.check_count(node_count, 4, "a nodal variable");
    std::vector<std::vector<double>> values(static_cast<std::size_t>(count));
    for (int v = 0; v < count; ++v) {
      values[static_cast<std::size_t>(v)].assign(static_cast<std::size_t>(node_count), 0.0);
      file.check(ex_get_nodal_var(id, step, v + 1, node_count, values[static_cast<std::size_t>(v)].data()),
                 fmt::format("reading nodal variable '{}' at step {}", names[static_cast<std::size_t>(v)], step));
    }
    add_fields(mesh, mesh::Association::Point, names, values, static_cast<std::size_t>(node_count), dimension);
  }
  // Element variables: cell fields, NaN in the blocks the truth table leaves out.
  if (const int count = variable_count(file, EX_ELEM_BLOCK, "element"); count > 0 && !blocks.blocks.empty()) {
    const std::vector<std::string> names = file.variable_names(EX_ELEM_BLOCK, count);
    const std::int64_t all_blocks = file.inquire(EX_INQ_ELEM_BLK, "the number of element blocks");
    std::vector<int> truth(static_cast<std::size_t>(all_blocks * count), 1);
    file.check(ex_get_truth_table(id, EX_ELEM_BLOCK, static_cast<int>(all_blocks), count, truth.data()),
               "reading the element variables' truth table");
    std::vector<std::int64_t> ids(static_cast<std::size_t>(all_blocks));
    file.check(ex_get_ids(id, EX_ELEM_BLOCK, ids.data()), "reading the element block ids");
    const std::size_t cells = mesh.cell_count();
    std::vector<std::vector<double>> values(static_cast<std::size_t>(count),
                                            std::vector<double>(cells, std::numeric_limits<double>::quiet_NaN()));
    for (const Block& block : blocks.blocks) {
      std::size_t row = 0;
      while (row < ids.size() && ids[row] != block.id) ++row;
      for (int v = 0; v < count; ++v) {
        if (row < ids.size() && truth[row * static_cast<std::size_t>(count) + static_cast<std::size_t>(v)] == 0) continue;
        double* out = values[static_cast<std::size_t>(v)].data() + block.first_cell;
        file.check(ex_get_var(id, step, EX_ELEM_BLOCK, v + 1, block.id, block.elements, out),
                   fmt::format("reading element variable '{}' of element block {} at step {}",
                               names[static_cast<std::size_t>(v)], block.id, step));
      }
    }
    add_fields(mesh, mesh::Association::Cell, names, values, cells, dimension);
  }
  // Global variables: one tuple each.
  if (const int count = variable_count(file, EX_GLOBAL, "global"); count > 0) {
    const std::vector<std::string> names = file.variable_names(EX_GLOBAL, count);
    std::vector<double> all(static_cast<std::size_t>(count));
    file.check(ex_get_glob_vars(id, step, count, all.data()), fmt::format("reading the global variables at step {}", step));
    std::vector<std::vector<double>> values;
    for (double value : all) values.push_back({value});
    add_fields(mesh, mesh::Association::Global, names, values, 1, dimension);
  }
}
#endif

}  // namespace strata::io::exodus
