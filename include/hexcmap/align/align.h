// hexcmap/align/align.h -- the alignment job end to end, behind a plain
// interface (no CGAL in this header): the paper's pipeline from a hex mesh
// to its aligned re-parameterization, with the Table 1 row.
//
// Stages, in data-flow order (the README's "align" section numbers them
// the same way):
//  1. features: the input's boundary features (geometry/features.h) flag
//     its vertices, so that corners and feature curves stay where they are;
//  2. removal (§4), at most `max_removals` candidates (the paper's p), by
//     one of two operations:
//     - correction (correction/remove.h, the default): each candidate
//       corrected onto a zig-zag quad surface (§4.4), the loop's mesh
//       re-parameterized from the simplified base-complex; the singular
//       curves do not move;
//     - collapse (collapse/collapse.h): each sheet collapsed onto its
//       middle, in the greedy order (one removal at a time, the collapse
//       geometry of 3. on the region it changed after each, a removal that
//       leaves hexes inverted rolled back and its candidate skipped) or the
//       beam search over removal orders (search_removals; where the
//       geometry leaves hexes inverted, the search runs again with one
//       removal fewer while it stays no worse than the greedy order);
//  3. collapse geometry (collapse removal only, with `optimize`): every
//     vertex takes the role of the input vertex it descends from, is put
//     back on the input's corners, feature curves or surface, then
//     untangled (geometry/untangle.h) and smoothed; where that misses a
//     geometry target, the most stretched hex sheets are split towards
//     `target_hexes` (collapse/refine.h) and the better result kept; a
//     guarded max-min polish of the scaled Jacobian last;
//  4. re-parameterization (§5.1-5.2, reparam/remesh.h, with `optimize`,
//     after at least one removal): the mesh re-meshed from its own
//     base-complex with `target_hexes` hexes, its geometry finished against
//     the input's boundary and features, then the structure-aware
//     optimization (§5.3, optimize/domains.h); after a collapse removal it
//     is kept when it misses no target the collapse geometry met; after a
//     correction, where it leaves hexes inverted or misses the Hausdorff
//     target, the mesh after one removal fewer is tried;
//  5. checks on the output arrays, rebuilt from scratch: they build into a
//     valid map, the singularity signature equals the input's, and the
//     base-complex gives the components the removal reported.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hexcmap/correction/remove.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/optimize/domains.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"

namespace hexcmap {

/// One removal of align, as Align_options::progress sees it.
struct Align_step {
  std::size_t removal = 0;  ///< 1, 2, ...
  ///@{ The candidate's width T; the mesh's hexes and B's components after it.
  std::size_t width = 0, hexes_after = 0, components_after = 0;
  ///@}
  double weight = 0;  ///< the candidate's W
};

/// Where the output's geometry comes from after the removals.
enum class Align_geometry {
  reparameterization,  ///< stage 4: re-meshed from the aligned base-complex
  collapse,            ///< stage 3 only: the collapse's mesh, restored (the Fig. 8a baseline)
};

/// How a candidate is removed.
enum class Align_removal {
  /// correction, or collapse when `o` asks for a collapse step
  /// (uses_collapse_steps) or when the correction removes no
  /// candidate (then Align_report::correction keeps what it tried)
  automatic,
  collapse,    ///< stages 2-4: the sheet collapsed onto its middle, the geometry restored
  correction,  ///< correction/remove.h: corrected onto a zig-zag quad surface (§4.4), re-parameterized from B'
};

struct Align_options;

/// Whether `o` asks for something only the collapse removal has: the search
/// order, the collapse geometry, or its refinement or polish off (what
/// Align_removal::automatic takes as asking for the collapse).
bool uses_collapse_steps(const Align_options& o);

/// The rings of hexes around the hexes a collapse changed that the collapse
/// geometry moves after each greedy removal (stage 2): the collapse's
/// stretching reaches that far on the published meshes, and moving the
/// whole mesh each time costs most of the run on the large ones.
constexpr int collapse_geometry_rings = 12;

/// What align does, stage by stage (see the header comment);
/// align_options_problem says which values and combinations it refuses.
/// The command line sets the removal, order, seed, max_removals, alpha,
/// feature_angle, optimize and target_hexes; the others are for research on
/// the collapse stages and for tests.
struct Align_options {
  ///@{ \name Removal (stage 2)
  Align_removal removal = Align_removal::automatic;
  std::uint64_t seed = 0;  ///< correction: of its coins among equally good corners
  std::size_t max_removals = std::numeric_limits<std::size_t>::max();  ///< the paper's p
  double alpha = 6.0;               ///< of the weights W (§4.3)
  bool search = false;              ///< collapse: the beam search over removal orders instead of greedy
  std::size_t beam_width = 1;       ///< states the search keeps (Search_options)
  std::size_t max_collapses = 400;  ///< trial collapses the search may make
  ///@}
  ///@{ \name Geometry (stages 1, 3, 4)
  double feature_angle = 35.0;  ///< degrees; see detect_features
  /// Stages 3 and 4; off, the positions are those the removal leaves.
  bool optimize = true;
  /// Hexes the re-parameterization (stage 4) and the refinement (stage 3)
  /// aim at; 0: as many as the input.
  std::size_t target_hexes = 0;
  /// The geometry targets: stage 3 tries its second untangling (with the
  /// coverage term) and the refinement when its result misses one; stage 4
  /// is measured against them.
  double hausdorff_target = 0.01, sj_min_target = 0.25, sj_mean_target = 0.85;
  bool refine = true;  ///< stage 3's sheet splits (off: for tests of the other steps)
  bool polish = true;  ///< stage 3's max-min polish (off: for tests of the other steps)
  /// Stage 4 (with `optimize`); Align_geometry::collapse keeps stage 3's mesh.
  Align_geometry geometry = Align_geometry::reparameterization;
  ///@}
  std::function<void(const Align_step&)> progress;  ///< after each removal
  std::function<void(const std::string&)> stage;    ///< at the start of each stage
};

/// What align did: the paper's Table 1 row, and each step's outcome.
struct Align_report {
  ///@{ Hexes of the input and of the output.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  std::size_t hexes_after_removals = 0;  ///< before the refinement and the re-parameterization
  std::size_t sheets_split = 0;  ///< by stage 3's refinement, in the result kept (0: not tried or not kept)
  ///@{ Candidates of the input, and those removed.
  std::size_t candidates_at_start = 0, candidates_removed = 0;
  ///@}
  ///@{ Base-complex components of the input and of the output.
  std::size_t components_before = 0, components_after = 0;
  ///@}
  double ar = 0;  ///< (components_before - components_after) / components_before
  ///@{ Scaled Jacobian of the input (re-oriented if mirrored) and of the output.
  Quality_summary sj_before, sj_after;
  ///@}
  bool singularity_preserved = false;  ///< output's signature == input's (rebuilt from the arrays)
  bool components_confirmed = false;   ///< output's base-complex has components_after components
  double hausdorff_ratio = 0;          ///< boundary distance / bounding-box diagonal
  ///@{ The input's feature corners and feature-curve vertices (stage 1).
  std::size_t feature_corners = 0, feature_curve_vertices = 0;
  ///@}
  std::vector<Align_step> steps;  ///< the removals kept, in order
  std::string stopped;  ///< why the removal loop ended
  std::size_t rolled_back = 0;  ///< greedy collapse: removals rolled back after the geometry
  bool polished = false;        ///< stage 3's polish was kept
  /// Stage 4: whether its result was kept, what it did, and the collapse
  /// geometry's numbers on the same removals (hexes, quality, Hausdorff).
  bool reparameterized = false;
  Reparam_report reparameterization;  ///< stage 4's re-parameterization (when it ran)
  Shape_report shape_optimization;  ///< of the re-parameterized mesh (geometry/shape.h)
  bool shape_kept = false;          ///< Remesh_report::shape_kept
  Domain_report structure_optimization;  ///< of the re-parameterized mesh (optimize/domains.h)
  std::size_t hexes_collapse = 0;  ///< hexes of the collapse geometry (stage 3)
  Quality_summary sj_collapse;     ///< scaled Jacobian of the collapse geometry
  double hausdorff_collapse = 0;   ///< Hausdorff ratio of the collapse geometry
  double seconds_reparameterization = 0;  ///< wall time of stage 4
  Align_removal removal = Align_removal::collapse;  ///< the removal that ran (collapse or correction)
  Correction_removal_report correction;  ///< the correction's loop, when it ran
  std::vector<std::string> warnings;  ///< the input's repairs (e.g. a wholly mirrored mesh re-oriented)
  ///@{ Wall time: in all, of the removals, of the refinement, of the collapse geometry.
  double seconds = 0, seconds_removals = 0, seconds_refinement = 0, seconds_geometry = 0;
  ///@}
};

/// Why `options` cannot run, or "" when they can: a value out of its range
/// (alpha and the targets finite, feature_angle in [0, 180], beam_width and
/// max_collapses >= 1, target_hexes at most max_target_hexes of
/// reparam/remesh.h), or an option set for a mode it does not apply to
/// (beam_width / max_collapses without search; search or the collapse
/// geometry with the correction removal; seed with the collapse removal;
/// target_hexes without optimize, or with neither refine nor the
/// re-parameterization).
std::string align_options_problem(const Align_options& options);

/// The input's scaled Jacobian (report.sj_before) is measured after a wholly
/// mirrored input is re-oriented (report.warnings says so), as `info` does.
/// \pre `input` builds (build_hex_map throws Build_error otherwise)
/// \throws std::invalid_argument when align_options_problem(options) is not "";
///         Internal_error (cmap/internal_error.h) if the output arrays do not
///         build (a fault of hexcmap, never of the input).
/// \post `output` builds; report.singularity_preserved and
///       report.components_confirmed say whether the checks of stage 5 hold
///       (they do unless there is a bug: each collapse checks the same).
Align_report align(const Hex_mesh& input, Hex_mesh& output, const Align_options& options = {});

}  // namespace hexcmap
