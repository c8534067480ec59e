// ExodusFile: an open Exodus II file (read only, 64-bit integers and doubles throughout) and
// the checks every library call goes through. Internal to the Exodus reader; only compiled
// when strata is built with Exodus support.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <exodusII.h>

#include "core/error.hpp"

namespace strata::io::exodus {

class ExodusFile {
 public:
  /// Opens `path`, silencing the library's own messages on stderr; throws strata::Error
  /// when the file is not an Exodus file the library can read.
  explicit ExodusFile(std::string path);
  ~ExodusFile();
  ExodusFile(const ExodusFile&) = delete;
  ExodusFile& operator=(const ExodusFile&) = delete;

  int id() const { return id_; }
  const std::string& path() const { return path_; }
  /// Size of the file in bytes (bounds what a corrupt header may ask to allocate).
  std::uint64_t size() const { return size_; }

  /// Throws "<path>: <what>: <library message>" when `status` is negative (an error).
  void check(int status, const std::string& what) const;
  /// ex_inquire_int, checked.
  std::int64_t inquire(int what, const char* label) const;
  /// Longest name the file stores (variable and block names), at least 32.
  int name_length() const { return name_length_; }
  /// Names of the `count` variables (or blocks...) of `type`, via `get(names)`.
  std::vector<std::string> variable_names(ex_entity_type type, int count) const;
  /// Throws when `count` values of `bytes_each` cannot be in a file of this size (a corrupt
  /// header naming billions of entries); netCDF-4 files may compress, hence the slack.
  void check_count(std::int64_t count, std::int64_t bytes_each, const std::string& what) const;

 private:
  std::string path_;
  int id_ = -1;
  std::uint64_t size_ = 0;
  bool compressed_ = false;
  int name_length_ = 32;
};

}  // namespace strata::io::exodus
