// hexcmap/io/input_error.h -- the one exception type the mesh readers throw.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace hexcmap::io {

/// A mesh file that cannot be read: missing, empty, truncated or malformed.
///
/// what() is "FILE:LINE: message", or "FILE: message" when no line applies
/// (empty file, binary data, element-level checks done after parsing).
/// Element-level messages start with the element, "hex 12: repeats vertex 7",
/// so they read "FILE: hex 12: repeats vertex 7" or, when the reader can tell
/// the hex's line, "FILE:LINE: hex 12: repeats vertex 7".  Element and vertex
/// numbers follow the file's own convention (MEDIT one-based, VTK zero-based)
/// so that they can be looked up in the file.
class Input_error : public std::runtime_error {
 public:
  /// \pre `line` is 1-based, or 0 for "no line".
  Input_error(std::string file, std::size_t line, std::string message);

  /// The FILE of what(): the name the reader was given.
  const std::string& file() const noexcept { return file_; }
  /// 1-based line of the offending token, 0 if none.
  std::size_t line() const noexcept { return line_; }
  /// The message without the "FILE:LINE: " prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

}  // namespace hexcmap::io
