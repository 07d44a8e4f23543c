#include "hexcmap/quality/scaled_jacobian.h"

#include <algorithm>
#include <cmath>

namespace hexcmap {
namespace {

struct V {
  double x, y, z;
};
V sub(const Point3& a, const Point3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double norm(V a) { return std::sqrt(dot(a, a)); }


/// Normalised triple product, or nullopt-like NaN when a vector vanishes.
double scaled_triple(V a, V b, V c) {
  const double l = norm(a) * norm(b) * norm(c);
  if (!(l > 0) || !std::isfinite(l)) return std::nan("");
  return std::clamp(dot(a, cross(b, c)) / l, -1.0, 1.0);
}

double corner_value(const Hex_points& p, int i) {
  const auto& n = hex_corner_neighbours[i];
  return scaled_triple(sub(p[n[0]], p[i]), sub(p[n[1]], p[i]), sub(p[n[2]], p[i]));
}

double centre_value(const Hex_points& p) {
  auto sum4 = [&](int a, int b, int c, int d) {
    return V{p[a][0] + p[b][0] + p[c][0] + p[d][0], p[a][1] + p[b][1] + p[c][1] + p[d][1],
             p[a][2] + p[b][2] + p[c][2] + p[d][2]};
  };
  auto minus = [](V a, V b) { return V{a.x - b.x, a.y - b.y, a.z - b.z}; };
  const V x1 = minus(sum4(1, 2, 5, 6), sum4(0, 3, 4, 7));
  const V x2 = minus(sum4(2, 3, 6, 7), sum4(0, 1, 4, 5));
  const V x3 = minus(sum4(4, 5, 6, 7), sum4(0, 1, 2, 3));
  return scaled_triple(x1, x2, x3);
}

Hex_points points_of(const Hex_mesh& mesh, const Hex_vertices& h) {
  Hex_points p;
  for (int i = 0; i < 8; ++i) p[i] = mesh.points[h[i]];
  return p;
}

}  // namespace

double scaled_jacobian_corners(const Hex_points& p) {
  double m = 1.0;
  for (int i = 0; i < 8; ++i) {
    const double v = corner_value(p, i);
    if (std::isnan(v)) return degenerate_value;
    m = std::min(m, v);
  }
  return m;
}

double scaled_jacobian(const Hex_points& p) {
  const double c = centre_value(p);
  if (std::isnan(c)) return degenerate_value;
  return std::min(c, scaled_jacobian_corners(p));
}

std::array<double, 9> scaled_jacobian_values(const Hex_points& p) {
  std::array<double, 9> v;
  for (int i = 0; i < 8; ++i) v[i] = corner_value(p, i);
  v[8] = centre_value(p);
  for (double& x : v)
    if (std::isnan(x)) x = degenerate_value;
  return v;
}

bool is_degenerate(const Hex_points& p) {
  if (std::isnan(centre_value(p))) return true;
  for (int i = 0; i < 8; ++i)
    if (std::isnan(corner_value(p, i))) return true;
  return false;
}

std::vector<double> scaled_jacobians(const Hex_mesh& mesh) {
  std::vector<double> r;
  r.reserve(mesh.hexes.size());
  for (const auto& h : mesh.hexes) r.push_back(scaled_jacobian(points_of(mesh, h)));
  return r;
}

Quality_summary summarize_quality(const Hex_mesh& mesh) {
  Quality_summary q;
  q.min = q.min_corners = 1.0;
  double sum = 0, sum_corners = 0;
  for (const auto& h : mesh.hexes) {
    const Hex_points p = points_of(mesh, h);
    const double corners = scaled_jacobian_corners(p);
    const double centre = centre_value(p);
    const bool degenerate = corners == degenerate_value && is_degenerate(p);
    const double full = std::isnan(centre) ? degenerate_value : std::min(centre, corners);
    if (degenerate || std::isnan(centre)) ++q.degenerate;
    if (full <= 0) ++q.inverted;
    q.min = std::min(q.min, full);
    q.min_corners = std::min(q.min_corners, corners);
    sum += full;
    sum_corners += corners;
  }
  const double n = static_cast<double>(mesh.hexes.size());
  q.mean = n > 0 ? sum / n : 0;
  q.mean_corners = n > 0 ? sum_corners / n : 0;
  return q;
}

}  // namespace hexcmap
