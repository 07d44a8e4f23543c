// hexcmap/io/atomic_file.h -- write a file so that readers see all of it or none.
#pragma once

#include <string>
#include <string_view>

namespace hexcmap::io {

/// RAII writer of a whole file: bytes go to a temporary file in the target's
/// directory ("TARGET.tmp.PID.N"); commit() flushes, syncs and renames it onto
/// the target, so the target never holds a half-written file.  If commit() is
/// not reached (an exception, an early return) the destructor removes the
/// temporary file and the target keeps its old contents, or stays absent.
///
/// The temporary is created with mode 0666 minus the umask, like a plain
/// fopen; renaming replaces a symbolic link at `target`, not the file it
/// points to.
class Atomic_file {
 public:
  /// \post a temporary file exists next to `target`, open for writing.
  /// \throws std::runtime_error naming `target` if it cannot be created
  ///         (e.g. the directory does not exist or is not writable).
  explicit Atomic_file(std::string target);
  Atomic_file(const Atomic_file&) = delete;
  Atomic_file& operator=(const Atomic_file&) = delete;
  /// Removes the temporary file unless commit() succeeded.  Never throws.
  ~Atomic_file();

  /// Appends bytes (buffered).
  /// \pre commit() has not been called.
  /// \throws std::runtime_error naming the target on a write error.
  void write(std::string_view bytes);

  /// Makes the written bytes the target's contents.
  /// \pre commit() has not been called.
  /// \post the target holds exactly the bytes written; the temporary is gone.
  /// \throws std::runtime_error naming the target; the target is then untouched.
  void commit();

  const std::string& target() const noexcept { return target_; }
  const std::string& temp_path() const noexcept { return temp_; }

 private:
  void flush();
  [[noreturn]] void fail(const char* what) const;

  std::string target_;
  std::string temp_;
  std::string buffer_;
  int fd_ = -1;
  bool committed_ = false;
};

}  // namespace hexcmap::io
