// hexcmap/cmap/build.h -- Hex_mesh arrays -> Hex_map, with the input checks
// that a combinatorial map cannot express.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// What build_hex_map and its variants did besides building the map.
struct Build_report {
  std::vector<std::string> warnings;  ///< repairs made to the input (a mirrored component re-oriented)
  std::size_t reoriented_hexes = 0;  ///< hexes whose order was mirrored back
  std::size_t boundary_faces = 0;  ///< quads on one hex only
  std::size_t interior_faces = 0;  ///< quads shared by two hexes
};

/// Checks the combinatorics of `mesh` and builds `map` from it by creating
/// 24 darts per hex and linking beta1/beta2 inside each hex and beta3 across
/// matched quads (faces matched by their vertex sets).
///
/// Rejected with Build_error (map left empty):
///  - a vertex id out of range, or a hex repeating a vertex;
///  - a quad shared by three or more hexes; a hex glued to itself;
///    two hexes sharing more than one quad (duplicate hexes);
///  - hexes whose vertex order is mirrored against their neighbours (the
///    smaller class is listed); where hexes of that class are positively
///    oriented in their own order, the fault is not the order but a fold:
///    two hexes on the same side of their shared quad (overlapping), named
///    with the quad, and the folded hexes listed;
///  - a non-manifold edge (hexes meeting along an edge with no quad between)
///    or a non-manifold vertex (hexes meeting only at a vertex).
/// A connected component whose hexes are all mirrored (its boundary encloses
/// a negative volume) is re-oriented in `mesh` with a warning.  Geometric
/// inversion of single hexes is not an error here (see quality/).
///
/// \post on success: check_validity(map) holds; map.vertices[i] holds
///       mesh.points[i] with Vertex_data::id == i; map.hex_darts[h] is the
///       frame dart of hex h (hex_corners gives mesh.hexes[h]).
Build_report build_hex_map(Hex_mesh& mesh, Hex_map& map);

/// Builds `map` afresh from `arrays` and puts the vertex tags back (flags
/// and origins, which a build starts without): how an operation that
/// changed the map is undone from a snapshot of it (its export_hex_mesh
/// and vertex_tags).
/// \pre `arrays` builds (it did when the snapshot was taken)
void rebuild_hex_map(Hex_map& map, Hex_mesh& arrays, const Vertex_tags& tags);

/// Builds `map` from hexes glued by the caller: opposite[6 h + f] is the
/// quad slot 6 h' + f' glued to quad f of hex h, or 0xffffffff on the
/// boundary (quad f as in hex_faces_outward).  For complexes whose cells
/// share vertex sets in more than one way (blocks of a base-complex), where
/// matching by vertices would be ambiguous.
/// \pre hexes positively ordered (no re-orientation is made)
/// Two edges may join the same two vertices, and two hexes may share more
/// than one quad (both happen in base-complexes).
/// \throws Build_error when the gluing is not symmetric, glues quads that
///         are not the same oppositely oriented quad, or leaves a vertex
///         whose hexes are not connected across quads.
/// \post as build_hex_map
Build_report build_glued_hex_map(const Hex_mesh& mesh, const std::vector<std::uint32_t>& opposite,
                                 Hex_map& map);

/// Builds `map` from hexes glued dart by dart: beta3[24 h + s] = 24 h' + s'
/// when the dart of slot s of hex h (cmap/local_hex.h) is 3-linked with slot
/// s' of hex h', or 0xffffffff where it is 3-free.  For complexes whose
/// cells meet themselves: a base-complex block glued to itself, or two of
/// whose corners are one node, which neither a vertex-set matching nor a
/// quad gluing can say.  Here mesh.hexes may repeat a vertex id; each vertex
/// id must be one vertex of the gluing (one 0-orbit), and a hex may be glued
/// to itself along two distinct quads.
/// \pre hexes positively ordered (no re-orientation is made)
/// \throws Build_error when beta3 is not an involution, links darts of one
///         quad, is not quad to quad with opposite directions (beta3 beta1 =
///         beta0 beta3), links darts whose ends are not the same vertex ids
///         reversed, or when a vertex id is not exactly one 0-orbit (the
///         corners of its hexes not connected across glued quads, or unused).
/// \post as build_hex_map
Build_report build_dart_glued_hex_map(const Hex_mesh& mesh, const std::vector<std::uint32_t>& beta3,
                                      Hex_map& map);

}  // namespace hexcmap
