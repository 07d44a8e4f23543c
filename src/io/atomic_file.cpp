#include "hexcmap/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace hexcmap::io {
namespace {

constexpr std::size_t buffer_capacity = std::size_t{1} << 20;

}  // namespace

Atomic_file::Atomic_file(std::string target) : target_(std::move(target)) {
  // O_EXCL on a fresh name instead of mkstemp: mkstemp's mode 0600 would
  // survive the rename, while 0666 lets the umask decide as for any new file.
  static std::atomic<unsigned long> counter{0};
  int err = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_ = target_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) {
      buffer_.reserve(buffer_capacity);
      return;
    }
    err = errno;
    if (err != EEXIST) break;
  }
  temp_.clear();
  throw std::runtime_error("cannot write '" + target_ +
                           "': cannot create a temporary file beside it: " + std::strerror(err));
}

Atomic_file::~Atomic_file() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void Atomic_file::fail(const char* what) const {
  throw std::runtime_error("cannot write '" + target_ + "': " + what + ": " +
                           std::strerror(errno));
}

void Atomic_file::flush() {
  const char* p = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write failed");
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void Atomic_file::write(std::string_view bytes) {
  if (fd_ < 0) throw std::logic_error("Atomic_file::write after commit");
  buffer_.append(bytes);
  if (buffer_.size() >= buffer_capacity) flush();
}

void Atomic_file::commit() {
  if (fd_ < 0) throw std::logic_error("Atomic_file::commit called twice");
  flush();
  // fsync before rename: otherwise a crash can leave the new name pointing at
  // a file whose data never reached the disk.
  if (::fsync(fd_) != 0) fail("fsync failed");
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("close failed");
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec)
    throw std::runtime_error("cannot write '" + target_ + "': cannot rename the temporary file '" +
                             temp_ + "' onto it: " + ec.message());
  committed_ = true;
}

}  // namespace hexcmap::io
