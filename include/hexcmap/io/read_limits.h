// hexcmap/io/read_limits.h -- how much a reader takes in before it gives up.
#pragma once

#include <cstdint>

namespace hexcmap::io {

/// Bounds on one input file, checked while it is read, so that an endless
/// stream (a pipe, /dev/zero behind a .mesh name) or a header declaring
/// billions of entries fails fast with the file named instead of exhausting
/// memory.  The defaults hold meshes of about 100 million hexes.
struct Read_limits {
  /// Bytes of the file: a regular file larger than this is refused before it
  /// is mapped; a stream, as soon as it has delivered more.
  std::uint64_t max_bytes = std::uint64_t{4} << 30;  // 4 GiB
  /// Numbers the file's sections declare, summed as each section header is
  /// read (MEDIT: 4 per vertex, 9 per hexahedron, the skipped sections' own
  /// sizes; VTK: 3 per point, the CELLS size, 1 per cell type).
  std::uint64_t max_tokens = std::uint64_t{1} << 30;
};

}  // namespace hexcmap::io
