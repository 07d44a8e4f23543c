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
//  V4 every volume is a combinatorial hexahedron
//     (Lcc::is_volume_combinatorial_hexahedron).
//  V5 the boundary is a closed quad surface and the mesh a 3-manifold: the
//     3-free darts pair up across boundary edges, and each vertex's star is a
//     ball (interior) or half-ball (boundary): its link has Euler
//     characteristic 2 or 1 and, on the boundary, one cycle of boundary quads.
//  V6 cached data agrees with the orbits: every dart's hex id (Dart_data) is
//     constant on its 3-orbit and names one volume; hex_darts[h] lies in hex
//     h; vertices[i] carries id i and belongs to a 0-orbit. proofs: orbits_partition
#pragma once

#include <string>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/cmap/topology.h"

namespace hexcmap {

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

struct Validity_report {
  Validity_clause failed = Validity_clause::none;
  std::string element;  ///< e.g. "hex 12", "vertex 7", "dart of hex 3 slot 5"
  std::string detail;   ///< what is wrong there
  bool ok() const { return failed == Validity_clause::none; }
  /// "valid" or "V3 quad faces: hex 12: beta1 cycle of length 5"
  std::string to_string() const;
};

/// Checks clauses V1..V6 and reports the first that fails with its element.
/// When `counts` is given and the map is valid, it receives the cell counts
/// that V5 computes anyway (the same as count_cells, without a second pass).
/// Cost: linear in the darts (about 3 s for 1M hexes, most of it in V1).
Validity_report check_validity(const Hex_map& map, Cell_counts* counts = nullptr);

}  // namespace hexcmap
