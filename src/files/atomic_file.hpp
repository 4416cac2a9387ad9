// Writes a whole file so that readers never see half of it: to a temporary
// name beside it, flushed, then renamed over the target. AtomicFileWriter
// streams the content through a small buffer, so a large output (contacts
// or a VTU of a million spheres) is never held in memory whole.
#pragma once

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <iterator>
#include <string_view>
#include <utility>

namespace finepack {

class AtomicFileWriter {
 public:
  // Creates `file`.tmp; throws std::runtime_error naming the file.
  explicit AtomicFileWriter(std::filesystem::path file);
  // Without commit() (an exception on the way), the temporary is removed
  // and the target is left as it was.
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void write(std::string_view text);
  template <class... Args>
  void print(fmt::format_string<Args...> format, Args&&... args) {
    if (buffer_.size() > kFlushBytes - kLineRoom) flush();
    fmt::format_to(std::back_inserter(buffer_), format, std::forward<Args>(args)...);
  }
  // Replaces bytes already written at `offset` (a header whose sizes and
  // checksum are known only at the end).
  void overwrite_at(std::uint64_t offset, std::string_view bytes);
  // Writes what is buffered, syncs it to disk and renames it onto the
  // target. Throws std::runtime_error naming the file (disk full...).
  void commit();

 private:
  // The buffer is reserved once and never grows (a growing buffer holds its
  // old and new storage at once, 3 MB at a checkpoint): writes that would
  // overflow it flush first, and print() leaves room for a line.
  static constexpr std::size_t kFlushBytes = 1 << 20;
  static constexpr std::size_t kLineRoom = 1 << 16;
  void flush();
  void write_at(std::uint64_t offset, const char* data, std::size_t size);
  [[noreturn]] void fail(const char* what);

  std::filesystem::path file_, tmp_;
  int fd_ = -1;
  std::uint64_t end_ = 0;  // bytes written to the file so far
  fmt::memory_buffer buffer_;
};

// The whole content at once.
void write_file_atomically(const std::filesystem::path& file, std::string_view content);

}  // namespace finepack
