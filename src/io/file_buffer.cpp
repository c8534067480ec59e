#include "io/file_buffer.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace strata::io {

std::shared_ptr<const FileBuffer> FileBuffer::read(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
  struct stat info {};
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode)) {
    ::close(fd);
    fail("{}: not a regular file", path);
  }
  std::shared_ptr<FileBuffer> buffer(new FileBuffer());
  buffer->name_ = path;
  buffer->size_ = static_cast<std::size_t>(info.st_size);
  if (buffer->size_ > 0) {
    // A private read-only mapping: pages come from the page cache without a copy.
    void* map = ::mmap(nullptr, buffer->size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (map == MAP_FAILED) {
      ::close(fd);
      fail("{}: cannot map: {}", path, std::strerror(errno));
    }
    buffer->mapping_ = map;
    buffer->data_ = static_cast<const std::byte*>(map);
  }
  ::close(fd);
  return buffer;
}

std::shared_ptr<const FileBuffer> FileBuffer::external(std::span<const std::byte> bytes, std::string name) {
  std::shared_ptr<FileBuffer> buffer(new FileBuffer());
  buffer->data_ = bytes.data();
  buffer->size_ = bytes.size();
  buffer->name_ = std::move(name);
  return buffer;
}

FileBuffer::~FileBuffer() {
  if (mapping_) ::munmap(mapping_, size_);
}

}  // namespace strata::io
