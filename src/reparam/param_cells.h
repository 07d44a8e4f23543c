// src/reparam/param_cells.h -- internal to the re-parameterization and the
// structure optimization: maps of hex regions to parameter space as the
// paper's §5.1 builds them (mean value systems, the 24-tet split, cells in
// parameter space and their bucketed location).  Not installed; the public
// interface is hexcmap/reparam/volume_map.h.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/reparam/mean_value.h"

namespace hexcmap::param_cells {

using Param2 = std::array<double, 2>;
using Param3 = std::array<double, 3>;
using Sparse = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

template <int D>
using Box = std::array<std::array<double, D>, 2>;  ///< lower and upper corner

/// The unit square or cube.
template <int D>
Box<D> unit_box() {
  Box<D> b{};
  b[1].fill(1.0);
  return b;
}

/// Uniform buckets over `extent` (points outside it go to the nearest
/// bucket), each listing the cells whose parameter-space bounding box meets it.
template <int D>
class Buckets {
 public:
  Buckets(std::size_t cells, const std::function<Box<D>(std::size_t)>& box, const Box<D>& extent = unit_box<D>())
      : extent_(extent) {
    r_ = std::max(1, static_cast<int>(std::lround(std::pow(static_cast<double>(cells) / 2.0, 1.0 / D))));
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) total *= r_;
    lists_.resize(total);
    for (std::size_t c = 0; c < cells; ++c) {
      const auto b = box(c);
      std::array<int, D> lo{}, hi{};
      for (int d = 0; d < D; ++d) lo[d] = slot(b[0][d], d), hi[d] = slot(b[1][d], d);
      std::array<int, D> at = lo;
      while (true) {
        lists_[flat(at)].push_back(static_cast<std::uint32_t>(c));
        int d = 0;
        while (d < D && ++at[d] > hi[d]) at[d] = lo[d], ++d;
        if (d == D) break;
      }
    }
  }
  const std::vector<std::uint32_t>& at(const std::array<double, D>& x) const {
    std::array<int, D> s{};
    for (int d = 0; d < D; ++d) s[d] = slot(x[d], d);
    return lists_[flat(s)];
  }

 private:
  int slot(double x, int d) const {
    const double span = extent_[1][d] - extent_[0][d];
    return std::clamp(static_cast<int>(std::floor((x - extent_[0][d]) / span * r_)), 0, r_ - 1);
  }
  std::size_t flat(const std::array<int, D>& s) const {
    std::size_t f = 0;
    for (int d = D - 1; d >= 0; --d) f = f * r_ + s[d];
    return f;
  }
  Box<D> extent_;
  int r_ = 1;
  std::vector<std::vector<std::uint32_t>> lists_;
};

/// Barycentric coordinates of x in the simplex `p` (D + 1 points of
/// dimension D); false when the simplex is degenerate.
template <int D>
bool barycentric(const std::array<std::array<double, D>, D + 1>& p, const std::array<double, D>& x,
                 std::array<double, D + 1>& l) {
  Eigen::Matrix<double, D, D> m;
  Eigen::Matrix<double, D, 1> r;
  for (int d = 0; d < D; ++d) {
    for (int c = 0; c < D; ++c) m(d, c) = p[c + 1][d] - p[0][d];
    r(d) = x[d] - p[0][d];
  }
  const double det = m.determinant();
  if (!(std::abs(det) > 1e-300)) return false;
  const Eigen::Matrix<double, D, 1> s = m.partialPivLu().solve(r);
  l[0] = 1;
  for (int d = 0; d < D; ++d) l[d + 1] = s(d), l[0] -= s(d);
  return true;
}

/// Locates x among simplices (parameter points `param`, physical points
/// `phys` per simplex, as index lists into them) and interpolates; counts
/// a clamped point.
template <int D>
struct Locator {
  const std::vector<std::array<double, D>>& param;
  const std::vector<std::array<std::uint32_t, D + 1>>& cells;
  Buckets<D> buckets;
  /// `extent`: the box the buckets cover (where the points to locate lie).
  Locator(const std::vector<std::array<double, D>>& pr, const std::vector<std::array<std::uint32_t, D + 1>>& c,
          const Box<D>& extent = unit_box<D>())
      : param(pr), cells(c), buckets(c.size(), [&](std::size_t i) {
          Box<D> b;
          b[0] = b[1] = pr[c[i][0]];
          for (const std::uint32_t v : c[i])
            for (int d = 0; d < D; ++d) b[0][d] = std::min(b[0][d], pr[v][d]), b[1][d] = std::max(b[1][d], pr[v][d]);
          return b;
        }, extent) {}

  /// Best cell for x and its (clamped) barycentric coordinates; `clamped`
  /// says whether x lay outside every cell looked at.
  std::pair<std::uint32_t, std::array<double, D + 1>> locate(const std::array<double, D>& x, bool& clamped) const {
    double best = -std::numeric_limits<double>::infinity();
    std::uint32_t best_cell = 0;
    std::array<double, D + 1> best_l{};
    const auto try_cells = [&](auto&& ids) {
      for (const std::uint32_t c : ids) {
        std::array<std::array<double, D>, D + 1> p;
        for (int k = 0; k <= D; ++k) p[k] = param[cells[c][k]];
        std::array<double, D + 1> l;
        if (!barycentric<D>(p, x, l)) continue;
        const double worst = *std::min_element(l.begin(), l.end());
        if (worst > best) best = worst, best_cell = c, best_l = l;
      }
    };
    try_cells(buckets.at(x));
    if (best < -1e-9) {
      std::vector<std::uint32_t> all(cells.size());
      std::iota(all.begin(), all.end(), 0u);
      try_cells(all);
    }
    clamped = best < -1e-9;
    if (clamped) {
      double sum = 0;
      for (double& v : best_l) sum += (v = std::max(v, 0.0));
      for (double& v : best_l) v = sum > 0 ? v / sum : 1.0 / (D + 1);
    }
    return {best_cell, best_l};
  }
};

/// Mean value weights (Ju et al.) of an interior vertex over the link of
/// its hexes: `points` its link vertices, `quads` the link's quads (indices
/// into points, outward), each cut into 4 triangles at its centroid whose
/// weight goes to the quad's corners; uniform when they cannot be computed.
inline std::vector<double> link_weights(const Point3& center, const std::vector<Point3>& link_points,
                                 const std::vector<std::array<std::uint32_t, 4>>& quads) {
  const std::size_t n = link_points.size();
  std::vector<Point3> points = link_points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (const auto& q : quads) {
    Point3 c{0, 0, 0};
    for (const std::uint32_t v : q)
      for (int d = 0; d < 3; ++d) c[d] += points[v][d] / 4;
    const auto ci = static_cast<std::uint32_t>(points.size());
    points.push_back(c);
    for (int m = 0; m < 4; ++m) triangles.push_back({ci, q[m], q[(m + 1) % 4]});
  }
  std::vector<double> w(n, 0.0);
  try {
    const std::vector<double> all = mean_value_weights_3d(center, points, triangles);
    for (std::size_t v = 0; v < n; ++v) w[v] = all[v];
    for (std::size_t q = 0; q < quads.size(); ++q)
      for (const std::uint32_t v : quads[q]) w[v] += all[n + q] / 4;
  } catch (const std::domain_error&) {
    std::fill(w.begin(), w.end(), 1.0 / static_cast<double>(n));
  }
  return w;
}

/// Union-find over 0..n-1.
struct Union_find {
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { parent[find(a)] = find(b); }
};

/// The free vertices (fixed[v] == 0) numbered 0..n-1 in order; -1 for the fixed ones.
inline std::vector<int> number_unknowns(const std::vector<char>& fixed, int& n) {
  std::vector<int> unknown(fixed.size(), -1);
  n = 0;
  for (std::size_t v = 0; v < fixed.size(); ++v)
    if (!fixed[v]) unknown[v] = n++;
  return unknown;
}

/// Where each of the values 0..n-1 stands in `items` (W values each): the
/// positions item * W + slot of value v are at[start[v] .. start[v + 1]).
template <std::size_t W>
struct Incidences {
  std::vector<std::uint32_t> start, at;
  Incidences(std::size_t n, const std::vector<std::array<std::uint32_t, W>>& items) : start(n + 1, 0) {
    for (const auto& item : items)
      for (const std::uint32_t v : item) ++start[v + 1];
    for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
    at.resize(start[n]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < items.size(); ++i)
      for (std::size_t m = 0; m < W; ++m) at[fill[items[i][m]]++] = static_cast<std::uint32_t>(i * W + m);
  }
};

/// Solves x_r - sum_c W_rc x_c = b_r (unknowns r, c), columns of x at once.
inline Eigen::MatrixXd solve_system(const Sparse& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& guess) {
  if (a.rows() == 0) return Eigen::MatrixXd(0, b.cols());
  if (a.rows() > 2000) {
    Eigen::BiCGSTAB<Sparse> it;  // Jacobi-preconditioned: an incomplete LU costs more than the solve on 3D stencils
    it.setTolerance(1e-11);
    it.compute(a);
    if (it.info() == Eigen::Success) {
      Eigen::MatrixXd x(b.rows(), b.cols());
      bool ok = true;
      for (int c = 0; c < b.cols() && ok; ++c) {
        x.col(c) = it.solveWithGuess(b.col(c), guess.col(c));
        ok = it.info() == Eigen::Success;
      }
      if (ok) return x;
    }
  }
  Eigen::SparseLU<Sparse> lu;
  lu.compute(a);
  return lu.solve(b);
}

/// The 24 tets of a hex around its face and cell centroids, over 15 local
/// points: corners 0..7 (dx + 2 dy + 4 dz), the centroid of face (axis a,
/// side s) at 8 + 2 a + s, the cell centroid at 14; and the sign of each
/// tet's volume in lattice coordinates.
struct Hex_split {
  std::array<std::array<int, 4>, 24> tets{};
  std::array<std::array<int, 4>, 6> face_corners{};  ///< cyclic, per face 2 a + s
  std::array<double, 24> sign{};
  Hex_split() {
    std::array<Param3, 15> at{};
    for (int c = 0; c < 8; ++c) at[c] = {double(c & 1), double(c >> 1 & 1), double(c >> 2)};
    at[14] = {0.5, 0.5, 0.5};
    int t = 0;
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        const int b = (a + 1) % 3, c = (a + 2) % 3, f = 2 * a + side;
        const int cyc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int m = 0; m < 4; ++m) face_corners[f][m] = side << a | cyc[m][0] << b | cyc[m][1] << c;
        at[8 + f] = {0.5, 0.5, 0.5};
        at[8 + f][a] = side;
        for (int m = 0; m < 4; ++m) {
          tets[t] = {face_corners[f][m], face_corners[f][(m + 1) % 4], 8 + f, 14};
          const auto& q = tets[t];
          const Param3 d1 = sub(at[q[1]], at[q[0]]), d2 = sub(at[q[2]], at[q[0]]), d3 = sub(at[q[3]], at[q[0]]);
          sign[t++] = dot(d1, cross(d2, d3)) > 0 ? 1.0 : -1.0;
        }
      }
  }
};
inline const Hex_split& hex_split() {
  static const Hex_split k;
  return k;
}

/// A block's or face's cells in parameter space: points (the lattice's
/// first, then the centroids) with their parameters and positions.
template <int D>
struct Cells {
  std::vector<std::array<double, D>> param;
  std::vector<Point3> position;
  std::vector<std::array<std::uint32_t, D + 1>> cells;
  std::vector<double> sign;  ///< of each cell's volume in lattice coordinates
  std::uint32_t add(const std::array<double, D>& u, const Point3& p) {
    param.push_back(u);
    position.push_back(p);
    return static_cast<std::uint32_t>(param.size() - 1);
  }
  /// The centroid of points `ids`, added.
  template <std::size_t N>
  std::uint32_t centroid(const std::array<std::uint32_t, N>& ids) {
    std::array<double, D> u{};
    Point3 p{0, 0, 0};
    for (const std::uint32_t i : ids)
      for (int d = 0; d < D; ++d) u[d] += param[i][d] / N;
    for (const std::uint32_t i : ids)
      for (int d = 0; d < 3; ++d) p[d] += position[i][d] / N;
    return add(u, p);
  }
};

inline double volume(const Param3& a, const Param3& b, const Param3& c, const Param3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}
inline double area(const Param2& a, const Param2& b, const Param2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

}  // namespace hexcmap::param_cells
