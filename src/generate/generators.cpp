#include "hexcmap/generate/generators.h"

#include "hexcmap/quality/scaled_jacobian.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace hexcmap::generate {
namespace {

using Face_key = std::array<std::uint32_t, 4>;

Face_key sorted(Face_key k) {
  std::sort(k.begin(), k.end());
  return k;
}

Face_key face_of(const Hex_vertices& h, int f) {
  const auto& o = hex_faces_outward[f];
  return {h[o[0]], h[o[1]], h[o[2]], h[o[3]]};
}

Point3 centroid(const Hex_mesh& mesh, const Hex_vertices& h) {
  Point3 c{0, 0, 0};
  for (const auto v : h)
    for (int k = 0; k < 3; ++k) c[k] += mesh.points[v][k] / 8;
  return c;
}

std::uint32_t find(std::vector<std::uint32_t>& p, std::uint32_t x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

Hex_mesh grid(int nx, int ny, int nz) {
  if (nx < 1 || ny < 1 || nz < 1) throw std::invalid_argument("grid: sizes must be >= 1");
  Hex_mesh m;
  auto id = [&](int i, int j, int k) {
    return static_cast<std::uint32_t>((k * (ny + 1) + j) * (nx + 1) + i);
  };
  m.points.reserve(static_cast<std::size_t>(nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.points.push_back({double(i), double(j), double(k)});
  m.hexes.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        m.hexes.push_back({id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                           id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1),
                           id(i, j + 1, k + 1)});
  return m;
}

Hex_mesh rotated_edge_slab(int nx, int ny, int layers, int offset) {
  if (nx < 7 || layers < 1 || offset < 0 || ny < offset + 3)
    throw std::invalid_argument("rotated_edge_slab: needs nx >= 7, ny >= offset + 3, layers >= 1, offset >= 0");
  Hex_mesh m = grid(nx, ny, layers);
  auto id = [&](int a, int b, int k) { return static_cast<std::uint32_t>((k * (ny + 1) + b) * (nx + 1) + a); };
  for (const auto [i, j] : {std::array<int, 2>{1, 1}, std::array<int, 2>{nx - 3, 1 + offset}}) {
    for (int k = 0; k <= layers; ++k) {
      m.points[id(i + 1, j, k)][1] -= 0.35;
      m.points[id(i + 1, j + 1, k)][1] += 0.35;
    }
    for (int k = 0; k < layers; ++k) {
      const auto hex = [&](std::array<std::array<int, 2>, 4> q) {
        return Hex_vertices{id(q[0][0], q[0][1], k),     id(q[1][0], q[1][1], k),     id(q[2][0], q[2][1], k),
                            id(q[3][0], q[3][1], k),     id(q[0][0], q[0][1], k + 1), id(q[1][0], q[1][1], k + 1),
                            id(q[2][0], q[2][1], k + 1), id(q[3][0], q[3][1], k + 1)};
      };
      const std::size_t left = (static_cast<std::size_t>(k) * ny + j) * nx + i;
      m.hexes[left] = hex({{{i, j}, {i + 1, j}, {i + 2, j}, {i + 2, j + 1}}});
      m.hexes[left + 1] = hex({{{i, j}, {i + 2, j + 1}, {i + 1, j + 1}, {i, j + 1}}});
    }
  }
  return m;
}

Hex_mesh singular_column(int n, int s, int layers) {
  if (n < 3 || s < 1 || layers < 1)
    throw std::invalid_argument("singular_column: needs n >= 3, s >= 1, layers >= 1");
  const double pi = std::acos(-1.0);
  // Per level: the axis point, n spokes of s points (toward the edge
  // midpoints a_i), n sector interiors of s x s points.
  const std::uint32_t per_level = 1 + n * s + n * s * s;
  auto spoke = [&](int i, int t) { return 1 + ((i % n + n) % n) * s + (t - 1); };
  auto interior = [&](int i, int u, int v) { return 1 + n * s + i * s * s + (u - 1) * s + (v - 1); };
  auto local = [&](int i, int u, int v) -> std::uint32_t {
    if (u == 0 && v == 0) return 0;
    if (v == 0) return spoke(i, u);
    if (u == 0) return spoke(i + 1, v);
    return interior(i, u, v);
  };
  Hex_mesh m;
  m.points.resize(static_cast<std::size_t>(per_level) * (layers + 1));
  for (int k = 0; k <= layers; ++k)
    for (int i = 0; i < n; ++i) {
      const double t = 2 * pi * i / n, h = pi / n, r = std::cos(h);
      const Point3 c{0, 0, 0}, a0{r * std::cos(t - h), r * std::sin(t - h), 0},
          q{std::cos(t), std::sin(t), 0}, a1{r * std::cos(t + h), r * std::sin(t + h), 0};
      for (int u = 0; u <= s; ++u)
        for (int v = 0; v <= s; ++v) {
          const double x = double(u) / s, y = double(v) / s;
          Point3 p;
          for (int d = 0; d < 2; ++d)
            p[d] = (1 - x) * (1 - y) * c[d] + x * (1 - y) * a0[d] + x * y * q[d] + (1 - x) * y * a1[d];
          p[2] = double(k) / s;
          m.points[k * per_level + local(i, u, v)] = p;
        }
    }
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < n; ++i)
      for (int u = 0; u < s; ++u)
        for (int v = 0; v < s; ++v) {
          const std::uint32_t b = k * per_level, t = (k + 1) * per_level;
          const std::uint32_t q0 = local(i, u, v), q1 = local(i, u + 1, v),
                              q2 = local(i, u + 1, v + 1), q3 = local(i, u, v + 1);
          m.hexes.push_back({b + q0, b + q1, b + q2, b + q3, t + q0, t + q1, t + q2, t + q3});
        }
  return m;
}

Hex_mesh singular_torus(int n, int s, int segments) {
  if (segments < 3) throw std::invalid_argument("singular_torus: needs segments >= 3");
  Hex_mesh column = singular_column(n, s, segments);
  const std::uint32_t per_level = static_cast<std::uint32_t>(column.points.size() / (segments + 1));
  const double pi = std::acos(-1.0);
  Hex_mesh m;
  m.points.resize(static_cast<std::size_t>(per_level) * segments);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const Point3& p = column.points[v];
    const double angle = 2 * pi * static_cast<double>(v / per_level) / segments;
    m.points[v] = {(3 + p[0]) * std::cos(angle), (3 + p[0]) * std::sin(angle), p[1]};
  }
  // Sweeping x along +angle turns the column's +z into the circle's
  // direction; the swept frame (x, z, y) is mirrored, so flip each hex.
  for (auto h : column.hexes) {
    for (auto& v : h) v %= per_level * segments;
    m.hexes.push_back(mirrored(h));
  }
  return m;
}

Hex_mesh twisted_ogrid_ring(int n, int rings, int segments, int quarter_turns) {
  if (n < 1 || rings < 1 || segments < 3 || quarter_turns < 0 || quarter_turns > 3)
    throw std::invalid_argument(
        "twisted_ogrid_ring: needs n >= 1, rings >= 1, segments >= 3, 0 <= quarter_turns <= 3");
  const double pi = std::acos(-1.0);
  // The cross-section: the square's (n+1)^2 grid points, then each ring's 4 n
  // points in counter-clockwise order from the square's corner (-1, -1).
  const std::uint32_t side = static_cast<std::uint32_t>(n) + 1, around = 4 * static_cast<std::uint32_t>(n);
  const std::uint32_t per_layer = side * side + static_cast<std::uint32_t>(rings) * around;
  auto square = [&](int i, int j) { return static_cast<std::uint32_t>(j) * side + static_cast<std::uint32_t>(i); };
  auto square_boundary = [&](std::uint32_t k) -> std::array<int, 2> {
    const int t = static_cast<int>(k % around), q = t / n, r = t % n;
    switch (q) {
      case 0: return {r, 0};
      case 1: return {n, r};
      case 2: return {n - r, n};
      default: return {0, n - r};
    }
  };
  auto ring = [&](int r, std::uint32_t k) -> std::uint32_t {
    if (r == 0) {
      const auto [i, j] = square_boundary(k);
      return square(i, j);
    }
    return side * side + static_cast<std::uint32_t>(r - 1) * around + k % around;
  };
  std::vector<std::array<double, 2>> uv(per_layer);
  std::vector<std::uint32_t> turned(per_layer);  // the point a quarter turn on
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      uv[square(i, j)] = {-1 + 2.0 * i / n, -1 + 2.0 * j / n};
      turned[square(i, j)] = square(n - j, i);
    }
  for (int r = 1; r <= rings; ++r)
    for (std::uint32_t k = 0; k < around; ++k) {
      const auto q = uv[ring(0, k)];
      const double t = double(r) / rings, len = std::hypot(q[0], q[1]);
      uv[ring(r, k)] = {(1 - t) * q[0] + t * 2 * q[0] / len, (1 - t) * q[1] + t * 2 * q[1] / len};
      turned[ring(r, k)] = ring(r, k + static_cast<std::uint32_t>(n));
    }
  // Counter-clockwise quads of the cross-section.
  std::vector<std::array<std::uint32_t, 4>> quads;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) quads.push_back({square(i, j), square(i + 1, j), square(i + 1, j + 1), square(i, j + 1)});
  for (int r = 1; r <= rings; ++r)
    for (std::uint32_t k = 0; k < around; ++k)
      quads.push_back({ring(r - 1, k), ring(r, k), ring(r, k + 1), ring(r - 1, k + 1)});
  // Layer L turns the cross-section by L / segments of the total twist
  // (three quarters as minus one), so the closing layer is the first one turned.
  const double twist = (quarter_turns == 3 ? -1 : quarter_turns) * pi / 2;
  Hex_mesh m;
  m.points.reserve(static_cast<std::size_t>(per_layer) * segments);
  for (int layer = 0; layer < segments; ++layer) {
    const double angle = 2 * pi * layer / segments, phi = twist * layer / segments;
    for (std::uint32_t v = 0; v < per_layer; ++v) {
      const double u = std::cos(phi) * uv[v][0] - std::sin(phi) * uv[v][1];
      const double w = std::sin(phi) * uv[v][0] + std::cos(phi) * uv[v][1];
      m.points.push_back({(5 + u) * std::cos(angle), (5 + u) * std::sin(angle), w});
    }
  }
  auto closing = [&](std::uint32_t v) {
    for (int t = 0; t < quarter_turns; ++t) v = turned[v];
    return v;
  };
  for (int layer = 0; layer < segments; ++layer)
    for (const auto& q : quads) {
      const std::uint32_t b = static_cast<std::uint32_t>(layer) * per_layer;
      Hex_vertices h;
      for (int c = 0; c < 4; ++c) {
        h[c] = b + q[c];
        h[c + 4] = layer + 1 < segments ? b + per_layer + q[c] : closing(q[c]);
      }
      // (u, w, angle) is a mirrored frame of space (as in singular_torus).
      m.hexes.push_back(mirrored(h));
    }
  return m;
}

bool pillow_box(Hex_mesh& mesh, const Point3& lo, const Point3& hi, double shrink) {
  const std::size_t nh = mesh.hexes.size();
  std::vector<char> in(nh, 0);
  std::size_t count = 0;
  for (std::size_t h = 0; h < nh; ++h) {
    const Point3 c = centroid(mesh, mesh.hexes[h]);
    in[h] = c[0] >= lo[0] && c[0] <= hi[0] && c[1] >= lo[1] && c[1] <= hi[1] && c[2] >= lo[2] &&
            c[2] <= hi[2];
    count += in[h];
  }
  if (count == 0 || count == nh) return false;
  // Interface quads, seen from their region hex (outward = away from region).
  std::map<Face_key, std::vector<std::pair<std::uint32_t, int>>> faces;
  for (std::uint32_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) faces[sorted(face_of(mesh.hexes[h], f))].push_back({h, f});
  std::vector<Face_key> interface;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> boundary_edge;
  for (const auto& [key, users] : faces) {
    if (users.size() == 1) {
      const Face_key q = face_of(mesh.hexes[users[0].first], users[0].second);
      for (int i = 0; i < 4; ++i)
        boundary_edge[{std::min(q[i], q[(i + 1) % 4]), std::max(q[i], q[(i + 1) % 4])}] = 1;
    }
    if (users.size() != 2 || in[users[0].first] == in[users[1].first]) continue;
    const auto& r = in[users[0].first] ? users[0] : users[1];
    interface.push_back(face_of(mesh.hexes[r.first], r.second));
  }
  // The interface must be a manifold surface, ending only on the boundary:
  // each of its edges in 2 interface quads (1 on the mesh boundary), and the
  // interface quads at each vertex connected through interface edges.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::uint32_t>> edge_faces;
  for (std::uint32_t f = 0; f < interface.size(); ++f)
    for (int i = 0; i < 4; ++i) {
      const auto a = interface[f][i], b = interface[f][(i + 1) % 4];
      edge_faces[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<std::uint32_t> parent(interface.size());
  std::iota(parent.begin(), parent.end(), 0u);
  for (const auto& [e, fs] : edge_faces) {
    const std::size_t want = boundary_edge.count(e) ? 1 : 2;
    if (fs.size() != want) return false;
    if (fs.size() == 2) parent[find(parent, fs[0])] = find(parent, fs[1]);
  }
  // Connectivity per vertex: faces at v joined through edges at v.
  std::map<std::uint32_t, std::vector<std::uint32_t>> vertex_faces;
  for (std::uint32_t f = 0; f < interface.size(); ++f)
    for (const auto v : interface[f]) vertex_faces[v].push_back(f);
  for (const auto& [v, fs] : vertex_faces) {
    std::map<std::uint32_t, std::uint32_t> local;
    for (const auto f : fs) local[f] = f;
    std::function<std::uint32_t(std::uint32_t)> root = [&](std::uint32_t x) {
      return local[x] == x ? x : local[x] = root(local[x]);
    };
    for (const auto& [e, efs] : edge_faces)
      if ((e.first == v || e.second == v) && efs.size() == 2) local[root(efs[0])] = root(efs[1]);
    std::size_t roots = 0;
    for (const auto& [f, p] : local) roots += root(f) == f;
    if (roots != 1) return false;
  }
  // Duplicate interface vertices for the region side.
  std::map<std::uint32_t, std::uint32_t> twin;
  std::map<std::uint32_t, std::pair<Point3, int>> pull;
  for (std::uint32_t h = 0; h < nh; ++h) {
    if (!in[h]) continue;
    const Point3 c = centroid(mesh, mesh.hexes[h]);
    for (const auto v : mesh.hexes[h])
      if (vertex_faces.count(v)) {
        auto& [sum, k] = pull[v];
        for (int d = 0; d < 3; ++d) sum[d] += c[d];
        ++k;
      }
  }
  for (const auto& [v, sk] : pull) {
    const Point3 p = mesh.points[v];
    Point3 q;
    for (int d = 0; d < 3; ++d) q[d] = p[d] + shrink * (sk.first[d] / sk.second - p[d]);
    twin[v] = static_cast<std::uint32_t>(mesh.points.size());
    mesh.points.push_back(q);
  }
  for (std::uint32_t h = 0; h < nh; ++h)
    if (in[h])
      for (auto& v : mesh.hexes[h])
        if (auto t = twin.find(v); t != twin.end()) v = t->second;
  for (const auto& q : interface)
    mesh.hexes.push_back({twin[q[0]], twin[q[1]], twin[q[2]], twin[q[3]], q[0], q[1], q[2], q[3]});
  return true;
}

Hex_mesh offset_pillow_pair(int w, int h, int offset) {
  if (w < 1 || h < 1 || offset < 0)
    throw std::invalid_argument("offset_pillow_pair: needs w >= 1, h >= 1, offset >= 0");
  Hex_mesh m = grid(2 * w + 3, w + 2, h + offset + 2);
  // Boxes select hexes by centroid (at half-integers); 0.1 keeps clear of
  // the pillow hexes of the first box when selecting the second.
  const double e = 0.1;
  const bool a = pillow_box(m, {1 + e, 1 + e, 1 + e}, {w + 1 - e, w + 1 - e, h + 1 - e});
  const bool b = pillow_box(m, {w + 2 + e, 1 + e, 1 + offset + e},
                            {2 * w + 2 - e, w + 1 - e, h + 1 + offset - e});
  if (!a || !b) throw std::logic_error("offset_pillow_pair: a box was not pillowed");
  return m;
}

void rigid_transform(Hex_mesh& mesh, const std::array<std::array<double, 3>, 3>& r,
                     const Point3& t) {
  for (auto& p : mesh.points) {
    const Point3 q = p;
    for (int i = 0; i < 3; ++i) p[i] = r[i][0] * q[0] + r[i][1] * q[1] + r[i][2] * q[2] + t[i];
  }
}

void random_rigid_transform(Hex_mesh& mesh, std::mt19937_64& rng) {
  // Uniform rotation from a random unit quaternion.
  std::normal_distribution<double> normal;
  double w = normal(rng), x = normal(rng), y = normal(rng), z = normal(rng);
  const double l = std::sqrt(w * w + x * x + y * y + z * z);
  w /= l, x /= l, y /= l, z /= l;
  const std::array<std::array<double, 3>, 3> r = {{
      {1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
      {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
      {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)},
  }};
  std::uniform_real_distribution<double> shift(-10, 10);
  rigid_transform(mesh, r, {shift(rng), shift(rng), shift(rng)});
}

void random_relabeling(Hex_mesh& mesh, std::mt19937_64& rng) {
  std::vector<std::uint32_t> perm(mesh.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::vector<Point3> points(mesh.points.size());
  for (std::size_t v = 0; v < perm.size(); ++v) points[perm[v]] = mesh.points[v];
  mesh.points = std::move(points);
  for (auto& h : mesh.hexes)
    for (auto& v : h) v = perm[v];
  std::shuffle(mesh.hexes.begin(), mesh.hexes.end(), rng);
}

void random_hex_frames(Hex_mesh& mesh, std::mt19937_64& rng) {
  // The 24 rotations of the cube as corner permutations, generated by the
  // quarter turns about z (0123 4567 -> 1230 5674) and about x.
  static const std::vector<std::array<int, 8>> rotations = [] {
    const std::array<int, 8> about_z = {1, 2, 3, 0, 5, 6, 7, 4};
    const std::array<int, 8> about_x = {3, 2, 6, 7, 0, 1, 5, 4};
    std::vector<std::array<int, 8>> all = {{0, 1, 2, 3, 4, 5, 6, 7}};
    for (std::size_t i = 0; i < all.size(); ++i)
      for (const auto& g : {about_z, about_x}) {
        std::array<int, 8> c;
        for (int k = 0; k < 8; ++k) c[k] = all[i][g[k]];
        if (std::find(all.begin(), all.end(), c) == all.end()) all.push_back(c);
      }
    return all;
  }();
  std::uniform_int_distribution<std::size_t> pick(0, rotations.size() - 1);
  for (auto& h : mesh.hexes) {
    const auto& r = rotations[pick(rng)];
    const Hex_vertices old = h;
    for (int k = 0; k < 8; ++k) h[k] = old[r[k]];
  }
}

std::size_t shake_vertices(Hex_mesh& mesh, const std::vector<char>& moves, double amount, std::mt19937_64& rng) {
  std::vector<double> shortest(mesh.points.size(), std::numeric_limits<double>::max());
  for (const auto& hv : mesh.hexes)
    for (const auto& e : hex_edges) {
      const auto &a = mesh.points[hv[e[0]]], &b = mesh.points[hv[e[1]]];
      const double d = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
      shortest[hv[e[0]]] = std::min(shortest[hv[e[0]]], d);
      shortest[hv[e[1]]] = std::min(shortest[hv[e[1]]], d);
    }
  const auto at = hexes_at_vertices(mesh);
  std::uniform_real_distribution<double> d(-amount, amount);
  std::size_t moved = 0;
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
    if (!moves[v] || at[v].empty()) continue;
    const Point3 old = mesh.points[v];
    for (auto& x : mesh.points[v]) x += d(rng) * shortest[v];
    const bool inverts = std::any_of(at[v].begin(), at[v].end(), [&](std::uint32_t h) {
      Hex_points p;
      for (int i = 0; i < 8; ++i) p[i] = mesh.points[mesh.hexes[h][i]];
      return scaled_jacobian(p) <= 0;
    });
    if (inverts)
      mesh.points[v] = old;
    else
      ++moved;
  }
  return moved;
}

}  // namespace hexcmap::generate
