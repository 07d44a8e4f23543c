// hexcmap/io/read_report.h -- what a reader accepted, repaired or ignored.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hexcmap::io {

/// Filled by the readers beside the mesh: everything the file held that did
/// not make it into the Hex_mesh unchanged.  A reader resets it first, so a
/// report always describes one file.
struct Read_report {
  std::string format;                     ///< "medit", "vtk-ascii" or "vtk-binary"
  std::size_t unused_vertices_dropped = 0;  ///< vertices no hex uses (removed, ids renumbered)
  std::size_t skipped_cells = 0;          ///< non-hex cells: points, lines, tris, quads, tets...
  std::size_t relabelled_hexes = 0;       ///< 8-node cells whose type label was not "hexahedron"
  std::vector<std::string> skipped_sections;  ///< e.g. "Quadrilaterals", "CELL_DATA"
  std::vector<std::string> warnings;          ///< one human-readable line per repair
};

}  // namespace hexcmap::io
