// Test support: how far a mesh's singular curves lie from another's.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <unordered_map>
#include <vector>

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/io/hex_mesh.h"

namespace hexcmap {

/// The irregular edges of a mesh as segments (vertex pairs).
inline std::vector<std::array<std::uint32_t, 2>> irregular_edges(const Hex_mesh& m) {
  std::unordered_map<std::uint64_t, int> around;
  std::map<std::array<std::uint32_t, 4>, int> quads;
  const auto key = [](const Hex_vertices& h, const std::array<int, 4>& f) {
    std::array<std::uint32_t, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (const Hex_vertices& h : m.hexes) {
    for (const auto& e : hex_edges) ++around[edge_key(h[e[0]], h[e[1]])];
    for (const auto& f : hex_faces_outward) ++quads[key(h, f)];
  }
  std::set<std::uint64_t> boundary;
  for (const Hex_vertices& h : m.hexes)
    for (const auto& f : hex_faces_outward)
      if (quads[key(h, f)] == 1)
        for (int i = 0; i < 4; ++i) boundary.insert(edge_key(h[f[i]], h[f[(i + 1) % 4]]));
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const auto& [e, n] : around)
    if (n != (boundary.count(e) ? 2 : 4))
      out.push_back({static_cast<std::uint32_t>(e >> 32), static_cast<std::uint32_t>(e & 0xffffffffu)});
  return out;
}

inline double segment_distance(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = sub(b, a), ap = sub(p, a);
  const double t = std::clamp(dot(ap, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
  return distance(p, Point3{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

/// The largest distance from a vertex of an irregular edge of `out` to the
/// irregular edges of `in`.
inline double singular_curve_drift(const Hex_mesh& in, const Hex_mesh& out) {
  const auto segments = irregular_edges(in);
  double worst = 0;
  for (const auto& e : irregular_edges(out))
    for (const std::uint32_t v : e) {
      double best = HUGE_VAL;
      for (const auto& s : segments)
        best = std::min(best, segment_distance(out.points[v], in.points[s[0]], in.points[s[1]]));
      worst = std::max(worst, best);
    }
  return worst;
}

}  // namespace hexcmap
