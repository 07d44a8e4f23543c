// hexcmap/io/atomic_file.h -- write a file so that readers see all of it or none.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace hexcmap::io {

/// A file that could not be written (what() is "cannot write 'PATH': why"):
/// thrown by Atomic_file and by the writers built on it.
class Output_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// RAII writer of a whole file: bytes go to a temporary file in the target's
/// directory ("TARGET.tmp.PID.N"); commit() flushes, syncs and renames it onto
/// the target, so the target never holds a half-written file.  If commit() is
/// not reached (an exception, an early return) the destructor removes the
/// temporary file and the target keeps its old contents, or stays absent.
///
/// A symbolic link at `target` is written through: the temporary goes beside
/// the file the link (chain) names, and the link keeps naming it.  A new file
/// gets mode 0666 minus the umask, like a plain fopen; a replaced file keeps
/// its mode (and, when run as root, its owner).  While it exists, the
/// temporary is listed for remove_temporaries_on_signals().
class Atomic_file {
 public:
  /// \post a temporary file exists next to `target`, open for writing.
  /// \throws Output_error naming `target` if it cannot be created
  ///         (e.g. the directory does not exist or is not writable).
  explicit Atomic_file(std::string target);
  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;
  /// Removes the temporary file unless commit() succeeded.  Never throws.
  ~Atomic_file();

  /// Appends bytes (buffered).
  /// \pre commit() has not been called.
  /// \throws Output_error naming the target on a write error.
  void write(std::string_view bytes);

  /// Makes the written bytes the target's contents.
  /// \pre commit() has not been called.
  /// \post the target holds exactly the bytes written; the temporary is gone.
  /// \throws Output_error naming the target; the target is then untouched.
  void commit();

  /// The path the constructor was given.
  const std::string& target() const noexcept { return target_; }
  /// The file that commit() replaces: `target` with its symbolic links followed.
  const std::string& written_path() const noexcept { return written_; }
  /// The temporary file the bytes go to until commit().
  const std::string& temp_path() const noexcept { return temp_; }

 private:
  void flush();
  [[noreturn]] void fail(const char* what) const;

  std::string target_;
  std::string written_;
  std::string temp_;
  std::string buffer_;
  int fd_ = -1;
  int slot_ = -1;  // in the table of temporaries a signal removes
  bool committed_ = false;
};

/// Installs handlers for SIGINT, SIGTERM, SIGHUP and SIGQUIT (those not
/// ignored) that remove every Atomic_file temporary still open, then end the
/// process by the same signal (default action).  For programs: a library does
/// not install signal handlers by itself.  Call once, early in main.
void remove_temporaries_on_signals();

}  // namespace hexcmap::io
