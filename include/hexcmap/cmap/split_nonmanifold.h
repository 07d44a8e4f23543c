// hexcmap/cmap/split_nonmanifold.h -- a non-manifold hex mesh made manifold
// the way a 3-map reads it (no CGAL in this header).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// What split_nonmanifold changed.
struct Split_report {
  /// The vertices duplicated (ids before the split, increasing): those
  /// whose hexes are not connected across shared quads.
  std::vector<std::uint32_t> split_vertices;
  /// The pinched edges (a, b), a < b, ids before the split, sorted: hexes
  /// meet along them in more than one fan with no quad between the fans.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pinched_edges;
  /// copy_of[i] is the vertex that vertex first_copy + i copies.
  std::vector<std::uint32_t> copy_of;
  std::uint32_t first_copy = 0;  ///< points.size() before the split
  /// Whether some vertex was duplicated.
  bool changed() const { return !copy_of.empty(); }
  /// "" when nothing was split; else one line for a warning, naming the
  /// first vertices and edges.
  std::string summary() const;
};

/// Makes `mesh` manifold as a 3-map reads it: hexes glued across shared
/// quads (matched by vertex set), each vertex's hex corners split into the
/// fans connected across those quads.  A vertex with k > 1 fans keeps its id
/// for the fan of its lowest hex (then lowest corner); the k - 1 others get
/// new ids appended after the existing points, with the same coordinates
/// (copy_of).  Hex ids, hex vertex order and every other id stay as they
/// were.  An edge pinched between fans is split through its ends.
/// A manifold mesh is left unchanged (empty report).
/// \throws Build_error for faults splitting cannot mend, found by the
///         quad matching (ids out of range, repeated vertex, a quad of three
///         hexes, twisted or duplicate hexes), or an edge still pinched after
///         its ends are split (its hexes' fans meet at both ends); `mesh`
///         is then unchanged.
/// \post build_hex_map(mesh) raises no non-manifold vertex or edge error.
Split_report split_nonmanifold(Hex_mesh& mesh);

}  // namespace hexcmap
