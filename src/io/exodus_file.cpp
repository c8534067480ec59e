#if STRATA_EXODUS
#include "io/exodus_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <filesystem>
#include <fstream>

#include "io/netcdf_header.hpp"

namespace strata::io::exodus {
namespace {

std::string library_message() {
  const char* message = nullptr;
  const char* function = nullptr;
  int code = 0;
  ex_get_err(&message, &function, &code);
  std::string text = message != nullptr ? message : "";
  if (text.empty() && code != 0) text = fmt::format("error {}", code);
  return text.empty() ? "the Exodus library reported an error" : text;
}

// Sends stderr to /dev/null while it lives. The Exodus library prints "Attempting to open the
// netcdf-4 file ... with a netcdf library that does not support netcdf-4" itself when netCDF
// refuses an HDF5 file (a corrupt one, here), whatever ex_opts says; the reason reaches the
// user in the strata::Error instead. Process-wide for the length of one ex_open call, so only
// used for HDF5 files.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = dup(STDERR_FILENO);
    const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) dup2(null, STDERR_FILENO);
    if (null >= 0) close(null);
  }
  ~QuietStderr() {
    std::fflush(stderr);
    if (saved_ >= 0) {
      dup2(saved_, STDERR_FILENO);
      close(saved_);
    }
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

}  // namespace

ExodusFile::ExodusFile(std::string path) : path_(std::move(path)) {
  ex_opts(0);  // no messages on stderr, no abort: every status is checked here
  std::error_code error;
  size_ = std::filesystem::file_size(path_, error);
  if (error) fail("{}: cannot open: {}", path_, error.message());
  if (size_ < 4) fail("{}: not an Exodus II file: {} bytes, too short for a netCDF header", path_, size_);
  {
    // The header is checked before netCDF parses it (see netcdf_header.hpp); it is at most a
    // few hundred KiB for any real file, so reading up to 64 MiB of it bounds the cost.
    std::vector<std::uint8_t> head(static_cast<std::size_t>(std::min<std::uint64_t>(size_, 64u << 20)));
    std::ifstream in(path_, std::ios::binary);
    if (!in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size())))
      fail("{}: cannot read the file", path_);
    compressed_ = head[0] != 'C';  // HDF5 (netCDF-4)
    check_netcdf_header(head, size_, path_);
  }
  int cpu_word_size = 8, io_word_size = 0;
  float version = 0;
  {
    std::optional<QuietStderr> quiet;
    if (compressed_) quiet.emplace();
    id_ = ex_open(path_.c_str(), EX_READ, &cpu_word_size, &io_word_size, &version);
  }
  if (id_ < 0) fail("{}: not a readable Exodus II file: {}", path_, library_message());
  ex_set_int64_status(id_, EX_ALL_INT64_API);
  const std::int64_t used = ex_inquire_int(id_, EX_INQ_DB_MAX_USED_NAME_LENGTH);
  if (used > 32 && used <= 1024) {
    name_length_ = static_cast<int>(used);
    ex_set_max_name_length(id_, name_length_);
  }
}

ExodusFile::~ExodusFile() {
  if (id_ >= 0) ex_close(id_);
}

void ExodusFile::check(int status, const std::string& what) const {
  if (status < 0) fail("{}: {}: {}", path_, what, library_message());
}

std::int64_t ExodusFile::inquire(int what, const char* label) const {
  const std::int64_t value = ex_inquire_int(id_, what);
  if (value < 0) fail("{}: reading {}: {}", path_, label, library_message());
  return value;
}

std::vector<std::string> ExodusFile::variable_names(ex_entity_type type, int count) const {
  std::vector<std::vector<char>> buffers(static_cast<std::size_t>(count),
                                         std::vector<char>(static_cast<std::size_t>(name_length_) + 1, '\0'));
  std::vector<char*> pointers;
  for (auto& buffer : buffers) pointers.push_back(buffer.data());
  check(ex_get_variable_names(id_, type, count, pointers.data()), "reading variable names");
  std::vector<std::string> names;
  for (auto& buffer : buffers) {
    std::string name(buffer.data());
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (name.empty()) name = fmt::format("variable_{}", names.size() + 1);
    names.push_back(std::move(name));
  }
  return names;
}

void ExodusFile::check_count(std::int64_t count, std::int64_t bytes_each, const std::string& what) const {
  // A classic netCDF file stores every value; an HDF5 one may compress (sequential ids and
  // constant fields compress far), so it is only held to a loose bound.
  const double limit = static_cast<double>(size_) / static_cast<double>(bytes_each) * (compressed_ ? 4096.0 : 1.0);
  if (count < 0 || static_cast<double>(count) > limit)
    fail("{}: {} claims {} values, more than a file of {} bytes can hold (truncated or corrupt)", path_, what, count,
         size_);
}

}  // namespace strata::io::exodus
#endif
