// hexcmap/geometry/hex_rings.h -- growing a set of vertices by rings of
// hexes: the regions the geometry steps move (align's step after a
// removal, the correction loop's untangling).  Plain arrays.
#pragma once

#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// Adds to `in` (by vertex: 1 in the set) the vertices within `rings` rings
/// of hexes of those already in it: ring r + 1 is the vertices of the hexes
/// that hold a vertex of ring r.  rings <= 0 leaves `in` as it is.
/// \pre in.size() == mesh.points.size()
void grow_by_hex_rings(const Hex_mesh& mesh, std::vector<char>& in, int rings);

}  // namespace hexcmap
