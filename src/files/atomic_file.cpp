#include "files/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

namespace finepack {

AtomicFileWriter::AtomicFileWriter(std::filesystem::path file)
    : file_(std::move(file)), tmp_(file_.string() + ".tmp") {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd_ < 0) fail("create");
  buffer_.reserve(kFlushBytes);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ >= 0) {
    ::close(fd_);
    std::error_code ignored;
    std::filesystem::remove(tmp_, ignored);
  }
}

void AtomicFileWriter::fail(const char* what) {
  const std::string reason = std::strerror(errno);
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  std::error_code ignored;
  std::filesystem::remove(tmp_, ignored);
  throw std::runtime_error("cannot " + std::string(what) + " " + file_.string() + ": " + reason);
}

void AtomicFileWriter::write_at(std::uint64_t offset, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t w = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(offset + done));
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write");
    }
    done += static_cast<std::size_t>(w);
  }
}

void AtomicFileWriter::write(std::string_view text) {
  if (buffer_.size() + text.size() > kFlushBytes) flush();
  if (text.size() < kFlushBytes) {
    buffer_.append(text.data(), text.data() + text.size());
    return;
  }
  // A large piece goes straight to the file, not through a copy.
  write_at(end_, text.data(), text.size());
  end_ += text.size();
}

void AtomicFileWriter::flush() {
  write_at(end_, buffer_.data(), buffer_.size());
  end_ += buffer_.size();
  buffer_.clear();
}

void AtomicFileWriter::overwrite_at(std::uint64_t offset, std::string_view bytes) {
  flush();
  write_at(offset, bytes.data(), bytes.size());
}

void AtomicFileWriter::commit() {
  flush();
  if (::fsync(fd_) != 0) fail("flush");
  const int fd = fd_;
  fd_ = -1;  // closed below, whatever close() says
  if (::close(fd) != 0) fail("close");
  if (std::rename(tmp_.c_str(), file_.c_str()) != 0) fail("rename onto");
}

void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
  AtomicFileWriter out(file);
  out.write(content);
  out.commit();
}

}  // namespace finepack
