// hexcmap/cmap/topology.h -- cell counts and the Euler characteristic.
#pragma once

#include <cstddef>
#include <cstdint>

#include "hexcmap/cmap/hex_map.h"

namespace hexcmap {

struct Cell_counts {
  std::size_t vertices = 0, edges = 0, faces = 0, hexes = 0;
  std::size_t boundary_vertices = 0, boundary_faces = 0;  // boundary edges = 2 x faces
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
