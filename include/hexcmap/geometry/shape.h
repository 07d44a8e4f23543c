// hexcmap/geometry/shape.h -- shape optimization of an uninverted hex mesh,
// the final local improvement of §5.3 (the paper used Mesquite), guarded so
// that its minimum scaled Jacobian never drops (plain arrays).
//
// Let m be the mesh's minimum scaled Jacobian at the start.
//  1. Energy: the foldover-free energy of geometry/untangle.h over every
//     vertex but the corners, boundary vertices sliding on the reference
//     surface and feature curves with its coverage term (their closest
//     points refreshed every 10 L-BFGS iterations), then smooth() and
//     polish().  The energy lowers the summed distortion of all hexes: it
//     raises the mean and may lower the minimum.
//  2. Guard: every hex below m has its vertices put back where they were
//     at the start, then again for the hexes that puts below m, until no
//     hex is below m.  A hex whose vertices are all back is as it was, so
//     the loop ends, with every hex at or above m.
//  3. Mean: smooth() in mean mode (hold_minimum: the mean rises, no hex
//     falls below the minimum), then polish(); their rule counts a minimum
//     within 1e-9 of the old one as a tie, so the guard of stage 2 runs
//     again, back to the positions stage 2 left (all at or above m).
// Each stage moves a boundary vertex only onto the reference by its role
// (smooth.h), so the result lies on the reference as the start did.
#pragma once

#include <cstddef>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {

/// How optimize_shape() runs (see the header comment).
struct Shape_options {
  double sliding_weight = 1e4;  ///< Untangle_options::sliding_weight of stage 1
  double coverage_weight = 100; ///< Untangle_options::coverage_weight of stage 1
};

/// What optimize_shape() did.
struct Shape_report {
  bool ran = false;            ///< false: the mesh had an inverted hex and was left as it was
  std::size_t reverted = 0;    ///< vertices the guards put back (stage 2 and after stage 3)
  ///@{ The mesh's quality before and after.
  Quality_summary before, after;
  ///@}
  ///@{ Wall time of stages 1, 2 and 3.
  double seconds_energy = 0, seconds_guard = 0, seconds_mean = 0;
  ///@}
};

/// \pre role.size() == mesh.points.size(); `curves` is not empty when some
///      role is Vertex_role::curve
/// Optimizes the shape of `mesh` by the stages of the header comment; a
/// mesh with an inverted hex is left as it is.  Afterwards no hex is below
/// the minimum before, and no corner has moved.
Shape_report optimize_shape(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                            const std::vector<Vertex_role>& role, const Shape_options& options = {});

}  // namespace hexcmap
