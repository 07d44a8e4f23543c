// hexcmap/cmap/topology.h -- cell counts and the Euler characteristic.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hexcmap/cmap/hex_map.h"

namespace hexcmap {

/// The numbers of cells of a hex mesh, as count_cells finds them.
struct Cell_counts {
  ///@{ Cells of each dimension.
  std::size_t vertices = 0, edges = 0, faces = 0, hexes = 0;
  ///@}
  ///@{ Cells on the boundary (boundary edges = 2 x boundary faces).
  std::size_t boundary_vertices = 0, boundary_faces = 0;
  ///@}
  /// chi = V - E + F - C of the hex mesh (1 for a ball, 0 for a solid torus).
  std::int64_t euler() const {
    return static_cast<std::int64_t>(vertices) - static_cast<std::int64_t>(edges) +
           static_cast<std::int64_t>(faces) - static_cast<std::int64_t>(hexes);
  }
};

/// Counts the cells of the map by orbits (0-cells, <b2,b3>-edges,
/// <b1,b3>-faces, <b1,b2>-volumes).  Linear in the darts.
Cell_counts count_cells(const Hex_map& map);

}  // namespace hexcmap
