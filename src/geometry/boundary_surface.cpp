#include "hexcmap/geometry/boundary_surface.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <list>
#include <thread>
#include <unordered_set>
#include <utility>

#include <CGAL/AABB_triangle_primitive.h>

#include "../cmap/face_matching.h"
#include "aabb_tree.h"

namespace hexcmap {

std::vector<std::array<std::uint32_t, 4>> boundary_quads(const Hex_mesh& mesh) {
  const detail::Face_matching m = detail::match_faces(mesh);
  std::vector<std::array<std::uint32_t, 4>> quads;
  quads.reserve(m.boundary_faces);
  for (std::uint32_t fs = 0; fs < m.opposite.size(); ++fs) {
    if (m.opposite[fs] != detail::no_face) continue;
    const auto& h = mesh.hexes[fs / 6];
    const auto& o = hex_faces_outward[fs % 6];
    quads.push_back({h[o[0]], h[o[1]], h[o[2]], h[o[3]]});
  }
  return quads;
}

namespace {
using geometry_detail::K;
using geometry_detail::kernel_point;
using Triangle = K::Triangle_3;
}  // namespace

/// The triangles of the boundary quads (4 a quad, at its centroid), in `objects`.
struct Boundary_surface::Tree : geometry_detail::Owned_aabb_tree<Triangle, CGAL::AABB_triangle_primitive> {};

Boundary_surface::Boundary_surface(const Hex_mesh& mesh) : tree_(std::make_unique<Tree>()) {
  quads_ = boundary_quads(mesh);
  const auto& quads = quads_;
  std::vector<char> used(mesh.points.size(), 0);
  Point3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const auto& q : quads) {
    Point3 c{0, 0, 0};
    for (const auto v : q)
      for (int k = 0; k < 3; ++k) c[k] += mesh.points[v][k] / 4;
    samples_.push_back(c);
    for (int i = 0; i < 4; ++i) {
      const auto v = q[i];
      tree_->objects.emplace_back(kernel_point(mesh.points[v]), kernel_point(mesh.points[q[(i + 1) % 4]]), kernel_point(c));
      if (!used[v]) {
        used[v] = 1;
        samples_.push_back(mesh.points[v]);
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mesh.points[v][k]), hi[k] = std::max(hi[k], mesh.points[v][k]);
      }
    }
  }
  tree_->tree.insert(tree_->objects.cbegin(), tree_->objects.cend());
  tree_->tree.accelerate_distance_queries();
  diagonal_ = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                        (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

Boundary_surface::~Boundary_surface() = default;

Point3 Boundary_surface::closest_point(const Point3& p) const {
  const K::Point_3 c = tree_->tree.closest_point(kernel_point(p));
  return {c.x(), c.y(), c.z()};
}

Point3 Boundary_surface::closest_point(const Point3& p, Point3& normal) const {
  const auto [c, it] = tree_->tree.closest_point_and_primitive(kernel_point(p));
  const K::Vector_3 n = it->supporting_plane().orthogonal_vector();
  const double len = std::sqrt(n.squared_length());
  normal = len > 0 ? Point3{n.x() / len, n.y() / len, n.z() / len} : Point3{0, 0, 0};
  return {c.x(), c.y(), c.z()};
}

Point3 Boundary_surface::closest_point(const Point3& p, Location& where) const {
  const auto [c, it] = tree_->tree.closest_point_and_primitive(kernel_point(p));
  const std::size_t t = static_cast<std::size_t>(it - tree_->objects.cbegin());
  const int i = static_cast<int>(t % 4);
  where.quad = quads_[t / 4];
  // Barycentric coordinates of c in the triangle (q_i, q_i+1, centroid).
  const Triangle& tr = *it;
  const K::Vector_3 v0 = tr[1] - tr[0], v1 = tr[2] - tr[0], v2 = c - tr[0];
  const double d00 = v0 * v0, d01 = v0 * v1, d11 = v1 * v1, d20 = v2 * v0, d21 = v2 * v1;
  const double den = d00 * d11 - d01 * d01;
  double lb = den > 0 ? (d11 * d20 - d01 * d21) / den : 0, lc = den > 0 ? (d00 * d21 - d01 * d20) / den : 0;
  lb = std::clamp(lb, 0.0, 1.0), lc = std::clamp(lc, 0.0, 1.0 - lb);
  const double la = 1 - lb - lc;
  where.weights = {lc / 4, lc / 4, lc / 4, lc / 4};
  where.weights[i] += la;
  where.weights[(i + 1) % 4] += lb;
  return {c.x(), c.y(), c.z()};
}

double Boundary_surface::distance(const Point3& p) const {
  return std::sqrt(tree_->tree.squared_distance(kernel_point(p)));
}

double hausdorff_ratio(const Hex_mesh& mesh, const Hex_mesh& reference) {
  return hausdorff_ratio(mesh, Boundary_surface(reference));
}

namespace {

// A triangle as its three corners in lexicographic order: equal keys, the
// same triangle whatever its corner order.
using Triangle_key = std::array<double, 9>;
Triangle_key key_of(const Triangle& t) {
  std::array<std::array<double, 3>, 3> c;
  for (int i = 0; i < 3; ++i) c[i] = {t[i].x(), t[i].y(), t[i].z()};
  std::sort(c.begin(), c.end());
  return {c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]};
}
struct Triangle_key_hash {
  std::size_t operator()(const Triangle_key& k) const noexcept {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const double x : k) h = (h ^ std::bit_cast<std::uint64_t>(x + 0.0)) * 0x100000001b3ull;  // +0.0: -0 == 0
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace

std::vector<Point3> Boundary_surface::fine_samples(int steps, const Boundary_surface* except) const {
  std::unordered_set<Triangle_key, Triangle_key_hash> shared;
  if (except)
    for (const Triangle& t : except->tree_->objects) shared.insert(key_of(t));
  std::vector<Point3> out;
  out.reserve(tree_->objects.size() * static_cast<std::size_t>((steps + 1) * (steps + 2) / 2));
  for (const Triangle& t : tree_->objects) {
    if (!shared.empty() && shared.count(key_of(t))) continue;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; i + j <= steps; ++j) {
        const double u = static_cast<double>(i) / steps, w = static_cast<double>(j) / steps;
        Point3 p;
        for (int k = 0; k < 3; ++k) p[k] = (1 - u - w) * t[0][k] + u * t[1][k] + w * t[2][k];
        out.push_back(p);
      }
  }
  return out;
}

double Boundary_surface::distance(const Point3& p, Point3& hint) const {
  const K::Point_3 q = kernel_point(p), c = tree_->tree.closest_point(q, kernel_point(hint));
  hint = {c.x(), c.y(), c.z()};
  return std::sqrt(CGAL::squared_distance(q, c));
}

namespace {

/// The farthest of `samples` from `surface`: distance and index (the first
/// of equals), over [begin, end).  Each query starts from the previous
/// one's closest point (consecutive samples lie on one triangle's grid), so
/// the AABB traversal prunes early and skips the KD-tree's hint search.
std::pair<double, std::size_t> farthest(const std::vector<Point3>& samples, const Boundary_surface& surface,
                                        std::size_t begin, std::size_t end) {
  std::pair<double, std::size_t> best{0.0, begin};
  if (begin >= end) return best;
  Point3 hint = surface.closest_point(samples[begin]);
  for (std::size_t i = begin; i < end; ++i) {
    const double d = surface.distance(samples[i], hint);
    if (d > best.first) best = {d, i};
  }
  return best;
}

/// farthest() over all of `samples`, split in contiguous chunks over the
/// threads oneTBB may use (all cores unless a tbb::global_control limits
/// them; at most 8); the result is the serial one: chunks are combined in
/// order, a later chunk winning only when strictly farther.
std::pair<double, std::size_t> farthest(const std::vector<Point3>& samples, const Boundary_surface& surface) {
  const std::size_t cores = std::clamp<std::size_t>(
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism), 1, 8);
  const std::size_t chunks = samples.size() < 4096 ? 1 : cores;
  std::vector<std::pair<double, std::size_t>> part(chunks);
  // The first query builds the AABB tree (lazily, in CGAL): here, before
  // the workers, whose queries are then read-only.
  if (!samples.empty()) surface.distance(samples.front());
  const auto run = [&](std::size_t c) {
    part[c] = farthest(samples, surface, samples.size() * c / chunks, samples.size() * (c + 1) / chunks);
  };
  std::vector<std::thread> workers;
  for (std::size_t c = 1; c < chunks; ++c) workers.emplace_back(run, c);
  run(0);
  for (auto& w : workers) w.join();
  std::pair<double, std::size_t> best = part[0];
  for (std::size_t c = 1; c < chunks; ++c)
    if (part[c].first > best.first) best = part[c];
  return best;
}

}  // namespace

Hausdorff_halves hausdorff_halves(const Boundary_surface& a, const Boundary_surface& b, int steps) {
  Hausdorff_halves h;
  // A triangle both surfaces hold is at distance 0 from the other: only the
  // others are sampled (after a local change, most of the surface).
  h.a_to_b = farthest(a.fine_samples(steps, &b), b).first;
  const std::vector<Point3> of_b = b.fine_samples(steps, &a);
  const auto [d, i] = farthest(of_b, a);
  h.b_to_a = d;
  if (d > 0) h.farthest_of_b = of_b[i];
  return h;
}

double hausdorff_ratio(const Hex_mesh& mesh, const Boundary_surface& b, int steps) {
  const double d = hausdorff_halves(Boundary_surface(mesh), b, steps).max();
  return b.diagonal() > 0 ? d / b.diagonal() : 0;
}

}  // namespace hexcmap
