#include "hexcmap/cmap/validity.h"

#include <sstream>
#include <vector>

#include "hexcmap/cmap/topology.h"

namespace hexcmap {
namespace {

/// One pass over edges and faces: per-vertex counts of incident edges,
/// faces and hex corners (the link's V, E, F) and the global cell counts.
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
  for (auto it = m.one_dart_per_cell<1>().begin(), end = m.one_dart_per_cell<1>().end();
       it != end; ++it) {
    ++s.cells.edges;
    ++s.link_euler[vertex_id(m, it)];
    ++s.link_euler[vertex_id(m, m.beta(it, 1))];
  }
  for (auto it = m.one_dart_per_cell<2>().begin(), end = m.one_dart_per_cell<2>().end();
       it != end; ++it) {
    ++s.cells.faces;
    Dart_const d = it;
    // A 2-cell seen from its 3-free side (if any) is a boundary quad.
    const bool boundary = m.is_free(d, 3);
    if (boundary) ++s.cells.boundary_faces;
    for (int i = 0; i < 4; ++i, d = m.beta(d, 1)) {
      --s.link_euler[vertex_id(m, d)];
      if (boundary) s.on_boundary[vertex_id(m, d)] = 1;
    }
  }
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

Validity_report check_validity(const Hex_map& map, Cell_counts* counts) {
  const Lcc& m = map.lcc;
  if (!m.is_valid()) return fail(Validity_clause::cgal_valid, "map", "Lcc::is_valid() is false");
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it) {
    if (m.is_free(it, 1) || m.is_free(it, 2))
      return fail(Validity_clause::only_3_free, dart_name(m, it),
                  m.is_free(it, 1) ? "dart is 1-free" : "dart is 2-free");
  }
  for (auto it = m.darts().begin(), end = m.darts().end(); it != end; ++it) {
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
  for (std::size_t h = 0; h < map.hex_darts.size(); ++h)
    if (!m.is_volume_combinatorial_hexahedron(map.hex_darts[h]))
      return fail(Validity_clause::hexahedral_volumes, "hex " + std::to_string(h),
                  "volume is not a combinatorial hexahedron");
  // V6: Dart_data is constant on volumes, each registered hex is one volume,
  // and together the registered volumes hold every dart.
  std::size_t darts_in_hexes = 0;
  for (std::size_t h = 0; h < map.hex_darts.size(); ++h) {
    if (m.info(map.hex_darts[h]).hex != h)
      return fail(Validity_clause::cached_data, "hex " + std::to_string(h),
                  "frame dart carries hex id " + std::to_string(m.info(map.hex_darts[h]).hex));
    for (auto d = m.darts_of_cell<3>(map.hex_darts[h]).begin();
         d != m.darts_of_cell<3>(map.hex_darts[h]).end(); ++d, ++darts_in_hexes)
      if (m.info(d).hex != h)
        return fail(Validity_clause::cached_data, "hex " + std::to_string(h),
                    "holds a dart with hex id " + std::to_string(m.info(d).hex));
  }
  if (darts_in_hexes != m.number_of_darts())
    return fail(Validity_clause::cached_data, "map",
                std::to_string(m.number_of_darts() - darts_in_hexes) +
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
