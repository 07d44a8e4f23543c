#include "hexcmap/geometry/smooth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "hexcmap/geometry/point_ops.h"

namespace hexcmap {
namespace {

/// The quality of a vertex's hexes, compared lexicographically: fewer
/// inverted hexes, then a higher minimum, then a higher mean; where both
/// minima are at or above `floor`, by the mean alone, a rise of the sum of
/// less than `gain` not counting.
struct Local_quality {
  std::size_t inverted = 0;
  double min = 1.0, sum = 0;
  bool better_than(const Local_quality& o, double floor = 2.0, double gain = 0) const {
    if (inverted != o.inverted) return inverted < o.inverted;
    if (min >= floor && o.min >= floor) return sum > o.sum + gain;
    if (min > o.min + 1e-9) return true;
    if (min < o.min - 1e-9) return false;
    return sum > o.sum + 1e-9;
  }
};

Local_quality local_quality(const Hex_mesh& mesh, const std::vector<std::uint32_t>& hexes) {
  Local_quality q;
  for (const std::uint32_t h : hexes) {
    Hex_points p;
    for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
    const double sj = scaled_jacobian(p);
    q.min = std::min(q.min, sj);
    q.sum += sj;
    q.inverted += sj <= 0;
  }
  return q;
}

/// p moved onto what a vertex of role `role` slides on (unchanged for an
/// interior vertex; a corner is never moved by the callers).
Point3 onto_role(Vertex_role role, const Point3& p, const Boundary_surface& surface, const Feature_curves& curves) {
  if (role == Vertex_role::surface) return surface.closest_point(p);
  if (role == Vertex_role::curve) return curves.closest_point(p);
  return p;
}

/// Vertex v of `mesh` moved to the best of `trials`, each first moved onto
/// what its role slides on (onto_role), by Local_quality::better_than (with
/// `floor` and `gain`) on `hexes` (v's hexes, of quality `current` where v
/// is); it stays where it is when none beats that.  Returns whether it moved.
bool move_to_best_trial(Hex_mesh& mesh, std::uint32_t v, const std::vector<std::uint32_t>& hexes,
                        const std::vector<Point3>& trials, Vertex_role role, const Boundary_surface& surface,
                        const Feature_curves& curves, const Local_quality& current, double floor = 2.0, double gain = 0) {
  const Point3 old = mesh.points[v];
  Local_quality best = current;
  Point3 best_p = old;
  for (const Point3& trial : trials) {
    const Point3 p = onto_role(role, trial, surface, curves);
    mesh.points[v] = p;
    const Local_quality q = local_quality(mesh, hexes);
    if (q.better_than(best, floor, gain)) best = q, best_p = p;
  }
  mesh.points[v] = best_p;
  return best_p != old;
}

/// Mean length of the edges at vertex v in `hexes` (each counted once per hex).
double mean_edge_at(const Hex_mesh& mesh, const std::vector<std::uint32_t>& hexes, std::uint32_t v) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto h : hexes)
    for (const auto& e : hex_edges) {
      const auto a = mesh.hexes[h][e[0]], b = mesh.hexes[h][e[1]];
      if (a == v || b == v) sum += distance(mesh.points[a], mesh.points[b]), ++n;
    }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

/// Soft minimum (log-sum-exp) of the 9 values of each of `hexes`.
double soft_min(const Hex_mesh& mesh, const std::vector<std::uint32_t>& hexes, double k) {
  double m = 1.0;
  std::vector<double> values;
  values.reserve(9 * hexes.size());
  for (const std::uint32_t h : hexes) {
    Hex_points p;
    for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
    for (const double x : scaled_jacobian_values(p)) values.push_back(x), m = std::min(m, x);
  }
  double sum = 0;
  for (const double x : values) sum += std::exp(-k * (x - m));
  return m - std::log(sum) / k;
}

/// The unit direction in which vertex v's move raises the soft minimum of
/// its hexes (central differences at 1e-4 of `edge`), within its tangent
/// plane (surface) or line (curve); zero where there is none.
Point3 ascent_direction(Hex_mesh& mesh, const std::vector<std::uint32_t>& hexes, std::uint32_t v, double edge,
                        Vertex_role role, const Boundary_surface& surface, const Feature_curves& curves,
                        double softness) {
  const Point3 old = mesh.points[v];
  Point3 g{0, 0, 0};
  const double delta = 1e-4 * edge;
  for (int k = 0; k < 3; ++k) {
    mesh.points[v][k] = old[k] + delta;
    const double up = soft_min(mesh, hexes, softness);
    mesh.points[v][k] = old[k] - delta;
    const double down = soft_min(mesh, hexes, softness);
    mesh.points[v][k] = old[k];
    g[k] = (up - down) / (2 * delta);
  }
  if (role == Vertex_role::surface) {
    Point3 normal;
    surface.closest_point(old, normal);
    const double n = dot(g, normal);
    for (int k = 0; k < 3; ++k) g[k] -= n * normal[k];
  } else if (role == Vertex_role::curve) {
    Point3 tangent;
    curves.closest_point(old, tangent);
    const double t = dot(g, tangent);
    for (int k = 0; k < 3; ++k) g[k] = t * tangent[k];
  }
  return unit(g);
}

/// The vertices of `mesh` that are not corners and have hexes, in classes
/// of which no two share a hex (greedy colouring in vertex order; each
/// class in increasing vertex order).
std::vector<std::vector<std::uint32_t>> sweep_classes(const Hex_mesh& mesh,
                                                      const std::vector<std::vector<std::uint32_t>>& hexes_at,
                                                      const std::vector<Vertex_role>& role) {
  const std::size_t nv = mesh.points.size();
  constexpr std::uint32_t none = ~std::uint32_t{0};
  std::vector<std::uint32_t> colour(nv, none);
  std::vector<std::size_t> seen_by;  // by colour: the last vertex + 1 whose hexes hold it
  std::vector<std::vector<std::uint32_t>> classes;
  for (std::uint32_t v = 0; v < nv; ++v) {
    if (role[v] == Vertex_role::corner || hexes_at[v].empty()) continue;
    for (const auto h : hexes_at[v])
      for (const auto w : mesh.hexes[h])
        if (colour[w] != none) seen_by[colour[w]] = v + 1;
    std::uint32_t c = 0;
    while (c < classes.size() && seen_by[c] == v + 1) ++c;
    if (c == classes.size()) classes.emplace_back(), seen_by.push_back(0);
    colour[v] = c;
    classes[c].push_back(v);
  }
  return classes;
}

}  // namespace

Smoothing_report polish(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                        const std::vector<Vertex_role>& role, const Polish_options& o) {
  Smoothing_report r;
  r.before = summarize_quality(mesh);
  const std::vector<std::vector<std::uint32_t>> hexes_at = hexes_at_vertices(mesh);
  double last_min = -2;
  int stalled = 0;
  for (; r.passes < o.sweeps; ++r.passes) {
    const std::vector<double> sj = scaled_jacobians(mesh);
    const double min = sj.empty() ? 1.0 : *std::min_element(sj.begin(), sj.end());
    stalled = min < last_min + o.stall_gain ? stalled + 1 : 0;
    if (stalled >= o.stall_sweeps) break;
    last_min = std::max(last_min, min);
    std::vector<std::pair<double, std::uint32_t>> active;
    {
      std::vector<double> worst(mesh.points.size(), 2.0);
      for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h)
        if (sj[h] < o.below)
          for (const auto v : mesh.hexes[h]) worst[v] = std::min(worst[v], sj[h]);
      for (std::uint32_t v = 0; v < worst.size(); ++v)
        if (worst[v] < 2.0 && role[v] != Vertex_role::corner) active.push_back({worst[v], v});
    }
    std::sort(active.begin(), active.end());
    std::size_t moves = 0;
    for (const auto& [w, v] : active) {
      const Point3 old = mesh.points[v];
      const auto& hexes = hexes_at[v];
      const double edge = mean_edge_at(mesh, hexes, v);
      const Point3 g = ascent_direction(mesh, hexes, v, edge, role[v], surface, curves, o.softness);
      if (dot(g, g) == 0) continue;
      std::vector<Point3> trials;
      for (const double t : {0.2, 0.1, 0.05, 0.02, 0.01, 0.005}) {
        Point3 p = old;
        for (int k = 0; k < 3; ++k) p[k] += t * edge * g[k];
        trials.push_back(p);
      }
      moves += move_to_best_trial(mesh, v, hexes, trials, role[v], surface, curves, local_quality(mesh, hexes));
    }
    r.moves += moves;
    if (moves == 0) break;
  }
  r.after = summarize_quality(mesh);
  return r;
}

Smoothing_report smooth(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                        const std::vector<Vertex_role>& role, const Smoothing_options& o) {
  Smoothing_report r;
  r.before = summarize_quality(mesh);
  const std::size_t nv = mesh.points.size();
  const std::vector<std::vector<std::uint32_t>> hexes_at = hexes_at_vertices(mesh);
  std::vector<std::vector<std::uint32_t>> neighbours(nv);
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h) {
    for (const auto& e : hex_edges) {
      neighbours[mesh.hexes[h][e[0]]].push_back(mesh.hexes[h][e[1]]);
      neighbours[mesh.hexes[h][e[1]]].push_back(mesh.hexes[h][e[0]]);
    }
  }
  for (auto& n : neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  // A vertex's trials and their scores depend only on the points of its
  // hexes: where none of them moved since its last visit, the visit would
  // find what it found then (no move), so only the others are visited.
  std::vector<char> unsettled(nv, 1);
  const double floor = o.hold_minimum ? r.before.min : 2.0;
  // One visit: vertex v moved to its best trial; returns whether it moved.
  // It reads the points of v's hexes and writes v's only.
  const auto visit = [&](std::uint32_t v) {
    const Point3 old = mesh.points[v];
    Point3 avg{0, 0, 0};
    double edge = 0;
    for (const auto n : neighbours[v]) {
      for (int k = 0; k < 3; ++k) avg[k] += mesh.points[n][k] / static_cast<double>(neighbours[v].size());
      edge += distance(mesh.points[n], old) / static_cast<double>(neighbours[v].size());
    }
    // Trials: the blended average, then a pattern search around the
    // current point (needed to pull inverted hexes out), best one kept.
    std::vector<Point3> trials;
    Point3 blend;
    for (int k = 0; k < 3; ++k) blend[k] = (1 - o.step) * old[k] + o.step * avg[k];
    trials.push_back(blend);
    const Local_quality q_old = local_quality(mesh, hexes_at[v]);
    if (q_old.inverted > 0 || q_old.min < 0.5 || o.hold_minimum)
      for (const double h : {0.25, 0.1})
        for (int k = 0; k < 3; ++k)
          for (const int sgn : {-1, 1}) {
            Point3 p = old;
            p[k] += sgn * h * edge;
            trials.push_back(p);
          }
    return move_to_best_trial(mesh, v, hexes_at[v], trials, role[v], surface, curves, q_old, floor, o.mean_gain);
  };
  // Gauss-Seidel by classes: the vertices of a class share no hex, so their
  // visits neither read nor write each other's points and run in parallel;
  // the classes run in turn.  The result does not depend on the threads.
  const std::vector<std::vector<std::uint32_t>> classes = sweep_classes(mesh, hexes_at, role);
  std::vector<char> moved;
  for (; r.passes < o.passes; ++r.passes) {
    std::size_t moves = 0;
    for (const auto& members : classes) {
      moved.assign(members.size(), 0);
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, members.size(), 64), [&](const auto& range) {
        for (std::size_t i = range.begin(); i != range.end(); ++i) {
          const std::uint32_t v = members[i];
          if (!unsettled[v]) continue;
          unsettled[v] = 0;
          moved[i] = visit(v);
        }
      });
      for (std::size_t i = 0; i < members.size(); ++i) {
        if (!moved[i]) continue;
        ++moves;
        for (const auto h : hexes_at[members[i]])
          for (const auto w : mesh.hexes[h]) unsettled[w] = 1;
      }
    }
    r.moves += moves;
    if (moves == 0) break;
  }
  r.after = summarize_quality(mesh);
  return r;
}

std::size_t cover_reference(Hex_mesh& mesh, const Boundary_surface& reference, const std::vector<Vertex_role>& role,
                            double tolerance, double min_sj, int max_trials) {
  const std::vector<std::vector<std::uint32_t>> hexes_at = hexes_at_vertices(mesh);
  std::size_t moves = 0;
  // The mesh's own boundary and its distances to the reference, rebuilt
  // once per evaluated trial and kept with the move that is kept.
  auto own = std::make_unique<const Boundary_surface>(mesh);
  Hausdorff_halves current = hausdorff_halves(*own, reference, Hausdorff_steps::search);
  // Only the reference-to-mesh half is repaired: once it is within
  // `tolerance`, whatever is left of the distance is the other half.
  for (int trials = 0; trials < max_trials && current.b_to_a > tolerance;) {
    const Point3 target = current.farthest_of_b;
    Boundary_surface::Location where;
    own->closest_point(target, where);
    std::array<int, 4> order{0, 1, 2, 3};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return where.weights[a] > where.weights[b]; });
    bool moved = false;
    for (const int i : order) {
      const std::uint32_t v = where.quad[i];
      if (role[v] != Vertex_role::surface) continue;
      const Point3 old = mesh.points[v];
      const Local_quality before = local_quality(mesh, hexes_at[v]);
      for (const double t : {1.0, 0.5}) {
        Point3 p;
        for (int k = 0; k < 3; ++k) p[k] = old[k] + t * (target[k] - old[k]);
        mesh.points[v] = reference.closest_point(p);
        const Local_quality after = local_quality(mesh, hexes_at[v]);
        if (after.inverted == 0 && after.min >= std::min(min_sj, before.min)) {
          ++trials;
          auto next = std::make_unique<const Boundary_surface>(mesh);
          const Hausdorff_halves d = hausdorff_halves(*next, reference, Hausdorff_steps::search);
          if (d.max() < current.max()) {
            own = std::move(next);
            current = d;
            moved = true;
            break;
          }
        }
        mesh.points[v] = old;
      }
      if (moved) break;
    }
    if (!moved) break;
    ++moves;
  }
  return moves;
}

}  // namespace hexcmap
