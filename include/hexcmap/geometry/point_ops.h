// hexcmap/geometry/point_ops.h -- the few vector operations on Point3 that
// the geometry code needs (header only, no CGAL).
#pragma once

#include <cmath>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// a - b.
inline Point3 sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
/// The dot product of a and b.
inline double dot(const Point3& a, const Point3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
/// The cross product a x b.
inline Point3 cross(const Point3& a, const Point3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
/// a / |a|, or a itself when it is zero.
inline Point3 unit(Point3 a) {
  const double n = std::sqrt(dot(a, a));
  if (n > 0)
    for (double& x : a) x /= n;
  return a;
}
/// |a - b|^2.
inline double squared_distance(const Point3& a, const Point3& b) {
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
}
/// |a - b|.
inline double distance(const Point3& a, const Point3& b) { return std::sqrt(squared_distance(a, b)); }

}  // namespace hexcmap
