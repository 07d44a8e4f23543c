// hexcmap/report/mesh_info.h -- the `hexcmap info` analysis behind a plain
// interface (no CGAL in this header): build the map, check it, extract the
// singularity structure, measure quality, time every stage.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "hexcmap/cmap/build_error.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {

/// The wall time of one stage of an analysis.
struct Stage_time {
  std::string stage;  ///< as passed to the Stage_callback
  double seconds = 0; ///< wall time
};

/// One singular curve, as plain arrays.
struct Curve_summary {
  std::string type;  ///< "I3", "B1", ...
  int valence = 0;        ///< of each of its mesh edges
  bool boundary = false;  ///< a curve on the boundary
  bool closed = false;    ///< a ring with no node
  Polyline line;     ///< vertex ids along the curve
};

/// What `hexcmap info` reports on a mesh: counts, singularity structure,
/// quality and validity.
struct Mesh_info {
  ///@{ Cells of each dimension (Cell_counts).
  std::size_t vertices = 0, hexes = 0, edges = 0, faces = 0;
  ///@}
  ///@{ Cells on the boundary.
  std::size_t boundary_faces = 0, boundary_vertices = 0;
  ///@}
  std::int64_t euler = 0;  ///< V - E + F - C
  std::map<std::string, std::size_t> valence_histogram;  ///< irregular edges
  ///@{ As in Singularity_structure.
  std::size_t irregular_edges = 0, singular_nodes = 0, open_curves = 0, closed_curves = 0;
  ///@}
  std::map<std::string, std::size_t> curves_by_type;     ///< "I3 open" -> n
  std::vector<Curve_summary> curves;  ///< the singular curves
  Quality_summary quality;            ///< scaled Jacobian summary
  std::vector<double> scaled_jacobian;  ///< per hex, 9-value form
  bool valid = false;                   ///< check_validity holds
  std::string validity;                 ///< "valid" or the failed clause
  std::vector<std::string> warnings;    ///< the builder's (Build_report::warnings)
  std::vector<Stage_time> times;        ///< in the order the stages ran
};

/// Called at the start of each stage with its name (for progress lines).
using Stage_callback = std::function<void(const std::string& stage)>;

/// Builds the map of `mesh` (which may be re-oriented, see build_hex_map),
/// checks it, extracts the singularity structure and measures quality.
/// \throws Build_error when the mesh is not a manifold hex mesh.
Mesh_info analyze_mesh(Hex_mesh& mesh, const Stage_callback& on_stage = {});

/// Builds the map of `mesh` and checks it, nothing more: what `convert`
/// runs before writing, so that it never writes a mesh it could not read.
/// \throws Build_error when the mesh is not a manifold hex mesh or the map
///         fails check_validity.  \returns the builder's warnings.
std::vector<std::string> check_hex_mesh(Hex_mesh& mesh);

}  // namespace hexcmap
