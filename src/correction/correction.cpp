#include "hexcmap/correction/correction.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <random>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include <boost/graph/adjacency_list.hpp>

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/graph/yen_ksp.h"
#include "hexcmap/reparam/reparameterize.h"

namespace hexcmap {
namespace {

using Quad_key = std::array<std::uint32_t, 4>;

Quad_key quad_key(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  Quad_key k{a, b, c, d};
  std::sort(k.begin(), k.end());
  return k;
}

struct Quad_hash {
  std::size_t operator()(const Quad_key& k) const {
    std::uint64_t h = 1469598103934665603ull;
    for (const std::uint32_t v : k) h = (h ^ v) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

constexpr std::uint32_t none = ~0u;

/// The mesh's adjacency: the hexes on each quad, the hexes around each edge.
struct Mesh_adjacency {
  struct Quad {
    std::array<std::uint32_t, 2> hexes{none, none};  ///< the second none on the boundary
    std::array<std::uint32_t, 4> cycle{};             ///< its vertices in cyclic order
  };
  std::unordered_map<Quad_key, Quad, Quad_hash> quads;
  std::unordered_map<std::uint64_t, std::uint32_t> edge_hexes;
  std::unordered_set<std::uint64_t> boundary_edges;
  std::unordered_map<std::uint64_t, std::uint32_t> hex_of_diagonal;  ///< edge_key(corner 0, corner 6) -> hex

  explicit Mesh_adjacency(const Hex_mesh& m) {
    for (std::uint32_t h = 0; h < m.hexes.size(); ++h) {
      const Hex_vertices& v = m.hexes[h];
      for (const auto& f : hex_faces_outward) {
        auto [it, fresh] = quads.try_emplace(quad_key(v[f[0]], v[f[1]], v[f[2]], v[f[3]]));
        if (fresh) it->second.hexes[0] = h, it->second.cycle = {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
        else it->second.hexes[1] = h;
      }
      for (const auto& e : hex_edges) ++edge_hexes[edge_key(v[e[0]], v[e[1]])];
      for (int c = 0; c < 4; ++c) hex_of_diagonal[edge_key(v[c], v[(c + 2) % 4 + 4])] = h;
    }
    for (const auto& [k, q] : quads)
      if (q.hexes[1] == none)
        for (int i = 0; i < 4; ++i) boundary_edges.insert(edge_key(q.cycle[i], q.cycle[(i + 1) % 4]));
  }
  bool irregular(std::uint64_t edge) const {
    const auto n = edge_hexes.at(edge);
    return boundary_edges.count(edge) ? n != 2 : n != 4;
  }
  const std::array<std::uint32_t, 2>& hexes_of(const Quad_key& k) const { return quads.at(k).hexes; }
};

/// The lattice point of block l with coordinate x along axis a and (p, q)
/// along the two other axes (a + 1, a + 2 mod 3).
std::uint32_t point(const Block_lattice& l, int a, int x, int p, int q) {
  std::array<int, 3> c{};
  c[a] = x, c[(a + 1) % 3] = p, c[(a + 2) % 3] = q;
  return l.at(c[0], c[1], c[2]);
}

/// The corners of a cross-section in cyclic order, as multiples of (P, Q).
constexpr std::array<std::array<int, 2>, 4> section_corner = {{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};

struct Middle_block {
  std::uint32_t block = 0;
  int axis = 0;
  bool flip = false;                  ///< the left face at x = size[axis]
  std::array<int, 4> edge{};          ///< class B-edge at each section corner
  std::uint32_t left = none, right = none;  ///< blocks across the left / right face
};

using Face_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;

class Correction {
 public:
  Correction(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks, const Correction_options& options)
      : mesh_(mesh), blocks_(blocks), options_(options), adjacency_(mesh), rng_(options.seed) {}

  Correction_result run(std::array<std::uint32_t, 2> candidate_edge) {
    Correction_result result;
    report_.blocks_before = blocks_.size();
    const std::string problem = correct(candidate_edge, result.block_of_hex);
    report_.problem = problem;
    if (!problem.empty()) result.block_of_hex.clear();
    result.report = std::move(report_);
    return result;
  }

 private:
  std::string correct(std::array<std::uint32_t, 2> candidate_edge, std::vector<std::uint32_t>& block_of_hex) {
    index_blocks();
    const auto found = segment_edge_.find(edge_key(candidate_edge[0], candidate_edge[1]));
    if (found == segment_edge_.end()) return "the candidate's edge lies on no B-edge";
    if (std::string p = find_middle(root(found->second)); !p.empty()) return p;
    if (std::string p = orient(); !p.empty()) return p;
    if (std::string p = choose_corners(); !p.empty()) return p;
    if (std::string p = trace_sides(); !p.empty()) return p;
    if (std::string p = partition(block_of_hex); !p.empty()) return p;
    return check_partition(block_of_hex);
  }

  // --- entities -----------------------------------------------------------

  void index_blocks() {
    hex_block_.assign(mesh_.hexes.size(), none);
    block_edges_.resize(blocks_.size());
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
      const Block_lattice& l = blocks_[b];
      for (int k = 0; k < l.size[2]; ++k)
        for (int j = 0; j < l.size[1]; ++j)
          for (int i = 0; i < l.size[0]; ++i) hex_block_[cell_hex(l, i, j, k)] = b;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 4; ++c) {
          const int p = section_corner[c][0] * l.size[(a + 1) % 3], q = section_corner[c][1] * l.size[(a + 2) % 3];
          std::vector<std::uint32_t> chain;
          for (int x = 0; x <= l.size[a]; ++x) chain.push_back(point(l, a, x, p, q));
          const auto [it, fresh] = segment_edge_.try_emplace(edge_key(chain[0], chain[1]), static_cast<int>(chains_.size()));
          if (fresh) {
            for (std::size_t i = 1; i + 1 < chain.size(); ++i) segment_edge_.emplace(edge_key(chain[i], chain[i + 1]), it->second);
            chains_.push_back(chain);
            parent_.push_back(it->second);
          }
          block_edges_[b][a][c] = it->second;
        }
      for (int a = 0; a < 3; ++a)
        for (int c = 1; c < 4; ++c) parent_[root(block_edges_[b][a][c])] = root(block_edges_[b][a][0]);
    }
  }

  std::uint32_t cell_hex(const Block_lattice& l, int i, int j, int k) const {
    return adjacency_.hex_of_diagonal.at(edge_key(l.at(i, j, k), l.at(i + 1, j + 1, k + 1)));
  }

  int root(int e) {
    while (parent_[e] != e) e = parent_[e] = parent_[parent_[e]];
    return e;
  }

  std::string find_middle(int group) {
    for (std::uint32_t b = 0; b < blocks_.size(); ++b) {
      int axes = 0;
      for (int a = 0; a < 3; ++a)
        if (root(block_edges_[b][a][0]) == group) {
          ++axes;
          Middle_block m;
          m.block = b, m.axis = a;
          m.edge = block_edges_[b][a];
          middle_.push_back(m);
        }
      if (axes > 1) return "block " + std::to_string(b) + " holds the sheet along two axes (self-intersecting)";
    }
    report_.middle_blocks = middle_.size();
    report_.width = static_cast<std::size_t>(blocks_[middle_.front().block].size[middle_.front().axis]);
    for (const Middle_block& m : middle_)
      if (blocks_[m.block].size[m.axis] != static_cast<int>(report_.width)) return "the sheet's width is not uniform";
    return {};
  }

  /// Left ends of the class B-edges consistent over the middle blocks.
  std::string orient() {
    for (std::size_t i = 0; i < middle_.size(); ++i)
      for (const int e : middle_[i].edge) blocks_of_edge_[e].push_back(i);
    report_.parallel_edges = blocks_of_edge_.size();
    std::vector<int> state(middle_.size(), -1);
    const int T = static_cast<int>(report_.width);
    const auto left_vertex = [&](std::size_t i, int c) {
      const Middle_block& m = middle_[i];
      const Block_lattice& l = blocks_[m.block];
      const int p = section_corner[c][0] * l.size[(m.axis + 1) % 3], q = section_corner[c][1] * l.size[(m.axis + 2) % 3];
      return point(l, m.axis, m.flip ? T : 0, p, q);
    };
    for (std::size_t start = 0; start < middle_.size(); ++start) {
      if (state[start] >= 0) continue;
      state[start] = 0;
      std::vector<std::size_t> stack{start};
      while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        for (int c = 0; c < 4; ++c) {
          const int e = middle_[i].edge[c];
          const std::uint32_t lv = left_vertex(i, c);
          const auto [it, fresh] = left_end_.try_emplace(e, lv);
          if (!fresh && it->second != lv) return "the sheet has no consistent left and right (non-orientable)";
          for (const std::size_t j : blocks_of_edge_[e]) {
            if (state[j] >= 0) continue;
            state[j] = 0;
            middle_[j].flip = false;
            bool matches = false;
            for (int cj = 0; cj < 4; ++cj)
              if (middle_[j].edge[cj] == e && left_vertex(j, cj) == lv) matches = true;
            if (!matches) middle_[j].flip = true;
            stack.push_back(j);
          }
        }
      }
    }
    // Left is the side of the smaller area (F_l and F_r by geometry, not by
    // which block came first), so that ties in the choices below go the
    // same way in every labelling.
    std::array<double, 2> area{};
    for (const Middle_block& m : middle_) {
      const Block_lattice& l = blocks_[m.block];
      const int P = l.size[(m.axis + 1) % 3], Q = l.size[(m.axis + 2) % 3];
      for (const int side : {0, 1}) {
        const int x = (side == 1) != m.flip ? T : 0;
        for (int q = 0; q < Q; ++q)
          for (int p = 0; p < P; ++p)
            area[side] += quad_area(point(l, m.axis, x, p, q), point(l, m.axis, x, p + 1, q),
                                    point(l, m.axis, x, p + 1, q + 1), point(l, m.axis, x, p, q + 1));
      }
    }
    if (area[1] < area[0] * (1 - 1e-9)) {
      for (Middle_block& m : middle_) m.flip = !m.flip;
      for (auto& [e, left] : left_end_) left = chains_[e].front() == left ? chains_[e].back() : chains_[e].front();
    }
    for (Middle_block& m : middle_) {
      const Block_lattice& l = blocks_[m.block];
      const int x = m.flip ? T : 0, xr = m.flip ? 0 : T;
      m.left = across(m.block, quad_key(point(l, m.axis, x, 0, 0), point(l, m.axis, x, 1, 0), point(l, m.axis, x, 1, 1),
                                        point(l, m.axis, x, 0, 1)));
      m.right = across(m.block, quad_key(point(l, m.axis, xr, 0, 0), point(l, m.axis, xr, 1, 0),
                                         point(l, m.axis, xr, 1, 1), point(l, m.axis, xr, 0, 1)));
      if (m.left == m.block || m.right == m.block) return "block " + std::to_string(m.block) + " is glued to itself across the sheet";
    }
    return {};
  }

  double quad_area(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const auto& x = mesh_.points;
    const auto half = [](const Point3& u, const Point3& v) { return std::sqrt(dot(cross(u, v), cross(u, v))) / 2; };
    return half(sub(x[b], x[a]), sub(x[c], x[a])) + half(sub(x[c], x[a]), sub(x[d], x[a]));
  }

  /// The block across quad k from block b; none on the boundary.
  std::uint32_t across(std::uint32_t b, const Quad_key& k) const {
    const auto& h = adjacency_.hexes_of(k);
    if (h[1] == none) return none;
    return hex_block_[h[0]] == b ? hex_block_[h[1]] : hex_block_[h[0]];
  }

  // --- §4.4.1 configurations ----------------------------------------------

  bool on_singular_curve(std::uint32_t v) const { return singular_vertices_.count(v) > 0; }

  std::string choose_corners() {
    for (const auto& [edge, n] : adjacency_.edge_hexes)
      if (adjacency_.irregular(edge)) singular_vertices_.insert(static_cast<std::uint32_t>(edge >> 32)),
            singular_vertices_.insert(static_cast<std::uint32_t>(edge & 0xffffffffu));
    const auto force = [&](int e, int end, const std::string& why) -> std::string {
      const auto [it, fresh] = end_.try_emplace(e, end);
      if (!fresh && it->second != end) return "Conditions 1 and 2 leave no configuration: " + why;
      return {};
    };
    for (const auto& [e, left] : left_end_) {
      const std::vector<std::uint32_t>& chain = chains_[e];
      const std::uint32_t right = chain.front() == left ? chain.back() : chain.front();
      const bool sl = on_singular_curve(left), sr = on_singular_curve(right);
      if (sl && sr && !adjacency_.irregular(edge_key(chain[0], chain[1])))
        return "regular parallel B-edge " + std::to_string(left) + "-" + std::to_string(right) + " has both ends on singular curves";
      if (sl != sr)
        if (std::string p = force(e, sl ? 0 : 1, "the singular end of B-edge at vertex " + std::to_string(sl ? left : right)); !p.empty())
          return p;
    }
    // A singular B-edge of F_l or F_r between two parallel B-edges stays
    // where it is only if the patch runs along it: both corners at its end.
    const int T = static_cast<int>(report_.width);
    for (const Middle_block& m : middle_) {
      const Block_lattice& l = blocks_[m.block];
      const int P = l.size[(m.axis + 1) % 3], Q = l.size[(m.axis + 2) % 3];
      for (int s = 0; s < 4; ++s) {
        const auto c0 = section_corner[s], c1 = section_corner[(s + 1) % 4];
        const int p0 = c0[0] * P, q0 = c0[1] * Q;
        const int p1 = p0 + (c1[0] - c0[0]), q1 = q0 + (c1[1] - c0[1]);
        for (const int end : {0, 1}) {
          const int x = (end == 1) != m.flip ? T : 0;
          if (!adjacency_.irregular(edge_key(point(l, m.axis, x, p0, q0), point(l, m.axis, x, p1, q1)))) continue;
          const std::string why = "the singular B-edge at vertex " + std::to_string(point(l, m.axis, x, p0, q0)) + " on the " +
                                  (end ? "right" : "left") + " surface";
          for (const int e : {m.edge[s], m.edge[(s + 1) % 4]})
            if (std::string p = force(e, end, why); !p.empty()) return p;
        }
      }
    }
    for (const Middle_block& m : middle_) {
      if (m.left == none && m.right == none)
        return "block " + std::to_string(m.block) + " spans the sheet from boundary to boundary";
      for (const int e : m.edge) {
        if (m.left == none)
          if (std::string p = force(e, 0, "block " + std::to_string(m.block) + " has its left face on the boundary"); !p.empty()) return p;
        if (m.right == none)
          if (std::string p = force(e, 1, "block " + std::to_string(m.block) + " has its right face on the boundary"); !p.empty()) return p;
      }
    }
    report_.forced_corners = end_.size();
    for (const Middle_block& m : middle_)
      if (twisted(m)) return "Condition 2: block " + std::to_string(m.block) + " is forced into the twisted configuration";
    std::vector<int> free;
    for (const auto& [e, left] : left_end_)
      if (!end_.count(e)) free.push_back(e);
    if (free.size() <= exact_choice_limit) {
      if (!choose_best(free)) return "Condition 2: every choice of the free corners twists a block";
    }
    // Too many free corners to try them all: one at a time, the one with
    // the most decided block neighbours first.
    while (end_.size() < left_end_.size()) {
      int best = -1, best_decided = -1;
      std::array<int, 2> best_votes{};
      for (const auto& [e, blocks] : blocks_of_edge_) {
        if (end_.count(e)) continue;
        std::array<int, 2> votes{};
        for (const std::size_t i : blocks)
          for (const int f : middle_[i].edge)
            if (f != e && end_.count(f)) ++votes[end_.at(f)];
        if (votes[0] + votes[1] > best_decided) best = e, best_decided = votes[0] + votes[1], best_votes = votes;
      }
      // Fewer sides too thin for a diagonal first (Fig. 13), then the end
      // most block neighbours have, then the coin.
      std::array<int, 2> thin{};
      for (const int end : {0, 1}) {
        end_[best] = end;
        for (const std::size_t i : blocks_of_edge_.at(best)) thin[end] += thin_diagonal_sides(middle_[i]);
      }
      end_.erase(best);
      const int preferred = thin[0] != thin[1]                 ? thin[1] < thin[0]
                            : best_votes[0] != best_votes[1] ? best_votes[1] > best_votes[0]
                                                             : coin();
      bool placed = false;
      for (const int end : {preferred, 1 - preferred}) {
        end_[best] = end;
        bool ok = true;
        for (const std::size_t i : blocks_of_edge_.at(best)) ok = ok && !twisted(middle_[i]);
        if (ok) {
          placed = true;
          break;
        }
      }
      if (!placed) return "Condition 2: no corner of B-edge " + std::to_string(best) + " avoids a twisted block";
    }
    for (const Middle_block& m : middle_) {
      Component_patch patch;
      patch.block = m.block;
      int rights = 0;
      for (int c = 0; c < 4; ++c) rights += patch.right[c] = end_.at(m.edge[c]) == 1;
      patch.type = rights == 0 || rights == 4 ? Patch_type::original : rights == 2 ? Patch_type::diagonal : Patch_type::trigonal;
      ++(patch.type == Patch_type::original ? report_.original : patch.type == Patch_type::diagonal ? report_.diagonal : report_.trigonal);
      report_.patches.push_back(patch);
    }
    return {};
  }

  int coin() { return static_cast<int>(rng_() >> 63); }

  /// Up to this many free corners, every choice is tried (2^n, pruned).
  static constexpr std::size_t exact_choice_limit = 18;

  /// The cost of the decided corners: sides too thin for their diagonal
  /// (thin_diagonal_sides), then blocks that cannot be original.
  std::array<int, 2> cost() const {
    std::array<int, 2> c{};
    for (const Middle_block& m : middle_) {
      c[0] += thin_diagonal_sides(m);
      std::array<bool, 2> seen{};
      for (const int e : m.edge)
        if (const auto it = end_.find(e); it != end_.end()) seen[it->second] = true;
      c[1] += seen[0] && seen[1];
    }
    return c;
  }

  /// Chooses the free corners of least cost() with no block twisted (the
  /// first such choice, trying the left end first); false if none.
  bool choose_best(const std::vector<int>& free) {
    std::optional<std::array<int, 2>> best;
    std::vector<int> choice(free.size()), best_choice;
    const std::function<void(std::size_t)> search = [&](std::size_t i) {
      if (best && !(cost() < *best)) return;  // decided corners only add cost
      if (i == free.size()) {
        best = cost(), best_choice = choice;
        return;
      }
      for (const int end : {0, 1}) {
        end_[free[i]] = choice[i] = end;
        bool twist = false;
        for (const std::size_t b : blocks_of_edge_.at(free[i])) twist = twist || twisted(middle_[b]);
        if (!twist) search(i + 1);
      }
      end_.erase(free[i]);
    };
    search(0);
    if (!best) return false;
    for (std::size_t i = 0; i < free.size(); ++i) end_[free[i]] = best_choice[i];
    return true;
  }

  /// Sides of block m whose two corners are decided at different ends and
  /// that are less than two hexes long or wide (no diagonal fits them), and
  /// pairs of opposite sides one hex apart that cut it differently.
  int thin_diagonal_sides(const Middle_block& m) const {
    const Block_lattice& l = blocks_[m.block];
    const int T = static_cast<int>(report_.width), P = l.size[(m.axis + 1) % 3], Q = l.size[(m.axis + 2) % 3];
    // Per side: -1 undecided, 0 or 1 its constant end, 2 a diagonal.
    std::array<int, 4> side{};
    int n = 0;
    for (int s = 0; s < 4; ++s) {
      const auto a = end_.find(m.edge[s]), b = end_.find(m.edge[(s + 1) % 4]);
      side[s] = a == end_.end() || b == end_.end() ? -1 : a->second == b->second ? a->second : 2;
      n += side[s] == 2 && ((s % 2 ? Q : P) < 2 || T < 2);
    }
    // Two opposite sides one hex apart that cut the columns between them
    // differently: a column lies beside both.
    for (const int s : {0, 1})
      n += side[s] >= 0 && side[s + 2] >= 0 && (side[s] == 2 || side[s] != side[s + 2]) && (s ? P : Q) < 2;
    return n;
  }

  /// Two and two with the two at one end opposite (only when all 4 are decided).
  bool twisted(const Middle_block& m) const {
    std::array<int, 4> c{};
    for (int i = 0; i < 4; ++i) {
      const auto it = end_.find(m.edge[i]);
      if (it == end_.end()) return false;
      c[i] = it->second;
    }
    return c[0] == c[2] && c[1] == c[3] && c[0] != c[1];
  }

  // --- §4.4.2 diagonal B-edges --------------------------------------------

  /// Heights along each side of each middle block: side s runs from section
  /// corner s to corner s + 1; entry r is the height of the column beside
  /// its r-th quad edge.
  std::string trace_sides() {
    const int T = static_cast<int>(report_.width);
    for (std::size_t i = 0; i < middle_.size(); ++i) {
      const Middle_block& m = middle_[i];
      const Block_lattice& l = blocks_[m.block];
      const int P = l.size[(m.axis + 1) % 3], Q = l.size[(m.axis + 2) % 3];
      for (int s = 0; s < 4; ++s) {
        const int e1 = m.edge[s], e2 = m.edge[(s + 1) % 4];
        const int S = s % 2 ? Q : P;
        const int h1 = end_.at(e1) * T, h2 = end_.at(e2) * T;
        // The side's lattice point at step r from corner s, left coordinate t.
        const auto at = [&](int r, int t) {
          const auto c0 = section_corner[s], c1 = section_corner[(s + 1) % 4];
          const int p = c0[0] * P + (c1[0] - c0[0]) * r, q = c0[1] * Q + (c1[1] - c0[1]) * r;
          return point(l, m.axis, m.flip ? T - t : t, p, q);
        };
        // A side is shared by the blocks on both of its sides: known by its
        // two parallel B-edges, its heights stored from the smaller one.
        const bool reversed = e1 > e2;
        const std::uint64_t key = edge_key(static_cast<std::uint32_t>(e1), static_cast<std::uint32_t>(e2));
        auto found = side_heights_.find(key);
        if (found == side_heights_.end()) {
          std::vector<int> heights(static_cast<std::size_t>(S), h1);
          if (h1 != h2) {
            std::optional<std::vector<int>> path;
            if (S >= 2 && T >= 2) path = diagonal(S, T, h1, h2, at);
            if (!path && (S < 2 || T < 2)) report_.needs_refining = true;
            if (!path)
              return S < 2 || T < 2 ? "a side face of block " + std::to_string(m.block) + " is one hex thick (" +
                                          std::to_string(S) + " x " + std::to_string(T) + " quads): it needs refining"
                                    : "no valid diagonal B-edge on a side face of block " + std::to_string(m.block);
            heights = *path;
            ++report_.diagonal_edges;
          }
          if (reversed) std::reverse(heights.begin(), heights.end());
          found = side_heights_.emplace(key, heights).first;
        }
        if (found->second.size() != static_cast<std::size_t>(S)) return "two sides of the sheet share their parallel B-edges";
        sides_.push_back(found->second);
        if (reversed) std::reverse(sides_.back().begin(), sides_.back().end());
      }
    }
    return {};
  }

  /// The shortest valid path on an S x T side grid from (0, h1) to (S, h2),
  /// as the height at which it crosses each of the S steps.
  template <class At>
  std::optional<std::vector<int>> diagonal(int S, int T, int h1, int h2, const At& at) {
    Face_graph g(static_cast<std::size_t>((S + 1) * (T + 1)));
    const auto id = [&](int r, int t) { return static_cast<std::size_t>(r * (T + 1) + t); };
    const auto weight = [&](int r0, int t0, int r1, int t1) {
      const double length = distance(mesh_.points[at(r0, t0)], mesh_.points[at(r1, t1)]);
      const double rm = (r0 + r1) / 2.0 / S, tm = (t0 + t1) / 2.0 / T;
      const double offset = std::abs(tm - (h1 + (h2 - h1) * rm) / T);
      return length * (1 + 1e-3 * offset);
    };
    // The path stays inside the side: it leaves its first corner along the
    // left or right face (not along the parallel B-edge, which would make
    // the patch run down that edge) and reaches the other corner likewise;
    // every other vertex is interior.  So the side must be at least two
    // hexes long and two wide (the paper's Fig. 13).
    const auto allowed = [&](int r, int t) {
      return (r > 0 && r < S && t > 0 && t < T) || (r == 0 && t == h1) || (r == 1 && t == h1) ||
             (r == S && t == h2) || (r == S - 1 && t == h2);
    };
    for (int r = 0; r <= S; ++r)
      for (int t = 0; t <= T; ++t) {
        if (!allowed(r, t)) continue;
        if (r < S && allowed(r + 1, t)) boost::add_edge(id(r, t), id(r + 1, t), weight(r, t, r + 1, t), g);
        if (t < T && allowed(r, t + 1)) boost::add_edge(id(r, t), id(r, t + 1), weight(r, t, r, t + 1), g);
      }
    const auto rt = [&](std::size_t v) { return std::array<int, 2>{static_cast<int>(v) / (T + 1), static_cast<int>(v) % (T + 1)}; };
    std::size_t tried = 0;
    const auto valid = [&](const Weighted_path<Face_graph>& p) {
      ++tried;
      for (std::size_t i = 1; i < p.vertices.size(); ++i)
        if (rt(p.vertices[i])[0] < rt(p.vertices[i - 1])[0]) return false;  // steps back across the section
      for (std::size_t i = 0; i + 3 < p.vertices.size(); ++i) {  // three edges around one quad
        const auto a = rt(p.vertices[i]), d = rt(p.vertices[i + 3]);
        if (std::abs(a[0] - d[0]) + std::abs(a[1] - d[1]) == 1) return false;
      }
      return true;
    };
    const auto path = shortest_accepted_path(g, id(0, h1), id(S, h2), options_.paths, get(boost::edge_weight, g), valid);
    report_.paths_tried += tried;
    if (!path) return std::nullopt;
    std::vector<int> heights(static_cast<std::size_t>(S), 0);
    for (std::size_t i = 1; i < path->vertices.size(); ++i) {
      const auto a = rt(path->vertices[i - 1]), b = rt(path->vertices[i]);
      if (b[0] == a[0] + 1) heights[a[0]] = a[1];
    }
    return heights;
  }

  // --- §4.4.3 B' ----------------------------------------------------------

  std::string partition(std::vector<std::uint32_t>& block_of_hex) {
    const int T = static_cast<int>(report_.width);
    const std::vector<std::uint32_t> old_block = hex_block_;
    std::vector<int> label(mesh_.hexes.size(), -1);  // 0 left, 1 right, -1 not in the middle
    std::vector<bool> middle(blocks_.size(), false);
    for (const Middle_block& m : middle_) middle[m.block] = true;
    for (std::size_t i = 0; i < middle_.size(); ++i) {
      const Middle_block& m = middle_[i];
      Component_patch& patch = report_.patches[i];
      const Block_lattice& l = blocks_[m.block];
      const int P = l.size[(m.axis + 1) % 3], Q = l.size[(m.axis + 2) % 3];
      const auto side = [&](int s, int r) { return static_cast<double>(sides_[4 * i + s][r]); };
      const double C0 = end_.at(m.edge[0]) * T, C1 = end_.at(m.edge[1]) * T, C2 = end_.at(m.edge[2]) * T,
                   C3 = end_.at(m.edge[3]) * T;
      for (int q = 0; q < Q; ++q)
        for (int p = 0; p < P; ++p) {
          const double u = (p + 0.5) / P, v = (q + 0.5) / Q;
          // Coons: sides 0 (q = 0, along p), 1 (p = P, along q), 2 (q = Q,
          // from p = P), 3 (p = 0, from q = Q).
          const double H = (1 - v) * side(0, p) + v * side(2, P - 1 - p) + (1 - u) * side(3, Q - 1 - q) + u * side(1, q) -
                           ((1 - u) * (1 - v) * C0 + u * (1 - v) * C1 + u * v * C2 + (1 - u) * v * C3);
          int h = std::clamp(static_cast<int>(std::lround(H)), 0, T);
          // A column beside a side takes the side's height, so that the
          // blocks on both sides of it cut it along the same curve.
          std::optional<int> beside;
          for (const auto& [at_side, s, r] : {std::tuple{q == 0, 0, p}, std::tuple{p == P - 1, 1, q},
                                              std::tuple{q == Q - 1, 2, P - 1 - p}, std::tuple{p == 0, 3, Q - 1 - q}}) {
            if (!at_side) continue;
            const int v = sides_[4 * i + s][r];
            if (beside && *beside != v) {
              report_.needs_refining = true;
              return "a column of block " + std::to_string(m.block) + " lies beside two sides that cut it at " +
                     "different heights: the block is one hex thick across them and needs refining";
            }
            beside = v;
          }
          if (beside) h = *beside;
          for (int t = 0; t < T; ++t) {
            const int x = m.flip ? T - 1 - t : t;
            std::array<int, 3> c{};
            c[m.axis] = x, c[(m.axis + 1) % 3] = p, c[(m.axis + 2) % 3] = q;
            const std::uint32_t hex = cell_hex(l, c[0], c[1], c[2]);
            label[hex] = t < h ? 0 : 1;
            const std::uint32_t to = t < h ? m.left : m.right;
            if (to == none) return "block " + std::to_string(m.block) + " sends hexes across the boundary";
            if (middle[to]) return "block " + std::to_string(m.block) + " has a block of the sheet across its left or right face";
            hex_block_[hex] = to;
            ++(t < h ? patch.left_hexes : patch.right_hexes);
          }
        }
    }
    // F'_m: quads between the two sides, one of them in the middle part.
    std::vector<int> side_of_block(blocks_.size(), -1);
    for (const Middle_block& m : middle_) {
      if (m.left != none) side_of_block[m.left] = side_of_block[m.left] == 1 ? 2 : 0;
      if (m.right != none) side_of_block[m.right] = side_of_block[m.right] == 0 ? 2 : 1;
    }
    const auto side_of = [&](std::uint32_t h) { return label[h] >= 0 ? label[h] : side_of_block[old_block[h]]; };
    for (const auto& [k, q] : adjacency_.quads) {
      const auto& hexes = q.hexes;
      if (hexes[1] == none || (label[hexes[0]] < 0 && label[hexes[1]] < 0)) continue;
      const int a = side_of(hexes[0]), b = side_of(hexes[1]);
      if (a >= 0 && b >= 0 && a != 2 && b != 2 && a != b) ++report_.surface_quads;
    }
    std::vector<std::uint32_t> renumber(blocks_.size(), none);
    std::uint32_t next = 0;
    for (std::uint32_t b = 0; b < blocks_.size(); ++b)
      if (!middle[b]) renumber[b] = next++;
    report_.blocks_after = next;
    block_of_hex.resize(mesh_.hexes.size());
    for (std::size_t h = 0; h < block_of_hex.size(); ++h) block_of_hex[h] = renumber[hex_block_[h]];
    return {};
  }

  /// No T-junction of blocks: where three or more block faces meet at a
  /// mesh edge (or the edge is irregular), every quad around it is a face;
  /// each B-edge of B' is all of one edge type; and every block of B' is a
  /// topological cube (block_structure_problem: a block that grows by parts
  /// of several blocks of the sheet, where the sheet wraps around it, must
  /// still have six B-faces glued as a cube's).
  std::string check_partition(const std::vector<std::uint32_t>& block_of_hex) const {
    std::unordered_map<std::uint64_t, std::array<int, 2>> faces_at_edge;  // face quads, interior non-face quads
    for (const auto& [k, q] : adjacency_.quads) {
      const bool face = q.hexes[1] == none || block_of_hex[q.hexes[0]] != block_of_hex[q.hexes[1]];
      for (int i = 0; i < 4; ++i) ++faces_at_edge[edge_key(q.cycle[i], q.cycle[(i + 1) % 4])][face ? 0 : 1];
    }
    std::unordered_map<std::uint32_t, std::vector<std::uint64_t>> b_edges_at;
    for (const auto& [edge, n] : faces_at_edge) {
      if (!(n[0] >= 3 || adjacency_.irregular(edge))) continue;
      if (n[1] > 0)
        return "B' has a T-junction of blocks at mesh edge " + std::to_string(edge >> 32) + "-" +
               std::to_string(edge & 0xffffffffu);
      b_edges_at[static_cast<std::uint32_t>(edge >> 32)].push_back(edge);
      b_edges_at[static_cast<std::uint32_t>(edge & 0xffffffffu)].push_back(edge);
    }
    // Along a B-edge (through vertices of two B-edge edges) the mesh edges
    // are of one type: else a singular curve of B' would run on past its
    // node along a regular chain (the base-complex's B5).
    const auto type = [&](std::uint64_t e) {
      return std::pair{adjacency_.edge_hexes.at(e), adjacency_.boundary_edges.count(e) > 0};
    };
    for (const auto& [v, edges] : b_edges_at)
      if (edges.size() == 2 && type(edges[0]) != type(edges[1]))
        return "a B-edge of B' would be part singular, part regular (at vertex " + std::to_string(v) + ")";
    if (std::string p = block_structure_problem(mesh_, Block_partition{block_of_hex, {}}); !p.empty())
      return "B' is no block structure: " + p;
    return {};
  }

  const Hex_mesh& mesh_;
  const std::vector<Block_lattice>& blocks_;
  Correction_options options_;
  Mesh_adjacency adjacency_;
  std::mt19937_64 rng_;
  Correction_report report_;
  std::vector<std::uint32_t> hex_block_;
  std::vector<std::array<std::array<int, 4>, 3>> block_edges_;  ///< [block][axis][section corner]
  std::vector<std::vector<std::uint32_t>> chains_;              ///< by B-edge
  std::unordered_map<std::uint64_t, int> segment_edge_;          ///< mesh edge -> B-edge
  std::vector<int> parent_;
  std::vector<Middle_block> middle_;
  std::map<int, std::vector<std::size_t>> blocks_of_edge_;  ///< class B-edge -> the middle blocks holding it
  std::map<int, std::uint32_t> left_end_;  ///< class B-edge -> its left end vertex
  std::map<int, int> end_;                 ///< class B-edge -> 0 (left) or 1 (right)
  std::unordered_set<std::uint32_t> singular_vertices_;
  std::unordered_map<std::uint64_t, std::vector<int>> side_heights_;
  std::vector<std::vector<int>> sides_;  ///< [4 middle + side]
};

}  // namespace

std::vector<std::array<std::uint32_t, 2>> irregular_edges(const Hex_mesh& mesh) {
  const Mesh_adjacency adjacency(mesh);
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const auto& [edge, n] : adjacency.edge_hexes)
    if (adjacency.irregular(edge)) out.push_back({static_cast<std::uint32_t>(edge >> 32), static_cast<std::uint32_t>(edge & 0xffffffffu)});
  std::sort(out.begin(), out.end());
  return out;
}

double snap_singular_curves(Hex_mesh& mesh, const Hex_mesh& reference) {
  const auto segments = irregular_edges(reference);
  std::vector<std::uint32_t> vertices;
  for (const auto& e : irregular_edges(mesh)) vertices.insert(vertices.end(), e.begin(), e.end());
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  double largest = 0;
  for (const std::uint32_t v : vertices) {
    const Point3 p = mesh.points[v];
    Point3 best = p;
    double best_d = HUGE_VAL;
    for (const auto& s : segments) {
      const Point3& a = reference.points[s[0]];
      const Point3 ab = sub(reference.points[s[1]], a), ap = sub(p, a);
      const double t = std::clamp(dot(ap, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
      const Point3 q{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
      const double d = squared_distance(p, q);
      if (d < best_d) best_d = d, best = q;
    }
    if (best_d == HUGE_VAL) continue;
    largest = std::max(largest, std::sqrt(best_d));
    mesh.points[v] = best;
  }
  return largest;
}

Correction_result correct_candidate(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                                    std::array<std::uint32_t, 2> candidate_edge, const Correction_options& options) {
  return Correction(mesh, blocks, options).run(candidate_edge);
}

}  // namespace hexcmap
