// FileBuffer: a whole input file in memory, shared by the arrays that view into it.
//
// Readers parse from a byte span plus a name for messages, so the same code reads files,
// in-memory buffers and fuzzer inputs. Arrays read from a file may stay views into the
// buffer (zero copy); they hold it alive through the shared pointer.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace strata::io {

class FileBuffer {
 public:
  /// Reads `path` whole; throws strata::Error naming the file when it cannot.
  static std::shared_ptr<const FileBuffer> read(const std::string& path);
  /// Wraps memory the caller keeps alive for as long as the buffer (and what views it) lives.
  static std::shared_ptr<const FileBuffer> external(std::span<const std::byte> bytes, std::string name);

  std::span<const std::byte> bytes() const { return {data_, size_}; }
  std::string_view text() const { return {reinterpret_cast<const char*>(data_), size_}; }
  const std::string& name() const { return name_; }
  std::size_t size() const { return size_; }

  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer();

 private:
  FileBuffer() = default;
  const std::byte* data_ = nullptr;
  std::size_t size_ = 0;
  std::string name_;
  void* mapping_ = nullptr;  // mmap'ed region, unmapped on destruction
};

}  // namespace strata::io
