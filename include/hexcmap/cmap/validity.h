// hexcmap/cmap/validity.h -- what a valid Hex_map is, written once.
//
// A Hex_map is valid when all these clauses hold (checked in the order
// V1 V2 V3 V4 V6 V5: V5 counts cells through the ids that V6 vouches for):
//  V1 CGAL validity: beta1 is a permutation, beta2 and beta3 are involutions
//     compatible with beta1 (Lcc::is_valid), vertex attributes consistent
//     with the 0-orbits.                         proofs: involution_bijective
//  V2 only 3-free darts: no dart is 1-free or 2-free (each hex is closed;
//     the boundary is where beta3 is free).      proofs: sew_valid, unsew_valid
//  V3 every face is a quad: every beta1 cycle has length 4.
//  V4 every volume is a combinatorial hexahedron: from hex_darts[h], the 24
//     slot walks reach 24 distinct darts linked by beta1 and beta2 as the
//     slot tables of a cube say.
//  V5 the boundary is a closed quad surface and the mesh a 3-manifold: the
//     3-free darts pair up across boundary edges, and each vertex's star is a
//     ball (interior) or half-ball (boundary): its link has Euler
//     characteristic 2 or 1 and, on the boundary, one cycle of boundary quads.
//  V6 cached data agrees with the orbits: the dart at slot s of hex h
//     carries Dart_data (h, s), so hex ids are constant on 3-orbits; the
//     registered hexes hold all darts; vertices[i] carries id i and is the
//     attribute of a dart.                         proofs: orbits_partition
#pragma once

#include <string>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/cmap/topology.h"

namespace hexcmap {

/// The clauses V1..V6 that check_validity checks, in the order it checks
/// them; `none` when all hold.
enum class Validity_clause {
  none = 0,
  cgal_valid = 1,
  only_3_free = 2,
  quad_faces = 3,
  hexahedral_volumes = 4,
  closed_manifold_boundary = 5,
  cached_data = 6,
};

/// "V1 CGAL validity" etc.
const char* clause_name(Validity_clause c);

/// The result of check_validity: the first clause that fails, and where.
struct Validity_report {
  Validity_clause failed = Validity_clause::none;  ///< `none` when every clause holds
  std::string element;  ///< e.g. "hex 12", "vertex 7", "dart of hex 3 slot 5"
  std::string detail;   ///< what is wrong there
  /// Whether every clause holds.
  bool ok() const { return failed == Validity_clause::none; }
  /// "valid" or "V3 quad faces: hex 12: beta1 cycle of length 5"
  std::string to_string() const;
};

/// Checks clauses V1..V6 and reports the first that fails with its element.
/// V1 checks CGAL's conditions dart by dart (as Combinatorial_map::is_valid
/// states them); with `cgal_is_valid` it also runs CGAL's own is_valid()
/// (several times slower; the tests do).  When `counts` is given and the map
/// is valid, it receives the cell counts that V5 computes anyway.
/// Cost: linear in the darts, no allocation per orbit.
Validity_report check_validity(const Hex_map& map, Cell_counts* counts = nullptr,
                               bool cgal_is_valid = false);

}  // namespace hexcmap
