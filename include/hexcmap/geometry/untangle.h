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
// vertices.  Fixed vertices (the boundary, typically) do not move.
#pragma once

#include <vector>

#include "hexcmap/io/hex_mesh.h"

namespace hexcmap {

struct Untangle_options {
  int outer_iterations = 30;
  int inner_iterations = 60;
};

struct Untangle_report {
  int outer_iterations = 0;
  std::size_t inverted_corners_before = 0, inverted_corners_after = 0;
};

/// \pre fixed.size() == mesh.points.size()
Untangle_report untangle(Hex_mesh& mesh, const std::vector<char>& fixed, const Untangle_options& o = {});

}  // namespace hexcmap
