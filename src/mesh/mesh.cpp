#include "mesh/mesh.hpp"

#include <algorithm>

namespace strata::mesh {
namespace {

std::size_t array_bytes(const DataArray& a) {
  return a.size() * static_cast<std::size_t>(a.components()) * dtype_size(a.dtype());
}

}  // namespace

std::string_view Mesh::kind_name() const {
  static constexpr std::string_view names[] = {"unstructured", "uniform", "shell", "structured"};
  return names[geometry_.index()];
}

std::size_t Mesh::cell_count() const {
  return std::visit([](const auto& g) { return g.cell_count(); }, geometry_);
}

std::size_t Mesh::point_count() const {
  return std::visit([](const auto& g) { return g.point_count(); }, geometry_);
}

void Mesh::add_field(Field field) {
  if (field.association == Association::Global) {
    fields_.add(std::move(field));
    return;
  }
  const std::size_t expected = field.association == Association::Point ? point_count() : cell_count();
  if (field.data.size() != expected)
    fail("field '{}' has {} tuples but the mesh has {} {}s", field.name, field.data.size(), expected,
         association_name(field.association));
  fields_.add(std::move(field));
}

Aabb Mesh::bounds() const {
  if (const auto* grid = std::get_if<UniformGrid>(&geometry_)) {
    Aabb box;
    box.add(grid->origin());
    const auto& d = grid->dims();
    box.add(grid->origin() + Vec3d{static_cast<double>(d[0] - 1) * grid->spacing().x,
                                   static_cast<double>(d[1] - 1) * grid->spacing().y,
                                   static_cast<double>(d[2] - 1) * grid->spacing().z});
    return box;
  }
  return visit_cells(*this, [](const auto& source) {
    return reduce(
        IndexRange{0, source.point_count()}, Aabb{},
        [&](std::size_t begin, std::size_t end) {
          Aabb box;
          for (std::size_t i = begin; i < end; ++i) box.add(source.point(static_cast<std::int64_t>(i)));
          return box;
        },
        [](Aabb a, const Aabb& b) {
          a.add(b);
          return a;
        });
  });
}

std::array<std::size_t, 256> Mesh::shape_counts() const {
  using Counts = std::array<std::size_t, 256>;
  Counts counts{};
  if (const auto shape = single_shape()) {
    counts[static_cast<int>(*shape)] = cell_count();
    return counts;
  }
  const auto* unstructured = std::get_if<UnstructuredMesh>(&geometry_);
  const auto shapes = unstructured->shapes().view<std::uint8_t>();
  return reduce(
      IndexRange{0, shapes.size()}, counts,
      [&](std::size_t begin, std::size_t end) {
        Counts local{};
        for (std::size_t i = begin; i < end; ++i) ++local[shapes(i)];
        return local;
      },
      [](Counts a, const Counts& b) {
        for (int k = 0; k < 256; ++k) a[k] += b[k];
        return a;
      });
}

std::optional<CellShape> Mesh::single_shape() const {
  if (const auto* u = std::get_if<UnstructuredMesh>(&geometry_)) return u->single_shape();
  if (const auto* s = std::get_if<StructuredGrid>(&geometry_)) return s->cell_shape();
  return std::holds_alternative<UniformGrid>(geometry_) ? CellShape::Hexahedron : CellShape::Wedge;
}

Mesh::Memory Mesh::memory() const {
  Memory memory;
  auto count = [&](const DataArray& a) { (a.owns_memory() ? memory.owned : memory.viewed) += array_bytes(a); };
  if (const auto* u = std::get_if<UnstructuredMesh>(&geometry_)) {
    count(u->points());
    count(u->shapes());
    count(u->offsets());
    count(u->connectivity());
  }
  if (const auto* s = std::get_if<StructuredGrid>(&geometry_)) count(s->points());
  for (const auto& field : fields_.all()) count(field.data);
  memory.owned += std::visit([](const auto& g) { return sizeof(g); }, geometry_);
  return memory;
}

int Mesh::dimension() const {
  int dimension = -1;
  const auto counts = shape_counts();
  for (CellShape shape : all_shapes())
    if (counts[static_cast<int>(shape)] > 0) dimension = std::max(dimension, shape_info(shape).dimension);
  return dimension;
}

}  // namespace strata::mesh
