// hexcmap/reparam/remesh.h -- `hexcmap remesh`: a hex mesh re-meshed from
// its own base-complex (reparam/reparameterize.h), its geometry finished
// and its structure checked; plain arrays.
//
// Steps: the input's base-complex (report/base_complex_info.h) gives the
// block structure; reparameterize() samples the new mesh with the target
// count (its boundary points lie on the boundary quads of the mesh it was
// sampled from); two geometry trials, the better kept (fewer inverted
// hexes, then the Hausdorff ratio within hausdorff_target, then the higher
// scaled Jacobian minimum): the sampled points, and the same with the
// boundary projected onto the reference (corners stay, feature-curve
// points onto its feature edges, surface points onto its boundary),
// untangled with the boundary sliding where that inverts hexes
// (geometry/untangle.h); each then through guarded smoothing and polish
// (geometry/smooth.h), each stage kept only when it leaves no more hexes
// inverted and does not lower the scaled Jacobian minimum; the shape
// optimization of the better (geometry/shape.h: raises the mean, never
// lowers the minimum), kept when its Hausdorff ratio stays within
// hausdorff_target or the ratio before; coverage repair
// (cover_reference) where the result misses hausdorff_target; then the
// structure optimization of §5.3 (optimize/domains.h: edge and face
// domains re-sampled, each kept only when its hexes get no worse, so it
// never undoes what the local steps reached).  Then the checks: the
// output builds into a valid map, its base-complex has the input's nodes,
// B-edges, B-faces, components and blocks, and its singularity signature
// (without lengths) is the input's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/optimize/domains.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/mesh_info.h"

namespace hexcmap {

/// The most hexes a re-parameterization aims at: its arrays and the output
/// file stay within a few GB.
constexpr std::size_t max_target_hexes = 100'000'000;

/// How remesh runs (see the header comment); remesh_options_problem says
/// which values it refuses.
struct Remesh_options {
  std::size_t target_hexes = 0;  ///< 0: the input's hex count
  double feature_angle = 35.0;   ///< degrees; see detect_features
  bool optimize = true;          ///< off: the sampled positions as they are
  /// The mesh whose boundary and feature curves the geometry slides on and
  /// the Hausdorff ratio is measured against (its features detected with
  /// feature_angle); null: the input itself.  `align` passes its input
  /// while it re-meshes the aligned mesh.
  const Hex_mesh* reference = nullptr;
  /// The input's roles and feature edges, when the caller knows them
  /// (Reparam_result::features of the re-parameterization that made it:
  /// angle detection misreads the staircase boundary of a mesh sampled
  /// from corrected blocks); null: detected on the input with
  /// feature_angle.  \pre by vertex of the input
  const Boundary_features* features = nullptr;
  double hausdorff_target = 0.01;  ///< what the geometry's trials are judged by (see remesh.cpp)
  Stage_callback stage;          ///< at the start of each stage
};

/// The structure both meshes are compared by.
struct Structure_counts {
  ///@{ Base-complex counts (as in Base_complex_info).
  std::size_t nodes = 0, edges = 0, faces = 0, components = 0, blocks = 0;
  ///@}
  std::string signature;  ///< singularity signature without lengths
  /// Member-wise equality.
  friend bool operator==(const Structure_counts&, const Structure_counts&) = default;
};

/// What remesh did and found.
struct Remesh_report {
  Reparam_report reparam;  ///< of the re-parameterization
  ///@{ Hexes of the input and of the output.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  ///@{ Scaled Jacobian of the input, of the sampled mesh, of the output.
  Quality_summary sj_before, sj_sampled, sj_after;
  ///@}
  Shape_report shape;       ///< the shape optimization (geometry/shape.h), when it ran
  bool shape_kept = false;  ///< whether the mesh it optimized was kept (see the header comment)
  Domain_report domains;  ///< the structure optimization (optimize/domains.h), when it ran
  double hausdorff_ratio = 0;  ///< boundary distance / bounding-box diagonal
  ///@{ The structure of the input and of the output.
  Structure_counts structure_before, structure_after;
  ///@}
  /// "" when the output passed the checks; else what differs (then the
  /// output must not be written).
  std::string problem;
  std::vector<std::string> warnings;  ///< the input's repairs (build_hex_map)
  ///@{ Wall time: in all, of the geometry, of the checks.
  double seconds = 0, seconds_geometry = 0, seconds_checks = 0;
  ///@}
};

/// Why `options` cannot run, or "" when they can: target_hexes above
/// max_target_hexes, feature_angle outside [0, 180] degrees, a
/// hausdorff_target that is not a finite number >= 0.
std::string remesh_options_problem(const Remesh_options& options);

/// Re-meshes `input` into `output` as the header comment describes.
/// \pre `input` builds (build_hex_map throws Build_error otherwise; a wholly
///      mirrored input is re-oriented in place)
/// \throws std::invalid_argument when remesh_options_problem(options) is not "";
///         Build_error on an input that is not a manifold hex mesh;
///         Internal_error when its base-complex cannot be built
/// \post report.problem is "" or says which check `output` failed
Remesh_report remesh(Hex_mesh& input, Hex_mesh& output, const Remesh_options& options = {});

}  // namespace hexcmap
