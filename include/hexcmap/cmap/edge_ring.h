// hexcmap/cmap/edge_ring.h -- the walk around an edge of a hex 3-map, the
// one every module uses (sheets, collapse, singularity, validity, and the
// base-complex on its index view, cmap/hex_index.h).
//
// The darts of an edge with one origin form its ring: x -> beta3(beta2(x))
// keeps the origin and steps to the next hex around the edge.  Around a
// boundary edge the ring is open: it starts at a dart whose beta3 is free
// (a boundary side) and stops where beta3 of beta2 is free.
#pragma once

namespace hexcmap {

/// The first dart of the ring of `d`'s edge: a dart with 3-free beta3 (a
/// boundary side) when the edge is on the boundary, else `d`.  Works on any
/// CGAL 3-map (`Map` a Linear_cell_complex or Combinatorial_map, const for
/// a `D` that is its Dart_const_handle) and on a Hex_index_view (`D` its
/// Idx): whatever has beta(d, i, ...) and is_free(d, i).
template <class Map, class D>
D edge_ring_start(Map& m, D d) {
  D start = d;
  for (D x = d; !m.is_free(x, 3);) {
    x = m.beta(x, 3, 2);
    if (x == d) break;
    start = x;
  }
  return start;
}

/// Calls `f(x)` for each dart x of the ring of `d`'s edge with `d`'s origin,
/// one per hex around the edge, in order from edge_ring_start(m, d).
/// Returns whether the edge is on the boundary (the ring is open).
/// Linear in the edge's valence.
template <class Map, class D, class F>
bool for_each_around_edge(Map& m, D d, F&& f) {
  const D start = edge_ring_start(m, d);
  for (D x = start;;) {
    f(x);
    const D y = m.beta(x, 2);
    if (m.is_free(y, 3)) return true;
    x = m.beta(y, 3);
    if (x == start) return false;
  }
}

}  // namespace hexcmap
