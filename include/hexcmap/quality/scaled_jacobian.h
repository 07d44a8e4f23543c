// hexcmap/quality/scaled_jacobian.h -- the scaled Jacobian of hexahedra.
//
// Formulas of Verdict (Stimpson et al. 2007, "The Verdict Geometric Quality
// Library", hex scaled Jacobian).  Corners in core/hex_mesh.h order; corner i
// uses the edge vectors to its neighbours (a, b, c):
//   0:(1,3,4) 1:(2,0,5) 2:(3,1,6) 3:(0,2,7) 4:(7,5,0) 5:(4,6,1) 6:(5,7,2) 7:(6,4,3)
//   SJ_i = det[pa-pi, pb-pi, pc-pi] / (|pa-pi| |pb-pi| |pc-pi|)
// and the centre value from the principal axes
//   X1 = (p1+p2+p5+p6)-(p0+p3+p4+p7), X2 = (p2+p3+p6+p7)-(p0+p1+p4+p5),
//   X3 = (p4+p5+p6+p7)-(p0+p1+p2+p3),  SJ_c = X1.(X2 x X3) / (|X1||X2||X3|).
// Unit cube: 1.  Values lie in [-1, 1].
//
// Degenerate hexes: where a needed edge or axis has zero length, Verdict
// returns 1e30, which silently drops the hex from a minimum.  hexcmap
// returns degenerate_value = -1 instead (the worst value) and counts the hex
// in Quality_summary::degenerate.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// The scaled Jacobian given where a needed edge or axis has zero length
/// (the value is undefined there): the worst value, as for an inverted hex.
inline constexpr double degenerate_value = -1.0;

/// The three neighbours (a, b, c) of each hex corner, ordered so that the
/// unit cube's corner Jacobians det[pa-pi, pb-pi, pc-pi] are positive.
inline constexpr int hex_corner_neighbours[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                                    {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

using Hex_points = std::array<Point3, 8>;  ///< a hex's corners in core/hex_mesh.h order

/// min over the 8 corner values (the paper's first author's code).
double scaled_jacobian_corners(const Hex_points& p);
/// min over the 8 corner values and the centre value (Verdict, VTK).
double scaled_jacobian(const Hex_points& p);
/// The 9 values scaled_jacobian takes the minimum of: corners 0..7, then
/// the centre; degenerate_value where a needed vector vanishes.
std::array<double, 9> scaled_jacobian_values(const Hex_points& p);
/// true when some needed edge or axis has zero length.
bool is_degenerate(const Hex_points& p);

/// The scaled Jacobian of a mesh's hexes, as summarize_quality measures it.
struct Quality_summary {
  ///@{
  double min = 0, mean = 0;                  ///< 9-value form (Verdict)
  ///@}
  ///@{
  double min_corners = 0, mean_corners = 0;  ///< 8-corner form
  ///@}
  std::size_t inverted = 0;    ///< hexes with 9-value scaled Jacobian <= 0 (degenerate included)
  std::size_t degenerate = 0;  ///< hexes with a zero-length edge or axis
};

/// Per-hex 9-value scaled Jacobian, in hex order.
std::vector<double> scaled_jacobians(const Hex_mesh& mesh);
/// Min / mean in both forms, inverted and degenerate counts.
/// \pre !mesh.hexes.empty()
Quality_summary summarize_quality(const Hex_mesh& mesh);

}  // namespace hexcmap
