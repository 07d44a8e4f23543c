// src/collapse/collapse_steps.h -- internal to the collapse module: the
// steps its files share.  collapse.cpp holds the collapse operations (a hex
// sheet, a base-complex sheet), merged_surface.cpp where the merged
// vertices of a base-complex sheet go, removal_order.cpp the orders of
// removals (greedy, beam search).  Not installed; the interface is
// hexcmap/collapse/collapse.h.
#pragma once

#include <vector>

#include "hexcmap/base_complex/base_complex.h"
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

/// The stretched placement: the merged surface at merged_heights whose
/// goal splits the width T in proportion to the thicknesses a_l, a_r of
/// the blocks beside the column (T a_l / (a_l + a_r): both sides stretch
/// alike), and the blocks beside the sheet re-sampled so that they fill
/// the removed layers: on each line of edges from L_0 through the block
/// on that side to its far face (a_l edges), vertex k (0 at L_0) moves to
/// parameter (a_l - k) / a_l (a_l + h) from the far face along the
/// polyline far .. L_0 .. L_T, and likewise on the other side; the far
/// faces stay; a vertex that several lines move goes to the mean of their
/// points.  Origins are kept.  Returns false (and changes nothing) when
/// the columns or lines cannot be followed.  `chain` and `forward` as for
/// place_merged_surface; `bc` the base-complex of `h` as it is.
bool place_stretched(Hex_map& h, const Base_complex& bc, const std::vector<Dart>& chain,
                     const std::vector<char>& forward);

}  // namespace hexcmap::collapse_detail
