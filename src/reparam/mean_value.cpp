#include "hexcmap/reparam/mean_value.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "hexcmap/geometry/point_ops.h"

namespace hexcmap {
namespace {

// pi - h below this: the centre lies on the triangle.  The deficit pi - h
// grows like the square of the centre's height over the triangle relative to
// its size (8 height^2 over the centroid of a unit equilateral one), so this
// is a height of a few 1e-7 of the size; rounding alone leaves a few 1e-16.
constexpr double on_triangle_tolerance = 1e-12;
// |s_i| below this: the centre lies in the triangle's plane outside it.
// There every c_i is +-1 up to rounding, and s_i = sqrt(1 - c_i^2) turns a
// rounding of 1e-16 in c_i into 1e-8, so the bar must sit above that.
constexpr double in_plane_tolerance = 1e-7;

/// tan(alpha/2) for the angle alpha between the vectors a and b, as
/// sin alpha / (1 + cos alpha) = |a x b| / (|a| |b| + a.b): no inverse
/// trigonometry.  NaN when a or b is zero or alpha = pi.
double tan_half_angle(const Point3& a, const Point3& b) {
  const Point3 n = cross(a, b);
  return std::sqrt(dot(n, n)) / (std::sqrt(dot(a, a) * dot(b, b)) + dot(a, b));
}

/// w / sum(w).  `scale` is the sum of the absolute values of the terms that
/// made up w: a sum not finite or vanishing against it means the input was
/// degenerate, and the caller should fall back to other weights.
std::vector<double> normalized(std::vector<double> w, double scale, const std::string& who) {
  double total = 0;
  for (const double x : w) total += x;
  if (!std::isfinite(total) || !(std::abs(total) > 1e-12 * scale))
    throw std::domain_error(who + ": the total weight is " + std::to_string(total) +
                            " (degenerate input: the centre is not enclosed, or lies on a point or edge)");
  for (double& x : w) x /= total;
  return w;
}

}  // namespace

std::vector<double> mean_value_weights_2d(const Point3& center, const std::vector<Point3>& ring) {
  const std::size_t n = ring.size();
  if (n < 3) throw std::domain_error("mean_value_weights_2d: the ring has fewer than 3 points");
  std::vector<double> t(n);  // t[j] = tan(a_j / 2)
  for (std::size_t j = 0; j < n; ++j) t[j] = tan_half_angle(sub(ring[j], center), sub(ring[(j + 1) % n], center));
  std::vector<double> w(n);
  double scale = 0;
  for (std::size_t j = 0; j < n; ++j) {
    w[j] = (t[(j + n - 1) % n] + t[j]) / distance(ring[j], center);
    scale += std::abs(w[j]);
  }
  return normalized(std::move(w), scale, "mean_value_weights_2d");
}

std::vector<double> mean_value_weights_3d(const Point3& center, const std::vector<Point3>& points,
                                          const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  std::vector<double> w(points.size(), 0.0);
  double scale = 0;
  for (const auto& t : triangles) {
    std::array<double, 3> d, theta, c, s;
    std::array<Point3, 3> u;
    for (int i = 0; i < 3; ++i) {
      if (t[i] >= points.size()) throw std::out_of_range("mean_value_weights_3d: a triangle names no point");
      d[i] = distance(points[t[i]], center);
      if (d[i] == 0) throw std::domain_error("mean_value_weights_3d: a surface point lies at the centre");
      u[i] = unit(sub(points[t[i]], center));
    }
    // theta_i is the arc of the spherical triangle opposite corner i, from
    // its chord; sin(theta_i) then reads as sin of that arc.
    double h = 0;
    for (int i = 0; i < 3; ++i) {
      const Point3 chord = sub(u[(i + 1) % 3], u[(i + 2) % 3]);
      theta[i] = 2 * std::asin(std::clamp(std::sqrt(dot(chord, chord)) / 2, 0.0, 1.0));
      h += theta[i] / 2;
    }
    if (std::numbers::pi - h < on_triangle_tolerance) {
      // Barycentric: corner i's weight is the area of the sub-triangle
      // x p_{i+1} p_{i+2}, half of d_{i+1} d_{i+2} sin(theta_i).
      std::vector<double> b(points.size(), 0.0);
      double b_scale = 0;
      for (int i = 0; i < 3; ++i) {
        const double bi = std::sin(theta[i]) * d[(i + 1) % 3] * d[(i + 2) % 3];
        b[t[i]] += bi;
        b_scale += std::abs(bi);
      }
      return normalized(std::move(b), b_scale, "mean_value_weights_3d");
    }
    // The sign of det makes s_i, and so the weights, change sign together
    // when all triangles flip: the normalization cancels it.
    const double det = dot(u[0], cross(u[1], u[2]));
    const double sign = det > 0 ? 1.0 : det < 0 ? -1.0 : 0.0;
    bool in_plane = false;
    for (int i = 0; i < 3; ++i) {
      const double next = theta[(i + 1) % 3], prev = theta[(i + 2) % 3];
      c[i] = std::clamp(2 * std::sin(h) * std::sin(h - theta[i]) / (std::sin(next) * std::sin(prev)) - 1, -1.0, 1.0);
      s[i] = sign * std::sqrt(1 - c[i] * c[i]);
      in_plane = in_plane || std::abs(s[i]) < in_plane_tolerance;
    }
    if (in_plane) continue;  // its spherical image is an arc: no contribution
    for (int i = 0; i < 3; ++i) {
      const int n = (i + 1) % 3, p = (i + 2) % 3;
      const double wi = (theta[i] - c[n] * theta[p] - c[p] * theta[n]) / (d[i] * std::sin(theta[n]) * s[p]);
      w[t[i]] += wi;
      scale += std::abs(wi);
    }
  }
  return normalized(std::move(w), scale, "mean_value_weights_3d");
}

}  // namespace hexcmap
