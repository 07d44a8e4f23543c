#include "hexcmap/cmap/hex_map.h"

#include "hexcmap/cmap/local_hex.h"

namespace hexcmap {

std::array<Dart, 8> hex_corner_darts(Lcc& m, Dart d) {
  const Dart front = m.beta(d, 2, 1, 1);     // runs 4 -> 5 in the front quad
  const Dart top = m.beta(front, 2);         // runs 5 -> 4 in the top quad
  return {d,
          m.beta(d, 1),
          m.beta(d, 1, 1),
          m.beta(d, 0),
          m.beta(top, 1),                    // 4 -> 7
          m.beta(d, 2, 0),                   // 5 -> 1
          m.beta(top, 0),                    // 6 -> 5
          m.beta(top, 1, 1)};                // 7 -> 6
}

std::array<std::uint32_t, 8> hex_corners(const Lcc& m, Dart_const d) {
  const Dart_const front = m.beta(d, 2, 1, 1);
  const Dart_const top = m.beta(front, 2);
  return {vertex_id(m, d),
          vertex_id(m, m.beta(d, 1)),
          vertex_id(m, m.beta(d, 1, 1)),
          vertex_id(m, m.beta(d, 0)),
          vertex_id(m, front),
          vertex_id(m, m.beta(d, 2, 0)),
          vertex_id(m, m.beta(top, 0)),
          vertex_id(m, m.beta(top, 1, 1))};
}

namespace {

/// Walk from slot 0 of a hex to slot s with beta1 / beta2 only (hex-local).
struct Slot_paths {
  std::array<std::array<int, 6>, 6> ops{};  // sequence of 1 / 2, 0-terminated
  Slot_paths() {
    std::array<int, 24> parent{}, via{};
    parent.fill(-1);
    parent[0] = 0;
    std::array<int, 24> queue{};
    int head = 0, tail = 0;
    queue[tail++] = 0;
    while (head < tail) {
      const int s = queue[head++];
      for (const int op : {1, 2}) {
        const int t = op == 1 ? local_hex::next(s) : local_hex::beta2[s];
        if (parent[t] >= 0) continue;
        parent[t] = s, via[t] = op, queue[tail++] = t;
      }
    }
    for (int f = 0; f < 6; ++f) {
      std::array<int, 6> rev{};
      int n = 0;
      for (int s = 4 * f; s != 0; s = parent[s]) rev[n++] = via[s];
      for (int i = 0; i < n; ++i) ops[f][i] = rev[n - 1 - i];
    }
  }
};

const Slot_paths& slot_paths() {
  static const Slot_paths paths;
  return paths;
}

template <class Map, class D>
D walk_to_slot(Map& m, D frame, int s) {
  D d = frame;
  for (const int op : slot_paths().ops[s / 4]) {
    if (op == 0) break;
    d = m.beta(d, op);
  }
  for (int i = 0; i < s % 4; ++i) d = m.beta(d, 1);
  return d;
}

}  // namespace

Dart dart_at_slot(Lcc& m, Dart frame, int s) { return walk_to_slot(m, frame, s); }
Dart_const dart_at_slot(const Lcc& m, Dart_const frame, int s) { return walk_to_slot(m, frame, s); }

}  // namespace hexcmap

#include "hexcmap/cmap/hex_index.h"

namespace hexcmap {

std::vector<Hex_index::Idx> index_beta3(const Hex_map& h) {
  const Lcc& m = h.lcc;
  std::vector<Hex_index::Idx> twin(24 * h.number_of_hexes(), Hex_index::no_dart);
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it)
    if (!m.is_free(it, 3)) twin[index_of(m, it)] = index_of(m, m.beta(it, 3));
  return twin;
}

Vertex_tags vertex_tags(const Hex_map& map) {
  Vertex_tags t;
  t.flags.reserve(map.vertices.size());
  t.origin.reserve(map.vertices.size());
  for (const Vertex_handle v : map.vertices) {
    const Vertex_data& d = map.lcc.info_of_attribute<0>(v);
    t.flags.push_back(d.flags);
    t.origin.push_back(d.origin);
  }
  return t;
}

void set_vertex_tags(Hex_map& map, const Vertex_tags& tags) {
  for (std::size_t i = 0; i < map.vertices.size(); ++i) {
    Vertex_data& d = map.lcc.info_of_attribute<0>(map.vertices[i]);
    d.flags = tags.flags[i];
    d.origin = tags.origin[i];
  }
}

}  // namespace hexcmap
