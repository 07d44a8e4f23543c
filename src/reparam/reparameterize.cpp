#include "hexcmap/reparam/reparameterize.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/reparam/mean_value.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using Param2 = std::array<double, 2>;
using Param3 = std::array<double, 3>;
using Sparse = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

/// A block's view of a B-edge: which one, and whether it runs the other way.
struct Edge_view {
  int id = -1;
  bool reversed = false;
};

struct B_edge {
  std::vector<std::uint32_t> verts;  ///< mesh vertices along it
  std::vector<double> t;             ///< arc length parameter of each, 0 .. 1
  double length = 0;
  int group = -1;
  int n = 0;                            ///< hex edges of the output along it
  std::vector<std::uint32_t> samples;   ///< n + 1 output vertex ids
};

/// How a block's view (i, j) of a B-face reads the face's own grid:
/// (x, y) = transpose ? (j, i) : (i, j), then each flipped or not.
struct Face_sym {
  bool transpose = false, flip_p = false, flip_q = false;
  std::pair<int, int> apply(int i, int j, int P, int Q) const {  // P, Q: the face's dims
    const int x = transpose ? j : i, y = transpose ? i : j;
    return {flip_p ? P - x : x, flip_q ? Q - y : y};
  }
  /// The view's (s, t) of the face's parameter `st`.
  Param2 view_param(const Param2& st) const {
    const double x = flip_p ? 1 - st[0] : st[0], y = flip_q ? 1 - st[1] : st[1];
    return transpose ? Param2{y, x} : Param2{x, y};
  }
};

struct B_face {
  int P = 0, Q = 0;                    ///< quads along p and q
  std::vector<std::uint32_t> verts;    ///< (P+1)(Q+1), p fastest
  std::vector<Param2> st;
  bool boundary = false;
  /// Sides in increasing index order: 0 (i, 0), 1 (P, j), 2 (i, Q), 3 (0, j).
  std::array<Edge_view, 4> sides{};
  int np = 0, nq = 0;
  std::vector<std::uint32_t> samples;  ///< (np+1)(nq+1), p fastest
  std::uint32_t at(int i, int j) const { return verts[static_cast<std::size_t>(j) * (P + 1) + i]; }
};

struct Face_view {
  int id = -1;
  Face_sym sym;
};

/// Block face f: normal axis f / 2 at side f % 2; its view's axes (p, q)
/// are the two other axes in increasing order.
constexpr std::array<std::array<int, 2>, 3> face_axes = {{{1, 2}, {0, 2}, {0, 1}}};

std::array<int, 3> lattice_coords(int normal, int side_value, int p_axis, int p, int q_axis, int q) {
  std::array<int, 3> c{};
  c[normal] = side_value;
  c[p_axis] = p;
  c[q_axis] = q;
  return c;
}

/// Block edge e = 4 axis + s1 + 2 s2: along `axis`, the other two axes
/// (increasing order) at 0 or their maximum by s1, s2.
std::array<int, 2> edge_other_axes(int axis) { return face_axes[axis]; }

std::array<std::uint32_t, 4> quad_key(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  std::array<std::uint32_t, 4> k{a, b, c, d};
  std::sort(k.begin(), k.end());
  return k;
}

/// Uniform buckets over the unit square or cube, each listing the cells
/// whose parameter-space bounding box meets it.
template <int D>
class Buckets {
 public:
  Buckets(std::size_t cells, const std::function<std::array<std::array<double, D>, 2>(std::size_t)>& box) {
    r_ = std::max(1, static_cast<int>(std::lround(std::pow(static_cast<double>(cells) / 2.0, 1.0 / D))));
    std::size_t total = 1;
    for (int d = 0; d < D; ++d) total *= r_;
    lists_.resize(total);
    for (std::size_t c = 0; c < cells; ++c) {
      const auto b = box(c);
      std::array<int, D> lo{}, hi{};
      for (int d = 0; d < D; ++d) lo[d] = slot(b[0][d]), hi[d] = slot(b[1][d]);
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
    for (int d = 0; d < D; ++d) s[d] = slot(x[d]);
    return lists_[flat(s)];
  }

 private:
  int slot(double x) const { return std::clamp(static_cast<int>(std::floor(x * r_)), 0, r_ - 1); }
  std::size_t flat(const std::array<int, D>& s) const {
    std::size_t f = 0;
    for (int d = D - 1; d >= 0; --d) f = f * r_ + s[d];
    return f;
  }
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
  Locator(const std::vector<std::array<double, D>>& pr, const std::vector<std::array<std::uint32_t, D + 1>>& c)
      : param(pr), cells(c), buckets(c.size(), [&](std::size_t i) {
          std::array<std::array<double, D>, 2> b;
          b[0] = b[1] = pr[c[i][0]];
          for (const std::uint32_t v : c[i])
            for (int d = 0; d < D; ++d) b[0][d] = std::min(b[0][d], pr[v][d]), b[1][d] = std::max(b[1][d], pr[v][d]);
          return b;
        }) {}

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

/// The mean value weights of `center` over `ring`, or uniform ones if they
/// cannot be computed (a degenerate star).
std::vector<double> ring_weights(const Point3& center, const std::vector<Point3>& ring) {
  try {
    return mean_value_weights_2d(center, ring);
  } catch (const std::domain_error&) {
    return std::vector<double>(ring.size(), 1.0 / static_cast<double>(ring.size()));
  }
}

/// The link of an interior lattice vertex: its 26 neighbours (offset index
/// (di+1) + 3 (dj+1) + 9 (dk+1), 13 left out) and the 24 quads of the
/// 2 x 2 x 2 cube's boundary, each as 4 neighbours, outward.
struct Link {
  std::vector<std::array<int, 3>> offsets;     ///< 26
  std::vector<std::array<int, 4>> quads;       ///< indices into offsets
  Link() {
    std::map<std::array<int, 3>, int> index;
    for (int k = -1; k <= 1; ++k)
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i)
          if (i || j || k) index[{i, j, k}] = static_cast<int>(offsets.size()), offsets.push_back({i, j, k});
    for (int a = 0; a < 3; ++a)
      for (const int s : {-1, 1}) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (int qb = -1; qb <= 0; ++qb)
          for (int qc = -1; qc <= 0; ++qc) {
            std::array<int, 4> q{};
            const int corner[4][2] = {{qb, qc}, {qb + 1, qc}, {qb + 1, qc + 1}, {qb, qc + 1}};
            for (int m = 0; m < 4; ++m) {
              std::array<int, 3> o{};
              o[a] = s, o[b] = corner[m][0], o[c] = corner[m][1];
              q[s > 0 ? m : 3 - m] = index.at(o);
            }
            quads.push_back(q);
          }
      }
  }
};
const Link& link() {
  static const Link l;
  return l;
}

/// Weights of an interior lattice vertex over its 26 neighbours.
std::vector<double> link_weights(const Point3& center, const std::array<Point3, 26>& nb) {
  const Link& lk = link();
  std::vector<Point3> points(nb.begin(), nb.end());
  std::vector<std::array<std::uint32_t, 3>> triangles;
  for (const auto& q : lk.quads) {
    Point3 c{0, 0, 0};
    for (const int v : q)
      for (int d = 0; d < 3; ++d) c[d] += nb[v][d] / 4;
    const auto ci = static_cast<std::uint32_t>(points.size());
    points.push_back(c);
    for (int m = 0; m < 4; ++m)
      triangles.push_back({ci, static_cast<std::uint32_t>(q[m]), static_cast<std::uint32_t>(q[(m + 1) % 4])});
  }
  std::vector<double> w(26, 0.0);
  try {
    const std::vector<double> all = mean_value_weights_3d(center, points, triangles);
    for (int v = 0; v < 26; ++v) w[v] = all[v];
    for (std::size_t q = 0; q < lk.quads.size(); ++q)
      for (const int v : lk.quads[q]) w[v] += all[26 + q] / 4;
  } catch (const std::domain_error&) {
    std::fill(w.begin(), w.end(), 1.0 / 26);
  }
  return w;
}

/// Solves x_r - sum_c W_rc x_c = b_r (unknowns r, c), columns of x at once.
Eigen::MatrixXd solve_system(const Sparse& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& guess) {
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
const Hex_split& hex_split() {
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

double volume(const Param3& a, const Param3& b, const Param3& c, const Param3& d) {
  return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}
double area(const Param2& a, const Param2& b, const Param2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

class Reparameterization {
 public:
  Reparameterization(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks, const Reparam_options& o,
                     Reparam_report& r)
      : mesh_(mesh), blocks_(blocks), options_(o), report_(r) {}

  Reparam_result run() {
    const auto t0 = Clock::now();
    check_lattices();
    find_edges();
    find_faces();
    for (B_face& f : faces_) parameterize_face(f);
    block_params_.resize(blocks_.size());
    for (std::size_t b = 0; b < blocks_.size(); ++b) parameterize_block(b);
    report_.seconds_parameterization = seconds_since(t0);
    const auto t1 = Clock::now();
    size_groups();
    Reparam_result result = sample();
    report_.seconds_sampling = seconds_since(t1);
    return result;
  }

 private:
  [[noreturn]] void fail(std::size_t block, const std::string& what) const {
    throw Block_structure_error("block structure: block " + std::to_string(block) + ": " + what);
  }

  void check_lattices() const {
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const Block_lattice& l = blocks_[b];
      for (const int s : l.size)
        if (s < 1) fail(b, "a size below 1");
      if (l.vertices.size() != static_cast<std::size_t>(l.size[0] + 1) * (l.size[1] + 1) * (l.size[2] + 1))
        fail(b, "holds " + std::to_string(l.vertices.size()) + " vertex ids, not (a+1)(b+1)(c+1)");
      for (const std::uint32_t v : l.vertices)
        if (v >= mesh_.points.size()) fail(b, "vertex id " + std::to_string(v) + " is not a vertex of the mesh");
    }
  }

  std::vector<std::uint32_t> edge_of_block(const Block_lattice& l, int e) const {
    const int axis = e / 4, s1 = e % 2, s2 = e / 2 % 2;
    const auto other = edge_other_axes(axis);
    std::vector<std::uint32_t> seq;
    for (int x = 0; x <= l.size[axis]; ++x) {
      std::array<int, 3> c{};
      c[axis] = x, c[other[0]] = s1 * l.size[other[0]], c[other[1]] = s2 * l.size[other[1]];
      seq.push_back(l.at(c[0], c[1], c[2]));
    }
    return seq;
  }

  void find_edges() {
    block_edges_.assign(blocks_.size(), {});
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      for (int e = 0; e < 12; ++e) {
        const std::vector<std::uint32_t> seq = edge_of_block(blocks_[b], e);
        const auto found = segment_.find(edge_key(seq[0], seq[1]));
        if (found == segment_.end()) {
          const int id = static_cast<int>(edges_.size());
          B_edge be;
          be.verts = seq;
          be.t.assign(seq.size(), 0.0);
          for (std::size_t i = 1; i < seq.size(); ++i) {
            be.length += distance(mesh_.points[seq[i - 1]], mesh_.points[seq[i]]);
            be.t[i] = be.length;
            if (!segment_.emplace(edge_key(seq[i - 1], seq[i]), std::pair{id, static_cast<int>(i - 1)}).second)
              fail(b, "a mesh edge lies on two B-edges");
          }
          for (double& t : be.t) t = be.length > 0 ? t / be.length : 0;
          be.t.back() = 1;
          edges_.push_back(std::move(be));
          block_edges_[b][e] = {id, false};
        } else {
          block_edges_[b][e] = view_of(seq, b);
        }
      }
    report_.b_edges = edges_.size();
  }

  /// The B-edge a sequence of mesh vertices runs along, and its direction.
  Edge_view view_of(const std::vector<std::uint32_t>& seq, std::size_t block) const {
    const auto found = segment_.find(edge_key(seq[0], seq[1]));
    if (found == segment_.end()) fail(block, "a side that is no B-edge");
    const B_edge& e = edges_[found->second.first];
    if (e.verts.size() != seq.size()) fail(block, "a side as long as no B-edge");
    if (std::equal(seq.begin(), seq.end(), e.verts.begin())) return {found->second.first, false};
    if (std::equal(seq.begin(), seq.end(), e.verts.rbegin())) return {found->second.first, true};
    fail(block, "a side that runs along part of a B-edge");
  }

  /// Parameter of position i along a view of a B-edge.
  double edge_param(const Edge_view& v, int i) const {
    const B_edge& e = edges_[v.id];
    return v.reversed ? 1 - e.t[e.t.size() - 1 - i] : e.t[i];
  }

  std::vector<std::uint32_t> face_of_block(const Block_lattice& l, int f, int& P, int& Q) const {
    const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
    P = l.size[pa], Q = l.size[qa];
    std::vector<std::uint32_t> g;
    for (int j = 0; j <= Q; ++j)
      for (int i = 0; i <= P; ++i) {
        const auto c = lattice_coords(n, side * l.size[n], pa, i, qa, j);
        g.push_back(l.at(c[0], c[1], c[2]));
      }
    return g;
  }

  void find_faces() {
    std::map<std::array<std::uint32_t, 4>, int> by_quad;
    block_faces_.assign(blocks_.size(), {});
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      for (int f = 0; f < 6; ++f) {
        int P = 0, Q = 0;
        std::vector<std::uint32_t> g = face_of_block(blocks_[b], f, P, Q);
        const auto at = [&](int i, int j) { return g[static_cast<std::size_t>(j) * (P + 1) + i]; };
        std::array<std::uint32_t, 4> key{~0u, ~0u, ~0u, ~0u};
        for (int j = 0; j < Q; ++j)
          for (int i = 0; i < P; ++i) key = std::min(key, quad_key(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)));
        const auto found = by_quad.find(key);
        if (found == by_quad.end()) {
          const int id = static_cast<int>(faces_.size());
          by_quad.emplace(key, id);
          B_face face;
          face.P = P, face.Q = Q, face.verts = std::move(g);
          const auto side = [&](int s) {
            std::vector<std::uint32_t> seq;
            const int len = s % 2 ? Q : P;
            for (int x = 0; x <= len; ++x)
              seq.push_back(s == 0 ? face.at(x, 0) : s == 1 ? face.at(P, x) : s == 2 ? face.at(x, Q) : face.at(0, x));
            return seq;
          };
          for (int s = 0; s < 4; ++s) face.sides[s] = view_of(side(s), b);
          faces_.push_back(std::move(face));
          block_faces_[b][f] = {id, {}};
        } else {
          block_faces_[b][f] = {found->second, symmetry(faces_[found->second], g, P, Q, b)};
        }
      }
    report_.b_faces = faces_.size();
  }

  Face_sym symmetry(const B_face& face, const std::vector<std::uint32_t>& g, int P, int Q, std::size_t block) const {
    for (int s = 0; s < 8; ++s) {
      const Face_sym sym{(s & 1) != 0, (s & 2) != 0, (s & 4) != 0};
      if ((sym.transpose ? std::pair{Q, P} : std::pair{P, Q}) != std::pair{face.P, face.Q}) continue;
      bool same = true;
      for (int j = 0; j <= Q && same; ++j)
        for (int i = 0; i <= P && same; ++i) {
          const auto [x, y] = sym.apply(i, j, face.P, face.Q);
          same = g[static_cast<std::size_t>(j) * (P + 1) + i] == face.at(x, y);
        }
      if (same) return sym;
    }
    fail(block, "a face that meets another block's face in part only");
  }

  void parameterize_face(B_face& f) {
    const int P = f.P, Q = f.Q;
    f.st.assign(f.verts.size(), {0, 0});
    const auto idx = [&](int i, int j) { return static_cast<std::size_t>(j) * (P + 1) + i; };
    for (int i = 0; i <= P; ++i) {
      f.st[idx(i, 0)] = {edge_param(f.sides[0], i), 0};
      f.st[idx(i, Q)] = {edge_param(f.sides[2], i), 1};
    }
    for (int j = 0; j <= Q; ++j) {
      f.st[idx(P, j)] = {1, edge_param(f.sides[1], j)};
      f.st[idx(0, j)] = {0, edge_param(f.sides[3], j)};
    }
    f.boundary = true;
    if (options_.features)
      for (const std::uint32_t v : f.verts) f.boundary = f.boundary && options_.features->role[v] != Vertex_role::interior;
    if (P < 2 || Q < 2) return;
    const std::size_t folded = solve_face(f, true);
    report_.folded_triangles_mean_value += folded;
    if (folded == 0) return;
    ++report_.fallback_faces;
    report_.folded_triangles += solve_face(f, false);
  }

  /// Solves the face's interior (mean value or uniform 4-neighbour weights);
  /// returns its folded triangles.
  std::size_t solve_face(B_face& f, bool mean_value) {
    const int P = f.P, Q = f.Q;
    const auto idx = [&](int i, int j) { return static_cast<std::size_t>(j) * (P + 1) + i; };
    const auto unknown = [&](int i, int j) { return (j - 1) * (P - 1) + (i - 1); };
    const int n = (P - 1) * (Q - 1);
    static constexpr int ring8[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};
    static constexpr int ring4[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    Triplets tr;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2), guess(n, 2);
    for (int j = 1; j < Q; ++j)
      for (int i = 1; i < P; ++i) {
        const int r = unknown(i, j);
        tr.emplace_back(r, r, 1.0);
        guess(r, 0) = static_cast<double>(i) / P, guess(r, 1) = static_cast<double>(j) / Q;
        std::vector<std::array<int, 2>> nb;
        std::vector<double> w;
        if (mean_value) {
          std::vector<Point3> ring;
          for (const auto& o : ring8) nb.push_back({i + o[0], j + o[1]}), ring.push_back(mesh_.points[f.at(i + o[0], j + o[1])]);
          w = ring_weights(mesh_.points[f.at(i, j)], ring);
        } else {
          for (const auto& o : ring4) nb.push_back({i + o[0], j + o[1]});
          w.assign(4, 0.25);
        }
        for (std::size_t k = 0; k < nb.size(); ++k) {
          const auto [x, y] = nb[k];
          if (x > 0 && x < P && y > 0 && y < Q)
            tr.emplace_back(r, unknown(x, y), -w[k]);
          else
            for (int d = 0; d < 2; ++d) rhs(r, d) += w[k] * f.st[idx(x, y)][d];
        }
      }
    Sparse a(n, n);
    a.setFromTriplets(tr.begin(), tr.end());
    const Eigen::MatrixXd x = solve_system(a, rhs, guess);
    for (int j = 1; j < Q; ++j)
      for (int i = 1; i < P; ++i) f.st[idx(i, j)] = {x(unknown(i, j), 0), x(unknown(i, j), 1)};
    return count_folds(f);
  }

  /// Calls fn(index of the lattice point in `l`, index in the face's own
  /// grid of P x Q cells, p fastest) for each lattice point on face f of a
  /// block, read through the block's view `fv` of that face.
  template <class Fn>
  static void walk_face(const Block_lattice& l, int f, const Face_view& fv, int P, int Q, Fn&& fn) {
    const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
    for (int j = 0; j <= l.size[qa]; ++j)
      for (int i = 0; i <= l.size[pa]; ++i) {
        const auto [x, y] = fv.sym.apply(i, j, P, Q);
        const auto c = lattice_coords(n, side * l.size[n], pa, i, qa, j);
        fn(l.index(c[0], c[1], c[2]), static_cast<std::size_t>(y) * (P + 1) + x);
      }
  }

  void parameterize_block(std::size_t b) {
    const Block_lattice& l = blocks_[b];
    std::vector<Param3>& u = block_params_[b];
    u.assign(l.vertices.size(), {0, 0, 0});
    for (int f = 0; f < 6; ++f) {
      const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
      const Face_view& fv = block_faces_[b][f];
      const B_face& face = faces_[fv.id];
      walk_face(l, f, fv, face.P, face.Q, [&](std::size_t at, std::size_t on_face) {
        const Param2 st = fv.sym.view_param(face.st[on_face]);
        Param3& p = u[at];
        p[n] = side, p[pa] = st[0], p[qa] = st[1];
      });
    }
    if (l.size[0] < 2 || l.size[1] < 2 || l.size[2] < 2) {
      report_.folded_tets += count_folds(b);
      return;
    }
    solve_block(b, true);
    const std::size_t folded = count_folds(b);
    report_.folded_tets_mean_value += folded;
    if (folded == 0) return;
    ++report_.fallback_blocks;
    solve_block(b, false);
    report_.folded_tets += count_folds(b);
  }

  void solve_block(std::size_t b, bool mean_value) {
    const Block_lattice& l = blocks_[b];
    std::vector<Param3>& u = block_params_[b];
    const int A = l.size[0], B = l.size[1], C = l.size[2];
    const auto unknown = [&](int i, int j, int k) { return ((k - 1) * (B - 1) + (j - 1)) * (A - 1) + (i - 1); };
    const int n = (A - 1) * (B - 1) * (C - 1);
    const Link& lk = link();
    static constexpr int six[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    Triplets tr;
    tr.reserve(static_cast<std::size_t>(n) * (mean_value ? 27 : 7));
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3), guess(n, 3);
    for (int k = 1; k < C; ++k)
      for (int j = 1; j < B; ++j)
        for (int i = 1; i < A; ++i) {
          const int r = unknown(i, j, k);
          tr.emplace_back(r, r, 1.0);
          guess(r, 0) = static_cast<double>(i) / A, guess(r, 1) = static_cast<double>(j) / B,
                   guess(r, 2) = static_cast<double>(k) / C;
          std::vector<std::array<int, 3>> nb;
          std::vector<double> w;
          if (mean_value) {
            std::array<Point3, 26> pts;
            for (int m = 0; m < 26; ++m) {
              const auto& o = lk.offsets[m];
              nb.push_back({i + o[0], j + o[1], k + o[2]});
              pts[m] = mesh_.points[l.at(i + o[0], j + o[1], k + o[2])];
            }
            w = link_weights(mesh_.points[l.at(i, j, k)], pts);
          } else {
            for (const auto& o : six) nb.push_back({i + o[0], j + o[1], k + o[2]});
            w.assign(6, 1.0 / 6);
          }
          for (std::size_t m = 0; m < nb.size(); ++m) {
            const auto [x, y, z] = nb[m];
            if (x > 0 && x < A && y > 0 && y < B && z > 0 && z < C)
              tr.emplace_back(r, unknown(x, y, z), -w[m]);
            else
              for (int d = 0; d < 3; ++d) rhs(r, d) += w[m] * u[l.index(x, y, z)][d];
          }
        }
    Sparse a(n, n);
    a.setFromTriplets(tr.begin(), tr.end());
    const Eigen::MatrixXd x = solve_system(a, rhs, guess);
    for (int k = 1; k < C; ++k)
      for (int j = 1; j < B; ++j)
        for (int i = 1; i < A; ++i) {
          const int r = unknown(i, j, k);
          u[l.index(i, j, k)] = {x(r, 0), x(r, 1), x(r, 2)};
        }
  }

  /// The block's parameter-space tets (Hex_split).
  Cells<3> block_cells(std::size_t b) const {
    const Block_lattice& l = blocks_[b];
    const std::vector<Param3>& u = block_params_[b];
    Cells<3> c;
    for (std::size_t v = 0; v < l.vertices.size(); ++v) c.add(u[v], mesh_.points[l.vertices[v]]);
    const Hex_split& hs = hex_split();
    c.cells.reserve(l.hexes() * 24);
    for (int k = 0; k < l.size[2]; ++k)
      for (int j = 0; j < l.size[1]; ++j)
        for (int i = 0; i < l.size[0]; ++i) {
          std::array<std::uint32_t, 15> local{};
          std::array<std::uint32_t, 8> corners{};
          for (int m = 0; m < 8; ++m)
            corners[m] = local[m] = static_cast<std::uint32_t>(l.index(i + (m & 1), j + (m >> 1 & 1), k + (m >> 2)));
          for (int f = 0; f < 6; ++f) {
            std::array<std::uint32_t, 4> q{};
            for (int m = 0; m < 4; ++m) q[m] = local[hs.face_corners[f][m]];
            local[8 + f] = c.centroid(q);
          }
          local[14] = c.centroid(corners);
          for (int t = 0; t < 24; ++t) {
            const auto& tet = hs.tets[t];
            c.cells.push_back({local[tet[0]], local[tet[1]], local[tet[2]], local[tet[3]]});
            c.sign.push_back(hs.sign[t]);
          }
        }
    return c;
  }

  std::size_t count_folds(std::size_t b) const {
    const Cells<3> c = block_cells(b);
    std::size_t folded = 0;
    for (std::size_t t = 0; t < c.cells.size(); ++t) {
      const auto& q = c.cells[t];
      folded += !(c.sign[t] * volume(c.param[q[0]], c.param[q[1]], c.param[q[2]], c.param[q[3]]) > 0);
    }
    return folded;
  }

  /// The face's parameter-space triangles: each quad cut into 4 at its centroid.
  Cells<2> face_cells(const B_face& f) const {
    Cells<2> c;
    for (std::size_t v = 0; v < f.verts.size(); ++v) c.add(f.st[v], mesh_.points[f.verts[v]]);
    for (int j = 0; j < f.Q; ++j)
      for (int i = 0; i < f.P; ++i) {
        const auto v = [&](int x, int y) { return static_cast<std::uint32_t>(static_cast<std::size_t>(y) * (f.P + 1) + x); };
        const std::array<std::uint32_t, 4> q{v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)};
        const std::uint32_t m = c.centroid(q);
        for (int e = 0; e < 4; ++e) c.cells.push_back({q[e], q[(e + 1) % 4], m}), c.sign.push_back(1.0);
      }
    return c;
  }

  std::size_t count_folds(const B_face& f) const {
    const Cells<2> c = face_cells(f);
    std::size_t folded = 0;
    for (const auto& t : c.cells) folded += !(area(c.param[t[0]], c.param[t[1]], c.param[t[2]]) > 0);
    return folded;
  }

  int find_root(int g) {
    while (parent_[g] != g) g = parent_[g] = parent_[parent_[g]];
    return g;
  }

  void size_groups() {
    parent_.resize(edges_.size());
    std::iota(parent_.begin(), parent_.end(), 0);
    for (const auto& be : block_edges_)
      for (int axis = 0; axis < 3; ++axis)
        for (int e = 1; e < 4; ++e) parent_[find_root(be[4 * axis + e].id)] = find_root(be[4 * axis].id);
    std::vector<int> group_of_root(edges_.size(), -1);
    int groups = 0;
    for (std::size_t e = 0; e < edges_.size(); ++e) {
      int& g = group_of_root[find_root(static_cast<int>(e))];
      if (g < 0) g = groups++;
      edges_[e].group = g;
    }
    report_.sheet_groups = static_cast<std::size_t>(groups);
    // Mean hex edge length, over the B-edges' mesh edges (every mesh edge
    // lies in a block, but interior ones on no B-edge; the blocks' lattice
    // edges are all of them).
    double total = 0;
    std::size_t count = 0;
    for (const Block_lattice& l : blocks_)
      for (int k = 0; k <= l.size[2]; ++k)
        for (int j = 0; j <= l.size[1]; ++j)
          for (int i = 0; i <= l.size[0]; ++i) {
            const Point3& p = mesh_.points[l.at(i, j, k)];
            if (i < l.size[0]) total += distance(p, mesh_.points[l.at(i + 1, j, k)]), ++count;
            if (j < l.size[1]) total += distance(p, mesh_.points[l.at(i, j + 1, k)]), ++count;
            if (k < l.size[2]) total += distance(p, mesh_.points[l.at(i, j, k + 1)]), ++count;
          }
    const double mean_edge = count ? total / static_cast<double>(count) : 1.0;
    delta_.assign(groups, 0.0);
    std::vector<int> members(groups, 0);
    for (const B_edge& e : edges_) delta_[e.group] += e.length / mean_edge, ++members[e.group];
    for (int g = 0; g < groups; ++g) delta_[g] = std::max(delta_[g] / members[g], 1e-12);
    merge_equal_deltas();
    const std::size_t target = options_.target_hexes ? options_.target_hexes : mesh_.hexes.size();
    report_.target_hexes = target;
    double volume_sum = 0;
    for (const auto& be : block_edges_)
      volume_sum += delta_[edges_[be[0].id].group] * delta_[edges_[be[4].id].group] * delta_[edges_[be[8].id].group];
    const double w0 = std::cbrt(static_cast<double>(target) / volume_sum);
    report_.w_eq3 = w0;
    // Bisect for the smallest w whose count reaches the target, then keep
    // it or the count just below, whichever is closer to the target.
    double lo = w0 / 64, hi = w0 * 64;
    for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
      const double mid = (lo + hi) / 2;
      (estimate(mid) >= target ? hi : lo) = mid;
    }
    const std::size_t above = estimate(hi), below = estimate(lo);
    const bool take_below = target - std::min(target, below) <= above - target && below > 0;
    report_.w = take_below ? lo : hi;
    group_n_.assign(groups, 0);
    for (int g = 0; g < groups; ++g) group_n_[g] = count_of(g, report_.w);
    // One class of equal-length groups at a time by one hex edge each, the
    // move that brings the count closest to the target first (ties: the
    // least relative change from w delta, then the move that adds), while a
    // move brings it closer. Groups of one length move together, so the
    // sizes are those of the geometry, not of its labelling: a symmetric
    // mesh stays symmetric.
    const std::vector<std::vector<int>> classes = equal_delta_classes();
    std::size_t hexes = estimate(group_n_);
    const auto gap = [&](std::size_t n) { return n > target ? n - target : target - n; };
    const auto move = [&](const std::vector<int>& c, int step) {
      for (const int g : c) group_n_[g] += step;
    };
    while (hexes != target) {
      int best_class = -1, best_step = 0;
      std::size_t best_count = hexes;
      double best_change = 0;
      for (std::size_t c = 0; c < classes.size(); ++c)
        for (const int step : {-1, 1}) {
          const int g = classes[c].front();
          if (group_n_[g] + step < 1) continue;
          move(classes[c], step);
          const std::size_t n = estimate(group_n_);
          move(classes[c], -step);
          const double change = std::abs((group_n_[g] + step) / (report_.w * delta_[g]) - 1);
          const bool tied = best_class >= 0 && gap(n) == gap(best_count);
          const bool less_change = change < best_change - relative_tie * best_change;
          const bool same_change = !less_change && change <= best_change + relative_tie * best_change;
          if (gap(n) < gap(best_count) || (tied && (less_change || (same_change && step > best_step))))
            best_class = static_cast<int>(c), best_step = step, best_count = n, best_change = change;
        }
      if (best_class < 0) break;
      move(classes[best_class], best_step);
      hexes = best_count;
    }
    report_.estimated_hexes = hexes;
    for (B_edge& e : edges_) e.n = group_n_[e.group];
  }

  /// Relative difference below which two lengths or changes count as equal:
  /// far above the rounding of sums and rigid motions (1e-16 relative),
  /// far below any difference of edge lengths a mesh means.
  static constexpr double relative_tie = 1e-9;

  /// Gives groups whose representative lengths differ only by rounding one
  /// bit-identical length (the smallest of them), so that they round
  /// together and the sizes do not depend on the order of the sums, that
  /// is on the mesh's labelling or frame.
  void merge_equal_deltas() {
    std::vector<int> order(delta_.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return delta_[a] < delta_[b]; });
    for (std::size_t i = 1; i < order.size(); ++i) {
      const double previous = delta_[order[i - 1]];
      if (delta_[order[i]] - previous <= relative_tie * previous) delta_[order[i]] = previous;
    }
  }

  /// The groups in classes of one representative length, each class in
  /// group order, the classes by increasing length.
  std::vector<std::vector<int>> equal_delta_classes() const {
    std::map<double, std::vector<int>> by_length;
    for (std::size_t g = 0; g < delta_.size(); ++g) by_length[delta_[g]].push_back(static_cast<int>(g));
    std::vector<std::vector<int>> classes;
    for (auto& [length, groups] : by_length) classes.push_back(std::move(groups));
    return classes;
  }

  std::size_t estimate(const std::vector<int>& n) const {
    std::size_t total = 0;
    for (const auto& be : block_edges_)
      total += static_cast<std::size_t>(n[edges_[be[0].id].group]) * n[edges_[be[4].id].group] * n[edges_[be[8].id].group];
    return total;
  }

  int count_of(int group, double w) const {
    return std::max(1, static_cast<int>(std::lround(w * delta_[group])));
  }
  /// The hexes with every group's count at weight w.
  std::size_t estimate(double w) const {
    std::vector<int> n(delta_.size());
    for (std::size_t g = 0; g < n.size(); ++g) n[g] = count_of(static_cast<int>(g), w);
    return estimate(n);
  }

  std::uint32_t add_point(const Point3& p, Vertex_role role) {
    out_.mesh.points.push_back(p);
    if (options_.features) out_.role.push_back(role);
    return static_cast<std::uint32_t>(out_.mesh.points.size() - 1);
  }

  Reparam_result sample() {
    const std::vector<Vertex_role>* in_role = options_.features ? &options_.features->role : nullptr;
    std::unordered_set<std::uint64_t> feature_edges;
    if (options_.features)
      for (const auto& e : options_.features->edges) feature_edges.insert(edge_key(e[0], e[1]));
    // Nodes.
    std::unordered_map<std::uint32_t, std::uint32_t> node;
    const auto node_id = [&](std::uint32_t v) {
      const auto [it, added] = node.emplace(v, 0);
      if (added) it->second = add_point(mesh_.points[v], in_role ? (*in_role)[v] : Vertex_role::interior);
      return it->second;
    };
    for (const B_edge& e : edges_) node_id(e.verts.front()), node_id(e.verts.back());
    report_.nodes = node.size();
    // B-edges, by arc length.
    for (B_edge& e : edges_) {
      Vertex_role role = Vertex_role::interior;
      if (in_role) {
        bool curve = true, surface = true;
        for (std::size_t i = 0; i < e.verts.size(); ++i) {
          surface = surface && (*in_role)[e.verts[i]] != Vertex_role::interior;
          if (i > 0) curve = curve && feature_edges.count(edge_key(e.verts[i - 1], e.verts[i]));
        }
        role = curve ? Vertex_role::curve : surface ? Vertex_role::surface : Vertex_role::interior;
      }
      e.samples.assign(e.n + 1, 0);
      e.samples[0] = node.at(e.verts.front());
      e.samples[e.n] = node.at(e.verts.back());
      std::size_t seg = 0;
      for (int i = 1; i < e.n; ++i) {
        const double t = static_cast<double>(i) / e.n;
        while (seg + 2 < e.t.size() && e.t[seg + 1] < t) ++seg;
        const double span = e.t[seg + 1] - e.t[seg], s = span > 0 ? (t - e.t[seg]) / span : 0;
        const Point3 &a = mesh_.points[e.verts[seg]], &b = mesh_.points[e.verts[seg + 1]];
        e.samples[i] = add_point({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2])}, role);
      }
    }
    for (B_face& f : faces_) sample_face(f);
    out_.blocks.resize(blocks_.size());
    for (std::size_t b = 0; b < blocks_.size(); ++b) sample_block(b);
    report_.blocks = blocks_.size();
    report_.hexes = out_.mesh.hexes.size();
    return std::move(out_);
  }

  /// Output id of position x of a B-edge view with n samples.
  std::uint32_t edge_sample(const Edge_view& v, int x) const {
    const B_edge& e = edges_[v.id];
    return e.samples[v.reversed ? e.n - x : x];
  }

  void sample_face(B_face& f) {
    f.np = edges_[f.sides[0].id].n, f.nq = edges_[f.sides[3].id].n;
    const int np = f.np, nq = f.nq;
    f.samples.assign(static_cast<std::size_t>(np + 1) * (nq + 1), 0);
    const auto idx = [&](int a, int b) { return static_cast<std::size_t>(b) * (np + 1) + a; };
    for (int a = 0; a <= np; ++a) f.samples[idx(a, 0)] = edge_sample(f.sides[0], a), f.samples[idx(a, nq)] = edge_sample(f.sides[2], a);
    for (int b = 0; b <= nq; ++b) f.samples[idx(0, b)] = edge_sample(f.sides[3], b), f.samples[idx(np, b)] = edge_sample(f.sides[1], b);
    if (np < 2 || nq < 2) return;
    const Cells<2> cells = face_cells(f);
    const Locator<2> locator(cells.param, cells.cells);
    const Vertex_role role = f.boundary && options_.features ? Vertex_role::surface : Vertex_role::interior;
    for (int b = 1; b < nq; ++b)
      for (int a = 1; a < np; ++a) {
        bool clamped = false;
        const auto [cell, l] = locator.locate({static_cast<double>(a) / np, static_cast<double>(b) / nq}, clamped);
        report_.clamped_points += clamped;
        Point3 p{0, 0, 0};
        for (int m = 0; m < 3; ++m)
          for (int d = 0; d < 3; ++d) p[d] += l[m] * cells.position[cells.cells[cell][m]][d];
        f.samples[idx(a, b)] = add_point(p, role);
      }
  }

  void sample_block(std::size_t b) {
    Block_lattice& o = out_.blocks[b];
    for (int axis = 0; axis < 3; ++axis) o.size[axis] = edges_[block_edges_[b][4 * axis].id].n;
    o.vertices.assign(static_cast<std::size_t>(o.size[0] + 1) * (o.size[1] + 1) * (o.size[2] + 1), ~0u);
    for (int f = 0; f < 6; ++f) {
      const Face_view& fv = block_faces_[b][f];
      const B_face& face = faces_[fv.id];
      walk_face(o, f, fv, face.np, face.nq,
                [&](std::size_t at, std::size_t on_face) { o.vertices[at] = face.samples[on_face]; });
    }
    if (o.size[0] >= 2 && o.size[1] >= 2 && o.size[2] >= 2) {
      const Cells<3> cells = block_cells(b);
      const Locator<3> locator(cells.param, cells.cells);
      for (int k = 1; k < o.size[2]; ++k)
        for (int j = 1; j < o.size[1]; ++j)
          for (int i = 1; i < o.size[0]; ++i) {
            bool clamped = false;
            const Param3 x{static_cast<double>(i) / o.size[0], static_cast<double>(j) / o.size[1],
                           static_cast<double>(k) / o.size[2]};
            const auto [cell, w] = locator.locate(x, clamped);
            report_.clamped_points += clamped;
            Point3 p{0, 0, 0};
            for (int m = 0; m < 4; ++m)
              for (int d = 0; d < 3; ++d) p[d] += w[m] * cells.position[cells.cells[cell][m]][d];
            o.vertices[o.index(i, j, k)] = add_point(p, Vertex_role::interior);
          }
    }
    for (int k = 0; k < o.size[2]; ++k)
      for (int j = 0; j < o.size[1]; ++j)
        for (int i = 0; i < o.size[0]; ++i) {
          Hex_vertices h{};
          for (int c = 0; c < 8; ++c) h[lattice_corner[c]] = o.at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2));
          out_.mesh.hexes.push_back(h);
        }
  }

  const Hex_mesh& mesh_;
  const std::vector<Block_lattice>& blocks_;
  const Reparam_options& options_;
  Reparam_report& report_;
  std::vector<B_edge> edges_;
  std::vector<B_face> faces_;
  std::unordered_map<std::uint64_t, std::pair<int, int>> segment_;  ///< mesh edge -> (B-edge, segment)
  std::vector<std::array<Edge_view, 12>> block_edges_;
  std::vector<std::array<Face_view, 6>> block_faces_;
  std::vector<std::vector<Param3>> block_params_;
  std::vector<int> parent_;
  std::vector<double> delta_;
  std::vector<int> group_n_;
  Reparam_result out_;
};

}  // namespace

Reparam_result reparameterize(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                              const Reparam_options& options, Reparam_report& report) {
  report = {};
  return Reparameterization(mesh, blocks, options, report).run();
}

}  // namespace hexcmap
