#include "hexcmap/cmap/hex_map.h"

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

}  // namespace hexcmap
