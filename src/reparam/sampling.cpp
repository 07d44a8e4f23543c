// src/reparam/sampling.cpp -- step 5 of the re-parameterization
// (reparameterize.h): the output lattices mapped back to space.  Nodes keep
// their points, B-edge points go by arc length, B-face and block points are
// located in the parameter-space cells and interpolated; then the blocks'
// hexes.
#include <unordered_map>
#include <unordered_set>

#include "reparameterization.h"

namespace hexcmap::reparam_detail {
namespace {

std::array<int, 3> lattice_coords(int normal, int side_value, int p_axis, int p, int q_axis, int q) {
  std::array<int, 3> c{};
  c[normal] = side_value;
  c[p_axis] = p;
  c[q_axis] = q;
  return c;
}

/// Calls fn(index of the lattice point in `l`, index in the face's own
/// grid of P x Q cells, p fastest) for each lattice point on face f of a
/// block, read through the block's view `fv` of that face.
template <class Fn>
void walk_face(const Block_lattice& l, int f, const Face_view& fv, int P, int Q, Fn&& fn) {
  const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
  for (int j = 0; j <= l.size[qa]; ++j)
    for (int i = 0; i <= l.size[pa]; ++i) {
      const auto [x, y] = fv.sym.apply(i, j, P, Q);
      const auto c = lattice_coords(n, side * l.size[n], pa, i, qa, j);
      fn(l.index(c[0], c[1], c[2]), static_cast<std::size_t>(y) * (P + 1) + x);
    }
}

}  // namespace

std::uint32_t Reparameterization::add_point(const Point3& p, Vertex_role role) {
  out_.mesh.points.push_back(p);
  if (options_.features) out_.features.role.push_back(role);
  return static_cast<std::uint32_t>(out_.mesh.points.size() - 1);
}

Reparam_result Reparameterization::sample() {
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
  // The boundary, by topology: a B-face held by one block, a B-edge on one
  // (a chord of boundary vertices through a thin part is not).
  std::vector<int> holders(faces_.size(), 0);
  for (const auto& views : block_faces_)
    for (const Face_view& v : views) ++holders[static_cast<std::size_t>(v.id)];
  std::vector<char> edge_on_boundary(edges_.size(), 0);
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    faces_[f].boundary = holders[f] == 1;
    if (faces_[f].boundary)
      for (const Edge_view& side : faces_[f].sides) edge_on_boundary[static_cast<std::size_t>(side.id)] = 1;
  }
  // B-edges, by arc length.
  for (std::size_t id = 0; id < edges_.size(); ++id) {
    B_edge& e = edges_[id];
    Vertex_role role = Vertex_role::interior;
    if (in_role && edge_on_boundary[id]) {
      bool curve = true;
      for (std::size_t i = 1; i < e.verts.size(); ++i)
        curve = curve && feature_edges.count(edge_key(e.verts[i - 1], e.verts[i]));
      role = curve ? Vertex_role::curve : Vertex_role::surface;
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
    if (role == Vertex_role::curve)
      for (int i = 1; i <= e.n; ++i) out_.features.edges.push_back({e.samples[i - 1], e.samples[i]});
  }
  for (B_face& f : faces_) sample_face(f);
  out_.blocks.resize(blocks_.size());
  for (std::size_t b = 0; b < blocks_.size(); ++b) sample_block(b);
  report_.blocks = blocks_.size();
  report_.hexes = out_.mesh.hexes.size();
  for (const Vertex_role r : out_.features.role) {
    out_.features.corners += r == Vertex_role::corner;
    out_.features.curve_vertices += r == Vertex_role::curve;
  }
  return std::move(out_);
}

std::uint32_t Reparameterization::edge_sample(const Edge_view& v, int x) const {
  const B_edge& e = edges_[v.id];
  return e.samples[v.reversed ? e.n - x : x];
}

void Reparameterization::sample_face(B_face& f) {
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

void Reparameterization::sample_block(std::size_t b) {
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
    const Region_sampler sampler(region(b), block_params_[b]);
    for (int k = 1; k < o.size[2]; ++k)
      for (int j = 1; j < o.size[1]; ++j)
        for (int i = 1; i < o.size[0]; ++i) {
          bool clamped = false;
          const Param3 x{static_cast<double>(i) / o.size[0], static_cast<double>(j) / o.size[1],
                         static_cast<double>(k) / o.size[2]};
          const Point3 p = sampler.at(x, clamped);
          report_.clamped_points += clamped;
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

}  // namespace hexcmap::reparam_detail
