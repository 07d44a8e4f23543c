// hexcmap/align/align.h -- the alignment job end to end, behind a plain
// interface (no CGAL in this header): read arrays, remove misaligned
// singularities sheet by sheet (§4.1-4.3, by collapse), restore the
// geometry (boundary and features back on the input, untangle, smooth),
// check, report the paper's Table 1 row.
//
// Steps:
//  1. the input's boundary features (geometry/features.h) flag its vertices,
//     so that a collapse keeps corners and feature curves where they were;
//  2. removals: greedy (remove_candidates) or the beam search
//     (search_removals), at most `max_removals` (the paper's p);
//  2'. greedy with `check_each_removal` (the default): one removal at a
//     time, step 3 after each on the region it changed (geometry_rings),
//     the next removal from its positions; a
//     removal after which step 3 leaves hexes inverted (or the scaled
//     Jacobian minimum below removal_sj_floor) is rolled back (the map
//     rebuilt as it was) and its candidate skipped (remove_candidates'
//     `skip`), and the loop goes on; Align_report::rolled_back counts them;
//     with `retry_stretched` such a removal is first done again with the
//     stretched placement (the blocks beside the sheet fill its layers)
//     and kept if step 3 then passes;
//  2b. refinement (collapse/refine.h), when the result of step 3 misses a
//     geometry target: the most stretched hex sheets are split until the
//     hex count is back near a target (default: the input's), as the
//     paper's §5.2 discretizes to a target count; each split keeps the
//     singularity structure and the components; step 3 runs again on the
//     refined mesh and the better of the two results is kept;
//  3. geometry: every vertex takes the role of the input vertex it descends
//     from (Vertex_data::origin): feature-curve vertices are projected onto
//     the input's feature edges, surface vertices onto its boundary; then
//     untangling (geometry/untangle.h) with the boundary sliding on the
//     input, measured against the input's sizes, and guarded smoothing
//     (corners fixed, curve and surface vertices slide); see
//     restore_geometry in src/align/align.cpp for the fallbacks;
//  3b. the search's back-off (search only): where step 3 leaves hexes
//     inverted, steps 2-3 run again with one removal fewer, and so on, as
//     long as the search's component count stays no worse than the greedy
//     order's; the first result with no inverted hex is kept (Align_report
//     ::stopped says so).  A wide late removal is the usual cause: on Joint
//     the search's second removal (width 36) leaves 11 hexes inverted.
//  3c. polish (geometry/smooth.h, polish) of the result of steps 2b-3,
//     in each run of the back-off too: a local max-min of the scaled
//     Jacobian on the vertices of its hexes below 0.5; kept when it leaves
//     no hex inverted, raises the minimum, misses no target the result met
//     and keeps the Hausdorff ratio within the larger of the result's and
//     hausdorff_target (Align_report::polished);
//  3d. the re-parameterization (Align_geometry::reparameterization, the
//     default, with optimize, after at least one removal): the result of steps 2-3c is re-meshed from
//     its own base-complex (reparam/remesh.h) with `target_hexes` hexes
//     (default: the input's), its geometry finished against the input's
//     boundary and features, as the paper's pipeline does after its
//     removals (§5.1-5.2, Fig. 5); kept when it passes its checks, leaves no
//     more hexes inverted than the collapse geometry and misses no target
//     the collapse geometry met (each of the Hausdorff ratio, the scaled
//     Jacobian minimum and mean no worse than the collapse geometry's or
//     within its target); else the collapse geometry stays and a warning
//     says why;
//  4. checks on the output arrays, rebuilt from scratch: they build into a
//     valid map, the singularity signature equals the input's, and the
//     base-complex gives the components the loop reported.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hexcmap/correction/remove.h"
#include "hexcmap/io/hex_mesh.h"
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
  reparameterization,  ///< step 3d: re-meshed from the aligned base-complex
  collapse,            ///< steps 2b-3c only: the collapse's mesh, restored (the Fig. 8a baseline)
};

/// How a candidate is removed.
enum class Align_removal {
  /// correction, or collapse when an option of the collapse steps is set
  /// (uses_collapse_steps) or when the correction removes no candidate
  /// (then Align_report::correction keeps what it tried)
  automatic,
  collapse,    ///< steps 2-3d: the sheet collapsed onto its middle, the geometry restored
  correction,  ///< correction/remove.h: corrected onto a zig-zag quad surface (§4.4), re-parameterized from B'
};

struct Align_options;

/// Whether `o` sets an option of the collapse steps away from its default:
/// the search order, the collapse geometry, check_each_removal off,
/// removal_sj_floor, geometry_rings, retry_stretched, refine or polish off,
/// min_stretch (what Align_removal::automatic takes as asking for the collapse).
bool uses_collapse_steps(const Align_options& o);

/// What align does, step by step (see the header comment); align_options_problem
/// says which values and combinations it refuses.
struct Align_options {
  /// With correction, the steps below are replaced by correction/remove.h's
  /// loop; its result then goes through remesh (reparam/remesh.h) against
  /// the input when `optimize` is on (kept when it passes its checks and
  /// leaves no more hexes inverted and no lower scaled Jacobian minimum than
  /// the mesh as sampled), and through step 4.  Options of the collapse
  /// steps (search, refine, polish, geometry, check_each_removal and the
  /// step 2' knobs) do not apply to it.
  Align_removal removal = Align_removal::automatic;
  std::uint64_t seed = 0;  ///< correction: of its coins among equally good corners
  std::size_t max_removals = std::numeric_limits<std::size_t>::max();  ///< the paper's p
  double alpha = 6.0;              ///< of the weights W (§4.3)
  bool search = false;             ///< --order search (beam over removal orders)
  std::size_t beam_width = 1;       ///< states the search keeps (Search_options)
  std::size_t max_collapses = 400;  ///< budget of the search
  double feature_angle = 35.0;     ///< degrees; see detect_features
  bool optimize = true;            ///< step 3 (off: positions as the collapse leaves them)
  /// Greedy order with `optimize`: step 3 after every removal (step 2'),
  /// and a removal it leaves hexes inverted after is rolled back.
  bool check_each_removal = true;
  /// Step 2': a removal is also rolled back when step 3 leaves the scaled
  /// Jacobian minimum below this floor (0: only when it leaves a hex
  /// inverted, i.e. at or below 0).  Greedy with check_each_removal only.
  double removal_sj_floor = 0;
  /// Step 2': the geometry step after a removal moves only the vertices
  /// within this many rings of hexes of the hexes the removal changed (those
  /// whose 8 points are not those of a hex before it); the others stay where
  /// the previous step left them.  Negative: every vertex moves.  (The
  /// retry_stretched retry always restores the whole mesh.)
  int geometry_rings = 12;
  /// Step 2': before rolling a removal back, do it again from the map as
  /// it was with the stretched placement (collapse.h, Merge_placement) and
  /// run step 3 again; kept if that passes (Align_report::kept_stretched).
  /// Greedy with check_each_removal only.
  bool retry_stretched = false;
  ///@{
  /// The geometry targets: step 3 tries a second untangling (with the
  /// coverage term) when the first leaves inverted hexes or misses
  /// `hausdorff_target`; step 2b is tried when the result misses one of
  /// the three (and has no inverted hex), and kept when it does better.
  double hausdorff_target = 0.01, sj_min_target = 0.25, sj_mean_target = 0.85;
  ///@}
  /// Step 2b: split stretched hex sheets until the
  /// mesh has about `target_hexes` hexes (0: as many as the input), never past 1.15 times
  /// that; only sheets whose parallel edges are on average at least
  /// `min_stretch` times the input's edge lengths there are split.
  bool refine = true;
  std::size_t target_hexes = 0;  ///< \see refine
  double min_stretch = 1.25;     ///< \see refine
  /// Step 3c (with `optimize`).
  bool polish = true;
  /// Step 3d (with `optimize`; without, the geometry is the collapse's).
  Align_geometry geometry = Align_geometry::reparameterization;
  std::function<void(const Align_step&)> progress;  ///< after each removal
  std::function<void(const std::string&)> stage;    ///< at the start of each stage
};

/// What align did: the paper's Table 1 row, and each step's outcome.
struct Align_report {
  ///@{ Hexes of the input and of the output.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  std::size_t hexes_after_removals = 0;  ///< before step 2b and the re-parameterization
  std::size_t sheets_split = 0;  ///< by step 2b, in the result kept (0: not tried or not kept)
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
  ///@{ The input's feature corners and feature-curve vertices (step 1).
  std::size_t feature_corners = 0, feature_curve_vertices = 0;
  ///@}
  std::vector<Align_step> steps;  ///< the removals kept, in order
  std::string stopped;  ///< why the removal loop ended
  std::size_t rolled_back = 0;  ///< step 2': removals rolled back after the geometry step
  std::size_t kept_stretched = 0;  ///< step 2': removals kept on their retry_stretched retry
  bool polished = false;           ///< step 3c's result was kept
  /// Step 3d: whether its result was kept, what it did, and the collapse
  /// geometry's numbers on the same removals (hexes, quality, Hausdorff).
  bool reparameterized = false;
  Reparam_report reparameterization;  ///< step 3d's re-parameterization (when it ran)
  Domain_report structure_optimization;  ///< of the re-parameterized mesh (optimize/domains.h)
  std::size_t hexes_collapse = 0;  ///< hexes of the collapse geometry (steps 2-3c)
  Quality_summary sj_collapse;     ///< scaled Jacobian of the collapse geometry
  double hausdorff_collapse = 0;   ///< Hausdorff ratio of the collapse geometry
  double seconds_reparameterization = 0;  ///< wall time of step 3d
  Align_removal removal = Align_removal::collapse;  ///< the removal that ran (collapse or correction)
  Correction_removal_report correction;  ///< the correction's loop, when it ran
  std::vector<std::string> warnings;  ///< the input's repairs (e.g. a wholly mirrored mesh re-oriented)
  ///@{ Wall time: in all, of the removals, of step 2b, of step 3.
  double seconds = 0, seconds_removals = 0, seconds_refinement = 0, seconds_geometry = 0;
  ///@}
};

/// Why `options` cannot run, or "" when they can: a value out of its range
/// (alpha and the targets finite, feature_angle in [0, 180], removal_sj_floor
/// in [0, 1], beam_width and max_collapses >= 1, min_stretch >= 1), or an
/// option set for a mode it does not apply to (beam_width / max_collapses
/// without search; target_hexes with neither refine nor the
/// re-parameterization; removal_sj_floor,
/// retry_stretched and a geometry_rings other than the default outside the
/// greedy order with optimize and check_each_removal).
std::string align_options_problem(const Align_options& options);

/// The input's scaled Jacobian (report.sj_before) is measured after a wholly
/// mirrored input is re-oriented (report.warnings says so), as `info` does.
/// \pre `input` builds (build_hex_map throws Build_error otherwise)
/// \throws std::invalid_argument when align_options_problem(options) is not "";
///         Internal_error (cmap/internal_error.h) if the output arrays do not
///         build (a fault of hexcmap, never of the input).
/// \post `output` builds; report.singularity_preserved and
///       report.components_confirmed say whether the checks of step 4 hold
///       (they do unless there is a bug: each collapse checks the same).
Align_report align(const Hex_mesh& input, Hex_mesh& output, const Align_options& options = {});

}  // namespace hexcmap
