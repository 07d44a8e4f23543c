// hex_volume: the volume the re-parameterization tests judge hexes by.
#pragma once

#include <Eigen/Dense>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::test {

/// A hex's volume with each quad cut into 4 triangles at its centroid: the
/// same from each of its 24 vertex orders (exact for a parallelepiped).
inline double hex_volume(const Hex_mesh& m, const Hex_vertices& h) {
  const auto p = [&](int c) { return Eigen::Vector3d(m.points[h[c]].data()); };
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (int c = 0; c < 8; ++c) centre += p(c) / 8;
  double v = 0;
  for (const auto& f : hex_faces_outward) {
    const Eigen::Vector3d mid = (p(f[0]) + p(f[1]) + p(f[2]) + p(f[3])) / 4 - centre;
    for (int e = 0; e < 4; ++e) v += mid.dot((p(f[e]) - centre).cross(p(f[(e + 1) % 4]) - centre)) / 6;
  }
  return v;
}

}  // namespace hexcmap::test
