#include "hexcmap/cmap/validity.h"

#include <algorithm>
#include <array>
#include <sstream>
#include <vector>

#include "hexcmap/cmap/edge_ring.h"
#include "hexcmap/cmap/local_hex.h"
#include "hexcmap/cmap/topology.h"

namespace hexcmap {
namespace {

/// One pass over edges and faces: per-vertex counts of incident edges,
/// faces and hex corners (the link's V, E, F) and the global cell counts.
/// Orbits are walked by hand with one mark (no allocation per orbit); every
/// dart ends marked, so negating the mark frees it in O(1).
struct Star_counts {
  std::vector<std::int32_t> link_euler;   // edges - faces + corners, per vertex
  std::vector<std::uint8_t> on_boundary;  // vertex has a 3-free dart
  Cell_counts cells;
};

Star_counts star_counts(const Hex_map& map) {
  const Lcc& m = map.lcc;
  Star_counts s;
  s.link_euler.assign(map.vertices.size(), 0);
  s.on_boundary.assign(map.vertices.size(), 0);
  s.cells.vertices = map.vertices.size();
  s.cells.hexes = map.hex_darts.size();
  const auto edge_mark = m.get_new_mark(), face_mark = m.get_new_mark();
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it) {
    if (!m.is_marked(it, edge_mark)) {
      // The edge orbit <beta2, beta3>: each dart of the ring and its beta2.
      for_each_around_edge(m, Dart_const(it), [&](Dart_const x) {
        m.mark(x, edge_mark);
        m.mark(m.beta(x, 2), edge_mark);
      });
      ++s.cells.edges;
      ++s.link_euler[vertex_id(m, it)];
      ++s.link_euler[vertex_id(m, m.beta(it, 1))];
    }
    if (!m.is_marked(it, face_mark)) {
      const bool boundary = m.is_free(it, 3);
      Dart_const d = it;
      for (int i = 0; i < 4; ++i, d = m.beta(d, 1)) {
        m.mark(d, face_mark);
        if (!boundary) m.mark(m.beta(d, 3), face_mark);
        --s.link_euler[vertex_id(m, d)];
        if (boundary) s.on_boundary[vertex_id(m, d)] = 1;
      }
      ++s.cells.faces;
      if (boundary) ++s.cells.boundary_faces;
    }
  }
  m.negate_mark(edge_mark);
  m.negate_mark(face_mark);
  m.free_mark(edge_mark);
  m.free_mark(face_mark);
  for (Dart_const h : map.hex_darts)
    for (const std::uint32_t v : hex_corners(m, h)) ++s.link_euler[v];
  for (auto b : s.on_boundary) s.cells.boundary_vertices += b;
  return s;
}

std::string dart_name(const Lcc& m, Dart_const d) {
  std::ostringstream s;
  s << "hex " << m.info(d).hex << " (dart slot " << m.info(d).slot << ")";
  return s.str();
}

Validity_report fail(Validity_clause c, std::string element, std::string detail) {
  return {c, std::move(element), std::move(detail)};
}

}  // namespace

const char* clause_name(Validity_clause c) {
  switch (c) {
    case Validity_clause::none: return "valid";
    case Validity_clause::cgal_valid: return "V1 CGAL validity";
    case Validity_clause::only_3_free: return "V2 only 3-free darts";
    case Validity_clause::quad_faces: return "V3 quad faces";
    case Validity_clause::hexahedral_volumes: return "V4 hexahedral volumes";
    case Validity_clause::closed_manifold_boundary: return "V5 closed manifold boundary";
    case Validity_clause::cached_data: return "V6 cached data agrees with orbits";
  }
  return "?";
}

std::string Validity_report::to_string() const {
  if (ok()) return "valid";
  return std::string(clause_name(failed)) + ": " + element + ": " + detail;
}

Cell_counts count_cells(const Hex_map& map) { return star_counts(map).cells; }

Validity_report check_validity(const Hex_map& map, Cell_counts* counts, bool cgal_is_valid) {
  const Lcc& m = map.lcc;
  // V1 as CGAL states it (Combinatorial_map::is_valid), checked dart by
  // dart without marks: beta0 inverse of beta1; beta2, beta3 involutions;
  // beta0 o beta3 and beta1 o beta3 involutions; the vertex attribute
  // constant along the generators of the 0-orbit (b2 b1, b3 b1, b3 b2).
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it) {
    const char* broken = nullptr;
    if ((!m.is_free(it, 0) && m.beta(it, 0, 1) != it) || (!m.is_free(it, 1) && m.beta(it, 1, 0) != it))
      broken = "beta0 is not the inverse of beta1";
    for (int i = 2; i <= 3 && !broken; ++i)
      if (!m.is_free(it, i) && (m.beta(it, i, i) != it || m.beta(it, i) == it))
        broken = i == 2 ? "beta2 is not an involution" : "beta3 is not an involution";
    if (!broken && !m.is_free(it, 0) &&
        ((m.is_free(it, 3) != m.is_free(m.beta(it, 0), 3)) ||
         (!m.is_free(it, 3) && m.beta(it, 0, 3) != m.beta(it, 3, 1))))
      broken = "beta0 o beta3 is not an involution";
    if (!broken && !m.is_free(it, 1) &&
        ((m.is_free(it, 3) != m.is_free(m.beta(it, 1), 3)) ||
         (!m.is_free(it, 3) && m.beta(it, 1, 3) != m.beta(it, 3, 0))))
      broken = "beta1 o beta3 is not an involution";
    if (!broken && m.vertex_attribute(it) == nullptr) broken = "dart has no vertex attribute";
    if (!broken && !m.is_free(it, 1) && !m.is_free(it, 2) &&
        m.vertex_attribute(m.beta(it, 2, 1)) != m.vertex_attribute(it))
      broken = "vertex attribute differs along its 0-orbit (beta2 beta1)";
    if (!broken && !m.is_free(it, 3) && !m.is_free(it, 1) &&
        (m.vertex_attribute(m.beta(it, 3, 1)) != m.vertex_attribute(it) ||
         (!m.is_free(it, 2) && !m.is_free(m.beta(it, 3), 2) &&
          m.vertex_attribute(m.beta(it, 3, 2)) != m.vertex_attribute(it))))
      broken = "vertex attribute differs along its 0-orbit (beta3)";
    if (broken) return fail(Validity_clause::cgal_valid, dart_name(m, it), broken);
  }
  if (cgal_is_valid && !m.is_valid())
    return fail(Validity_clause::cgal_valid, "map", "Lcc::is_valid() is false");
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it) {
    if (m.is_free(it, 1) || m.is_free(it, 2))
      return fail(Validity_clause::only_3_free, dart_name(m, it),
                  m.is_free(it, 1) ? "dart is 1-free" : "dart is 2-free");
    Dart_const d = it;
    int length = 0;
    do {
      d = m.beta(d, 1);
      ++length;
    } while (d != Dart_const(it) && length <= 4);
    if (length != 4)
      return fail(Validity_clause::quad_faces, dart_name(m, it),
                  "beta1 cycle of length " + (length > 4 ? std::string("> 4") : std::to_string(length)));
  }
  // V4 and V6 together, hex by hex: the 24 darts reached from the frame by
  // the slot walks must be distinct, linked by beta1 and beta2 as the slot
  // tables say (a combinatorial hexahedron), and carry (hex, slot).
  for (std::size_t h = 0; h < map.hex_darts.size(); ++h) {
    std::array<Dart_const, 24> d;
    for (int s = 0; s < 24; ++s) d[s] = dart_at_slot(m, Dart_const(map.hex_darts[h]), s);
    std::array<Dart_const, 24> sorted = d;
    std::sort(sorted.begin(), sorted.end());
    bool hexahedron = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    for (int s = 0; s < 24 && hexahedron; ++s)
      hexahedron = m.beta(d[s], 1) == d[local_hex::next(s)] && m.beta(d[s], 2) == d[local_hex::beta2[s]];
    if (!hexahedron)
      return fail(Validity_clause::hexahedral_volumes, "hex " + std::to_string(h),
                  "volume is not a combinatorial hexahedron");
    for (int s = 0; s < 24; ++s)
      if (m.info(d[s]).hex != h || m.info(d[s]).slot != static_cast<std::uint32_t>(s))
        return fail(Validity_clause::cached_data, "hex " + std::to_string(h),
                    "holds a dart labelled hex " + std::to_string(m.info(d[s]).hex) + " slot " +
                        std::to_string(m.info(d[s]).slot) + " at slot " + std::to_string(s));
  }
  if (24 * map.hex_darts.size() != m.number_of_darts())
    return fail(Validity_clause::cached_data, "map",
                std::to_string(m.number_of_darts() - 24 * map.hex_darts.size()) +
                    " darts belong to no registered hex");
  for (std::size_t v = 0; v < map.vertices.size(); ++v) {
    const Vertex_const_handle a = map.vertices[v];
    if (m.info_of_attribute<0>(a).id != v)
      return fail(Validity_clause::cached_data, "vertex " + std::to_string(v),
                  "attribute carries id " + std::to_string(m.info_of_attribute<0>(a).id));
    const Dart_const d = m.dart_of_attribute<0>(a);
    if (d == nullptr || m.vertex_attribute(d) != a)
      return fail(Validity_clause::cached_data, "vertex " + std::to_string(v),
                  "attribute is not attached to a dart of its vertex");
  }
  // V5 last: its counts go through the vertex ids that V6 vouches for.
  const Star_counts stars = star_counts(map);
  for (std::size_t v = 0; v < map.vertices.size(); ++v) {
    const int want = stars.on_boundary[v] ? 1 : 2;
    if (stars.link_euler[v] != want)
      return fail(Validity_clause::closed_manifold_boundary, "vertex " + std::to_string(v),
                  "link has Euler characteristic " + std::to_string(stars.link_euler[v]) +
                      ", a " + (stars.on_boundary[v] ? "disk" : "sphere") + " has " +
                      std::to_string(want));
  }
  if (counts) *counts = stars.cells;
  return {};
}

}  // namespace hexcmap
