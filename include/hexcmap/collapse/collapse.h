// hexcmap/collapse/collapse.h -- removing a hex sheet by collapse, as dart
// operations on H (the baseline of the paper's Fig. 8a).
//
// collapse_sheet contracts every edge of the sheet's parallel class
// (CGAL contract_cell<1>, merging each edge's two vertices), then the side
// quads that became digons (contract_cell<2>), then the hexes that became
// pillows (contract_cell<3>, which 3-sews the two quads across each).  The
// map's tables are then renumbered (hex and vertex ids in order of the
// survivors' old ids) and the postconditions checked; if one fails, the map
// is rebuilt from the arrays it had before, so nothing is lost.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/sheets/sheets.h"

namespace hexcmap {

/// The arrays of a map: points by vertex id, hexes by hex id in each hex's
/// frame order.  \pre map valid
Hex_mesh export_hex_mesh(const Hex_map& map);

/// "" when `sheet` may be collapsed, else why not: it is non-orientable or
/// self-intersecting; two of its parallel edges share a vertex (the sheet
/// touches itself); a hex outside the sheet holds both ends of a parallel
/// edge (it would lose a vertex).
std::string collapse_refusal(Hex_map& map, const Sheet& sheet);
/// Whether collapse_refusal(map, sheet) is "".
inline bool is_collapsible(Hex_map& map, const Sheet& sheet) { return collapse_refusal(map, sheet).empty(); }

/// What a collapse did, or why it did not.
struct Collapse_report {
  bool done = false;         ///< the collapse was made and passed its checks
  std::string reason;        ///< why it was refused or rolled back ("" when done)
  bool rebuilt = false;      ///< rolled back by rebuilding: Dart handles into the map are stale
  /// collapse_base_complex_sheet, done: merged onto the height field (the
  /// middle layer away from held curves; else at midpoints, which left
  /// fewer hexes inverted).
  bool height_field = false;
  ///@{ Hexes of the map before and after.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  ///@{ Vertices of the map before and after.
  std::size_t vertices_before = 0, vertices_after = 0;
  ///@}
};

/// Where a merged vertex goes: the end of higher rank keeps its position
/// (and gives the merged vertex its Vertex_data::origin); equal ranks meet
/// at the midpoint.  Ranks, from Vertex_data flags: 4 a feature corner,
/// 3 a feature curve (on_feature_curve, or a boundary singular curve),
/// 2 the boundary, 1 an interior singular curve, 0 the rest.
int placement_rank(std::uint32_t flags);

/// Collapses `sheet`.  Merged vertices are placed by placement_rank; the
/// feature flags of Vertex_data are kept, the boundary and singular-curve
/// flags recomputed before each collapse.
/// \post done: map valid (V1..V6), hex count lowered by the sheet's hexes,
///       Euler characteristic and singularity signature (curves, valences,
///       kinds, incidences; not lengths) unchanged, and the map is a hex
///       mesh (export_hex_mesh builds again: no two quads on the same
///       vertices).  Otherwise the map is as
///       before (rebuilt from its arrays; Dart handles into it are then stale)
///       and `reason` says which check failed.
Collapse_report collapse_sheet(Hex_map& map, const Sheet& sheet);

/// The dart surgery of collapse_sheet alone, for the differential test
/// against the Coq model (tests/proofs, proofs/Sheet_collapse.v): the
/// refusal (collapse_refusal), the contractions (midpoint merges) and the
/// renumbering, but no postcondition and no rollback, so the map is left as
/// CGAL's contract_cell<1>, <2>, <3> leave it.  Returns "" when the
/// contractions ran, else the refusal or the failed contraction (the map is
/// then unchanged after a refusal, broken after a failed contraction).
/// Not for use outside tests: collapse_sheet is the operation.
std::string collapse_sheet_unchecked(Hex_map& map, const Sheet& sheet);

/// Removes a base-complex sheet of width T by collapsing the T hex sheets it
/// is made of (the sheets of the T hex edges of one of its B-edges), one
/// after the other, each checked.  If any one fails, the map is rebuilt as
/// it was before the first: all or nothing.  The merged surface is a height
/// field over the sheet's columns (the chains of T parallel edges through
/// the layers L_0 .. L_T): a column whose highest placement_rank only some
/// of its vertices hold stays at that vertex (the one nearest the middle);
/// the other columns take the heights h in [0, T] that minimise
///   sum over neighbouring columns (h_a - h_b)^2 + 0.05 sum (h - T/2)^2,
/// so that curves held on opposite sides are joined by a ramp, not a step,
/// and away from them (about 4 columns) the surface is the middle layer
/// L_{T/2}.  Each merged vertex lies on its column at its height, with the
/// origin of the column's vertex nearest it: the merged surface lies in the
/// mesh as it was, not on chords across the removed layers.  (The tie rules
/// of placement_rank then only choose which vertex survives.)  Where that
/// leaves hexes inverted (scaled Jacobian <= 0),
/// the removal is done again from the map as it was with equal ranks
/// meeting at midpoints (one hex sheet after the other), and that result
/// is kept if it has fewer inverted hexes (`height_field` says which; the
/// map was then rebuilt).
/// \pre bsheet from base_complex_sheets(bc, h, ...) on the current h
Collapse_report collapse_base_complex_sheet(Hex_map& h, const Base_complex& bc, const Base_complex_sheet& bsheet);

}  // namespace hexcmap
