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
#include "hexcmap/reparam/volume_map.h"
#include "param_cells.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

using namespace param_cells;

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


/// The mean value weights of `center` over `ring`, or uniform ones if they
/// cannot be computed (a degenerate star).
std::vector<double> ring_weights(const Point3& center, const std::vector<Point3>& ring) {
  try {
    return mean_value_weights_2d(center, ring);
  } catch (const std::domain_error&) {
    return std::vector<double>(ring.size(), 1.0 / static_cast<double>(ring.size()));
  }
}

constexpr std::uint32_t none = ~0u;

/// A B-face: a disc of quads in the frame (s, t) of the first block that
/// holds it.
struct B_face {
  std::vector<std::uint32_t> verts;                 ///< by face vertex: its mesh vertex
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< face vertices, counter-clockwise in (s, t)
  std::vector<char> fixed;                          ///< by face vertex: on the face's boundary loop
  std::vector<Param2> st;
  bool boundary = false;
  /// Sides 0 (s, 0), 1 (1, t), 2 (s, 1), 3 (0, t), each toward increasing s or t.
  std::array<Edge_view, 4> sides{};
  std::array<std::vector<std::uint32_t>, 4> side_verts;  ///< face vertices along each side, in its direction
  std::array<std::uint32_t, 4> corner{};                 ///< face vertex at (s, t) = (x, y), index x + 2 y
  int np = 0, nq = 0;
  std::vector<std::uint32_t> samples;  ///< (np+1)(nq+1), p fastest
};

/// A block's view of a B-face: which one, the symmetry from the view's
/// (p, q) to the face's (s, t), and the face vertex of each block vertex on it.
struct Face_view {
  int id = -1;
  Face_sym sym;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> vertices;  ///< (block vertex, face vertex)
};

/// A block of the partition in its cube frame.  Block vertices are the
/// mesh vertices of its hexes, those on a cut once per side.
struct Block {
  std::vector<std::uint32_t> hexes;                   ///< mesh hexes, increasing
  std::vector<std::array<std::uint32_t, 8>> corners;  ///< by hex of the block: block vertex at lattice corner dx + 2 dy + 4 dz
  std::vector<std::uint32_t> vertex;                  ///< by block vertex: its mesh vertex
  std::vector<char> boundary;                         ///< by block vertex: on a face of the block
  std::array<std::uint32_t, 8> cube_corner{};         ///< block vertex at cube corner dx + 2 dy + 4 dz
  std::array<std::vector<std::uint32_t>, 12> edge_chain;               ///< block vertices along cube edge e, toward +axis
  std::array<std::vector<std::array<std::uint32_t, 4>>, 6> face_quads;  ///< by cube face: block vertices, outward
  std::array<std::vector<std::uint32_t>, 6> face_quad_ids;              ///< the same quads as hex * 6 + side
  std::uint32_t vtk(std::size_t hex, int position) const { return corners[hex][lattice_corner[position]]; }
};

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

/// Cube edge along `axis` whose other two coordinates are at[...] (0 or 1).
int cube_edge(int axis, const std::array<int, 3>& at) {
  const auto& o = face_axes[axis];
  return 4 * axis + at[o[0]] + 2 * at[o[1]];
}


class Reparameterization {
 public:
  /// `frames`: when given, each block's cube frame is its lattice's.
  Reparameterization(const Hex_mesh& mesh, const Block_partition& partition, const std::vector<Block_lattice>* frames,
                     const Reparam_options& o, Reparam_report& r)
      : mesh_(mesh), partition_(partition), block_of_(partition.block_of_hex), frames_(frames), options_(o), report_(r) {}

  Reparam_result run() {
    const auto t0 = Clock::now();
    analyze_mesh();
    for (std::size_t b = 0; b < blocks_.size(); ++b) frame_block(b);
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

  bool is_face_quad(std::uint32_t q) const {
    const std::uint32_t o = partner_[q];
    return o == none || block_of_[o / 6] != block_of_[q / 6] || cut_[q];
  }

  /// The blocks' hexes, the face quads, the B-edge mesh edges and the nodes.
  void analyze_mesh() {
    const std::size_t hexes = mesh_.hexes.size();
    if (block_of_.size() != hexes)
      throw Block_structure_error("block structure: " + std::to_string(block_of_.size()) + " block ids for " +
                                  std::to_string(hexes) + " hexes");
    std::uint32_t count = 0;
    for (const std::uint32_t b : block_of_) {
      if (b >= hexes) throw Block_structure_error("block structure: block id " + std::to_string(b) + " with " + std::to_string(hexes) + " hexes");
      count = std::max(count, b + 1);
    }
    blocks_.resize(count);
    position_.resize(hexes);
    for (std::uint32_t h = 0; h < hexes; ++h) {
      Block& k = blocks_[block_of_[h]];
      position_[h] = static_cast<std::uint32_t>(k.hexes.size());
      k.hexes.push_back(h);
    }
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      if (blocks_[b].hexes.empty()) fail(b, "no hexes");
    partner_ = quad_partners(mesh_);
    cut_.assign(hexes * 6, 0);
    for (const std::uint32_t q : partition_.cut_quads) {
      if (q >= hexes * 6) throw Block_structure_error("block structure: cut quad " + std::to_string(q) + " is no quad of the mesh");
      const std::uint32_t o = partner_[q];
      if (o == none || block_of_[o / 6] != block_of_[q / 6])
        fail(block_of_[q / 6], "cut quad " + std::to_string(q) + " does not lie between two of its hexes");
      cut_[q] = cut_[o] = 1;
    }
    struct Edge_info {
      std::uint32_t hexes = 0, face_quads = 0, hex = 0;
      bool boundary = false;
    };
    std::unordered_map<std::uint64_t, Edge_info> info;
    info.reserve(hexes * 4);
    for (std::uint32_t h = 0; h < hexes; ++h)
      for (const auto& e : hex_edges) {
        Edge_info& i = info[edge_key(mesh_.hexes[h][e[0]], mesh_.hexes[h][e[1]])];
        ++i.hexes, i.hex = h;
      }
    for (std::uint32_t q = 0; q < hexes * 6; ++q) {
      if (!is_face_quad(q) || (partner_[q] != none && partner_[q] < q)) continue;  // each face quad once
      const auto& h = mesh_.hexes[q / 6];
      const auto& side = hex_faces_outward[q % 6];
      for (int m = 0; m < 4; ++m) {
        Edge_info& i = info[edge_key(h[side[m]], h[side[(m + 1) % 4]])];
        ++i.face_quads;
        i.boundary = i.boundary || partner_[q] == none;
      }
    }
    std::vector<std::uint32_t> b_edges_at(mesh_.points.size(), 0);
    b_edge_.reserve(info.size() / 4);
    for (const auto& [key, i] : info) {
      const bool irregular = i.boundary ? i.hexes != 2 : i.hexes != 4;
      if (!irregular && i.face_quads < 3) continue;
      if (i.face_quads == 0) fail(block_of_[i.hex], "a B-edge inside it (mesh edge " + std::to_string(key >> 32) + "-" +
                                                       std::to_string(key & 0xffffffffu) + ")");
      b_edge_.insert(key);
      ++b_edges_at[key >> 32], ++b_edges_at[key & 0xffffffffu];
    }
    node_.assign(mesh_.points.size(), 0);
    for (std::size_t v = 0; v < mesh_.points.size(); ++v) {
      if (b_edges_at[v] == 1) {
        std::size_t block = 0;
        for (std::uint32_t h = 0; h < hexes; ++h)
          if (std::find(mesh_.hexes[h].begin(), mesh_.hexes[h].end(), v) != mesh_.hexes[h].end()) block = block_of_[h], h = static_cast<std::uint32_t>(hexes);
        fail(block, "a B-edge ends at vertex " + std::to_string(v) + ", which is no node");
      }
      node_[v] = b_edges_at[v] >= 3;
    }
  }

  bool on_b_edge(std::uint32_t a, std::uint32_t b) const { return b_edge_.count(edge_key(a, b)) != 0; }

  /// Block b's vertices, its faces (the patches of its boundary between
  /// B-edges), and its cube frame; throws when it is no topological cube.
  void frame_block(std::size_t b) {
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
    // Each patch a disc: Euler characteristic 1, one boundary loop, 4 nodes on it.
    std::array<std::vector<std::uint32_t>, 6> loop;        // block vertices around the patch, outward order
    std::array<std::vector<std::size_t>, 6> corner_pos;    // positions of its corners in loop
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

  void find_edges() {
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

  /// The B-faces: a block's face whose quads no earlier face holds from
  /// their other side defines one (in that block's frame); the other
  /// holder reads it through the symmetry its corners give.
  void find_faces() {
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

  /// The B-face of block b's face f, in the block's frame (its view's identity).
  B_face define_face(std::size_t b, int f, std::vector<std::uint32_t>& slot, Face_view& view) {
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

  void parameterize_face(B_face& f) {
    f.st.assign(f.verts.size(), {0, 0});
    for (int s = 0; s < 4; ++s)
      for (std::size_t i = 0; i < f.side_verts[s].size(); ++i) {
        const double t = edge_param(f.sides[s], static_cast<int>(i));
        f.st[f.side_verts[s][i]] = s == 0 ? Param2{t, 0} : s == 1 ? Param2{1, t} : s == 2 ? Param2{t, 1} : Param2{0, t};
      }
    f.boundary = true;
    if (options_.features)
      for (const std::uint32_t v : f.verts) f.boundary = f.boundary && options_.features->role[v] != Vertex_role::interior;
    if (std::find(f.fixed.begin(), f.fixed.end(), 0) == f.fixed.end()) return;
    const std::size_t folded = solve_face(f, true);
    report_.folded_triangles_mean_value += folded;
    if (folded == 0) return;
    ++report_.fallback_faces;
    report_.folded_triangles += solve_face(f, false);
  }

  /// Solves the face's interior: each vertex the mean value combination of
  /// its ordered 1-ring (for k quads around it, the 2k-gon of its edge
  /// neighbours and the opposite corners), or the uniform one of its edge
  /// neighbours; returns its folded triangles.
  std::size_t solve_face(B_face& f, bool mean_value) {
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

  /// The block as a region of its own vertices.
  Hex_region region(std::size_t b) const {
    const Block& k = blocks_[b];
    Hex_region r;
    r.position.reserve(k.vertex.size());
    for (const std::uint32_t v : k.vertex) r.position.push_back(mesh_.points[v]);
    r.corners = k.corners;
    return r;
  }

  /// Solves the block's interior (volume_map.h), from the cube's centre.
  void solve_block(std::size_t b, bool mean_value) {
    const Block& k = blocks_[b];
    std::vector<Param3>& u = block_params_[b];
    for (std::size_t v = 0; v < k.vertex.size(); ++v)
      if (!k.boundary[v]) u[v] = {0.5, 0.5, 0.5};
    solve_region(region(b), k.boundary, u, mean_value ? Region_weights::mean_value : Region_weights::uniform);
  }

  std::size_t count_folds(std::size_t b) const { return count_region_folds(region(b), block_params_[b]); }

  /// The face's parameter-space triangles: each quad cut into 4 at its centroid.
  Cells<2> face_cells(const B_face& f) const {
    Cells<2> c;
    for (std::size_t v = 0; v < f.verts.size(); ++v) c.add(f.st[v], mesh_.points[f.verts[v]]);
    for (const auto& q : f.quads) {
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
    // Mean hex edge length over each block's edges (an edge on a B-face
    // once for each block that holds it).
    double total = 0;
    std::size_t count = 0;
    std::vector<std::uint64_t> block_edges;
    for (const Block& k : blocks_) {
      block_edges.clear();
      for (const auto& corners : k.corners)
        for (const auto& e : hex_edges)
          block_edges.push_back(edge_key(corners[lattice_corner[e[0]]], corners[lattice_corner[e[1]]]));
      std::sort(block_edges.begin(), block_edges.end());
      block_edges.erase(std::unique(block_edges.begin(), block_edges.end()), block_edges.end());
      for (const std::uint64_t e : block_edges)
        total += distance(mesh_.points[k.vertex[e >> 32]], mesh_.points[k.vertex[e & 0xffffffffu]]);
      count += block_edges.size();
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
          if (group_n_[g] + step < std::max(1, options_.min_group_edges)) continue;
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
    return std::max(std::max(1, options_.min_group_edges), static_cast<int>(std::lround(w * delta_[group])));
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


  const Hex_mesh& mesh_;
  const Block_partition& partition_;
  const std::vector<std::uint32_t>& block_of_;
  const std::vector<Block_lattice>* frames_;
  const Reparam_options& options_;
  Reparam_report& report_;
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> position_;  ///< by hex: its index in its block
  std::vector<std::uint32_t> partner_;   ///< quad_partners
  std::vector<char> cut_;                ///< by quad: a cut quad (either side)
  std::unordered_set<std::uint64_t> b_edge_;  ///< mesh edges on B-edges
  std::vector<char> node_;               ///< by mesh vertex
  std::vector<B_edge> edges_;
  std::vector<B_face> faces_;
  std::vector<std::uint32_t> face_of_quad_, quad_in_face_;  ///< by quad hex * 6 + side of the block defining the face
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

Reparam_result reparameterize(const Hex_mesh& mesh, const Block_partition& blocks, const Reparam_options& options,
                              Reparam_report& report) {
  report = {};
  return Reparameterization(mesh, blocks, nullptr, options, report).run();
}

Reparam_result reparameterize(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                              const Reparam_options& options, Reparam_report& report) {
  const Block_partition partition = block_partition_of(mesh, blocks);
  report = {};
  return Reparameterization(mesh, partition, &blocks, options, report).run();
}

}  // namespace hexcmap
