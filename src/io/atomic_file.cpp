#include "hexcmap/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "hexcmap/io/output_path.h"

namespace hexcmap::io {
namespace {

constexpr std::size_t buffer_capacity = std::size_t{1} << 20;

// ---- temporaries removed on a signal ------------------------------------------
// A fixed table, so that the handler touches no allocator and no lock: a slot
// is claimed with an atomic flag, its path written, then published.
struct Temp_slot {
  std::atomic<int> state{0};  // 0 free, 1 being written, 2 live
  std::array<char, 4096> path{};
};
std::array<Temp_slot, 32> live_temporaries;

int register_temporary(const std::string& path) {
  if (path.size() >= std::tuple_size_v<decltype(Temp_slot::path)>) return -1;
  for (int i = 0; i < static_cast<int>(live_temporaries.size()); ++i) {
    int expected = 0;
    Temp_slot& s = live_temporaries[i];
    if (!s.state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(s.path.data(), path.c_str(), path.size() + 1);
    s.state.store(2, std::memory_order_release);
    return i;
  }
  return -1;  // more than 32 files open at once: not removed on a signal
}

void unregister_temporary(int slot) {
  if (slot >= 0) live_temporaries[slot].state.store(0, std::memory_order_release);
}

extern "C" void remove_temporaries_and_reraise(int sig) {
  for (Temp_slot& s : live_temporaries)
    if (s.state.load(std::memory_order_acquire) == 2) ::unlink(s.path.data());
  // SA_RESETHAND restored the default action: the process ends by the signal.
  ::raise(sig);
}

}  // namespace

void remove_temporaries_on_signals() {
  for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;  // nohup keeps SIGHUP ignored
    struct sigaction act {};
    act.sa_handler = remove_temporaries_and_reraise;
    ::sigemptyset(&act.sa_mask);
    act.sa_flags = SA_RESETHAND;
    ::sigaction(sig, &act, nullptr);
  }
}

Atomic_file::Atomic_file(std::string target) : target_(std::move(target)), written_(io::written_path(target_)) {
  // O_EXCL on a fresh name instead of mkstemp: mkstemp's mode 0600 would
  // survive the rename, while 0666 lets the umask decide as for any new file.
  static std::atomic<unsigned long> counter{0};
  int err = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    temp_ = written_ + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    slot_ = register_temporary(temp_);
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ >= 0) break;
    err = errno;
    unregister_temporary(slot_);
    slot_ = -1;
    if (err != EEXIST) break;
  }
  if (fd_ < 0) {
    temp_.clear();
    throw Output_error("cannot write '" + target_ +
                             "': cannot create a temporary file beside it: " + std::strerror(err));
  }
  // A file that is replaced keeps its permissions (and, for root, its owner).
  struct stat old {};
  if (::stat(written_.c_str(), &old) == 0 && S_ISREG(old.st_mode)) {
    // Best effort: a file we may replace but not chown keeps our owner.
    if (::geteuid() == 0 && ::fchown(fd_, old.st_uid, old.st_gid) != 0) errno = 0;
    if (::fchmod(fd_, old.st_mode & 07777) != 0) errno = 0;
  }
  buffer_.reserve(buffer_capacity);
}

Atomic_file::~Atomic_file() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
  unregister_temporary(slot_);
}

void Atomic_file::fail(const char* what) const {
  throw Output_error("cannot write '" + target_ + "': " + what + ": " +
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
  std::filesystem::rename(temp_, written_, ec);
  if (ec)
    throw Output_error("cannot write '" + target_ + "': cannot rename the temporary file '" +
                             temp_ + "' onto it: " + ec.message());
  committed_ = true;
  unregister_temporary(slot_);
  slot_ = -1;
}

}  // namespace hexcmap::io
