// hexcmap/geometry/untangle.h -- untangling by the foldover-free energy of
// Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov (2021, "Foldover-
// free maps in 50 lines of code", ACM TOG 40(4)); plain arrays.
//
// Per hex corner i with neighbours (a, b, c) (quality/scaled_jacobian.h), J
// = [pa-pi, pb-pi, pc-pi] / s with s the hex's mean edge length at the
// start; D = det J, chi(D, e) = (D + sqrt(e^2 + D^2)) / 2,
//   E = sum over corners of (1 - theta) tr(J^T J) / chi^(2/3) + theta (D^2 + 1) / chi,
// theta = 1/2, finite for inverted corners.  Outer iterations lower e as the
// smallest D rises; each inner minimisation is L-BFGS over the free
// vertices; the energy and its smallest D are those of the hexes with a free
// vertex (the others do not change).  Fixed vertices do not move; boundary
// vertices either are fixed or slide on the reference boundary
// (Untangle_options).
#pragma once

#include <vector>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// How untangle() runs (see the header comment).
struct Untangle_options {
  int outer_iterations = 30;  ///< the most outer iterations (fewer once the smallest D is > 0.05)
  int inner_iterations = 60;  ///< L-BFGS iterations of each inner minimisation
  /// Boundary sliding (set all three, or none): vertices that are not fixed
  /// and whose role is surface or curve move too, held near the reference
  /// by a penalty sliding_weight * (distance to the tangent plane of
  /// `surface`, or to the tangent line of `curves`, at their closest point
  /// / hex scale)^2, refreshed every outer iteration (and every
  /// slide_refresh_iterations), and are projected onto the surface or
  /// curves at the end.  Corners do not move.
  const Boundary_surface* surface = nullptr;
  const Feature_curves* curves = nullptr;         ///< \see surface
  const std::vector<Vertex_role>* role = nullptr; ///< by vertex; \see surface
  double sliding_weight = 100;                    ///< \see surface
  /// With sliding and > 0: the sliding vertices' closest points and
  /// tangents are also refreshed every this many L-BFGS iterations (a
  /// stale tangent lets a vertex wander along it, off a curved reference,
  /// and the end's projection then moves it back).  The L-BFGS restarts.
  int slide_refresh_iterations = 0;
  /// Coverage, with sliding: each sample of `surface` pulls the closest
  /// point of the mesh's own boundary toward it (weight coverage_weight /
  /// hex scale^2, spread over that quad's vertices), so that no part of the
  /// reference is left uncovered (the other half of the Hausdorff distance).
  double coverage_weight = 0;
  /// Per hex, the length J is divided by; empty: the hex's mean edge length
  /// at the start (each hex then keeps its size; a reference taken from the
  /// input evens out hexes a collapse stretched).
  std::vector<double> hex_scale;
};

/// What untangle() did.
struct Untangle_report {
  int outer_iterations = 0;  ///< outer iterations run
  ///@{ Hex corners with det J <= 0, before and after.
  std::size_t inverted_corners_before = 0, inverted_corners_after = 0;
  ///@}
};

/// Moves the vertices of `mesh` that are not `fixed` to lower the energy E
/// of the header comment.
/// \pre fixed.size() == mesh.points.size()
Untangle_report untangle(Hex_mesh& mesh, const std::vector<char>& fixed, const Untangle_options& o = {});

/// \pre role.size() == mesh.points.size()
/// untangle() with the corners of `role` fixed and the boundary sliding on
/// `surface` and `curves` by `role` (o's surface, curves and role are set
/// to these; its other fields are kept).
Untangle_report untangle_sliding(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                                 const std::vector<Vertex_role>& role, Untangle_options o = {});

}  // namespace hexcmap
