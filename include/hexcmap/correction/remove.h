// hexcmap/correction/remove.h -- the paper's alignment loop (§4.1) with the
// candidate correction as its removal: each removal corrects the top-ranked
// candidate (correction/correction.h) and re-parameterizes the mesh from
// the simplified base-complex B' (reparam/reparameterize.h), so that the
// next removal starts from a mesh whose base-complex is B'.  Plain arrays.
//
// One removal:
//  1. the mesh's base-complex and its candidates, ranked by W (§4.2-4.3);
//  2. the first candidate, in rank order, that the correction accepts and
//     whose re-parameterization passes the checks below; a candidate the
//     correction refuses because a side is one hex thick (Fig. 13) is tried
//     again once after the mesh is re-parameterized from its own
//     base-complex with at least two hex edges per B-edge (the paper's
//     step 4: "re-parameterize H guided by B", inserting layers only);
//  3. the re-parameterized mesh is put back on the input's singular curves
//     (below) and relaxed: guarded smoothing (geometry/smooth.h) of the
//     vertices inside the volume and off the singular curves; then, where
//     hexes are still inverted, untangling (geometry/untangle.h) within
//     three vertex rings of them, the boundary vertices sliding on the
//     input's surface and feature curves (corners and singular-curve
//     vertices fixed), kept when it leaves fewer inverted.  Which vertices
//     are corners, curve or surface points is carried from the input's
//     features through each re-parameterization (Reparam_options::
//     features), not detected again on the staircase boundary, whose kinks
//     would read as corners and hold hexes folded;
//  4. checks of the re-parameterized mesh: its base-complex is valid, has
//     fewer components than before and the blocks of B', its singularity
//     signature (without lengths) is the input's, and no hex is inverted
//     (so the staircases of B''s faces, sampled onto lattices, never pile
//     up folds over the removals for the final geometry to inherit);
//     otherwise the candidate is skipped with the reason and the mesh is
//     unchanged.
// The loop ends after max_removals removals, or when no candidate passes.
// Every mesh of the loop has target_hexes hexes (re-parameterization
// discretizes to it).  B-edges are sampled by arc length along the chains
// of the mesh before, so the singular curves of each mesh lie on the
// chords of the one before; each is then put back on the input's
// (snap_singular_curves), so that they do not drift over the removals.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "hexcmap/correction/correction.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/geometry/features.h"

namespace hexcmap {

/// How remove_by_correction runs (see the header comment).
/// remove_by_correction's options; correction_removal_options_problem says
/// which values it refuses.
struct Correction_removal_options {
  std::size_t max_removals = std::numeric_limits<std::size_t>::max();  ///< the paper's p
  double alpha = 6.0;            ///< of W (§4.3)
  /// Degrees; the input's features (detect_features), which the loop carries
  /// and its meshes slide on, as align's final remesh reads them.
  double feature_angle = 35.0;
  std::size_t target_hexes = 0;  ///< 0: the input's hex count
  Correction_options correction;  ///< for each correct_candidate
  bool keep_meshes = false;      ///< keep the mesh after each removal (report.meshes)
  std::function<void(const struct Correction_step&)> progress;  ///< after each removal
};

/// One removal kept.
struct Correction_step {
  ///@{ The removal's number (1, 2, ...); B's components and the hexes after it.
  std::size_t removal = 0, components_after = 0, hexes_after = 0;
  ///@}
  double weight = 0;  ///< the candidate's W
  bool refined = false;  ///< the mesh was re-parameterized with two layers first
  double sj_min = 0;  ///< the re-parameterized mesh's scaled Jacobian minimum
  Correction_report correction;  ///< of the candidate removed
};

/// A candidate tried and not kept.
struct Correction_skip {
  std::size_t removal = 0;  ///< during which removal
  double weight = 0;        ///< the candidate's W
  std::string reason;       ///< the correction's problem, or the check that failed
};

/// What remove_by_correction did.
struct Correction_removal_report {
  ///@{ B's components before and after the loop.
  std::size_t components_before = 0, components_after = 0;
  ///@}
  std::size_t candidates_at_start = 0;  ///< candidates of the input
  std::vector<Correction_step> steps;   ///< the removals kept, in order
  std::vector<Correction_skip> skipped; ///< the candidates tried and not kept
  std::size_t refinements = 0;          ///< re-parameterizations with two layers (Fig. 13)
  std::string stopped;  ///< why the loop ended
  std::vector<Hex_mesh> meshes;  ///< with keep_meshes: the mesh after each removal kept
  /// With keep_meshes, by mesh kept: its boundary roles and feature edges,
  /// the input's carried through each re-parameterization
  /// (Reparam_result::features).
  std::vector<Boundary_features> features;
  double seconds = 0;  ///< wall time of the loop
};

/// Why `options` cannot run, or "" when they can: alpha not a finite number
/// >= 0, feature_angle outside [0, 180] degrees, target_hexes above
/// max_target_hexes (reparam/remesh.h), no Yen path to try (correction.paths 0).
std::string correction_removal_options_problem(const Correction_removal_options& options);

/// The loop of the header comment on `mesh`.
/// \pre mesh builds into a valid hex mesh
/// \post mesh is the input, or the last re-parameterized mesh whose checks
///       passed (its base-complex has report.components_after components);
///       a refinement that no removal followed is undone
Correction_removal_report remove_by_correction(Hex_mesh& mesh, const Correction_removal_options& options = {});

}  // namespace hexcmap
