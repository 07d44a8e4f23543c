// hexcmap/reparam/mean_value.h -- mean value weights of a point over its
// 1-ring polygon (Floater 2003) and over a closed triangulated surface
// around it (Ju, Schaefer, Warren 2005), the weights the re-parameterization
// (reparam/reparameterize.h, the paper's §5.1) builds its linear systems from.
//
// Both are normalized to sum 1 and have linear precision where their
// preconditions hold: sum_i w_i p_i = center.  Both are plain arrays, no CGAL.
// The 3D weights lose accuracy as the centre nears the surface (there the
// c_i approach -1 and s_i = sqrt(1 - c_i^2) cancels); a centre within a
// few 1e-7 of a triangle's size from it is taken to lie on it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// Floater's (2003) mean value weights of `center` over its ordered 1-ring
/// `ring` (a closed polygon p_0..p_{n-1}, p_n = p_0), angles measured in 3D:
///   a_j = angle at center between p_j and p_{j+1},
///   w_j = (tan(a_{j-1}/2) + tan(a_j/2)) / |p_j - center|, then normalized to sum 1.
/// The weights are positive (every tan(a_j/2) > 0); for a planar ring
/// star-shaped around center they have linear precision.
/// \pre ring.size() >= 3; no ring point at center; every a_j < pi
/// \throws std::domain_error when ring.size() < 3 or the total weight is not
///         finite or zero (a ring point at center, center on an edge, all
///         points on one ray from center).
std::vector<double> mean_value_weights_2d(const Point3& center, const std::vector<Point3>& ring);

/// Ju, Schaefer, Warren (2005) 3D mean value weights of `center` with respect to the closed
/// triangulated surface (points, triangles) around it, triangles oriented consistently
/// (either all outward or all inward: the result is the same), normalized to sum 1.
/// Per triangle with u_i = (p_i - x)/d_i: theta_i = 2 asin(|u_{i+1} - u_{i-1}| / 2), h = sum(theta)/2;
/// if pi - h is tiny, x lies on the triangle: that triangle's 2D barycentric coordinates are the result;
/// c_i = 2 sin(h) sin(h - theta_i) / (sin theta_{i+1} sin theta_{i-1}) - 1,
/// s_i = sign(det[u_0,u_1,u_2]) sqrt(1 - c_i^2); if some |s_i| is tiny, x is in the triangle's plane outside it: skip the triangle;
/// w_i += (theta_i - c_{i+1} theta_{i-1} - c_{i-1} theta_{i+1}) / (d_i sin theta_{i+1} s_{i-1}).
/// The result has one weight per point; points no triangle uses get 0.
/// Positive for a convex polyhedron (Floater, Kos, Reimers 2005); on a
/// star-shaped one some weights may be negative.
/// \pre the surface encloses center (a star-shaped polyhedron whose kernel holds it: then the weights give
///      linear precision, sum_i w_i p_i = center); no point at center.
/// \throws std::out_of_range when a triangle names a point >= points.size();
///         std::domain_error when a triangle's point lies at center, or the
///         total weight is not finite or vanishes against the sum of the
///         absolute contributions (no triangles, all triangles skipped, or
///         contributions that cancel: the surface does not enclose center).
std::vector<double> mean_value_weights_3d(const Point3& center, const std::vector<Point3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles);

}  // namespace hexcmap
