// Private to the io module: what the writers share -- number formatting into
// an Atomic_file and the check of a writer's preconditions.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "hexcmap/io/atomic_file.h"
#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::io::detail {

/// Formats text and numbers into chunks handed to an Atomic_file.  Doubles are
/// written in std::to_chars' shortest form, which reads back to the same bits.
class Number_writer {
 public:
  explicit Number_writer(Atomic_file& file) : file_(file) { buffer_.reserve(chunk + 64); }
  void text(std::string_view s) {
    buffer_.append(s);
    if (buffer_.size() >= chunk) flush();
  }
  void integer(std::uint64_t v) {
    char b[24];
    buffer_.append(b, std::to_chars(b, b + sizeof b, v).ptr);
  }
  void real(double v) {
    char b[32];
    buffer_.append(b, std::to_chars(b, b + sizeof b, v).ptr);
  }
  /// `before`, `count`, then `after`: a keyword line with its count, as
  /// "Vertices\n" n "\n" (MEDIT) or "POINTS " n " double\n" (VTK).
  void counted(std::string_view before, std::uint64_t count, std::string_view after) {
    text(before);
    integer(count);
    text(after);
  }
  /// Each point as "x y z", then `end_of_line` (e.g. " 0\n" for a MEDIT ref).
  void points(const std::vector<Point3>& points, std::string_view end_of_line) {
    for (const Point3& p : points) {
      real(p[0]);
      text(" ");
      real(p[1]);
      text(" ");
      real(p[2]);
      text(end_of_line);
    }
  }
  void flush() {
    file_.write(buffer_);
    buffer_.clear();
  }

 private:
  static constexpr std::size_t chunk = std::size_t{1} << 16;
  Atomic_file& file_;
  std::string buffer_;
};

/// Throws std::invalid_argument naming `path` unless every point is finite and
/// every hex and polyline id is < mesh.points.size() and no polyline is empty.
void check_writable(const std::string& path, const Hex_mesh& mesh,
                    const std::vector<Polyline>& lines);

}  // namespace hexcmap::io::detail
