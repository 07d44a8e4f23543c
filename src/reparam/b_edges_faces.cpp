// src/reparam/b_edges_faces.cpp -- step 1 of the re-parameterization
// (reparameterize.h): the B-edges and B-faces, each found once from the
// blocks' cube frames (in the frame of the first block that holds it), and
// each block's views of them (the direction of a B-edge, the symmetry of a
// B-face).  A face that meets another block's face in part only is refused.
#include <algorithm>

#include "reparameterization.h"

namespace hexcmap::reparam_detail {
namespace {

/// Cube edge along `axis` whose other two coordinates are at[...] (0 or 1).
int cube_edge(int axis, const std::array<int, 3>& at) {
  const auto& o = face_axes[axis];
  return 4 * axis + at[o[0]] + 2 * at[o[1]];
}

}  // namespace

void Reparameterization::find_edges() {
  block_edges_.assign(blocks_.size(), {});
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    for (int e = 0; e < 12; ++e) {
      std::vector<std::uint32_t> seq;
      for (const std::uint32_t v : blocks_[b].edge_chain[e]) seq.push_back(blocks_[b].vertex[v]);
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

Edge_view Reparameterization::view_of(const std::vector<std::uint32_t>& seq, std::size_t block) const {
  const auto found = segment_.find(edge_key(seq[0], seq[1]));
  if (found == segment_.end()) fail(block, "a side that is no B-edge");
  const B_edge& e = edges_[found->second.first];
  if (e.verts.size() != seq.size()) fail(block, "a side as long as no B-edge");
  if (std::equal(seq.begin(), seq.end(), e.verts.begin())) return {found->second.first, false};
  if (std::equal(seq.begin(), seq.end(), e.verts.rbegin())) return {found->second.first, true};
  fail(block, "a side that runs along part of a B-edge");
}

void Reparameterization::find_faces() {
  const std::size_t quads = mesh_.hexes.size() * 6;
  face_of_quad_.assign(quads, none);
  quad_in_face_.assign(quads, none);
  block_faces_.assign(blocks_.size(), {});
  std::vector<std::uint32_t> slot;
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const Block& k = blocks_[b];
    slot.assign(k.vertex.size(), none);
    for (int f = 0; f < 6; ++f) {
      const std::vector<std::uint32_t>& ids = k.face_quad_ids[f];
      const std::vector<std::array<std::uint32_t, 4>>& lq = k.face_quads[f];
      Face_view& view = block_faces_[b][f];
      const std::uint32_t first = partner_[ids[0]];
      if (first == none || face_of_quad_[first] == none) {
        view.id = static_cast<int>(faces_.size());
        faces_.push_back(define_face(b, f, slot, view));
        continue;
      }
      view.id = static_cast<int>(face_of_quad_[first]);
      const B_face& face = faces_[view.id];
      if (lq.size() != face.quads.size()) fail(b, "a face that meets another block's face in part only");
      for (std::size_t i = 0; i < lq.size(); ++i) {
        const std::uint32_t o = partner_[ids[i]];
        if (o == none || face_of_quad_[o] != static_cast<std::uint32_t>(view.id))
          fail(b, "a face that meets another block's face in part only");
        const auto& fq = face.quads[quad_in_face_[o]];
        for (const std::uint32_t v : lq[i]) {
          std::uint32_t w = none;
          for (const std::uint32_t c : fq)
            if (face.verts[c] == k.vertex[v]) w = c;
          if (w == none || (slot[v] != none && slot[v] != w)) fail(b, "a face that meets another block's face in part only");
          if (slot[v] == none) slot[v] = w, view.vertices.push_back({v, w});
        }
      }
      const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
      bool found = false;
      for (int s = 0; s < 8 && !found; ++s) {
        const Face_sym sym{(s & 1) != 0, (s & 2) != 0, (s & 4) != 0};
        bool same = true;
        for (int c = 0; c < 4 && same; ++c) {
          const int i = c & 1, j = c >> 1;
          const auto [x, y] = sym.apply(i, j, 1, 1);
          same = slot[k.cube_corner[side << n | i << pa | j << qa]] == face.corner[x + 2 * y];
        }
        if (same) view.sym = sym, found = true;
      }
      if (!found) fail(b, "a face that meets another block's face in part only");
      for (const auto& [v, w] : view.vertices) slot[v] = none;
    }
  }
  report_.b_faces = faces_.size();
}

B_face Reparameterization::define_face(std::size_t b, int f, std::vector<std::uint32_t>& slot, Face_view& view) {
  const Block& k = blocks_[b];
  B_face face;
  const int n = f / 2, side = f % 2, pa = face_axes[n][0], qa = face_axes[n][1];
  // The outward quads are counter-clockwise in (p, q) where p x q points outward.
  const bool counter_clockwise = (side == 1) != (n == 1);
  const auto face_vertex = [&](std::uint32_t v) {
    if (slot[v] == none) {
      slot[v] = static_cast<std::uint32_t>(face.verts.size());
      face.verts.push_back(k.vertex[v]);
      view.vertices.push_back({v, slot[v]});
    }
    return slot[v];
  };
  const auto id = static_cast<std::uint32_t>(faces_.size());
  for (std::size_t i = 0; i < k.face_quads[f].size(); ++i) {
    const auto& q = k.face_quads[f][i];
    std::array<std::uint32_t, 4> fq{};
    for (int m = 0; m < 4; ++m) fq[m] = face_vertex(q[counter_clockwise ? m : (4 - m) % 4]);
    face.quads.push_back(fq);
    face_of_quad_[k.face_quad_ids[f][i]] = id;
    quad_in_face_[k.face_quad_ids[f][i]] = static_cast<std::uint32_t>(i);
  }
  face.fixed.assign(face.verts.size(), 0);
  for (int s = 0; s < 4; ++s) {
    std::array<int, 3> at{};
    at[n] = side;
    const int axis = s % 2 ? qa : pa;
    at[s % 2 ? pa : qa] = s == 1 || s == 2;
    const int e = cube_edge(axis, at);
    face.sides[s] = block_edges_[b][e];
    for (const std::uint32_t v : k.edge_chain[e]) face.side_verts[s].push_back(face_vertex(v)), face.fixed[slot[v]] = 1;
  }
  for (int c = 0; c < 4; ++c) face.corner[c] = slot[k.cube_corner[side << n | (c & 1) << pa | (c >> 1) << qa]];
  for (const auto& [v, w] : view.vertices) slot[v] = none;
  return face;
}

}  // namespace hexcmap::reparam_detail
