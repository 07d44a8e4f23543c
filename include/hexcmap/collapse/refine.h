// hexcmap/collapse/refine.h -- splitting a hex sheet into two layers, the
// inverse of a collapse: after removals, it brings the hex count back toward
// a target (the paper's §5.2 discretizes the aligned base-complex to a
// target number of hexes; this is its combinatorial core on the mesh).
//
// A split puts a new vertex at the midpoint of every parallel edge of the
// sheet and replaces every hex of the sheet by its two halves.  It is done
// on the map's arrays and the map rebuilt from them (not by dart surgery),
// then checked.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/sheets/sheets.h"

namespace hexcmap {

/// "" when `sheet` may be split, else why not (non-orientable or
/// self-intersecting: some hex would hold the class in two directions).
std::string refine_refusal(const Sheet& sheet);

/// What refine_sheet did, or why it did not.
struct Refine_report {
  bool done = false;   ///< the split was made and passed its checks
  std::string reason;  ///< why it was refused or rolled back
  ///@{ Hexes of the map before and after.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  /// The ends of the edge each new vertex splits, by new vertex id (new
  /// vertices are numbered after the existing ones, in this order).
  std::vector<std::array<std::uint32_t, 2>> midpoints;
};

/// \fn Refine_report refine_sheet(Hex_map& map, const Sheet& sheet, const Refine_invariants* known)
/// Splits `sheet`.  The first half of each sheet hex keeps its id, the
/// second is appended.  New vertices get flags 0 and the origin of the
/// edge's first end; the others keep their tags (Vertex_tags).
/// \post done: map valid (it is rebuilt and must build), hexes + the sheet's
///       hexes, Euler characteristic, singularity signature (without lengths)
///       and the number of base-complex components unchanged.  Otherwise the
///       map is as before (rebuilt if it was changed) and `reason` says why.
/// Dart handles into the map are stale afterwards either way.
/// `known`, when given, holds the map's signature (without lengths), Euler
/// characteristic and component count, to spare recomputing them.

/// What a split keeps: the map's singularity signature, Euler
/// characteristic and base-complex component count.
struct Refine_invariants {
  std::string signature;      ///< signature(S, false)
  std::int64_t euler = 0;     ///< chi of the map
  std::size_t components = 0; ///< B's components
};
/// The Refine_invariants of `map`.  \pre map valid
Refine_invariants refine_invariants(Hex_map& map);
Refine_report refine_sheet(Hex_map& map, const Sheet& sheet, const Refine_invariants* known = nullptr);

}  // namespace hexcmap
