// Private: matching the quads of a hex soup, and the combinatorial input
// checks made on it before any dart exists.  No CGAL here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::detail {

inline constexpr std::uint32_t no_face = 0xffffffffu;

/// opposite[6 h + f] = 6 h' + f' for the quad f of hex h glued to quad f' of
/// hex h', or no_face on the boundary.
struct Face_matching {
  std::vector<std::uint32_t> opposite;
  std::size_t boundary_faces = 0;
};

/// Every id in range, no hex repeating a vertex.  \throws Build_error
void check_hex_ids(const Hex_mesh& mesh);

/// Checks ids and repeated vertices, matches quads by vertex set, rejects
/// quads of 3+ hexes, self-glued and duplicate hexes, twisted quads.
/// \throws Build_error
Face_matching match_faces(const Hex_mesh& mesh);

/// Checks a matching given by the caller (e.g. blocks glued by patch): an
/// involution on quad slots pairing quads of distinct hexes with the same
/// vertices in opposite cyclic orders.  Fills boundary_faces.
/// \throws Build_error naming the quads
void check_given_matching(const Hex_mesh& mesh, Face_matching& m);

/// Checks a dart-level gluing (build_dart_glued_hex_map's contract); returns
/// the number of 3-free quads.  \throws Build_error naming the darts or vertex
std::size_t check_dart_gluing(const Hex_mesh& mesh, const std::vector<std::uint32_t>& beta3);

/// Makes hex orientations consistent: a component whose order is mirrored
/// everywhere is flipped in `mesh` (returns how many hexes were flipped and
/// appends a warning); a component mixing both orders is a Build_error that
/// lists the hexes mirrored against the geometry of their component, or,
/// when some of them enclose a positive volume in their own order (flipping
/// would invert them), names a pair of overlapping hexes on one side of
/// their shared quad and lists those folded hexes.
/// \pre m = match_faces(mesh)
std::size_t orient_consistently(Hex_mesh& mesh, const Face_matching& m,
                                std::vector<std::string>& warnings);

/// The stars of a hex soup read as a 3-map reads them: hex corners (8 h + c)
/// and hex edges (12 h + e, hex_edges order) joined across glued quads.
/// Each entry is its class's smallest member, so one class per vertex of
/// the map (per edge).  \pre m = match_faces(mesh) or a checked given matching
struct Star_classes {
  std::vector<std::uint32_t> corner, edge;
};
Star_classes star_classes(const Hex_mesh& mesh, const Face_matching& m);

/// Rejects non-manifold vertices (every vertex's hex corners must be
/// connected across glued quads) and, unless `allow_multi_edges`, two edges
/// between the same two vertices (in a mesh: hexes meeting along an edge
/// with no quad between them; in a block complex they are legitimate).
/// \pre m = match_faces(mesh) or a checked given matching
void check_manifold(const Hex_mesh& mesh, const Face_matching& m, bool allow_multi_edges = false);

}  // namespace hexcmap::detail
