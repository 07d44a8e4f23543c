// src/reparam/parameterization.cpp -- steps 2 and 3 of the
// re-parameterization (reparameterize.h, §5.1): each B-edge by arc length,
// each B-face onto the unit square and each block onto the unit cube by
// mean value weights (uniform ones where those fold), and the folds each
// map leaves.
#include <algorithm>
#include <stdexcept>

#include "reparameterization.h"

namespace hexcmap::reparam_detail {
namespace {

/// The mean value weights of `center` over `ring`, or uniform ones if they
/// cannot be computed (a degenerate star).
std::vector<double> ring_weights(const Point3& center, const std::vector<Point3>& ring) {
  try {
    return mean_value_weights_2d(center, ring);
  } catch (const std::domain_error&) {
    return std::vector<double>(ring.size(), 1.0 / static_cast<double>(ring.size()));
  }
}

}  // namespace

double Reparameterization::edge_param(const Edge_view& v, int i) const {
  const B_edge& e = edges_[v.id];
  return v.reversed ? 1 - e.t[e.t.size() - 1 - i] : e.t[i];
}

void Reparameterization::parameterize_face(B_face& f) {
  f.st.assign(f.verts.size(), {0, 0});
  for (int s = 0; s < 4; ++s)
    for (std::size_t i = 0; i < f.side_verts[s].size(); ++i) {
      const double t = edge_param(f.sides[s], static_cast<int>(i));
      f.st[f.side_verts[s][i]] = s == 0 ? Param2{t, 0} : s == 1 ? Param2{1, t} : s == 2 ? Param2{t, 1} : Param2{0, t};
    }
  if (std::find(f.fixed.begin(), f.fixed.end(), 0) == f.fixed.end()) return;
  const std::size_t folded = solve_face(f, true);
  report_.folded_triangles_mean_value += folded;
  if (folded == 0) return;
  ++report_.fallback_faces;
  report_.folded_triangles += solve_face(f, false);
}

std::size_t Reparameterization::solve_face(B_face& f, bool mean_value) {
  const std::size_t nv = f.verts.size();
  int n = 0;
  const std::vector<int> unknown = number_unknowns(f.fixed, n);
  // Around each vertex, its quads as (next, opposite, previous) corners.
  const Incidences<4> in_quads(nv, f.quads);
  const std::vector<std::uint32_t>& start = in_quads.start;
  std::vector<std::array<std::uint32_t, 3>> around(in_quads.at.size());
  for (std::size_t j = 0; j < around.size(); ++j) {
    const auto& q = f.quads[in_quads.at[j] / 4];
    const std::uint32_t m = in_quads.at[j] % 4;
    around[j] = {q[(m + 1) % 4], q[(m + 2) % 4], q[(m + 3) % 4]};
  }
  Triplets tr;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2), guess = Eigen::MatrixXd::Constant(n, 2, 0.5);
  std::vector<std::uint32_t> nb;
  std::vector<Point3> ring;
  std::vector<double> w;
  for (std::uint32_t v = 0; v < nv; ++v) {
    const int r = unknown[v];
    if (r < 0) continue;
    tr.emplace_back(r, r, 1.0);
    nb.clear(), ring.clear();
    const std::uint32_t first = start[v], count = start[v + 1] - first;
    if (mean_value) {
      std::uint32_t at = first;
      for (std::uint32_t step = 0; step < count; ++step) {
        nb.push_back(around[at][0]), nb.push_back(around[at][1]);
        const std::uint32_t previous = around[at][2];
        for (std::uint32_t j = first; j < first + count; ++j)
          if (around[j][0] == previous) at = j;
      }
      for (const std::uint32_t u : nb) ring.push_back(mesh_.points[f.verts[u]]);
      w = ring_weights(mesh_.points[f.verts[v]], ring);
    } else {
      for (std::uint32_t j = first; j < first + count; ++j) nb.push_back(around[j][0]);
      w.assign(nb.size(), 1.0 / static_cast<double>(nb.size()));
    }
    for (std::size_t j = 0; j < nb.size(); ++j) {
      if (unknown[nb[j]] >= 0)
        tr.emplace_back(r, unknown[nb[j]], -w[j]);
      else
        for (int d = 0; d < 2; ++d) rhs(r, d) += w[j] * f.st[nb[j]][d];
    }
  }
  Sparse a(n, n);
  a.setFromTriplets(tr.begin(), tr.end());
  const Eigen::MatrixXd x = solve_system(a, rhs, guess);
  for (std::size_t v = 0; v < nv; ++v)
    if (unknown[v] >= 0) f.st[v] = {x(unknown[v], 0), x(unknown[v], 1)};
  return count_folds(f);
}

void Reparameterization::parameterize_block(std::size_t b) {
  const Block& k = blocks_[b];
  std::vector<Param3>& u = block_params_[b];
  u.assign(k.vertex.size(), {0, 0, 0});
  for (int f = 0; f < 6; ++f) {
    const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
    const Face_view& fv = block_faces_[b][f];
    const B_face& face = faces_[fv.id];
    for (const auto& [v, w] : fv.vertices) {
      const Param2 st = fv.sym.view_param(face.st[w]);
      Param3& p = u[v];
      p[n] = side, p[pa] = st[0], p[qa] = st[1];
    }
  }
  if (std::find(k.boundary.begin(), k.boundary.end(), 0) == k.boundary.end()) {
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

Hex_region Reparameterization::region(std::size_t b) const {
  const Block& k = blocks_[b];
  Hex_region r;
  r.position.reserve(k.vertex.size());
  for (const std::uint32_t v : k.vertex) r.position.push_back(mesh_.points[v]);
  r.corners = k.corners;
  return r;
}

void Reparameterization::solve_block(std::size_t b, bool mean_value) {
  const Block& k = blocks_[b];
  std::vector<Param3>& u = block_params_[b];
  for (std::size_t v = 0; v < k.vertex.size(); ++v)
    if (!k.boundary[v]) u[v] = {0.5, 0.5, 0.5};
  solve_region(region(b), k.boundary, u, mean_value ? Region_weights::mean_value : Region_weights::uniform);
}

std::size_t Reparameterization::count_folds(std::size_t b) const { return count_region_folds(region(b), block_params_[b]); }

Cells<2> Reparameterization::face_cells(const B_face& f) const {
  Cells<2> c;
  for (std::size_t v = 0; v < f.verts.size(); ++v) c.add(f.st[v], mesh_.points[f.verts[v]]);
  for (const auto& q : f.quads) {
    const std::uint32_t m = c.centroid(q);
    for (int e = 0; e < 4; ++e) c.cells.push_back({q[e], q[(e + 1) % 4], m}), c.sign.push_back(1.0);
  }
  return c;
}

std::size_t Reparameterization::count_folds(const B_face& f) const {
  const Cells<2> c = face_cells(f);
  std::size_t folded = 0;
  for (const auto& t : c.cells) folded += !(area(c.param[t[0]], c.param[t[1]], c.param[t[2]]) > 0);
  return folded;
}

}  // namespace hexcmap::reparam_detail
