#include "hexcmap/base_complex/base_complex.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <unordered_map>

#include "../cmap/local_hex.h"
#include "hexcmap/cmap/build.h"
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

std::size_t side_index(const Lcc& m, Dart_const d) {
  return 6 * static_cast<std::size_t>(m.info(d).hex) + m.info(d).slot / 4;
}

bool regular_interior(const Lcc& m, Dart_const d) {
  const Edge_valence e = edge_valence(m, d);
  return !e.boundary && e.valence == 4;
}

/// One dart per hex around the edge of d, all with the origin of d, in
/// rotation order (from a boundary side when the edge is on the boundary).
std::vector<Dart> around_edge(Lcc& m, Dart d) {
  // Rewind (x -> beta3 then beta2) to a 3-free side, or stop after a full turn.
  Dart start = d;
  for (Dart x = d; !m.is_free(x, 3);) {
    x = m.beta(x, 3, 2);
    if (x == d) break;
    start = x;
  }
  std::vector<Dart> r;
  Dart x = start;
  for (;;) {
    r.push_back(x);
    const Dart y = m.beta(x, 2);
    if (m.is_free(y, 3)) break;
    x = m.beta(y, 3);
    if (x == start) break;
  }
  return r;
}

/// Traces a surface straight from the quads already queued, across regular
/// interior edges, setting `bit` on both sides of each quad.
void trace_surface(Lcc& m, std::vector<std::uint8_t>& flags, std::vector<Dart>& queue,
                   std::uint8_t bit) {
  while (!queue.empty()) {
    const Dart f = queue.back();
    queue.pop_back();
    Dart y = f;
    for (int i = 0; i < 4; ++i, y = m.beta(y, 1)) {
      if (!regular_interior(m, y)) continue;
      const Dart z = m.beta(y, 2, 3, 2);
      if (flags[side_index(m, z)] & bit) continue;
      flags[side_index(m, z)] |= bit;
      flags[side_index(m, m.beta(z, 3))] |= bit;
      queue.push_back(z);
    }
  }
}

void mark_quad(Lcc& m, std::vector<std::uint8_t>& flags, Dart q, std::uint8_t bit,
               std::vector<Dart>& queue) {
  if (flags[side_index(m, q)] & bit) return;
  flags[side_index(m, q)] |= bit;
  if (!m.is_free(q, 3)) flags[side_index(m, m.beta(q, 3))] |= bit;
  queue.push_back(q);
}

/// Flood classes of hexes across quads with none of `stop` bits.
std::size_t flood(Hex_map& h, const std::vector<std::uint8_t>& flags, std::uint8_t stop,
                  std::vector<std::uint32_t>& label, std::vector<std::uint32_t>* first = nullptr) {
  Lcc& m = h.lcc;
  label.assign(h.number_of_hexes(), unassigned);
  std::vector<std::uint32_t> queue;
  std::uint32_t classes = 0;
  for (std::uint32_t seed = 0; seed < label.size(); ++seed) {
    if (label[seed] != unassigned) continue;
    if (first) first->push_back(seed);
    label[seed] = classes;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const std::uint32_t hex = queue.back();
      queue.pop_back();
      for (int f = 0; f < 6; ++f) {
        const Dart x = side_dart(m, h.hex_darts[hex], static_cast<Direction>(f));
        if (flags[side_index(m, x)] & stop) continue;
        const std::uint32_t n = hex_id(m, m.beta(x, 3));
        if (label[n] == unassigned) label[n] = classes, queue.push_back(n);
      }
    }
    ++classes;
  }
  return classes;
}

struct Walk {
  Dart end;
  int steps = 0;
  bool closed = false;  ///< came back to the start hex
};

/// Walks from `f` toward `dir` while the side crossed is not special.
Walk walk(Lcc& m, const std::vector<std::uint8_t>& flags, Dart f, Direction dir, int limit) {
  Walk w{f};
  const std::uint32_t start = hex_id(m, f);
  while (w.steps <= limit && !flags[side_index(m, side_dart(m, w.end, dir))]) {
    w.end = neighbour_frame(m, w.end, dir);
    ++w.steps;
    if (hex_id(m, w.end) == start) {
      w.closed = true;
      break;
    }
  }
  return w;
}

/// Tries to read the class of `seed` as an a x b x c grid; fills `block`
/// and labels its hexes in hex_block.  Returns "" or why not.
std::string read_block(Lcc& m, const std::vector<std::uint8_t>& flags, Dart seed,
                       std::uint32_t label, const std::vector<std::uint32_t>& hex_class,
                       std::size_t class_size, std::uint32_t block_id,
                       std::vector<std::uint32_t>& hex_block, Block& block) {
  const int limit = static_cast<int>(class_size);
  Dart f = seed;
  for (int axis = 0; axis < 3; ++axis) {
    const Walk w = walk(m, flags, f, negative(axis), limit);
    if (w.closed || w.steps > limit) return "periodic";
    f = w.end;
  }
  for (int axis = 0; axis < 3; ++axis) {
    const Walk w = walk(m, flags, f, positive(axis), limit);
    if (w.closed || w.steps > limit) return "periodic";
    block.size[axis] = w.steps + 1;
  }
  const auto [a, b, c] = block.size;
  if (static_cast<std::size_t>(a) * b * c != class_size) return "not a grid";
  std::vector<std::uint32_t> visited;
  Dart layer = f;
  for (int k = 0; k < c; ++k, layer = k < c ? neighbour_frame(m, layer, Direction::plus_z) : layer) {
    Dart row = layer;
    for (int j = 0; j < b; ++j, row = j < b ? neighbour_frame(m, row, Direction::plus_y) : row) {
      Dart x = row;
      for (int i = 0; i < a; ++i, x = i < a ? neighbour_frame(m, x, Direction::plus_x) : x) {
        const std::uint32_t hx = hex_id(m, x);
        if (hex_class[hx] != label || hex_block[hx] != unassigned) {
          for (auto v : visited) hex_block[v] = unassigned;
          return "not a grid";
        }
        const std::array<int, 3> at{i, j, k};
        for (int axis = 0; axis < 3; ++axis)
          for (const bool plus : {false, true}) {
            const bool on_side = plus ? at[axis] == block.size[axis] - 1 : at[axis] == 0;
            const bool special = flags[side_index(m, side_dart(m, x, plus ? positive(axis) : negative(axis)))];
            if (on_side != special) {
              for (auto v : visited) hex_block[v] = unassigned;
              return "not a grid";
            }
          }
        hex_block[hx] = block_id;
        visited.push_back(hx);
        for (int corner = 0; corner < 8; ++corner) {
          const auto cc = corner_coords(corner);
          if (i == cc[0] * (a - 1) && j == cc[1] * (b - 1) && k == cc[2] * (c - 1))
            block.corner_frames[corner] = x;
        }
      }
    }
  }
  return "";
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
}

Dart side_dart(Lcc& m, Dart f, Direction dir) {
  switch (dir) {
    case Direction::minus_z: return f;
    case Direction::minus_y: return m.beta(f, 2);
    case Direction::plus_x: return m.beta(f, 1, 2);
    case Direction::minus_x: return m.beta(f, 0, 2);
    case Direction::plus_y: return m.beta(f, 1, 1, 2);
    case Direction::plus_z: return m.beta(f, 2, 1, 1, 2);
  }
  return f;
}

Dart neighbour_frame(Lcc& m, Dart f, Direction dir) {
  switch (dir) {
    case Direction::plus_x: return m.beta(f, 1, 2, 3, 2, 1);
    case Direction::minus_x: return m.beta(f, 0, 2, 3, 2, 0);
    case Direction::plus_y: return m.beta(f, 1, 1, 2, 3, 2);
    case Direction::minus_y: return m.beta(f, 2, 3, 2, 1, 1);
    case Direction::plus_z: return m.beta(f, 2, 1, 1, 2, 3);
    case Direction::minus_z: return m.beta(f, 3, 2, 1, 1, 2);
  }
  return f;
}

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
  bc.quad_flags.assign(6 * nh, 0);
  auto& flags = bc.quad_flags;
  for (std::uint32_t hex = 0; hex < nh; ++hex)
    for (int f = 0; f < 6; ++f) {
      const Dart x = side_dart(m, h.hex_darts[hex], static_cast<Direction>(f));
      if (m.is_free(x, 3)) flags[side_index(m, x)] |= boundary;
    }
  // Separation surfaces: every interior quad at an irregular edge, traced.
  std::vector<Dart> queue;
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
    for (const Dart d : s.graph[*e].darts)
      for (const Dart x : around_edge(m, d))
        for (const Dart q : {x, m.beta(x, 2)})
          if (!m.is_free(q, 3)) mark_quad(m, flags, q, separation, queue);
  trace_surface(m, flags, queue, separation);
  lap("separation surfaces");
  bc.components = flood(h, flags, separation | boundary, bc.hex_component);
  lap("components");

  // Blocks, with cuts where a class is periodic.
  for (int round = 0;; ++round) {
    std::vector<std::uint32_t> first, hex_class;
    const std::size_t classes = flood(h, flags, separation | boundary | cut, hex_class, &first);
    // (Before any cut this is the component flood again; it also gives each
    // class's first hex, which the cut rule needs.)
    std::vector<std::size_t> class_size(classes, 0);
    for (auto c : hex_class) ++class_size[c];
    bc.hex_block.assign(nh, unassigned);
    bc.blocks.clear();
    std::string failure;
    std::uint32_t failed_class = 0;
    for (std::uint32_t c = 0; c < classes && failure.empty(); ++c) {
      Block block;
      block.component = bc.hex_component[first[c]];
      failure = read_block(m, flags, h.hex_darts[first[c]], c, hex_class, class_size[c],
                           static_cast<std::uint32_t>(bc.blocks.size()), bc.hex_block, block);
      if (failure.empty()) bc.blocks.push_back(block);
      else failed_class = c;
    }
    if (failure.empty()) break;
    if (failure != "periodic" || round >= 64) {
      bc.error = "component of hex " + std::to_string(first[failed_class]) +
                 " is not a topological cube (" + failure + ")";
      return;
    }
    // The cut rule (header): two cuts along the first periodic direction.
    const Dart f0 = h.hex_darts[first[failed_class]];
    bool cut_made = false;
    for (int axis = 0; axis < 3 && !cut_made; ++axis) {
      const Walk w = walk(m, flags, f0, positive(axis), static_cast<int>(class_size[failed_class]));
      if (!w.closed) continue;
      const int period = w.steps;
      if (period < 2) {
        bc.error = "component of hex " + std::to_string(first[failed_class]) +
                   " is periodic with period 1: cannot cut";
        return;
      }
      Dart x = f0;
      for (int step = 0; step < period; ++step) {
        if (step == 0 || step == period / 2) {
          mark_quad(m, flags, side_dart(m, x, positive(axis)), cut, queue);
          ++bc.cut_surfaces;
        }
        x = neighbour_frame(m, x, positive(axis));
      }
      trace_surface(m, flags, queue, cut);
      cut_made = true;
    }
    if (!cut_made) {
      bc.error = "component of hex " + std::to_string(first[failed_class]) +
                 " is not a topological cube and has no periodic direction";
      return;
    }
  }

  lap("blocks");
  // B as a map: block corners are the nodes; blocks glued block face to block face.
  std::unordered_map<std::uint32_t, std::uint32_t> node_of;
  Hex_mesh blocks_mesh;
  std::vector<std::uint32_t> side_owner(6 * nh, unassigned);
  std::vector<std::array<std::vector<Dart>, 6>> sides(bc.blocks.size());
  for (std::uint32_t b = 0; b < bc.blocks.size(); ++b) {
    Hex_vertices corners;
    for (int i = 0; i < 8; ++i) {
      const std::uint32_t v = hex_corners(m, bc.blocks[b].corner_frames[i])[i];
      auto [it, fresh] = node_of.try_emplace(v, static_cast<std::uint32_t>(node_of.size()));
      if (fresh) {
        bc.node_vertex.push_back(v);
        const auto& p = m.point_of_vertex_attribute(h.vertices[v]);
        blocks_mesh.points.push_back({p.x(), p.y(), p.z()});
      }
      corners[i] = it->second;
    }
    blocks_mesh.hexes.push_back(corners);
    sides[b] = block_sides(bc, h, b);
    for (int f = 0; f < 6; ++f)
      for (const Dart q : sides[b][f]) side_owner[side_index(m, q)] = 6 * b + f;
  }
  std::vector<std::uint32_t> opposite(6 * bc.blocks.size(), unassigned);
  for (std::uint32_t b = 0; b < bc.blocks.size(); ++b)
    for (int f = 0; f < 6; ++f) {
      const auto& quads = sides[b][f];
      std::uint32_t other = unassigned;
      for (std::size_t i = 0; i < quads.size(); ++i) {
        const std::uint32_t o = m.is_free(quads[i], 3) ? unassigned : side_owner[side_index(m, m.beta(quads[i], 3))];
        if (i == 0) other = o;
        else if (o != other) {
          bc.error = "face " + std::to_string(f) + " of block " + std::to_string(b) +
                     " meets more than one block face (a T-junction)";
          return;
        }
      }
      opposite[6 * b + f] = other;
    }
  try {
    build_glued_hex_map(blocks_mesh, opposite, bc.map);
  } catch (const std::exception& e) {
    bc.map.clear();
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

Base_complex_report check_base_complex(const Base_complex& bc, Hex_map& h,
                                       const Singularity_structure& s) {
  Lcc& m = h.lcc;
  auto fail = [](std::string what) { return Base_complex_report{std::move(what)}; };
  if (!bc.error.empty()) return fail("B1 B map: not built: " + bc.error);
  const Validity_report v = check_validity(bc.map);
  if (!v.ok()) return fail("B1 B map: " + v.to_string());
  const std::int64_t euler_h = count_cells(h).euler();
  if (bc.euler != euler_h)
    return fail("B2 Euler characteristic: chi(B) = " + std::to_string(bc.euler) + ", chi(H) = " +
                std::to_string(euler_h));
  std::vector<std::uint32_t> seen(h.number_of_hexes(), 0);
  for (std::uint32_t b = 0; b < bc.blocks.size(); ++b) {
    const Block& bl = bc.blocks[b];
    const auto hexes = block_hexes(bc, h, b);
    if (hexes.size() != static_cast<std::size_t>(bl.size[0]) * bl.size[1] * bl.size[2])
      return fail("B3 block grid: block " + std::to_string(b) + ": wrong hex count");
    for (std::size_t i = 0; i < hexes.size(); ++i) {
      const std::uint32_t hx = hex_id(m, hexes[i]);
      if (bc.hex_block[hx] != b)
        return fail("B3 block grid: block " + std::to_string(b) + ": hex " + std::to_string(hx) +
                    " of its grid is labelled block " + std::to_string(bc.hex_block[hx]));
      ++seen[hx];
      const int at[3] = {static_cast<int>(i % bl.size[0]), static_cast<int>(i / bl.size[0] % bl.size[1]),
                         static_cast<int>(i / bl.size[0] / bl.size[1])};
      for (int axis = 0; axis < 3; ++axis)
        for (const bool plus : {false, true}) {
          const Direction d = static_cast<Direction>(2 * axis + (plus ? 1 : 0));
          const bool on_side = plus ? at[axis] == bl.size[axis] - 1 : at[axis] == 0;
          const Dart q = side_dart(m, hexes[i], d);
          const bool special = bc.quad_flags[6 * std::size_t(m.info(q).hex) + m.info(q).slot / 4] != 0;
          if (on_side != special)
            return fail("B3 block grid: block " + std::to_string(b) + ": hex " + std::to_string(hx) +
                        (special ? " has a separation quad inside the block" : " has an open block side"));
        }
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

}  // namespace hexcmap
