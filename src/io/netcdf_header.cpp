#include "io/netcdf_header.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include "core/error.hpp"

namespace strata::io {
namespace {

// The classic format (netCDF's "File Format Specification"): big-endian, 4-byte aligned.
//   header   = magic numrecs dim_list gatt_list var_list
//   dim      = name length                  attr = name type count values(padded)
//   var      = name ndims dimid... vatt_list type vsize begin
// Counts are 4 bytes, 8 in CDF-5; offsets 4 bytes in CDF-1, 8 in CDF-2 and CDF-5.
class HeaderCursor {
 public:
  HeaderCursor(std::span<const std::uint8_t> bytes, int version, const std::string& path)
      : bytes_(bytes), version_(version), path_(path) {}

  std::uint64_t u32(const char* what) { return read(4, what); }
  std::uint64_t count(const char* what) { return read(version_ == 5 ? 8 : 4, what); }
  std::uint64_t offset(const char* what) { return read(version_ == 1 ? 4 : 8, what); }
  void skip(std::uint64_t bytes, const char* what) {
    const std::uint64_t padded = (bytes + 3) / 4 * 4;
    if (padded > bytes_.size() - at_) fail_here(what, bytes);
    at_ += static_cast<std::size_t>(padded);
  }
  std::size_t at() const { return at_; }
  [[noreturn]] void fail_here(const char* what, std::uint64_t value) const {
    fail("{}: corrupt or truncated netCDF header at byte {}: {} ({}) does not fit in the file", path_, at_, what, value);
  }

 private:
  std::uint64_t read(int size, const char* what) {
    if (static_cast<std::size_t>(size) > bytes_.size() - at_)
      fail("{}: netCDF header ends early at byte {} (reading {}): the file is truncated", path_, at_, what);
    std::uint64_t value = 0;
    for (int k = 0; k < size; ++k) value = value << 8 | bytes_[at_++];
    return value;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  int version_;
  const std::string& path_;
};

int type_size(std::uint64_t type) {
  switch (type) {
    case 1: case 2: case 7: return 1;   // byte, char, ubyte
    case 3: case 8: return 2;           // short, ushort
    case 4: case 5: case 9: return 4;   // int, float, uint
    case 6: case 10: case 11: return 8; // double, int64, uint64
    default: return 0;
  }
}

void skip_name(HeaderCursor& in) {
  const std::uint64_t length = in.count("a name's length");
  in.skip(length, "a name");
}

void skip_attributes(HeaderCursor& in) {
  const std::uint64_t tag = in.u32("an attribute list's tag");
  const std::uint64_t count = in.count("an attribute count");
  if (tag == 0 && count == 0) return;
  if (tag != 0x0C) in.fail_here("an attribute list's tag", tag);
  for (std::uint64_t a = 0; a < count; ++a) {
    skip_name(in);
    const std::uint64_t type = in.u32("an attribute's type");
    const int size = type_size(type);
    if (size == 0) in.fail_here("an attribute's type", type);
    const std::uint64_t values = in.count("an attribute's length");
    if (values > (std::uint64_t{1} << 40)) in.fail_here("an attribute's length", values);
    in.skip(values * static_cast<std::uint64_t>(size), "an attribute's values");
  }
}

// HDF5 (netCDF-4 files): the superblock at byte 0 records where the file ends; a file shorter
// than that was cut. (HDF5 checks the rest; the Exodus library prints its own complaint about
// a file it cannot open as netCDF-4 on stderr, whatever ex_opts says, so this is caught first.)
void check_hdf5_superblock(std::span<const std::uint8_t> header, std::uint64_t file_size, const std::string& path) {
  if (header.size() < 12) fail("{}: truncated HDF5 file: {} bytes", path, file_size);
  const int version = header[8];
  std::size_t at = 0;
  int offset_size = 0;
  if (version == 0 || version == 1) {
    if (header.size() < 16) fail("{}: truncated HDF5 file: {} bytes", path, file_size);
    offset_size = header[13];
    at = 24 + (version == 1 ? 4 : 0);
    at += 2 * static_cast<std::size_t>(offset_size);  // base address, free-space address
  } else if (version == 2 || version == 3) {
    offset_size = header[9];
    at = 12 + 2 * static_cast<std::size_t>(offset_size);  // base address, superblock extension address
  } else {
    return;  // a later superblock: HDF5's to judge
  }
  if (offset_size != 2 && offset_size != 4 && offset_size != 8) fail("{}: corrupt HDF5 superblock (offsets of {} bytes)", path, offset_size);
  if (header.size() < at + static_cast<std::size_t>(offset_size)) fail("{}: truncated HDF5 file: {} bytes", path, file_size);
  std::uint64_t end = 0;
  for (int k = offset_size - 1; k >= 0; --k) end = end << 8 | header[at + static_cast<std::size_t>(k)];  // little-endian
  if (end > file_size && end != ~std::uint64_t{0})
    fail("{}: truncated HDF5 (netCDF-4) file: its superblock says it ends at byte {}, the file has {}", path, end,
         file_size);
}

}  // namespace

void check_netcdf_header(std::span<const std::uint8_t> header, std::uint64_t file_size, const std::string& path) {
  constexpr char kHdf5[] = "\x89HDF\r\n\x1a\n";
  if (header.size() >= 4 && std::memcmp(header.data(), kHdf5, std::min<std::size_t>(header.size(), 8)) == 0)
    return check_hdf5_superblock(header, file_size, path);
  if (header.size() < 4 || std::memcmp(header.data(), "CDF", 3) != 0) return;
  const int version = header[3];
  if (version != 1 && version != 2 && version != 5) fail("{}: unknown netCDF version {}", path, version);
  HeaderCursor in(header, version, path);
  in.skip(4, "the magic number");
  const std::uint64_t records = in.count("the record count");
  const bool streaming = records == (version == 5 ? ~std::uint64_t{0} : 0xFFFFFFFFu);

  // Dimensions: their lengths (0 is the record dimension).
  std::vector<std::uint64_t> dimensions;
  {
    const std::uint64_t tag = in.u32("the dimension list's tag");
    const std::uint64_t count = in.count("the dimension count");
    if (tag != 0 || count != 0) {
      if (tag != 0x0A) in.fail_here("the dimension list's tag", tag);
      if (count > header.size() / 8) in.fail_here("the dimension count", count);
      for (std::uint64_t d = 0; d < count; ++d) {
        skip_name(in);
        dimensions.push_back(in.count("a dimension's length"));
      }
    }
  }
  skip_attributes(in);

  // Variables: each one's data must lie in the file.
  struct Variable {
    bool record;
    std::uint64_t size, begin;
  };
  std::vector<Variable> variables;
  const std::uint64_t tag = in.u32("the variable list's tag");
  const std::uint64_t count = in.count("the variable count");
  if (tag != 0 || count != 0) {
    if (tag != 0x0B) in.fail_here("the variable list's tag", tag);
    if (count > header.size() / 8) in.fail_here("the variable count", count);
    for (std::uint64_t v = 0; v < count; ++v) {
      skip_name(in);
      const std::uint64_t rank = in.count("a variable's dimension count");
      if (rank > 1024) in.fail_here("a variable's dimension count", rank);
      bool record = false;
      for (std::uint64_t k = 0; k < rank; ++k) {
        const std::uint64_t id = in.count("a variable's dimension id");
        if (id >= dimensions.size()) in.fail_here("a variable's dimension id", id);
        if (k == 0 && dimensions[static_cast<std::size_t>(id)] == 0) record = true;
      }
      skip_attributes(in);
      const std::uint64_t type = in.u32("a variable's type");
      if (type_size(type) == 0) in.fail_here("a variable's type", type);
      const std::uint64_t size = version == 5 ? in.count("a variable's size") : in.u32("a variable's size");
      const std::uint64_t begin = in.offset("a variable's offset");
      variables.push_back({record, size, begin});
    }
  }
  const std::uint64_t header_end = static_cast<std::uint64_t>(in.at());
  std::uint64_t record_size = 0;
  for (const Variable& v : variables) record_size += v.record ? v.size : 0;
  for (std::size_t v = 0; v < variables.size(); ++v) {
    const Variable& var = variables[v];
    if (var.size == 0xFFFFFFFFu) continue;  // (a CDF-2 variable over 4 GiB: its size is not stored)
    std::uint64_t end = var.begin + var.size;
    if (var.record) end = streaming || records == 0 ? var.begin : var.begin + (records - 1) * record_size + var.size;
    if (var.begin < header_end || end > file_size)
      fail("{}: truncated or corrupt netCDF file: variable {} (of {}) spans bytes {}..{}, the file has {}", path, v + 1,
           variables.size(), var.begin, end, file_size);
  }
}

}  // namespace strata::io
