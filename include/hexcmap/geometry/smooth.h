// hexcmap/geometry/smooth.h -- guarded smoothing of vertex positions after
// topology changes (a first version of the §5.3 optimization; plain arrays).
//
// Each pass visits every free vertex once (Gauss-Seidel, class by class of
// a colouring in which no two vertices of a class share a hex; a class's
// visits run in parallel on oneTBB, and the result does not depend on the
// number of threads) and tries the
// average of its edge neighbours blended by `step`, and, where one of its
// hexes is inverted or poor (scaled Jacobian < 0.5), a pattern search of
// steps of 0.25 and 0.1 times its mean edge length along the axes.  A
// boundary vertex's trials are projected onto the reference boundary
// surface.  The best trial is kept if it beats the current position, judged
// lexicographically on the vertex's hexes: fewer inverted, higher minimum
// (a difference within 1e-9 is a tie), higher mean scaled Jacobian.  So no
// pass makes any vertex's neighbourhood worse (in mean mode, see
// Smoothing_options::hold_minimum, its mean rises and its minimum stays at
// or above the mesh's).  Each vertex moves by its role (geometry/features.h):
// a corner does not move, a curve vertex's trials are projected onto the
// feature curves, a surface vertex's onto the boundary surface, an interior
// vertex is free.
#pragma once

#include <vector>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {

/// How smooth() runs (see the header comment).
struct Smoothing_options {
  int passes = 30;    ///< the most passes; fewer when a pass moves nothing
  double step = 0.5;  ///< weight of the neighbours' average in the first trial
  /// Mean mode: let m be the mesh's minimum scaled Jacobian when smooth()
  /// starts.  Where a vertex's hexes are all at or above m, both where it
  /// is and at a trial, the trial is judged by their mean alone; every
  /// vertex tries the pattern search.  Elsewhere the lexicographic rule
  /// holds.  So the mean rises while no hex falls below m.
  bool hold_minimum = false;
  /// Mean mode: the least rise of the sum of a vertex's hexes' scaled
  /// Jacobians that moves it (smaller moves would keep its neighbours
  /// revisited for little).
  double mean_gain = 1e-4;
};

/// What smooth() or polish() did.
struct Smoothing_report {
  int passes = 0;          ///< passes (polish: sweeps) that moved some vertex
  std::size_t moves = 0;   ///< vertex moves kept, over all passes
  ///@{ The mesh's quality before and after.
  Quality_summary before, after;
  ///@}
};

/// \pre role.size() == mesh.points.size(); `curves` is not empty when some
///      role is Vertex_role::curve
/// Smooths the free vertices of `mesh` by the passes of the header comment,
/// projecting them onto `surface` and `curves` by `role`.
Smoothing_report smooth(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                        const std::vector<Vertex_role>& role, const Smoothing_options& options = {});

/// Polishing of the poorest hexes: a local max-min of the scaled Jacobian.
/// Each sweep takes the vertices of the hexes below `below` (corners
/// excepted), poorest neighbourhood first, and moves each along the
/// gradient of a soft minimum (log-sum-exp, sharpness `softness`) of the 9
/// values (scaled_jacobian_values) of its hexes, restricted by its role
/// (the tangent plane of the boundary surface, the tangent of the feature
/// curve) and projected back as smooth() does; steps of 0.2 down to 0.005
/// times its mean edge length are tried and the best is kept if it beats
/// the current position by smooth()'s lexicographic rule (fewer inverted,
/// higher minimum, higher mean).  So no vertex's neighbourhood gets worse,
/// and where the pattern search of smooth() stalls on coarse steps this
/// goes on.  Stops after `sweeps` sweeps, after one that moves nothing, or
/// once `stall_sweeps` sweeps in a row have raised the mesh's minimum by
/// less than `stall_gain` each.
struct Polish_options {
  double below = 0.5;        ///< scaled Jacobian under which a hex's vertices move
  int sweeps = 100;          ///< the most sweeps
  double softness = 40;      ///< sharpness of the soft minimum
  int stall_sweeps = 5;      ///< sweeps in a row of small gains that stop the polish
  double stall_gain = 1e-4;  ///< a gain of the minimum below this is small
};

/// Polishes `mesh` as Polish_options describes.
/// \pre as smooth()
Smoothing_report polish(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                        const std::vector<Vertex_role>& role, const Polish_options& options = {});

/// Coverage repair, the reference-to-mesh half of the Hausdorff distance:
/// while the mesh's sampled Hausdorff distance to `reference`
/// (hausdorff_ratio times the diagonal) is above `tolerance` and set by a
/// sample of the reference left uncovered, a vertex of the mesh's boundary
/// quad nearest that sample (largest weight first, role surface only) moves
/// onto it or halfway there (projected onto the reference).  A move is kept
/// only if the vertex's hexes stay uninverted with a minimum scaled Jacobian
/// of at least min(`min_sj`, their minimum before) and the distance drops;
/// the repair stops at the first sample no move helps, or after
/// `max_trials` distance evaluations.  Returns the number of moves kept.
/// \pre role.size() == mesh.points.size()
std::size_t cover_reference(Hex_mesh& mesh, const Boundary_surface& reference, const std::vector<Vertex_role>& role,
                            double tolerance, double min_sj, int max_trials = 40);

}  // namespace hexcmap
