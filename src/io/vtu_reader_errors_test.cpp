// Bad input for the .vtu reader: each case must give one strata::Error that names the file
// and a position, never a crash, a hang or a huge allocation.
#include <gtest/gtest.h>

#include <cstring>

#include "io/vtk_compression.hpp"
#include "io/vtu_reader.hpp"
#include "io/vtu_test_support.hpp"
#include "io/vtu_writer.hpp"

namespace strata::io {
namespace vtu_reader_errors_test {

using namespace testing;

std::string appended_tet(bool compress = false) {
  VtuWriteOptions options;
  options.compress = compress;
  return vtu_to_string(read_text(ascii_tet()), options);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(VtuReaderErrors, TruncatedAppendedData) {
  const std::string file = appended_tet();
  expect_read_error(file.substr(0, file.size() - 60), "truncated");
}

TEST(VtuReaderErrors, TruncatedInsideAnArray) {
  // The closing tags survive but the last bytes do not: all of types (9 bytes) and the end
  // of offsets (12 bytes: the tetrahedron's ids are read back as Int32).
  const std::string file = appended_tet();
  const std::string tail = "\n  </AppendedData>\n</VTKFile>\n";
  expect_read_error(file.substr(0, file.size() - tail.size() - 11) + tail, "remain");
}

TEST(VtuReaderErrors, TruncatedXml) {
  const std::string file = ascii_tet();
  expect_read_error(file.substr(0, file.size() / 2), "XML parse error");
}

TEST(VtuReaderErrors, EmptyFile) { expect_read_error("", "not a VTK XML file"); }

TEST(VtuReaderErrors, WrongMagic) {
  expect_read_error("# vtk DataFile Version 3.0\nlegacy\nASCII\n", "not a VTK XML file");
}

TEST(VtuReaderErrors, NotAVtkFileElement) {
  expect_read_error("<?xml version=\"1.0\"?>\n<svg width=\"1\"></svg>\n", "root element is <svg>");
}

TEST(VtuReaderErrors, WrongTypeAttribute) {
  expect_read_error(replaced(ascii_tet(), "type=\"UnstructuredGrid\"", "type=\"PolyData\""), "'PolyData' file");
}

TEST(VtuReaderErrors, MissingPiece) {
  expect_read_error("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>", "no <Piece>");
}

TEST(VtuReaderErrors, DecreasingOffsets) {
  const std::string file = ascii_vtu(5, 3, "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1", "0 1 2 3 1 2 4", "4 2 7", "10 5 3");
  expect_read_error(file, "cell 1 ends at offset 2");
}

TEST(VtuReaderErrors, OffsetsBeyondConnectivity) {
  // The last offset says 7 ids but the connectivity holds 4.
  expect_read_error(ascii_vtu(5, 2, "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1", "0 1 2 3", "4 7", "10 5"), "7 tuples");
}

TEST(VtuReaderErrors, OffsetsDisagreeWithShape) {
  expect_read_error(ascii_vtu(5, 2, "0 0 0 1 0 0 0 1 0 0 0 1 1 1 1", "0 1 2 3 1 2 4", "3 7", "10 5"),
                    "has 3 vertices, expected 4");
}

TEST(VtuReaderErrors, PointIdOutOfRange) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 4", "4", "10"), "refers to point 4");
}

TEST(VtuReaderErrors, NegativePointId) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 -1 2 3", "4", "10"), "refers to point -1");
}

TEST(VtuReaderErrors, UnknownCellType) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "7"),
                    "unknown or unsupported cell type 7");
}

TEST(VtuReaderErrors, CellTypeBeyondAByte) {
  std::string file = ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "266");
  expect_read_error(replaced(file, "type=\"UInt8\" Name=\"types\"", "type=\"Int32\" Name=\"types\""), "cell type 0");
}

TEST(VtuReaderErrors, NanCoordinate) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 nan 0 0 0 1", "0 1 2 3", "4", "10"), "point 2 has a coordinate");
}

TEST(VtuReaderErrors, AbsurdCellCountAscii) {
  expect_read_error(ascii_vtu(4, 1000000000, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "10"), "cannot fit");
}

TEST(VtuReaderErrors, AbsurdCellCountAppended) {
  const std::string file = replaced(appended_tet(), "NumberOfCells=\"1\"", "NumberOfCells=\"1000000000000000\"");
  expect_read_error(file, "need 4000000000000000");
}

TEST(VtuReaderErrors, AbsurdPointCountOverflows) {
  const std::string file = replaced(appended_tet(), "NumberOfPoints=\"4\"", "NumberOfPoints=\"18446744073709551615\"");
  expect_read_error(file, "absurdly many");
}

TEST(VtuReaderErrors, HeaderByteCountDisagrees) {
  std::vector<RawArray> arrays = tet_arrays();
  arrays[0].payload[0] = std::byte{44};  // 44 bytes is not 4 points x 3 x 4
  expect_read_error(appended_vtu(arrays, kTetCounts), "the data holds 44 bytes");
}

TEST(VtuReaderErrors, AppendedOffsetPastTheEnd) {
  std::string file = appended_vtu(tet_arrays(), kTetCounts);
  expect_read_error(replaced(file, "offset=\"0\"", "offset=\"99999\""), "past the end of the appended data");
}

TEST(VtuReaderErrors, MissingUnderscore) {
  std::string file = appended_vtu(tet_arrays(), kTetCounts);
  expect_read_error(replaced(file, "<AppendedData encoding=\"raw\">\n_", "<AppendedData encoding=\"raw\">\nX"),
                    "expected '_'");
}

// A compressed Float32 points array whose block header words are given.
std::string compressed_points(const std::vector<std::uint32_t>& header, const std::vector<std::byte>& blocks) {
  std::vector<RawArray> arrays = tet_arrays();
  const auto raw = bytes_of(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  auto good = compress_vtk_blocks(raw, false);
  // Every other array stays valid: compress them properly.
  for (auto& a : arrays) {
    const std::vector<std::byte> data(a.payload.begin() + 4, a.payload.end());
    auto c = compress_vtk_blocks(data, false);
    a.payload = c.header;
    a.payload.insert(a.payload.end(), c.blocks.begin(), c.blocks.end());
  }
  arrays[0].payload = bytes_of(header);
  arrays[0].payload.insert(arrays[0].payload.end(), blocks.begin(), blocks.end());
  if (blocks.empty()) arrays[0].payload.insert(arrays[0].payload.end(), good.blocks.begin(), good.blocks.end());
  return appended_vtu(arrays, kTetCounts,
                      "byte_order=\"LittleEndian\" header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\"");
}

// The tet with `ids` as its Int64 connectivity, every array zlib-compressed, as VTK writes.
std::string compressed_tet(const std::vector<std::int64_t>& ids) {
  std::vector<RawArray> arrays = tet_arrays();
  arrays[1].payload = payload(ids);
  for (auto& a : arrays) {
    const std::vector<std::byte> data(a.payload.begin() + 4, a.payload.end());
    auto c = compress_vtk_blocks(data, false);
    a.payload = c.header;
    a.payload.insert(a.payload.end(), c.blocks.begin(), c.blocks.end());
  }
  return appended_vtu(arrays, kTetCounts,
                      "byte_order=\"LittleEndian\" header_type=\"UInt32\" compressor=\"vtkZLibDataCompressor\"");
}

TEST(VtuReaderErrors, CompressedInt64IdsBecomeInt32AsTheyInflateOrAreCheckedAsInt64) {
  const mesh::Mesh m = read_text(compressed_tet({0, 1, 2, 3}));
  EXPECT_EQ(std::get<mesh::UnstructuredMesh>(m.geometry()).connectivity().dtype(), DType::Int32);
  EXPECT_EQ(cells_of(m), (std::vector<std::pair<int, std::vector<std::int64_t>>>{{10, {0, 1, 2, 3}}}));
  // An id beyond Int32 is not wrapped: the block is read as Int64 again and refused as such.
  expect_read_error(compressed_tet({0, 1, 2, std::int64_t{1} << 33}), "refers to point 8589934592");
  expect_read_error(compressed_tet({0, 1, 2, -(std::int64_t{1} << 33)}), "refers to point -8589934592");
}

TEST(VtuReaderErrors, CompressedHugeBlockCount) {
  expect_read_error(compressed_points({0xFFFFFFF0u, 32768, 48, 20}, {}), "claims 4294967280 blocks");
}

TEST(VtuReaderErrors, CompressedHugeBlockSize) {
  expect_read_error(compressed_points({1, 0xFFFFFFFFu, 0, 20}, {}), "blocks of 4294967295 bytes");
}

TEST(VtuReaderErrors, CompressedImpossibleRatio) {
  // 48 bytes claimed per block is fine; 1 GiB from 20 bytes is not.
  expect_read_error(compressed_points({1, 1u << 30, 0, 20}, std::vector<std::byte>(20)), "more than zlib can");
}

TEST(VtuReaderErrors, CompressedBlockPastTheEnd) {
  expect_read_error(compressed_points({1, 32768, 48, 100000}, {}), "runs past the end");
}

TEST(VtuReaderErrors, CompressedGarbage) {
  std::vector<std::byte> junk(20, std::byte{0x5A});
  expect_read_error(compressed_points({1, 32768, 48, 20}, junk), "zlib error");
}

TEST(VtuReaderErrors, CompressedLengthDisagrees) {
  // A valid zlib stream of 48 bytes, but the header says the block holds 40 + 8 in two.
  const auto raw = bytes_of(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1});
  auto good = compress_vtk_blocks(raw, false);
  std::uint32_t size;
  std::memcpy(&size, good.header.data() + 12, 4);
  std::vector<std::byte> two = good.blocks;
  two.insert(two.end(), good.blocks.begin(), good.blocks.end());
  expect_read_error(compressed_points({2, 40, 8, size, size}, two), "compressed block 0 of 2");
}

TEST(VtuReaderErrors, ArraysSharingOneCompressedBlockBomb) {
  // 10 MiB of zeros deflate to about 10 KiB; three arrays naming the same bytes claim more
  // than a file of this size can genuinely hold.
  const std::vector<std::byte> zeros(10 << 20);
  const auto bomb = compress_vtk_blocks(zeros, false);
  std::vector<std::byte> payload = bomb.header;
  payload.insert(payload.end(), bomb.blocks.begin(), bomb.blocks.end());
  std::vector<RawArray> arrays = tet_arrays();
  for (auto& a : arrays) {  // the tetrahedron's own arrays compressed too
    const std::vector<std::byte> data(a.payload.begin() + 4, a.payload.end());
    const auto c = compress_vtk_blocks(data, false);
    a.payload = c.header;
    a.payload.insert(a.payload.end(), c.blocks.begin(), c.blocks.end());
  }
  // FieldData comes first in the appended data: the bomb at offset 0, then two empty arrays.
  arrays.push_back({"FieldData", "bomb", "UInt8", payload});
  arrays.push_back({"FieldData", "again", "UInt8", {}});
  arrays.push_back({"FieldData", "and_again", "UInt8", {}});
  std::string file = appended_vtu(arrays, kTetCounts,
                                  "byte_order=\"LittleEndian\" header_type=\"UInt32\" "
                                  "compressor=\"vtkZLibDataCompressor\"");
  const std::string after_bomb = "offset=\"" + std::to_string(payload.size()) + "\"";
  for (int k = 0; k < 2; ++k) file = replaced(file, after_bomb, "offset=\"0\"");
  expect_read_error(file, "more than the file can hold");
}

TEST(VtuReaderErrors, CompressedLastBlockLargerThanBlocks) {
  expect_read_error(compressed_points({1, 16, 48, 20}, {}), "larger than its block size");
}

TEST(VtuReaderErrors, BadBase64Character) {
  std::string file = vtu_to_string(read_text(ascii_tet()), {VtuWriteOptions::Encoding::Binary});
  const auto at = file.find("format=\"binary\">");
  const auto data = file.find_first_not_of(" \n", file.find('>', at) + 1);
  file[data + 5] = '*';
  expect_read_error(file, "invalid base64 character");
}

TEST(VtuReaderErrors, Base64EndsEarly) {
  std::string file = vtu_to_string(read_text(ascii_tet()), {VtuWriteOptions::Encoding::Binary});
  const auto at = file.find("Name=\"connectivity\"");
  const auto data = file.find_first_not_of(" \n", file.find('>', at) + 1);
  const auto end = file.find('\n', data);
  file.erase(data + 12, end - data - 12);
  expect_read_error(file, "only 10 remain");
}

TEST(VtuReaderErrors, Base64EndsInsideAGroup) {
  // "AQAAAAo=" (header 1, then type 10) without its padding character.
  std::string file =
      replaced(ascii_tet(), "Name=\"types\" format=\"ascii\">\n10", "Name=\"types\" format=\"binary\">\nAQAAAAo");
  expect_read_error(file, "base64 data ends in the middle");
}

TEST(VtuReaderErrors, AsciiNotANumber) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 x 0 0 0 1", "0 1 2 3", "4", "10"), "found 'x'");
}

TEST(VtuReaderErrors, AsciiTooManyValues) {
  expect_read_error(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1 5", "0 1 2 3", "4", "10"), "more than the expected 12");
}

TEST(VtuReaderErrors, UnknownElementType) {
  expect_read_error(replaced(ascii_tet(), "type=\"Float32\"", "type=\"Float16\""), "unknown type 'Float16'");
}

TEST(VtuReaderErrors, FloatConnectivity) {
  expect_read_error(
      replaced(ascii_tet(), "type=\"Int64\" Name=\"connectivity\"", "type=\"Float32\" Name=\"connectivity\""),
      "must be one integer per entry");
}

TEST(VtuReaderErrors, TooManyComponents) {
  expect_read_error(replaced(ascii_tet(), "NumberOfComponents=\"3\"", "NumberOfComponents=\"10\""), "10 components");
}

TEST(VtuReaderErrors, PointCountDisagreesWithValues) {
  const std::string padding(40, ' ');
  expect_read_error(ascii_vtu(6, 1, "0 0 0 1 0 0 0 1 0 0 0 1" + padding, "0 1 2 3", "4", "10"),
                    "12 values, expected 18");
}

TEST(VtuReaderErrors, BadCountAttribute) {
  expect_read_error(replaced(ascii_tet(), "NumberOfPoints=\"4\"", "NumberOfPoints=\"four\""),
                    "NumberOfPoints=\"four\"");
}

TEST(VtuReaderErrors, UnknownHeaderType) {
  expect_read_error(replaced(appended_tet(), "header_type=\"UInt64\"", "header_type=\"UInt16\""),
                    "header_type 'UInt16'");
}

TEST(VtuReaderErrors, UnknownCompressor) {
  expect_read_error(replaced(appended_tet(true), "vtkZLibDataCompressor", "vtkLZ4DataCompressor"), "not supported");
}

TEST(VtuReaderErrors, UnknownByteOrder) {
  expect_read_error(replaced(appended_tet(), "LittleEndian", "MiddleEndian"), "byte_order 'MiddleEndian'");
}

TEST(VtuReaderErrors, UnknownFormat) {
  expect_read_error(replaced(ascii_tet(), "format=\"ascii\"", "format=\"hex\""), "unknown format 'hex'");
}

TEST(VtuReaderErrors, AppendedFormatWithoutAppendedData) {
  expect_read_error(replaced(ascii_tet(), "format=\"ascii\"", "format=\"appended\" offset=\"0\""), "no <AppendedData>");
}

TEST(VtuReaderErrors, MissingCellArrays) {
  expect_read_error(replaced(ascii_tet(), "Name=\"types\"", "Name=\"kinds\""), "needs connectivity, offsets and types");
}

TEST(VtuReaderErrors, ErrorsNameTheLine) {
  try {
    read_text(ascii_vtu(4, 1, "0 0 0 1 0 0 0 1 0 0 0 1", "0 1 2 3", "4", "7"));
    FAIL();
  } catch (const Error& e) {
    ASSERT_TRUE(e.where() && e.where()->line);
    EXPECT_EQ(*e.where()->line, 17u) << e.what();  // the types <DataArray>
  }
}

}  // namespace vtu_reader_errors_test
}  // namespace strata::io
