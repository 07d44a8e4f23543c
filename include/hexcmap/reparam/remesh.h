// hexcmap/reparam/remesh.h -- `hexcmap remesh`: a hex mesh re-meshed from
// its own base-complex (reparam/reparameterize.h), its geometry finished
// and its structure checked; plain arrays.
//
// Steps: the input's base-complex (report/base_complex_info.h) gives the
// block structure; reparameterize() samples the new mesh with the target
// count; its boundary vertices go onto the input's (corners where they
// were, feature-curve points onto the input's feature edges, surface points
// onto its boundary); where hexes are inverted, untangling with the
// boundary sliding on the input (geometry/untangle.h); guarded smoothing and
// polish (geometry/smooth.h), each kept only when it leaves no hex inverted
// and does not lower the scaled Jacobian minimum.  Then the checks: the
// output builds into a valid map, its base-complex has the input's nodes,
// B-edges, B-faces, components and blocks, and its singularity signature
// (without lengths) is the input's.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "hexcmap/io/hex_mesh.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/mesh_info.h"

namespace hexcmap {

struct Remesh_options {
  std::size_t target_hexes = 0;  ///< 0: the input's hex count
  double feature_angle = 35.0;   ///< degrees; see detect_features
  bool optimize = true;          ///< off: the sampled positions as they are
  Stage_callback stage;          ///< at the start of each stage
};

/// The structure both meshes are compared by.
struct Structure_counts {
  std::size_t nodes = 0, edges = 0, faces = 0, components = 0, blocks = 0;
  std::string signature;  ///< singularity signature without lengths
  friend bool operator==(const Structure_counts&, const Structure_counts&) = default;
};

struct Remesh_report {
  Reparam_report reparam;
  std::size_t hexes_before = 0, hexes_after = 0;
  Quality_summary sj_before, sj_sampled, sj_after;
  double hausdorff_ratio = 0;  ///< boundary distance / bounding-box diagonal
  Structure_counts structure_before, structure_after;
  /// "" when the output passed the checks; else what differs (then the
  /// output must not be written).
  std::string problem;
  std::vector<std::string> warnings;  ///< the input's repairs (build_hex_map)
  double seconds = 0, seconds_geometry = 0, seconds_checks = 0;
};

/// \pre `input` builds (build_hex_map throws Build_error otherwise; a wholly
///      mirrored input is re-oriented in place)
/// \throws Build_error on an input that is not a manifold hex mesh;
///         Internal_error when its base-complex cannot be built
/// \post report.problem is "" or says which check `output` failed
Remesh_report remesh(Hex_mesh& input, Hex_mesh& output, const Remesh_options& options = {});

}  // namespace hexcmap
