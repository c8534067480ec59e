#include "io/vtk_collection.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "io/block_join.hpp"
#include "io/mesh_io.hpp"
#include "io/test_files.hpp"
#include "mesh/generate.hpp"

namespace strata::io {
namespace vtk_collection_test {

namespace fs = std::filesystem;
using mesh::Association;

fs::path test_folder() { return test_files::test_folder("strata_collection_test"); }

using test_files::write_text;

ReadOptions at_step(std::size_t step) {
  ReadOptions options;
  options.step = step;
  return options;
}

std::string error_of(const std::string& path, const ReadOptions& options = {}) {
  try {
    read_mesh(path, options);
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << path << ": no error";
  return {};
}

// Two boxes of different sizes written as .vtu files in `dir`/parts, a field "T" on both.
void write_parts(const fs::path& dir) {
  for (int i = 0; i < 2; ++i) {
    mesh::BoxOptions box;
    box.n = 1 + i;
    mesh::Mesh m = mesh::generate_box(box);
    m.add_field({"T", Association::Cell, DataArray::owned(std::vector<float>(m.cell_count(), float(i)))});
    fs::create_directories(dir / "parts");
    write_mesh(m, (dir / "parts" / fmt::format("b{}.vtu", i)).string());
  }
}

TEST(Collection, MultiblockJoinsNestedLeavesWithBlockIds) {
  const fs::path dir = test_folder();
  write_parts(dir);
  const std::string vtm = write_text(dir / "m.vtm", R"xml(<?xml version="1.0"?>
<VTKFile type="vtkMultiBlockDataSet" version="1.0">
  <vtkMultiBlockDataSet>
    <DataSet index="0" file="parts/b0.vtu"/>
    <Block index="1"><Piece index="0"><DataSet index="0" file="parts/b1.vtu"/></Piece><DataSet index="1"/></Block>
  </vtkMultiBlockDataSet>
</VTKFile>
)xml");
  const mesh::Mesh m = read_mesh(vtm);
  const mesh::Mesh b0 = read_mesh((dir / "parts/b0.vtu").string()), b1 = read_mesh((dir / "parts/b1.vtu").string());
  ASSERT_EQ(m.cell_count(), b0.cell_count() + b1.cell_count());
  EXPECT_EQ(m.point_count(), b0.point_count() + b1.point_count());
  const auto& ids = m.fields().find(kBlockIdField, Association::Cell)->data;
  EXPECT_EQ(ids.as_int64(0), 0);
  EXPECT_EQ(ids.as_int64(m.cell_count() - 1), 1);
  EXPECT_NE(m.fields().find("T", Association::Cell), nullptr);
}

TEST(Collection, MultiblockNamingAMissingFileIsAnError) {
  const fs::path dir = test_folder();
  const std::string vtm = write_text(dir / "m.vtm", R"xml(<?xml version="1.0"?>
<VTKFile type="vtkMultiBlockDataSet" version="1.0">
  <vtkMultiBlockDataSet>
    <DataSet index="0" file="gone.vtu"/>
  </vtkMultiBlockDataSet>
</VTKFile>
)xml");
  const std::string what = error_of(vtm);
  EXPECT_NE(what.find("m.vtm:4"), std::string::npos) << what;
  EXPECT_NE(what.find("gone.vtu"), std::string::npos) << what;
}

TEST(Collection, SeriesReadsTheChosenStep) {
  const fs::path dir = test_folder();
  write_parts(dir);
  const std::string pvd = write_text(dir / "s.pvd", R"xml(<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1">
  <Collection>
    <DataSet timestep="2.5" part="0" file="parts/b1.vtu"/>
    <DataSet timestep="0.5" part="0" file="parts/b0.vtu"/>
  </Collection>
</VTKFile>
)xml");
  EXPECT_EQ(read_times(pvd), (std::vector<double>{0.5, 2.5}));
  const std::size_t small = read_mesh((dir / "parts/b0.vtu").string()).cell_count();
  const std::size_t large = read_mesh((dir / "parts/b1.vtu").string()).cell_count();
  EXPECT_EQ(read_mesh(pvd).cell_count(), small);  // the first time, as ParaView opens it
  EXPECT_EQ(read_mesh(pvd, at_step(1)).cell_count(), large);
  ReadOptions near;
  near.time = 2.0;
  EXPECT_EQ(read_mesh(pvd, near).cell_count(), large);
  EXPECT_NE(error_of(pvd, at_step(2)).find("out of range"), std::string::npos);
  const std::string empty = write_text(dir / "e.pvd", R"xml(<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1"><Collection></Collection></VTKFile>
)xml");
  const std::string what = error_of(empty);
  EXPECT_NE(what.find("e.pvd"), std::string::npos) << what;
  EXPECT_NE(what.find("no <DataSet>"), std::string::npos) << what;
}

}  // namespace vtk_collection_test
}  // namespace strata::io
