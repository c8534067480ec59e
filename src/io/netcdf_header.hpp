// A check of a classic netCDF file's header (CDF-1, CDF-2 and CDF-5, the containers of most
// Exodus files) before the netCDF library parses it: every count must fit in the file and
// every variable's data must lie inside it. netCDF trusts the counts (a corrupt one makes it
// allocate and clear gigabytes) and reads a truncated file's missing data as fill values; this
// turns both into one strata::Error naming the file and the byte.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace strata::io {

/// Throws strata::Error when `header` (the file's first bytes: all of it, or enough for the
/// header) is not a consistent classic netCDF header for a file of `file_size` bytes.
/// For an HDF5 (netCDF-4) file only the superblock's end-of-file address is checked, which
/// catches truncation; other content passes.
void check_netcdf_header(std::span<const std::uint8_t> header, std::uint64_t file_size, const std::string& path);

}  // namespace strata::io
