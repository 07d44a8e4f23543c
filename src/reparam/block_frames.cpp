// src/reparam/block_frames.cpp -- step 1 of the re-parameterization
// (reparameterize.h): each block's vertices, its boundary cut at B-edges
// into six patches, each a disc with four corners, and its cube frame (the
// corners labelled, the faces' quads, the cube edges as chains of block
// vertices).  A block that is no topological cube is refused here, by name.
#include <algorithm>
#include <map>

#include "reparameterization.h"

namespace hexcmap::reparam_detail {
namespace {

/// Cube face f = 2 axis + side: its corners (dx + 2 dy + 4 dz) in outward cyclic order.
const std::array<std::array<int, 4>, 6>& cube_face_cycles() {
  static const std::array<std::array<int, 4>, 6> cycles = [] {
    constexpr std::array<int, 6> outward_index = {4, 5, 2, 3, 0, 1};  // x0 left, x1 right, y0 front, y1 back, z0 bottom, z1 top
    std::array<std::array<int, 4>, 6> c{};
    for (int f = 0; f < 6; ++f)
      for (int m = 0; m < 4; ++m) c[f][m] = lattice_corner[hex_faces_outward[outward_index[f]][m]];
    return c;
  }();
  return cycles;
}

}  // namespace

/// The patches of a block's boundary: its boundary quads (block vertices,
/// outward) and their ids hex * 6 + side; by quad side (quad * 4 + m) the
/// side across the same edge and whether that edge lies on a B-edge; the
/// patch of each quad, the quads of each patch; by patch, its boundary
/// loop (block vertices, outward order) and the positions of its corners
/// in it (trace_face_loops).
struct Block_surface {
  std::vector<std::array<std::uint32_t, 4>> quad;
  std::vector<std::uint32_t> quad_id;
  std::vector<std::uint32_t> across;
  std::vector<char> on_b;
  std::vector<std::uint32_t> patch;
  std::vector<std::vector<std::uint32_t>> patch_quads;
  std::array<std::vector<std::uint32_t>, 6> loop;
  std::array<std::vector<std::size_t>, 6> corner_pos;
};

void Reparameterization::frame_block(std::size_t b) {
  glue_block_vertices(b);
  Block_surface surface = block_surface(b);
  trace_face_loops(b, surface);
  frame_cube(b, surface);
}

void Reparameterization::glue_block_vertices(std::size_t b) {
  Block& k = blocks_[b];
  const std::size_t n = k.hexes.size();
  // Block vertices: corners of its hexes glued across the quads inside it.
  Union_find glue(n * 8);
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint32_t h = k.hexes[p];
    for (std::uint32_t s = 0; s < 6; ++s) {
      const std::uint32_t q = h * 6 + s, o = partner_[q];
      if (is_face_quad(q) || o < q) continue;
      const Hex_vertices& other = mesh_.hexes[o / 6];
      for (const int c : hex_faces_outward[s]) {
        const int c2 = static_cast<int>(std::find(other.begin(), other.end(), mesh_.hexes[h][c]) - other.begin());
        glue.unite(static_cast<std::uint32_t>(p * 8 + c), position_[o / 6] * 8 + static_cast<std::uint32_t>(c2));
      }
    }
  }
  std::vector<std::uint32_t> id(n * 8, none);
  k.corners.resize(n);
  for (std::size_t p = 0; p < n; ++p)
    for (int c = 0; c < 8; ++c) {
      std::uint32_t& v = id[glue.find(static_cast<std::uint32_t>(p * 8 + c))];
      if (v == none) v = static_cast<std::uint32_t>(k.vertex.size()), k.vertex.push_back(mesh_.hexes[k.hexes[p]][c]);
      k.corners[p][lattice_corner[c]] = v;
    }
  const std::size_t nv = k.vertex.size();
  k.boundary.assign(nv, 0);
}

Block_surface Reparameterization::block_surface(std::size_t b) {
  Block& k = blocks_[b];
  const std::size_t n = k.hexes.size();
  // The boundary quads, outward, and their edges: each in two of them.
  std::vector<std::array<std::uint32_t, 4>> quad;
  std::vector<std::uint32_t> quad_id;
  for (std::size_t p = 0; p < n; ++p)
    for (std::uint32_t s = 0; s < 6; ++s) {
      const std::uint32_t q = k.hexes[p] * 6 + s;
      if (!is_face_quad(q)) continue;
      std::array<std::uint32_t, 4> v{};
      for (int m = 0; m < 4; ++m) k.boundary[v[m] = k.vtk(p, hex_faces_outward[s][m])] = 1;
      quad.push_back(v), quad_id.push_back(q);
    }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sides;  // (block edge, quad * 4 + m)
  sides.reserve(quad.size() * 4);
  for (std::uint32_t i = 0; i < quad.size(); ++i)
    for (std::uint32_t m = 0; m < 4; ++m) sides.push_back({edge_key(quad[i][m], quad[i][(m + 1) % 4]), i * 4 + m});
  std::sort(sides.begin(), sides.end());
  std::vector<std::uint32_t> across(quad.size() * 4, none);
  std::vector<char> on_b(quad.size() * 4, 0);
  Union_find patch_of(quad.size());
  for (std::size_t i = 0; i < sides.size(); ++i) {
    if (i + 1 >= sides.size() || sides[i + 1].first != sides[i].first || (i + 2 < sides.size() && sides[i + 2].first == sides[i].first))
      fail(b, "its boundary is not a closed surface");
    const std::uint32_t x = sides[i].second, y = sides[i + 1].second;
    across[x] = y, across[y] = x;
    const auto [hi, lo] = std::pair{static_cast<std::uint32_t>(sides[i].first >> 32), static_cast<std::uint32_t>(sides[i].first)};
    if (on_b_edge(k.vertex[hi], k.vertex[lo]))
      on_b[x] = on_b[y] = 1;
    else
      patch_of.unite(x / 4, y / 4);
    ++i;
  }
  // The patches, in order of their first quad.
  std::vector<std::uint32_t> patch(quad.size(), none), root_patch(quad.size(), none);
  std::vector<std::vector<std::uint32_t>> patch_quads;
  for (std::uint32_t i = 0; i < quad.size(); ++i) {
    std::uint32_t& r = root_patch[patch_of.find(i)];
    if (r == none) r = static_cast<std::uint32_t>(patch_quads.size()), patch_quads.emplace_back();
    patch[i] = r;
    patch_quads[r].push_back(i);
  }
  if (patch_quads.size() != 6) fail(b, std::to_string(patch_quads.size()) + " faces");
  return {std::move(quad), std::move(quad_id), std::move(across), std::move(on_b), std::move(patch), std::move(patch_quads), {}, {}};
}

void Reparameterization::trace_face_loops(std::size_t b, Block_surface& surface) const {
  const Block& k = blocks_[b];
  const std::size_t nv = k.vertex.size();
  auto& [quad, quad_id, across, on_b, patch, patch_quads, loop, corner_pos] = surface;
  // Each patch a disc: Euler characteristic 1, one boundary loop, 4 nodes on it.
  std::vector<std::uint32_t> next(nv, none), seen(nv, none);
  for (std::uint32_t f = 0; f < 6; ++f) {
    std::size_t vertices = 0, edges = 0, boundary = 0;
    std::uint32_t start = none;
    for (const std::uint32_t i : patch_quads[f])
      for (std::uint32_t m = 0; m < 4; ++m) {
        const std::uint32_t v = quad[i][m];
        if (seen[v] != f) seen[v] = f, ++vertices;
        const std::uint32_t s = i * 4 + m;
        if (!on_b[s]) {
          edges += 1;  // counted from both sides: halved below
          continue;
        }
        if (patch[across[s] / 4] == f) fail(b, "face " + std::to_string(f) + " is crossed by a B-edge");
        ++boundary;
        if (next[v] != none) fail(b, "face " + std::to_string(f) + " is not a disc");
        next[v] = quad[i][(m + 1) % 4];
        start = v;
      }
    const auto euler = static_cast<long long>(vertices) - static_cast<long long>(edges / 2 + boundary) +
                       static_cast<long long>(patch_quads[f].size());
    if (euler != 1) fail(b, "face " + std::to_string(f) + " is not a disc");
    for (std::uint32_t v = start; v != none && loop[f].size() <= boundary; v = next[v]) {
      loop[f].push_back(v);
      if (next[v] == start) break;
    }
    if (loop[f].size() != boundary) fail(b, "face " + std::to_string(f) + " has more than one boundary loop");
    for (std::size_t i = 0; i < loop[f].size(); ++i)
      if (node_[k.vertex[loop[f][i]]]) corner_pos[f].push_back(i);
    for (const std::uint32_t v : loop[f]) next[v] = none;
    if (corner_pos[f].size() != 4) fail(b, "face " + std::to_string(f) + " has " + std::to_string(corner_pos[f].size()) + " corners");
  }
}

void Reparameterization::frame_cube(std::size_t b, const Block_surface& surface) {
  Block& k = blocks_[b];
  const auto& [quad, quad_id, across, on_b, patch, patch_quads, loop, corner_pos] = surface;
  // The cube: 8 corners, each in 3 faces.
  std::map<std::uint32_t, int> faces_at;
  for (int f = 0; f < 6; ++f)
    for (const std::size_t i : corner_pos[f]) ++faces_at[loop[f][i]];
  if (faces_at.size() != 8) fail(b, std::to_string(faces_at.size()) + " corners");
  for (const auto& [v, count] : faces_at)
    if (count != 3) fail(b, "corner at vertex " + std::to_string(k.vertex[v]) + " in " + std::to_string(count) + " faces");
  // corner(f, j): the j-th corner of patch f along its loop.
  const auto corner = [&](int f, std::size_t j) { return loop[f][corner_pos[f][j % 4]]; };
  const auto corner_index = [&](int f, std::uint32_t v) {
    for (std::size_t j = 0; j < 4; ++j)
      if (corner(f, j) == v) return static_cast<int>(j);
    return -1;
  };
  // Frame: corner 0 and the neighbour toward +x, the pair smallest by
  // (mesh vertex of the corner, its block vertex, mesh vertex of the first
  // step toward the neighbour, its block vertex); a lattice's own frame
  // first when one is given.
  std::uint32_t c0 = none, x = none;
  std::array<std::uint32_t, 5> best{};
  best.fill(none);
  const Block_lattice* own = frames_ ? &(*frames_)[b] : nullptr;
  for (const auto& [v, count] : faces_at)
    for (int f = 0; f < 6; ++f) {
      const int j = corner_index(f, v);
      if (j < 0) continue;
      const std::size_t at = corner_pos[f][j], len = loop[f].size();
      for (const int toward : {1, 3}) {
        const std::uint32_t step = loop[f][(at + (toward == 1 ? 1 : len - 1)) % len], to = corner(f, j + toward);
        const bool lattice = own && k.vertex[v] == own->at(0, 0, 0) && k.vertex[step] == own->at(1, 0, 0) &&
                             k.vertex[to] == own->at(own->size[0], 0, 0);
        const std::array<std::uint32_t, 5> key{lattice ? 0u : 1u, k.vertex[v], v, k.vertex[step], step};
        if (key < best) best = key, c0 = v, x = to;
      }
    }
  // Label the corners face by face: z0 (where +x follows corner 0 backwards),
  // y0 (where it follows forwards), x0, then the opposite faces.
  std::array<std::uint32_t, 8> label;
  label.fill(none);
  label[0] = c0, label[1] = x;
  const auto& cycles = cube_face_cycles();
  std::array<int, 6> face_patch{};
  face_patch.fill(-1);
  std::array<bool, 6> used{};
  for (const int cf : {4, 2, 0, 1, 3, 5}) {
    for (int f = 0; f < 6 && face_patch[cf] < 0; ++f) {
      if (used[f]) continue;
      for (int r = 0; r < 4 && face_patch[cf] < 0; ++r) {
        int known = 0;
        bool fits = true;
        for (int m = 0; m < 4 && fits; ++m) {
          const std::uint32_t l = label[cycles[cf][m]], v = corner(f, r + m);
          if (l != none) fits = l == v, ++known;
        }
        if (fits && known >= 2) {
          face_patch[cf] = f, used[f] = true;
          for (int m = 0; m < 4; ++m) label[cycles[cf][m]] = corner(f, r + m);
        }
      }
    }
    if (face_patch[cf] < 0) fail(b, "its faces are not glued as a cube's");
  }
  std::array<std::uint32_t, 8> sorted_labels = label;
  std::sort(sorted_labels.begin(), sorted_labels.end());
  if (std::adjacent_find(sorted_labels.begin(), sorted_labels.end()) != sorted_labels.end())
    fail(b, "its faces are not glued as a cube's");
  k.cube_corner = label;
  for (int cf = 0; cf < 6; ++cf)
    for (const std::uint32_t i : patch_quads[face_patch[cf]])
      k.face_quads[cf].push_back(quad[i]), k.face_quad_ids[cf].push_back(quad_id[i]);
  // Cube edges as chains of block vertices, from the loop of a face that holds each.
  for (int e = 0; e < 12; ++e) {
    const int axis = e / 4;
    const auto& o = face_axes[axis];
    const int a = (e % 2) << o[0] | (e / 2 % 2) << o[1], bc = a | 1 << axis;
    const int f = face_patch[2 * o[0] + e % 2];
    const int ja = corner_index(f, label[a]), jb = corner_index(f, label[bc]);
    const bool forward = corner(f, ja + 1) == label[bc];
    std::size_t i = corner_pos[f][forward ? ja : jb];
    const std::size_t end = corner_pos[f][forward ? jb : ja], len = loop[f].size();
    std::vector<std::uint32_t>& chain = k.edge_chain[e];
    for (chain.push_back(loop[f][i]); i != end;) chain.push_back(loop[f][i = (i + 1) % len]);
    if (!forward) std::reverse(chain.begin(), chain.end());
  }
}

}  // namespace hexcmap::reparam_detail
