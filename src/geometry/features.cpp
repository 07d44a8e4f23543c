#include "hexcmap/geometry/features.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include <CGAL/AABB_segment_primitive.h>

#include "aabb_tree.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/point_ops.h"

namespace hexcmap {

Boundary_features detect_features(const Hex_mesh& mesh, double angle_degrees, double corner_degrees) {
  Boundary_features f;
  f.role.assign(mesh.points.size(), Vertex_role::interior);
  const auto quads = boundary_quads(mesh);
  // Per boundary edge: the normals of its boundary quads and its hex count.
  struct Edge {
    std::uint32_t a, b;
    Point3 n[2];
    int quads = 0, hexes = 0;
  };
  std::unordered_map<std::uint64_t, Edge> edges;
  edges.reserve(quads.size() * 2);
  for (const auto& q : quads) {
    const Point3 n = unit(cross(sub(mesh.points[q[2]], mesh.points[q[0]]), sub(mesh.points[q[3]], mesh.points[q[1]])));
    for (int i = 0; i < 4; ++i) {
      f.role[q[i]] = Vertex_role::surface;
      Edge& e = edges[edge_key(q[i], q[(i + 1) % 4])];
      e.a = q[i], e.b = q[(i + 1) % 4];
      if (e.quads < 2) e.n[e.quads] = n;
      ++e.quads;
    }
  }
  for (const auto& h : mesh.hexes)
    for (const auto& he : hex_edges)
      if (const auto it = edges.find(edge_key(h[he[0]], h[he[1]])); it != edges.end()) ++it->second.hexes;
  const double cos_sharp = std::cos(angle_degrees * std::numbers::pi / 180.0);
  std::vector<std::vector<std::uint32_t>> feature_neighbours(mesh.points.size());
  for (const auto& [key, e] : edges) {
    const bool sharp = e.hexes != 2 || (e.quads == 2 && dot(e.n[0], e.n[1]) < cos_sharp);
    if (!sharp) continue;
    f.edges.push_back({e.a, e.b});
    feature_neighbours[e.a].push_back(e.b);
    feature_neighbours[e.b].push_back(e.a);
  }
  std::sort(f.edges.begin(), f.edges.end());  // independent of hashing order
  const double cos_turn = std::cos(corner_degrees * std::numbers::pi / 180.0);
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
    const auto& n = feature_neighbours[v];
    if (n.empty()) continue;
    bool corner = n.size() != 2;
    if (!corner) {
      const Point3 d1 = unit(sub(mesh.points[v], mesh.points[n[0]])), d2 = unit(sub(mesh.points[n[1]], mesh.points[v]));
      corner = dot(d1, d2) < cos_turn;
    }
    f.role[v] = corner ? Vertex_role::corner : Vertex_role::curve;
    ++(corner ? f.corners : f.curve_vertices);
  }
  return f;
}

namespace {
using geometry_detail::K;
using geometry_detail::kernel_point;
}  // namespace

/// The feature edges as segments, in `objects`.
struct Feature_curves::Tree : geometry_detail::Owned_aabb_tree<K::Segment_3, CGAL::AABB_segment_primitive> {};

Feature_curves::Feature_curves(const Hex_mesh& mesh, const Boundary_features& features)
    : tree_(std::make_unique<Tree>()) {
  for (const auto& e : features.edges) {
    const Point3 &a = mesh.points[e[0]], &b = mesh.points[e[1]];
    tree_->objects.emplace_back(kernel_point(a), kernel_point(b));
  }
  if (tree_->objects.empty()) return;
  tree_->tree.insert(tree_->objects.cbegin(), tree_->objects.cend());
  tree_->tree.accelerate_distance_queries();
}

Feature_curves::~Feature_curves() = default;

bool Feature_curves::empty() const { return tree_->objects.empty(); }

Point3 Feature_curves::closest_point(const Point3& p) const {
  const K::Point_3 c = tree_->tree.closest_point(kernel_point(p));
  return {c.x(), c.y(), c.z()};
}

Point3 Feature_curves::closest_point(const Point3& p, Point3& tangent) const {
  const auto [c, it] = tree_->tree.closest_point_and_primitive(kernel_point(p));
  const K::Vector_3 t = it->to_vector();
  const double len = std::sqrt(t.squared_length());
  tangent = len > 0 ? Point3{t.x() / len, t.y() / len, t.z() / len} : Point3{0, 0, 0};
  return {c.x(), c.y(), c.z()};
}

}  // namespace hexcmap
