// src/collapse/collapse_steps.h -- internal to the collapse module: the
// steps its files share.  collapse.cpp holds the collapse operations (a hex
// sheet, a base-complex sheet), merged_surface.cpp where the merged
// vertices of a base-complex sheet go, removal_order.cpp the orders of
// removals (greedy, beam search).  Not installed; the interface is
// hexcmap/collapse/collapse.h.
#pragma once

#include <vector>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::collapse_detail {

/// The height-field placement: the merged surface at merged_heights with
/// the middle layer T/2 as goal.  Every vertex of a column is moved to the
/// point at height h along it and takes the origin of the column's vertex
/// nearest h; the collapse then merges equal points.  Returns false (and
/// changes nothing) when the columns cannot be followed (the tie rules
/// alone then place the merged vertices).
/// `chain`: the base-complex sheet's chain of T parallel edges
/// (edge_chain); forward[i]: whether chain[i] points from L_i to L_{i+1}.
bool place_merged_surface(Hex_map& h, const std::vector<Dart>& chain, const std::vector<char>& forward);

}  // namespace hexcmap::collapse_detail
