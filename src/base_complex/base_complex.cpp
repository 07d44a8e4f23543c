#include "hexcmap/base_complex/base_complex.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "hexcmap/cmap/local_hex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/edge_ring.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"

namespace hexcmap {
namespace {

constexpr std::uint8_t separation = 1, boundary = 2, cut = 4;
constexpr std::uint32_t unassigned = 0xffffffffu;

/// Face of hex_faces_outward on each side of a frame.
constexpr int face_of(Direction d) {
  constexpr int faces[6] = {4, 5, 2, 3, 0, 1};
  return faces[static_cast<int>(d)];
}
constexpr Direction positive(int axis) { return static_cast<Direction>(2 * axis + 1); }
constexpr Direction negative(int axis) { return static_cast<Direction>(2 * axis); }

/// Corner i of the unit cube: its x, y, z in {0, 1}.
constexpr std::array<int, 3> corner_coords(int c) {
  return {(c == 1 || c == 2 || c == 5 || c == 6) ? 1 : 0, (c == 2 || c == 3 || c == 6 || c == 7) ? 1 : 0,
          c >= 4 ? 1 : 0};
}

using Idx = Hex_index::Idx;
constexpr Idx no_dart = Hex_index::no_dart;

/// The beta words of side_dart and neighbour_frame, on any map with a
/// variadic beta: the CGAL map (Lcc, darts) and its index form (Index_view).
template <class Map, class D>
D frame_side(Map& m, D f, Direction d) {
  switch (d) {
    case Direction::minus_z: return f;
    case Direction::minus_y: return m.beta(f, 2);
    case Direction::plus_x: return m.beta(f, 1, 2);
    case Direction::minus_x: return m.beta(f, 0, 2);
    case Direction::plus_y: return m.beta(f, 1, 1, 2);
    case Direction::plus_z: return m.beta(f, 2, 1, 1, 2);
  }
  return f;
}

/// \copydoc frame_side
template <class Map, class D>
D frame_neighbour(Map& m, D f, Direction d) {
  switch (d) {
    case Direction::plus_x: return m.beta(f, 1, 2, 3, 2, 1);
    case Direction::minus_x: return m.beta(f, 0, 2, 3, 2, 0);
    case Direction::plus_y: return m.beta(f, 1, 1, 2, 3, 2);
    case Direction::minus_y: return m.beta(f, 2, 3, 2, 1, 1);
    case Direction::plus_z: return m.beta(f, 2, 1, 1, 2, 3);
    case Direction::minus_z: return m.beta(f, 3, 2, 1, 1, 2);
  }
  return f;
}

/// The index forms of side_dart and neighbour_frame.
struct Index_view : Hex_index_view {
  using Hex_index_view::Hex_index_view;
  Idx side_dart(Idx f, Direction d) const { return frame_side(*this, f, d); }
  Idx neighbour_frame(Idx f, Direction d) const { return frame_neighbour(*this, f, d); }
};

/// One dart per hex around the edge of d, all with the origin of d, in
/// rotation order (from a boundary side when the edge is on the boundary).
std::vector<Idx> around_edge(const Index_view& g, Idx d) {
  std::vector<Idx> r;
  for_each_around_edge(g, d, [&](Idx x) { r.push_back(x); });
  return r;
}

void mark_quad(const Index_view& g, std::vector<std::uint8_t>& flags, Idx q, std::uint8_t bit,
               std::vector<Idx>& queue) {
  if (flags[g.side(q)] & bit) return;
  flags[g.side(q)] |= bit;
  if (!g.free3(q)) flags[g.side(g.b3(q))] |= bit;
  queue.push_back(q);
}

/// Traces a surface straight from the quads already queued, across regular
/// interior edges, setting `bit` on both sides of each quad.
void trace_surface(const Index_view& g, std::vector<std::uint8_t>& flags, std::vector<Idx>& queue,
                   std::uint8_t bit) {
  while (!queue.empty()) {
    const Idx f = queue.back();
    queue.pop_back();
    Idx y = f;
    for (int i = 0; i < 4; ++i, y = g.b1(y))
      if (g.regular_interior(y)) mark_quad(g, flags, g.beta(y, 2, 3, 2), bit, queue);
  }
}

/// Flood classes of hexes across quads with none of `stop` bits.
std::size_t flood(const Index_view& g, std::size_t nh, const std::vector<std::uint8_t>& flags,
                  std::uint8_t stop, std::vector<std::uint32_t>& label,
                  std::vector<std::uint32_t>* first = nullptr) {
  label.assign(nh, unassigned);
  std::vector<std::uint32_t> queue;
  std::uint32_t classes = 0;
  for (std::uint32_t seed = 0; seed < nh; ++seed) {
    if (label[seed] != unassigned) continue;
    if (first) first->push_back(seed);
    label[seed] = classes;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const std::uint32_t hex = queue.back();
      queue.pop_back();
      for (int f = 0; f < 6; ++f) {
        if (flags[6 * hex + f] & stop) continue;
        const std::uint32_t n = g.hex(g.b3(24 * hex + 4 * f));
        if (label[n] == unassigned) label[n] = classes, queue.push_back(n);
      }
    }
    ++classes;
  }
  return classes;
}

struct Walk {
  Idx end;
  int steps = 0;
  bool closed = false;  ///< came back to the start hex
};

/// Walks from `f` toward `dir` while the side crossed is not special.
Walk walk(const Index_view& g, const std::vector<std::uint8_t>& flags, Idx f, Direction dir, int limit) {
  Walk w{f};
  const std::uint32_t start = g.hex(f);
  while (w.steps <= limit && !flags[g.side(g.side_dart(w.end, dir))]) {
    w.end = g.neighbour_frame(w.end, dir);
    ++w.steps;
    if (g.hex(w.end) == start) {
      w.closed = true;
      break;
    }
  }
  return w;
}

/// Tries to read the class of `seed` as an a x b x c grid; fills the size
/// and corner frames (as indices) and labels its hexes in hex_block.
/// Returns "" or why not.
std::string read_block(const Index_view& g, const std::vector<std::uint8_t>& flags, Idx seed,
                       std::uint32_t label, const std::vector<std::uint32_t>& hex_class,
                       std::size_t class_size, std::uint32_t block_id,
                       std::vector<std::uint32_t>& hex_block, std::array<int, 3>& size,
                       std::array<Idx, 8>& corners) {
  const int limit = static_cast<int>(class_size);
  Idx f = seed;
  for (int axis = 0; axis < 3; ++axis) {
    const Walk w = walk(g, flags, f, negative(axis), limit);
    if (w.closed || w.steps > limit) return "periodic";
    f = w.end;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const Walk w = walk(g, flags, f, positive(axis), limit);
    if (w.closed || w.steps > limit) return "periodic";
    size[axis] = w.steps + 1;
  }
  const auto [a, b, c] = size;
  if (static_cast<std::size_t>(a) * b * c != class_size) return "not a grid";
  std::vector<std::uint32_t> visited;
  auto undo = [&] {
    for (auto v : visited) hex_block[v] = unassigned;
    return std::string("not a grid");
  };
  Idx layer = f;
  for (int k = 0; k < c; ++k) {
    Idx row = layer;
    for (int j = 0; j < b; ++j) {
      Idx x = row;
      for (int i = 0; i < a; ++i) {
        const std::uint32_t hx = g.hex(x);
        if (hex_class[hx] != label || hex_block[hx] != unassigned) return undo();
        const int at[3] = {i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (const bool plus : {false, true}) {
            const bool on_side = plus ? at[axis] == size[axis] - 1 : at[axis] == 0;
            const bool special = flags[g.side(g.side_dart(x, plus ? positive(axis) : negative(axis)))];
            if (on_side != special) return undo();
          }
        hex_block[hx] = block_id;
        visited.push_back(hx);
        for (int corner = 0; corner < 8; ++corner) {
          const auto cc = corner_coords(corner);
          if (i == cc[0] * (a - 1) && j == cc[1] * (b - 1) && k == cc[2] * (c - 1)) corners[corner] = x;
        }
        if (i + 1 < a) x = g.neighbour_frame(x, Direction::plus_x);
      }
      if (j + 1 < b) row = g.neighbour_frame(row, Direction::plus_y);
    }
    if (k + 1 < c) layer = g.neighbour_frame(layer, Direction::plus_z);
  }
  return "";
}

/// The quads (side darts) of the six faces of a block in index form, faces
/// in hex_faces_outward order, seen from inside the block.
std::array<std::vector<Idx>, 6> block_side_quads(const Index_view& g, Idx corner0, const std::array<int, 3>& size) {
  constexpr Direction side_of_face[6] = {Direction::minus_z, Direction::plus_z, Direction::minus_y,
                                         Direction::plus_y,  Direction::minus_x, Direction::plus_x};
  constexpr int normal_axis[6] = {2, 2, 1, 1, 0, 0};
  constexpr int high_side[6] = {0, 1, 0, 1, 0, 1};
  std::array<std::vector<Idx>, 6> sides;
  Idx layer = corner0;
  for (int k = 0; k < size[2]; ++k) {
    Idx row = layer;
    for (int j = 0; j < size[1]; ++j) {
      Idx x = row;
      for (int i = 0; i < size[0]; ++i) {
        const int at[3] = {i, j, k};
        for (int face = 0; face < 6; ++face)
          if (at[normal_axis[face]] == (high_side[face] ? size[normal_axis[face]] - 1 : 0))
            sides[face].push_back(g.side_dart(x, side_of_face[face]));
        if (i + 1 < size[0]) x = g.neighbour_frame(x, Direction::plus_x);
      }
      if (j + 1 < size[1]) row = g.neighbour_frame(row, Direction::plus_y);
    }
    if (k + 1 < size[2]) layer = g.neighbour_frame(layer, Direction::plus_z);
  }
  return sides;
}

/// The quads of the six faces (hex_faces_outward order) of a block, seen
/// from inside the block, x fastest; one walk over the block's hexes.
std::array<std::vector<Dart>, 6> block_sides(const Base_complex& bc, Hex_map& h, std::uint32_t block) {
  constexpr int normal_axis[6] = {2, 2, 1, 1, 0, 0};
  constexpr int high_side[6] = {0, 1, 0, 1, 0, 1};
  const Block& bl = bc.blocks[block];
  const int a = bl.size[0], b = bl.size[1];
  std::array<std::vector<Dart>, 6> sides;
  const std::vector<Dart> hexes = block_hexes(bc, h, block);
  for (std::size_t i = 0; i < hexes.size(); ++i) {
    const int at[3] = {static_cast<int>(i % a), static_cast<int>(i / a % b), static_cast<int>(i / a / b)};
    for (int face = 0; face < 6; ++face)
      if (at[normal_axis[face]] == (high_side[face] ? bl.size[normal_axis[face]] - 1 : 0))
        sides[face].push_back(dart_at_slot(h.lcc, hexes[i], 4 * face));
  }
  return sides;
}


/// The separation surfaces (Algorithm 1): from every interior quad
/// at an irregular edge of `s`, traced straight (separation bits in flags).
void mark_separation_surfaces(const Index_view& g, const Lcc& m, const Singularity_structure& s,
                              std::vector<std::uint8_t>& flags) {
  std::vector<Idx> queue;
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
    for (const Dart d : s.graph[*e].darts)
      for (const Idx x : around_edge(g, index_of(m, d)))
        for (const Idx q : {x, Index_view::b2(x)})
          if (!g.free3(q)) mark_quad(g, flags, q, separation, queue);
  trace_surface(g, flags, queue, separation);
}

/// One reading of every class of hexes (`first`: a hex of each; `class_size`:
/// its hexes) as a block:
/// fills bc.blocks, bc.hex_block and the corner frames (index form).
/// Returns "" or why the class `failed_class` is no grid (read_block).
std::string read_blocks(const Index_view& g, std::size_t nh, const std::vector<std::uint32_t>& first,
                        const std::vector<std::uint32_t>& hex_class, const std::vector<std::size_t>& class_size,
                        Base_complex& bc, std::vector<std::array<Idx, 8>>& corners, std::uint32_t& failed_class) {
  const std::size_t classes = first.size();
  bc.hex_block.assign(nh, unassigned);
  bc.blocks.clear();
  corners.clear();
  std::string failure;
  for (std::uint32_t c = 0; c < classes && failure.empty(); ++c) {
    Block block;
    std::array<Idx, 8> corner{};
    block.component = bc.hex_component[first[c]];
    failure = read_block(g, bc.quad_flags, 24 * first[c], c, hex_class, class_size[c],
                         static_cast<std::uint32_t>(bc.blocks.size()), bc.hex_block, block.size, corner);
    if (failure.empty()) bc.blocks.push_back(block), corners.push_back(corner);
    else failed_class = c;
  }
  return failure;
}

/// The cut rule (base_complex.h): two cuts along the first periodic
/// direction of hex `hex`, whose class of `class_size` hexes is periodic.
/// False, with bc.error set, when no cut can be made.
bool cut_periodic_class(const Index_view& g, std::uint32_t hex, std::size_t class_size, Base_complex& bc) {
  auto& flags = bc.quad_flags;
  std::vector<Idx> queue;
  const Idx f0 = 24 * hex;
  for (int axis = 0; axis < 3; ++axis) {
    const Walk w = walk(g, flags, f0, positive(axis), static_cast<int>(class_size));
    if (!w.closed) continue;
    const int period = w.steps;
    if (period < 2) {
      bc.error = "component of hex " + std::to_string(hex) + " is periodic with period 1: cannot cut";
      return false;
    }
    Idx x = f0;
    for (int step = 0; step < period; ++step) {
      // A cut whose quad the first one's trace already took is not a
      // second surface (a tube closed up turned: its steps 0 and L/2 are
      // one cross-section); cut_surfaces counts the distinct ones.
      if ((step == 0 || step == period / 2) && !(flags[g.side(g.side_dart(x, positive(axis)))] & cut)) {
        mark_quad(g, flags, g.side_dart(x, positive(axis)), cut, queue);
        trace_surface(g, flags, queue, cut);
        ++bc.cut_surfaces;
      }
      x = g.neighbour_frame(x, positive(axis));
    }
    return true;
  }
  bc.error = "component of hex " + std::to_string(hex) + " is not a topological cube and has no periodic direction";
  return false;
}

/// The blocks (Algorithm 1), with cuts where a class is periodic,
/// read again after each cut.  `first` and `hex_class`: the components'
/// first hexes and the hexes' components.  False, with bc.error set, when
/// a class is neither a grid nor periodic, or cannot be cut.
bool read_blocks_with_cuts(const Index_view& g, std::size_t nh, std::vector<std::uint32_t>& first,
                           std::vector<std::uint32_t>& hex_class, Base_complex& bc,
                           std::vector<std::array<Idx, 8>>& corners) {
  for (int round = 0;; ++round) {
    if (round > 0) {
      first.clear();
      flood(g, nh, bc.quad_flags, separation | boundary | cut, hex_class, &first);
    }
    std::vector<std::size_t> class_size(first.size(), 0);
    for (auto c : hex_class) ++class_size[c];
    std::uint32_t failed_class = 0;
    const std::string failure = read_blocks(g, nh, first, hex_class, class_size, bc, corners, failed_class);
    if (failure.empty()) return true;
    if (failure != "periodic" || round >= 64) {
      bc.error = "component of hex " + std::to_string(first[failed_class]) +
                 " is not a topological cube (" + failure + ")";
      return false;
    }
    if (!cut_periodic_class(g, first[failed_class], class_size[failed_class], bc)) return false;
  }
}

/// B's gluing, dart by dart: B dart 24 b + s stands for the H dart
/// of slot s in the corner hex of b at s's origin corner (h_dart).  Its
/// beta3 is found through H: the H dart across its quad, turned back to
/// the same corner (beta3 then beta1), is the H dart of B dart
/// beta1(beta3(24 b + s)).  False, with bc.error set, at a T-junction or
/// a slot that meets no block corner.
bool glue_blocks(const Index_view& g, Lcc& m, std::size_t nh, const std::vector<std::array<Idx, 8>>& corners,
                 Base_complex& bc, std::vector<std::uint32_t>& b_beta3) {
  const std::size_t nb = bc.blocks.size();
  auto h_dart_index = [&](std::uint32_t x) {
    const int s = static_cast<int>(x % 24);
    return index_of(m, dart_at_slot(m, bc.blocks[x / 24].corner_frames[local_hex::origin(s)], s));
  };
  std::vector<std::uint32_t> b_dart_of(24 * nh, unassigned);
  for (std::uint32_t x = 0; x < 24 * nb; ++x) b_dart_of[h_dart_index(x)] = x;
  std::vector<std::uint32_t> side_owner(6 * nh, unassigned);
  std::vector<std::array<std::vector<Idx>, 6>> sides(nb);
  for (std::uint32_t b = 0; b < nb; ++b) {
    sides[b] = block_side_quads(g, corners[b][0], bc.blocks[b].size);
    for (int f = 0; f < 6; ++f)
      for (const Idx q : sides[b][f]) side_owner[g.side(q)] = 6 * b + f;
  }
  for (std::uint32_t b = 0; b < nb; ++b)
    for (int f = 0; f < 6; ++f) {
      const auto& quads = sides[b][f];
      std::uint32_t other = unassigned;
      for (std::size_t i = 0; i < quads.size(); ++i) {
        const std::uint32_t o = g.free3(quads[i]) ? unassigned : side_owner[g.side(g.b3(quads[i]))];
        if (i == 0) other = o;
        else if (o != other) {
          bc.error = "face " + std::to_string(f) + " of block " + std::to_string(b) +
                     " meets more than one block face (a T-junction)";
          return false;
        }
      }
    }
  b_beta3.assign(24 * nb, unassigned);
  for (std::uint32_t x = 0; x < 24 * nb; ++x) {
    const Idx d = h_dart_index(x);
    if (g.free3(d)) continue;
    const std::uint32_t across = b_dart_of[g.b1(g.b3(d))];
    if (across == unassigned) {
      bc.error = "slot " + std::to_string(x % 24) + " of block " + std::to_string(x / 24) +
                 " meets no block corner across its face";
      return false;
    }
    b_beta3[x] = Index_view::b0(across);
  }
  return true;
}

/// B's nodes: the block corners joined across the glued darts (first seen,
/// first numbered), each at one mesh vertex (bc.node_vertex); the blocks
/// as hexes on them.  False, with bc.error set, when a node lies at two
/// mesh vertices.
bool number_nodes(Hex_map& h, const std::vector<std::uint32_t>& b_beta3, Base_complex& bc, Hex_mesh& blocks_mesh) {
  Lcc& m = h.lcc;
  const std::size_t nb = bc.blocks.size();
  std::vector<std::uint32_t> parent(8 * nb);
  for (std::uint32_t c = 0; c < 8 * nb; ++c) parent[c] = c;
  auto root = [&](std::uint32_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  for (std::uint32_t x = 0; x < 24 * nb; ++x)
    if (b_beta3[x] != unassigned) {
      const std::uint32_t a = root(8 * (x / 24) + local_hex::origin(x % 24)),
                          c = root(8 * (b_beta3[x] / 24) + local_hex::target(b_beta3[x] % 24));
      parent[std::max(a, c)] = std::min(a, c);
    }
  std::vector<std::uint32_t> node_of(8 * nb, unassigned);
  for (std::uint32_t b = 0; b < nb; ++b) {
    Hex_vertices nodes;
    for (int i = 0; i < 8; ++i) {
      const std::uint32_t v = hex_corners(m, bc.blocks[b].corner_frames[i])[i];
      std::uint32_t& node = node_of[root(8 * b + i)];
      if (node == unassigned) {
        node = static_cast<std::uint32_t>(bc.node_vertex.size());
        bc.node_vertex.push_back(v);
        const auto& p = m.point_of_vertex_attribute(h.vertices[v]);
        blocks_mesh.points.push_back({p.x(), p.y(), p.z()});
      } else if (bc.node_vertex[node] != v) {
        bc.error = "corner " + std::to_string(i) + " of block " + std::to_string(b) + " is node " +
                   std::to_string(node) + " of the gluing but lies at mesh vertex " + std::to_string(v) +
                   ", not " + std::to_string(bc.node_vertex[node]);
        return false;
      }
      nodes[i] = node;
    }
    blocks_mesh.hexes.push_back(nodes);
  }
  return true;
}

}  // namespace

void Base_complex::clear() {
  hex_component.clear();
  hex_block.clear();
  quad_flags.clear();
  components = cut_surfaces = 0;
  blocks.clear();
  map.clear();
  node_vertex.clear();
  nodes = edges = faces = singular_edges = regular_edges = 0;
  euler = 0;
  error.clear();
  times.clear();
  h_beta3.clear();
}

Dart side_dart(Lcc& m, Dart f, Direction dir) { return frame_side(m, f, dir); }

Dart neighbour_frame(Lcc& m, Dart f, Direction dir) { return frame_neighbour(m, f, dir); }

void extract_base_complex(Hex_map& h, const Singularity_structure& s, Base_complex& bc) {
  Lcc& m = h.lcc;
  bc.clear();
  auto t0 = std::chrono::steady_clock::now();
  auto lap = [&](const char* stage) {
    const auto t = std::chrono::steady_clock::now();
    bc.times.emplace_back(stage, std::chrono::duration<double>(t - t0).count());
    t0 = t;
  };
  const std::size_t nh = h.number_of_hexes();
  bc.h_beta3 = index_beta3(h);
  const Index_view g(bc.h_beta3);
  bc.quad_flags.assign(6 * nh, 0);
  for (Idx x = 0; x < 24 * nh; x += 4)
    if (g.free3(x)) bc.quad_flags[g.side(x)] |= boundary;
  lap("index");
  mark_separation_surfaces(g, m, s, bc.quad_flags);
  lap("separation surfaces");
  // The components: hexes flooded across quads that are neither
  // separation nor boundary quads.
  std::vector<std::uint32_t> first, hex_class;
  bc.components = flood(g, nh, bc.quad_flags, separation | boundary, bc.hex_component, &first);
  hex_class = bc.hex_component;
  lap("components");
  std::vector<std::array<Idx, 8>> corners;
  if (!read_blocks_with_cuts(g, nh, first, hex_class, bc, corners)) return;
  for (std::size_t b = 0; b < bc.blocks.size(); ++b)
    for (int i = 0; i < 8; ++i)
      bc.blocks[b].corner_frames[i] = dart_at_slot(m, h.hex_darts[corners[b][i] / 24], corners[b][i] % 24);
  lap("blocks");
  // B as a map, glued dart by dart.  Nodes are the 0-orbits of that gluing,
  // not mesh vertices: a block may meet itself (a tube closed up turned,
  // whose two ends are one cut).
  std::vector<std::uint32_t> b_beta3;
  if (!glue_blocks(g, m, nh, corners, bc, b_beta3)) return;
  Hex_mesh blocks_mesh;
  if (!number_nodes(h, b_beta3, bc, blocks_mesh)) return;
  try {
    build_dart_glued_hex_map(blocks_mesh, b_beta3, bc.map);
  } catch (const std::exception& e) {
    bc.map.clear();
    bc.node_vertex.clear();
    bc.error = std::string("the blocks do not form a 3-map: ") + e.what();
    return;
  }
  lap("block map");
  const Cell_counts cells = count_cells(bc.map);
  bc.nodes = cells.vertices;
  bc.edges = cells.edges;
  bc.faces = cells.faces;
  bc.euler = cells.euler();
  Lcc& b = bc.map.lcc;
  for (auto it = b.one_dart_per_cell<1>().begin(); it != b.one_dart_per_cell<1>().end(); ++it)
    (edge_valence(m, h_dart(bc, h, it)).irregular() ? bc.singular_edges : bc.regular_edges)++;
  lap("counts");
}

Dart h_dart(const Base_complex& bc, Hex_map& h, Dart_const b) {
  const Lcc& bm = bc.map.lcc;
  const int s = static_cast<int>(bm.info(b).slot);
  return dart_at_slot(h.lcc, bc.blocks[bm.info(b).hex].corner_frames[local_hex::origin(s)], s);
}

namespace {

/// Axis and sign of slot s (from its origin corner to its target corner).
std::pair<int, int> slot_axis(int s) {
  const auto a = corner_coords(local_hex::origin(s)), b = corner_coords(local_hex::target(s));
  for (int axis = 0; axis < 3; ++axis)
    if (a[axis] != b[axis]) return {axis, b[axis] - a[axis]};
  return {0, 0};
}

}  // namespace

std::vector<Dart> edge_chain(const Base_complex& bc, Hex_map& h, Dart_const b) {
  const Lcc& bm = bc.map.lcc;
  const int s = static_cast<int>(bm.info(b).slot);
  const Block& block = bc.blocks[bm.info(b).hex];
  const auto [axis, sign] = slot_axis(s);
  Dart f = block.corner_frames[local_hex::origin(s)];
  std::vector<Dart> chain;
  for (int i = 0; i < block.size[axis]; ++i) {
    chain.push_back(dart_at_slot(h.lcc, f, s));
    if (i + 1 < block.size[axis]) f = neighbour_frame(h.lcc, f, sign > 0 ? positive(axis) : negative(axis));
  }
  return chain;
}

std::vector<Dart> face_quads(const Base_complex& bc, Hex_map& h, Dart_const b) {
  const Lcc& bm = bc.map.lcc;
  return block_sides(bc, h, bm.info(b).hex)[bm.info(b).slot / 4];
}

std::vector<Dart> block_hexes(const Base_complex& bc, Hex_map& h, std::uint32_t block) {
  const Block& bl = bc.blocks[block];
  Lcc& m = h.lcc;
  std::vector<Dart> r;
  r.reserve(static_cast<std::size_t>(bl.size[0]) * bl.size[1] * bl.size[2]);
  Dart layer = bl.corner_frames[0];
  for (int k = 0; k < bl.size[2]; ++k) {
    Dart row = layer;
    for (int j = 0; j < bl.size[1]; ++j) {
      Dart x = row;
      for (int i = 0; i < bl.size[0]; ++i) {
        r.push_back(x);
        if (i + 1 < bl.size[0]) x = neighbour_frame(m, x, Direction::plus_x);
      }
      if (j + 1 < bl.size[1]) row = neighbour_frame(m, row, Direction::plus_y);
    }
    if (k + 1 < bl.size[2]) layer = neighbour_frame(m, layer, Direction::plus_z);
  }
  return r;
}

}  // namespace hexcmap

namespace hexcmap {

std::int64_t mesh_euler_from_boundary(const Base_complex& bc, const Hex_map& h) {
  // chi(M) = chi(boundary of M) / 2 for a compact 3-manifold; the boundary is
  // a closed quad surface, so chi(boundary) = V_b - E_b + F_b = V_b - F_b.
  std::set<std::uint32_t> boundary_vertices;
  std::int64_t quads = 0;
  for (std::size_t i = 0; i < bc.quad_flags.size(); ++i) {
    if (!(bc.quad_flags[i] & boundary)) continue;
    ++quads;
    const auto corners = hex_corners(h.lcc, h.hex_darts[i / 6]);
    for (const int c : hex_faces_outward[i % 6]) boundary_vertices.insert(corners[c]);
  }
  return (static_cast<std::int64_t>(boundary_vertices.size()) - quads) / 2;
}

Base_complex_report check_base_complex(const Base_complex& bc, Hex_map& h,
                                       const Singularity_structure& s, const Cell_counts* h_counts) {
  Lcc& m = h.lcc;
  auto fail = [](std::string what) { return Base_complex_report{std::move(what)}; };
  if (!bc.error.empty()) return fail("B1 B map: not built: " + bc.error);
  const Validity_report v = check_validity(bc.map);
  if (!v.ok()) return fail("B1 B map: " + v.to_string());
  const std::int64_t euler_h = h_counts ? h_counts->euler() : mesh_euler_from_boundary(bc, h);
  if (bc.euler != euler_h)
    return fail("B2 Euler characteristic: chi(B) = " + std::to_string(bc.euler) + ", chi(H) = " +
                std::to_string(euler_h));
  std::vector<std::uint32_t> seen(h.number_of_hexes(), 0);
  if (bc.h_beta3.size() != 24 * h.number_of_hexes())
    return fail("B3 block grid: the base-complex was extracted from another mesh");
  const Index_view g(bc.h_beta3);
  for (std::uint32_t b = 0; b < bc.blocks.size(); ++b) {
    const Block& bl = bc.blocks[b];
    Idx layer = index_of(m, bl.corner_frames[0]);
    for (int k = 0; k < bl.size[2]; ++k) {
      Idx row = layer;
      for (int j = 0; j < bl.size[1]; ++j) {
        Idx x = row;
        for (int i = 0; i < bl.size[0]; ++i) {
          const std::uint32_t hx = g.hex(x);
          if (bc.hex_block[hx] != b)
            return fail("B3 block grid: block " + std::to_string(b) + ": hex " + std::to_string(hx) +
                        " of its grid is labelled block " + std::to_string(bc.hex_block[hx]));
          ++seen[hx];
          const int at[3] = {i, j, k};
          for (int axis = 0; axis < 3; ++axis)
            for (const bool plus : {false, true}) {
              const bool on_side = plus ? at[axis] == bl.size[axis] - 1 : at[axis] == 0;
              const bool special = bc.quad_flags[g.side(g.side_dart(x, plus ? positive(axis) : negative(axis)))] != 0;
              if (on_side != special)
                return fail("B3 block grid: block " + std::to_string(b) + ": hex " + std::to_string(hx) +
                            (special ? " has a separation quad inside the block" : " has an open block side"));
            }
          if (i + 1 < bl.size[0]) x = g.neighbour_frame(x, Direction::plus_x);
        }
        if (j + 1 < bl.size[1]) row = g.neighbour_frame(row, Direction::plus_y);
      }
      if (k + 1 < bl.size[2]) layer = g.neighbour_frame(layer, Direction::plus_z);
    }
  }
  for (std::size_t hx = 0; hx < seen.size(); ++hx)
    if (seen[hx] != 1)
      return fail("B4 hexes in one block: hex " + std::to_string(hx) + " lies in " +
                  std::to_string(seen[hx]) + " blocks");
  // B5, B6 over the B-edges.
  std::set<std::pair<std::uint32_t, std::uint32_t>> covered, irregular;
  auto key = [&](Dart_const d) {
    const auto a = vertex_id(m, d), b = vertex_id(m, m.beta(d, 1));
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
    for (const Dart d : s.graph[*e].darts) irregular.insert(key(d));
  const Lcc& bm = bc.map.lcc;
  for (auto it = bm.one_dart_per_cell<1>().begin(); it != bm.one_dart_per_cell<1>().end(); ++it) {
    const auto chain = edge_chain(bc, h, it);
    const Edge_valence first = edge_valence(m, chain.front());
    for (const Dart d : chain) {
      const Edge_valence e = edge_valence(m, d);
      if (e.valence != first.valence || e.boundary != first.boundary)
        return fail("B5 singular B-edges: B-edge from node " + std::to_string(vertex_id(bm, it)) +
                    " mixes hex edges " + valence_key(first) + " and " + valence_key(e));
      if (e.irregular()) covered.insert(key(d));
    }
    const Edge_valence be = edge_valence(bm, it);
    if (be.valence != first.valence || be.boundary != first.boundary)
      return fail("B6 B-edge valence: B-edge from node " + std::to_string(vertex_id(bm, it)) + " is " +
                  valence_key(be) + " in B but " + valence_key(first) + " in H");
  }
  if (covered != irregular)
    return fail("B5 singular B-edges: they cover " + std::to_string(covered.size()) +
                " irregular hex edges, S has " + std::to_string(irregular.size()));
  return {};
}

void extract_checked_base_complex(Hex_map& h, const Singularity_structure& s, Base_complex& bc,
                                  const Cell_counts* h_counts) {
  extract_base_complex(h, s, bc);
  if (!bc.error.empty()) throw Internal_error("base-complex: not built: " + bc.error);
  const Base_complex_report r = check_base_complex(bc, h, s, h_counts);
  if (!r.ok()) throw Internal_error("base-complex: invariant failed: " + r.failed);
}

}  // namespace hexcmap
