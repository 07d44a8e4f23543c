#include "hexcmap/geometry/untangle.h"

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/quality/scaled_jacobian.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace hexcmap {
namespace {

using M3 = std::array<std::array<double, 3>, 3>;  // m[row][col]

double det(const M3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
/// Cofactor matrix: d det / d m.
M3 cofactor(const M3& m) {
  M3 c;
  c[0][0] = m[1][1] * m[2][2] - m[1][2] * m[2][1];
  c[0][1] = m[1][2] * m[2][0] - m[1][0] * m[2][2];
  c[0][2] = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  c[1][0] = m[0][2] * m[2][1] - m[0][1] * m[2][2];
  c[1][1] = m[0][0] * m[2][2] - m[0][2] * m[2][0];
  c[1][2] = m[0][1] * m[2][0] - m[0][0] * m[2][1];
  c[2][0] = m[0][1] * m[1][2] - m[0][2] * m[1][1];
  c[2][1] = m[0][2] * m[1][0] - m[0][0] * m[1][2];
  c[2][2] = m[0][0] * m[1][1] - m[0][1] * m[1][0];
  return c;
}

/// A sliding vertex's penalty w |P (p - q)|^2, P = n n^T (surface: the
/// normal part) or I - t t^T (curve: all but the tangent part).
struct Slide {
  std::uint32_t vertex = 0;
  bool curve = false;
  Point3 q{}, dir{};  // closest point; normal (surface) or tangent (curve)
  double weight = 0;
};

/// A reference sample pulling a point of the mesh's boundary:
/// w |sum weights[i] p(quad[i]) - target|^2.
struct Attractor {
  Boundary_surface::Location at;
  Point3 target{};
  double weight = 0;
};

struct Problem {
  const Hex_mesh& mesh;
  std::vector<double> scale;        // per hex
  std::vector<std::int64_t> slot;   // vertex -> variable index or -1
  std::vector<Slide> slides;
  std::vector<Attractor> attractors;
  /// The hexes with a free vertex: the others' energy is constant.
  std::vector<std::uint32_t> active;
  double eps = 1;
  static constexpr double theta = 0.5;
  /// Per active hex: its smallest D, then per corner its energy and the 9
  /// components of the energy's derivative along its 3 edges (evaluate()).
  static constexpr std::size_t terms_per_hex = 1 + 8 * 10;
  mutable std::vector<double> terms;

  double penalty(const std::vector<double>& x, std::vector<double>& grad) const {
    double e = 0;
    for (const Slide& sl : slides) {
      const std::int64_t i = slot[sl.vertex];
      Point3 d;
      for (int k = 0; k < 3; ++k) d[k] = x[3 * i + k] - sl.q[k];
      const double dn = d[0] * sl.dir[0] + d[1] * sl.dir[1] + d[2] * sl.dir[2];
      Point3 r;  // the penalised part of d
      for (int k = 0; k < 3; ++k) r[k] = sl.curve ? d[k] - dn * sl.dir[k] : dn * sl.dir[k];
      e += sl.weight * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      for (int k = 0; k < 3; ++k) grad[3 * i + k] += 2 * sl.weight * r[k];
    }
    for (const Attractor& a : attractors) {
      Point3 r{-a.target[0], -a.target[1], -a.target[2]};
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = a.at.quad[j];
          r[k] += a.at.weights[j] * (slot[v] >= 0 ? x[3 * slot[v] + k] : mesh.points[v][k]);
        }
      e += a.weight * (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
      for (int j = 0; j < 4; ++j)
        if (const std::int64_t i = slot[a.at.quad[j]]; i >= 0)
          for (int k = 0; k < 3; ++k) grad[3 * i + k] += 2 * a.weight * a.at.weights[j] * r[k];
    }
    return e;
  }

  /// Energy and gradient at x (free vertex coordinates).
  double evaluate(const std::vector<double>& x, std::vector<double>& grad, double* min_det = nullptr) const {
    std::fill(grad.begin(), grad.end(), 0.0);
    auto position = [&](std::uint32_t v, int k) {
      return slot[v] >= 0 ? x[3 * slot[v] + k] : mesh.points[v][k];
    };
    // Each hex's terms in parallel (they read x only), then summed in hex
    // order by one thread: the sums, and so the result, do not depend on
    // the number of threads.
    terms.resize(active.size() * terms_per_hex);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, active.size(), 256), [&](const auto& range) {
      for (std::size_t a = range.begin(); a != range.end(); ++a) {
        const auto& hv = mesh.hexes[active[a]];
        const double s = scale[active[a]];
        double* t = &terms[a * terms_per_hex];  // min D, then per corner: E, dE/dp (3 x 3)
        t[0] = std::numeric_limits<double>::max();
        for (int i = 0; i < 8; ++i) {
          double* ti = t + 1 + 10 * i;
          M3 J;
          for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k)
              J[k][c] = (position(hv[hex_corner_neighbours[i][c]], k) - position(hv[i], k)) / s;
          const double D = det(J);
          t[0] = std::min(t[0], D);
          const double root = std::sqrt(eps * eps + D * D);
          const double chi = (D + root) / 2, dchi = (1 + D / root) / 2;
          double T = 0;
          for (const auto& row : J)
            for (const double v : row) T += v * v;
          const double c23 = std::pow(chi, -2.0 / 3.0);
          const double f = T * c23, g = (D * D + 1) / chi;
          ti[0] = (1 - theta) * f + theta * g;
          // dE/dJ = (1-theta) [2 J chi^(-2/3) - 2/3 T chi^(-5/3) dchi cof] + theta [2D/chi - (D^2+1)/chi^2 dchi] cof
          const M3 cof = cofactor(J);
          const double a2 = (1 - theta) * 2 * c23;
          const double b = (1 - theta) * (-2.0 / 3.0) * T * c23 / chi * dchi + theta * (2 * D / chi - (D * D + 1) / (chi * chi) * dchi);
          for (int c = 0; c < 3; ++c)
            for (int k = 0; k < 3; ++k) ti[1 + 3 * c + k] = (a2 * J[k][c] + b * cof[k][c]) / s;
        }
      }
    });
    double e = 0, md = std::numeric_limits<double>::max();
    for (std::size_t a = 0; a < active.size(); ++a) {
      const auto& hv = mesh.hexes[active[a]];
      const double* t = &terms[a * terms_per_hex];
      md = std::min(md, t[0]);
      for (int i = 0; i < 8; ++i) {
        const double* ti = t + 1 + 10 * i;
        e += ti[0];
        for (int c = 0; c < 3; ++c) {
          const std::uint32_t n = hv[hex_corner_neighbours[i][c]];
          for (int k = 0; k < 3; ++k) {
            const double d = ti[1 + 3 * c + k];
            if (slot[n] >= 0) grad[3 * slot[n] + k] += d;
            if (slot[hv[i]] >= 0) grad[3 * slot[hv[i]] + k] -= d;
          }
        }
      }
    }
    if (min_det) *min_det = md;
    return e + penalty(x, grad);
  }
};

/// A short L-BFGS with a backtracking (Armijo) line search.
void lbfgs(const Problem& p, std::vector<double>& x, int iterations) {
  const std::size_t n = x.size(), memory = 7;
  std::vector<double> g(n), g_new(n), d(n), x_new(n);
  std::deque<std::pair<std::vector<double>, std::vector<double>>> history;  // (s, y)
  double e = p.evaluate(x, g);
  for (int it = 0; it < iterations; ++it) {
    // Two-loop recursion: d = -H g.
    d = g;
    std::vector<double> alpha(history.size());
    for (std::size_t j = history.size(); j-- > 0;) {
      const auto& [s, y] = history[j];
      double sy = 0, sd = 0;
      for (std::size_t i = 0; i < n; ++i) sy += s[i] * y[i], sd += s[i] * d[i];
      alpha[j] = sd / sy;
      for (std::size_t i = 0; i < n; ++i) d[i] -= alpha[j] * y[i];
    }
    if (!history.empty()) {
      const auto& [s, y] = history.back();
      double sy = 0, yy = 0;
      for (std::size_t i = 0; i < n; ++i) sy += s[i] * y[i], yy += y[i] * y[i];
      for (auto& v : d) v *= sy / yy;
    }
    for (std::size_t j = 0; j < history.size(); ++j) {
      const auto& [s, y] = history[j];
      double sy = 0, yd = 0;
      for (std::size_t i = 0; i < n; ++i) sy += s[i] * y[i], yd += y[i] * d[i];
      const double beta = yd / sy;
      for (std::size_t i = 0; i < n; ++i) d[i] += s[i] * (alpha[j] - beta);
    }
    for (auto& v : d) v = -v;
    double slope = 0;
    for (std::size_t i = 0; i < n; ++i) slope += g[i] * d[i];
    if (slope >= 0) {  // not a descent direction: steepest descent
      for (std::size_t i = 0; i < n; ++i) d[i] = -g[i];
      slope = 0;
      for (std::size_t i = 0; i < n; ++i) slope -= g[i] * g[i];
      history.clear();
    }
    double step = 1, e_new = 0;
    bool accepted = false;
    for (int ls = 0; ls < 30; ++ls, step *= 0.5) {
      for (std::size_t i = 0; i < n; ++i) x_new[i] = x[i] + step * d[i];
      e_new = p.evaluate(x_new, g_new);
      if (std::isfinite(e_new) && e_new <= e + 1e-4 * step * slope) {
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    std::vector<double> s(n), y(n);
    for (std::size_t i = 0; i < n; ++i) s[i] = x_new[i] - x[i], y[i] = g_new[i] - g[i];
    double sy = 0;
    for (std::size_t i = 0; i < n; ++i) sy += s[i] * y[i];
    if (sy > 1e-16) {
      history.emplace_back(std::move(s), std::move(y));
      if (history.size() > memory) history.pop_front();
    }
    x.swap(x_new);
    g.swap(g_new);
    if (std::abs(e - e_new) < 1e-12 * std::abs(e)) break;
    e = e_new;
  }
}

std::size_t inverted_corners(const Hex_mesh& mesh) {
  std::size_t n = 0;
  for (const auto& hv : mesh.hexes)
    for (int i = 0; i < 8; ++i) {
      M3 J;
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) J[k][c] = mesh.points[hv[hex_corner_neighbours[i][c]]][k] - mesh.points[hv[i]][k];
      n += det(J) <= 0;
    }
  return n;
}

}  // namespace

Untangle_report untangle(Hex_mesh& mesh, const std::vector<char>& fixed, const Untangle_options& o) {
  Untangle_report r;
  r.inverted_corners_before = inverted_corners(mesh);
  Problem p{mesh, {}, std::vector<std::int64_t>(mesh.points.size(), -1), {}, {}, {}, 1, {}};
  const bool sliding = o.surface && o.curves && o.role;
  const auto slides = [&](std::size_t v) {
    if (!sliding || fixed[v]) return false;
    const Vertex_role r = (*o.role)[v];
    return r == Vertex_role::surface || (r == Vertex_role::curve && !o.curves->empty());
  };
  std::int64_t free = 0;
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (!fixed[v] && (!sliding || (*o.role)[v] == Vertex_role::interior || slides(v))) p.slot[v] = free++;
  if (free == 0) {
    r.inverted_corners_after = r.inverted_corners_before;
    return r;
  }
  for (const auto& hv : mesh.hexes) {
    if (!o.hex_scale.empty()) {
      p.scale.push_back(std::max(o.hex_scale[p.scale.size()], 1e-12));
      continue;
    }
    double sum = 0;
    for (const auto& e : hex_edges) {
      sum += distance(mesh.points[hv[e[0]]], mesh.points[hv[e[1]]]);
    }
    p.scale.push_back(std::max(sum / 12, 1e-12));
  }
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h)
    if (std::any_of(mesh.hexes[h].begin(), mesh.hexes[h].end(), [&](std::uint32_t v) { return p.slot[v] >= 0; }))
      p.active.push_back(h);
  std::vector<double> x(3 * free), g(3 * free);
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (p.slot[v] >= 0)
      for (int k = 0; k < 3; ++k) x[3 * p.slot[v] + k] = mesh.points[v][k];
  // Sliding vertices: the penalty's scale is the mean scale of their hexes.
  std::vector<double> vertex_scale(mesh.points.size(), 0.0), hexes_at(mesh.points.size(), 0.0);
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (const auto v : mesh.hexes[h]) vertex_scale[v] += p.scale[h], hexes_at[v] += 1;
  const auto position = [&](std::size_t v) {
    return Point3{x[3 * p.slot[v]], x[3 * p.slot[v] + 1], x[3 * p.slot[v] + 2]};
  };
  std::vector<std::uint32_t> sliders;  // the sliding vertices, in id order
  for (std::size_t v = 0; v < mesh.points.size(); ++v)
    if (slides(v)) sliders.push_back(static_cast<std::uint32_t>(v));
  // Each sliding vertex's closest point on what it slides on, and there the
  // normal or tangent; with `snap`, the vertex moved there.
  const auto refresh_slides = [&](bool snap) {
    p.slides.resize(sliders.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, sliders.size(), 256), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        const std::uint32_t v = sliders[i];
        Slide& sl = p.slides[i];
        sl.vertex = v;
        sl.curve = (*o.role)[v] == Vertex_role::curve;
        sl.q = sl.curve ? o.curves->closest_point(position(v), sl.dir) : o.surface->closest_point(position(v), sl.dir);
        const double s = vertex_scale[v] / hexes_at[v];
        sl.weight = o.sliding_weight / (s * s);
        if (snap)
          for (int k = 0; k < 3; ++k) x[3 * p.slot[v] + k] = sl.q[k];
      }
    });
  };
  // Each reference sample's closest point on the mesh's boundary as it is.
  const auto refresh_coverage = [&] {
    if (!sliding || o.coverage_weight <= 0) return;
    Hex_mesh now = mesh;
    for (std::size_t v = 0; v < now.points.size(); ++v)
      if (p.slot[v] >= 0) now.points[v] = position(v);
    const Boundary_surface own(now);
    const std::vector<Point3>& samples = o.surface->samples();
    p.attractors.resize(samples.size());
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, samples.size(), 256), [&](const auto& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i) {
        Attractor& a = p.attractors[i];
        a.target = samples[i];
        own.closest_point(a.target, a.at);
        double s = 0;
        for (const auto v : a.at.quad) s += vertex_scale[v] / hexes_at[v] / 4;
        a.weight = o.coverage_weight / (s * s);
      }
    });
  };
  double min_det = 0;
  p.eps = 1;
  refresh_slides(false);
  refresh_coverage();
  p.evaluate(x, g, &min_det);
  std::vector<double> x_before;
  for (; r.outer_iterations < o.outer_iterations; ++r.outer_iterations) {
    // e follows the smallest determinant (Garanzha et al., section 4).
    const double eps = min_det > 0 ? std::max(1e-6, 0.1 * p.eps) : std::sqrt(1e-8 + 0.04 * min_det * min_det);
    // An iteration that starts where the last one did, with its e, ends
    // there too (the L-BFGS found no step): so would all after it.
    if (r.outer_iterations > 0 && eps == p.eps && x == x_before) break;
    p.eps = eps;
    x_before = x;
    const int chunk = sliding && o.slide_refresh_iterations > 0 ? o.slide_refresh_iterations : o.inner_iterations;
    for (int done = 0; done < o.inner_iterations; done += chunk) {
      if (done > 0) refresh_slides(false);
      lbfgs(p, x, std::min(chunk, o.inner_iterations - done));
    }
    refresh_slides(false);
    refresh_coverage();
    p.evaluate(x, g, &min_det);
    if (min_det > 0.05 && r.outer_iterations >= 2) break;
  }
  refresh_slides(true);  // sliding vertices end on the reference
  Hex_mesh& m = mesh;
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (p.slot[v] >= 0)
      for (int k = 0; k < 3; ++k) m.points[v][k] = x[3 * p.slot[v] + k];
  r.inverted_corners_after = inverted_corners(mesh);
  return r;
}

Untangle_report untangle_sliding(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                                 const std::vector<Vertex_role>& role, Untangle_options o) {
  o.surface = &surface;
  o.curves = &curves;
  o.role = &role;
  std::vector<char> fixed(role.size(), 0);
  for (std::size_t v = 0; v < role.size(); ++v) fixed[v] = role[v] == Vertex_role::corner;
  return untangle(mesh, fixed, o);
}

}  // namespace hexcmap
