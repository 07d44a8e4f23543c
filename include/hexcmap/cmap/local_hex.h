// hexcmap/cmap/local_hex.h -- the combinatorics of one hexahedron, as
// static tables of its 24 dart slots (slot s = 4 f + i: quad f of
// hex_faces_outward, position i of its beta1 cycle, pointing inwards).
// Shared by the builder, the frame, the validity check and Hex_index.
#pragma once

#include <array>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::local_hex {

/// Quad f as its beta1 cycle (inward normal): reverse of hex_faces_outward.
inline constexpr std::array<std::array<int, 4>, 6> inward = [] {
  std::array<std::array<int, 4>, 6> r{};
  for (int f = 0; f < 6; ++f) {
    const auto& o = hex_faces_outward[f];
    r[f] = {o[0], o[3], o[2], o[1]};
  }
  return r;
}();

/// Dart slot s = 4 f + i runs from corner origin(s) to corner target(s).
constexpr int origin(int s) { return inward[s / 4][s % 4]; }
constexpr int target(int s) { return inward[s / 4][(s % 4 + 1) % 4]; }  ///< \see origin
/// beta1 inside the hex: the next slot around the same quad.
constexpr int next(int s) { return 4 * (s / 4) + (s % 4 + 1) % 4; }

/// beta2 inside the hex: the slot on the same edge, reversed, in another quad.
inline constexpr std::array<int, 24> beta2 = [] {
  std::array<int, 24> r{};
  for (int s = 0; s < 24; ++s)
    for (int t = 0; t < 24; ++t)
      if (t / 4 != s / 4 && origin(t) == target(s) && target(t) == origin(s)) r[s] = t;
  return r;
}();

/// Index 0..11 of the hex edge between corners a and b (in hex_edges).
constexpr int edge_index(int a, int b) {
  for (int e = 0; e < 12; ++e)
    if ((hex_edges[e][0] == a && hex_edges[e][1] == b) ||
        (hex_edges[e][0] == b && hex_edges[e][1] == a))
      return e;
  return -1;
}

}  // namespace hexcmap::local_hex
