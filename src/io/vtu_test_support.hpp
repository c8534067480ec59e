// Helpers for the .vtu reader and writer tests: hand-made files and mesh comparisons.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "io/file_buffer.hpp"
#include "io/vtu_reader.hpp"
#include "mesh/mesh.hpp"

namespace strata::io::testing {

/// A FileBuffer over `text`, which must outlive the buffer and any mesh read from it.
inline std::shared_ptr<const FileBuffer> buffer_of(const std::string& text, std::string name = "t.vtu") {
  return FileBuffer::external(std::as_bytes(std::span<const char>(text.data(), text.size())), std::move(name));
}

/// Reads `text` as a .vtu. Arrays may view the text (zero copy), so a copy of it is kept
/// for the rest of the test program.
inline mesh::Mesh read_text(const std::string& text) {
  static std::deque<std::string> kept;
  kept.push_back(text);
  return read_vtu_buffer(buffer_of(kept.back()));
}

/// Expects reading `text` to throw strata::Error whose what() names the file and a
/// position (a line or a byte offset) and contains `needle`.
inline void expect_read_error(const std::string& text, const std::string& needle) {
  try {
    read_text(text);
    ADD_FAILURE() << "no error; expected one containing '" << needle << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("t.vtu:", 0), 0u) << what;
    EXPECT_TRUE(e.where() && (e.where()->byte || e.where()->line)) << what;
    EXPECT_NE(what.find(needle), std::string::npos) << what;
  }
}

/// A small ascii .vtu with the given arrays' text.
inline std::string ascii_vtu(int points, int cells, const std::string& xyz, const std::string& connectivity,
                             const std::string& offsets, const std::string& types,
                             const std::string& point_type = "Float32") {
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "<UnstructuredGrid>\n"
         "<Piece NumberOfPoints=\"" +
         std::to_string(points) + "\" NumberOfCells=\"" + std::to_string(cells) +
         "\">\n"
         "<Points>\n<DataArray type=\"" +
         point_type + "\" NumberOfComponents=\"3\" format=\"ascii\">\n" + xyz +
         "\n</DataArray>\n</Points>\n"
         "<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" +
         connectivity +
         "\n</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" +
         offsets +
         "\n</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n" +
         types +
         "\n</DataArray>\n"
         "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

/// The unit tetrahedron as ascii: 4 points, one cell.
inline std::string ascii_tet() { return ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10"); }

template <class T>
std::vector<std::byte> bytes_of(const std::vector<T>& values, bool big_endian = false) {
  std::vector<std::byte> out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  if (big_endian)
    for (std::size_t i = 0; i < values.size(); ++i)
      std::reverse(out.begin() + i * sizeof(T), out.begin() + (i + 1) * sizeof(T));
  return out;
}

/// An uncompressed binary payload: the byte count as a header word, then the values.
template <class T>
std::vector<std::byte> payload(const std::vector<T>& values, bool header64 = false, bool big_endian = false) {
  std::vector<std::byte> out =
      header64
          ? bytes_of(std::vector<std::uint64_t>{values.size() * sizeof(T)}, big_endian)
          : bytes_of(std::vector<std::uint32_t>{static_cast<std::uint32_t>(values.size() * sizeof(T))}, big_endian);
  const auto data = bytes_of(values, big_endian);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

/// One array of a hand-made appended-raw file.
struct RawArray {
  std::string section;  ///< "Points", "Cells", "PointData", "CellData" or "FieldData"
  std::string name;
  std::string type;
  std::vector<std::byte> payload;  ///< exactly what goes into the appended section
  int components = 1;
  std::string attributes = {};  ///< extra attributes, e.g. NumberOfTuples="2"
};

/// A .vtu with one piece whose arrays are all appended raw.
inline std::string appended_vtu(
    const std::vector<RawArray>& arrays, const std::string& counts,
    const std::string& file_attributes = "byte_order=\"LittleEndian\" header_type=\"UInt32\"") {
  std::string data;
  auto section = [&](const std::string& name) {
    std::string xml = "<" + name + ">\n";
    for (const auto& a : arrays) {
      if (a.section != name) continue;
      xml += "<DataArray type=\"" + a.type + "\" Name=\"" + a.name + "\" NumberOfComponents=\"" +
             std::to_string(a.components) + "\" format=\"appended\" offset=\"" + std::to_string(data.size()) + "\" " +
             a.attributes + "/>\n";
      data.append(reinterpret_cast<const char*>(a.payload.data()), a.payload.size());
    }
    return xml + "</" + name + ">\n";
  };
  std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" " + file_attributes +
                    ">\n<UnstructuredGrid>\n";
  xml += section("FieldData");
  xml += "<Piece " + counts + ">\n";
  xml += section("PointData") + section("CellData") + section("Points") + section("Cells");
  xml += "</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_";
  return xml + data + "\n</AppendedData>\n</VTKFile>\n";
}

/// The unit tetrahedron's arrays for appended_vtu (UInt32 headers, Int64 ids).
inline std::vector<RawArray> tet_arrays() {
  return {{"Points", "Points", "Float32", payload(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}), 3},
          {"Cells", "connectivity", "Int64", payload(std::vector<std::int64_t>{0, 1, 2, 3})},
          {"Cells", "offsets", "Int64", payload(std::vector<std::int64_t>{4})},
          {"Cells", "types", "UInt8", payload(std::vector<std::uint8_t>{10})}};
}
inline const char* kTetCounts = "NumberOfPoints=\"4\" NumberOfCells=\"1\"";

/// Every cell as its shape and point ids.
inline std::vector<std::pair<int, std::vector<std::int64_t>>> cells_of(const mesh::Mesh& m) {
  std::vector<std::pair<int, std::vector<std::int64_t>>> out;
  visit_cells(m, [&](const auto& source) {
    mesh::CellIds ids;
    for (std::size_t i = 0; i < source.cell_count(); ++i) {
      source.get(i, ids);
      out.emplace_back(static_cast<int>(ids.shape),
                       std::vector<std::int64_t>(ids.ids.begin(), ids.ids.begin() + ids.count));
    }
  });
  return out;
}

inline std::vector<std::array<double, 3>> points_of(const mesh::Mesh& m) {
  std::vector<std::array<double, 3>> out;
  visit_cells(m, [&](const auto& source) {
    for (std::size_t i = 0; i < source.point_count(); ++i) {
      const Vec3d p = source.point(static_cast<std::int64_t>(i));
      out.push_back({p.x, p.y, p.z});
    }
  });
  return out;
}

/// All values of an array as doubles, tuple by tuple.
inline std::vector<double> values_of(const DataArray& a) {
  std::vector<double> out;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < a.components(); ++c) out.push_back(a.as_double(i, c));
  return out;
}

}  // namespace strata::io::testing
