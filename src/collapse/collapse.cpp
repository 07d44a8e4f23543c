#include "hexcmap/collapse/collapse.h"

#include <map>
#include <set>
#include <unordered_set>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {

Hex_mesh export_hex_mesh(const Hex_map& map) {
  Hex_mesh mesh;
  mesh.points.reserve(map.vertices.size());
  for (const Vertex_handle v : map.vertices) {
    const auto& p = map.lcc.point_of_vertex_attribute(v);
    mesh.points.push_back({p.x(), p.y(), p.z()});
  }
  mesh.hexes.reserve(map.hex_darts.size());
  for (const Dart d : map.hex_darts) mesh.hexes.push_back(hex_corners(map.lcc, d));
  return mesh;
}

std::string collapse_refusal(Hex_map& map, const Sheet& sheet) {
  Lcc& m = map.lcc;
  if (!sheet.orientable) return "the sheet is non-orientable";
  if (sheet.self_intersecting) return "the sheet is self-intersecting";
  std::set<std::uint32_t> ends;
  for (const Dart e : sheet.edges)
    for (const std::uint32_t v : {vertex_id(m, e), vertex_id(m, m.beta(e, 1))})
      if (!ends.insert(v).second) return "the sheet touches itself at vertex " + std::to_string(v);
  // A hex outside the sheet holding both ends of a parallel edge.
  const std::unordered_set<std::uint32_t> in_sheet(sheet.hexes.begin(), sheet.hexes.end());
  std::map<std::uint32_t, std::set<std::uint32_t>> hexes_at;
  for (std::uint32_t h = 0; h < map.hex_darts.size(); ++h) {
    if (in_sheet.count(h)) continue;
    for (const std::uint32_t v : hex_corners(m, map.hex_darts[h]))
      if (ends.count(v)) hexes_at[v].insert(h);
  }
  for (const Dart e : sheet.edges) {
    const auto& a = hexes_at[vertex_id(m, e)];
    for (const std::uint32_t h : hexes_at[vertex_id(m, m.beta(e, 1))])
      if (a.count(h))
        return "hex " + std::to_string(h) + " outside the sheet holds both ends of edge " +
               std::to_string(vertex_id(m, e)) + "-" + std::to_string(vertex_id(m, m.beta(e, 1)));
  }
  return "";
}

namespace {

/// Renumbers hexes and vertices of a map after surgery: survivors keep their
/// order; Dart_data.hex and Vertex_data.id are rewritten, the tables rebuilt.
void renumber(Hex_map& map, const std::unordered_set<std::uint32_t>& removed) {
  Lcc& m = map.lcc;
  std::vector<Dart> frames;
  for (std::uint32_t h = 0; h < map.hex_darts.size(); ++h)
    if (!removed.count(h)) frames.push_back(map.hex_darts[h]);
  map.hex_darts = frames;
  for (std::uint32_t h = 0; h < frames.size(); ++h)
    for (int s = 0; s < 24; ++s) m.info(dart_at_slot(m, frames[h], s)).hex = h;
  std::vector<std::pair<std::uint32_t, Vertex_handle>> alive;
  for (auto it = m.vertex_attributes().begin(); it != m.vertex_attributes().end(); ++it)
    alive.emplace_back(m.info_of_attribute<0>(it).id, it);
  std::sort(alive.begin(), alive.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  map.vertices.clear();
  for (const auto& [old, v] : alive) {
    m.info_of_attribute<0>(v).id = static_cast<std::uint32_t>(map.vertices.size());
    map.vertices.push_back(v);
  }
}

}  // namespace

Collapse_report collapse_sheet(Hex_map& map, const Sheet& sheet) {
  Lcc& m = map.lcc;
  Collapse_report r;
  r.hexes_before = map.number_of_hexes();
  r.vertices_before = map.number_of_vertices();
  r.reason = collapse_refusal(map, sheet);
  if (!r.reason.empty()) return r;

  // What the postconditions compare, and the arrays to roll back to.
  Hex_mesh before = export_hex_mesh(map);
  const Cell_counts counts_before = count_cells(map);
  const std::string signature_before = signature(extract_singularity(map), false);
  std::set<std::uint32_t> special;  // vertices on singular curves or the boundary
  {
    const Singularity_structure s = extract_singularity(map);
    for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
      special.insert(s.graph[*e].vertices.begin(), s.graph[*e].vertices.end());
    for (auto it = m.darts().begin(); it != m.darts().end(); ++it)
      if (m.is_free(it, 3)) special.insert(vertex_id(m, it));
  }
  // Merged positions, decided before the vertices merge.
  std::map<std::uint32_t, Point3> positions;  // by old vertex id, both ends
  for (const Dart e : sheet.edges) {
    const std::uint32_t a = vertex_id(m, e), b = vertex_id(m, m.beta(e, 1));
    const Point3& pa = before.points[a];
    const Point3& pb = before.points[b];
    const bool sa = special.count(a) > 0, sb = special.count(b) > 0;
    Point3 p = sa && !sb ? pa : sb && !sa ? pb : Point3{(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2};
    // Whichever attribute survives the merge carries one of the two old ids.
    positions[a] = p;
    positions[b] = p;
  }
  // Darts that survive each stage: per side quad (2-cell) its perpendicular
  // dart; per sheet hex a dart of a cap quad.
  const std::unordered_set<std::uint32_t> in_sheet(sheet.hexes.begin(), sheet.hexes.end());
  std::vector<Dart> sides, volumes;
  std::unordered_set<const void*> side_seen;
  std::set<std::uint32_t> volume_seen;
  for (const Dart e : sheet.edges) {
    // Every dart of the edge's ring lies in a side quad of a sheet hex.
    Dart start = e;
    for (Dart x = e; !m.is_free(x, 3);) {
      x = m.beta(x, 3, 2);
      if (x == e) break;
      start = x;
    }
    for (Dart x = start;;) {
      for (const Dart y : {x, m.beta(x, 2)}) {
        if (side_seen.count(&*y)) continue;
        // Record the quad once (all its darts, both sides): it is reached
        // again from its other parallel edge.
        Dart q = y;
        for (int i = 0; i < 4; ++i, q = m.beta(q, 1)) {
          side_seen.insert(&*q);
          if (!m.is_free(q, 3)) side_seen.insert(&*m.beta(q, 3));
        }
        sides.push_back(m.beta(y, 1));  // perpendicular: survives the edge contractions
      }
      if (volume_seen.insert(hex_id(m, x)).second) volumes.push_back(m.beta(x, 1, 2));
      const Dart z = m.beta(x, 2);
      if (m.is_free(z, 3)) break;
      x = m.beta(z, 3);
      if (x == start) break;
    }
  }
  for (const Dart e : sheet.edges) m.contract_cell<1>(e);
  for (const Dart f : sides) {
    if (!m.is_contractible<2>(f)) {
      r.reason = "a side quad did not become a digon";
      break;
    }
    m.contract_cell<2>(f);
  }
  for (const Dart v : volumes) {
    if (!r.reason.empty()) break;
    if (!m.is_contractible<3>(v)) {
      r.reason = "a sheet hex did not become a pillow";
      break;
    }
    m.contract_cell<3>(v);
  }
  if (r.reason.empty()) {
    for (auto it = m.vertex_attributes().begin(); it != m.vertex_attributes().end(); ++it)
      if (const auto p = positions.find(m.info_of_attribute<0>(it).id); p != positions.end())
        m.point_of_vertex_attribute(it) = Map_point(p->second[0], p->second[1], p->second[2]);
    renumber(map, in_sheet);
    const Validity_report v = check_validity(map);
    const Cell_counts counts_after = v.ok() ? count_cells(map) : Cell_counts{};
    if (!v.ok()) r.reason = "the map is not valid after the collapse: " + v.to_string();
    else if (map.number_of_hexes() + sheet.hexes.size() != r.hexes_before)
      r.reason = "the hex count did not drop by the sheet's hexes";
    else if (counts_after.euler() != counts_before.euler())
      r.reason = "the Euler characteristic changed";
    else if (signature(extract_singularity(map), false) != signature_before)
      r.reason = "the singularity structure changed";
  }
  if (!r.reason.empty()) {
    build_hex_map(before, map);  // roll back: the map as it was
    r.rebuilt = true;
    r.hexes_after = map.number_of_hexes();
    r.vertices_after = map.number_of_vertices();
    return r;
  }
  r.done = true;
  r.hexes_after = map.number_of_hexes();
  r.vertices_after = map.number_of_vertices();
  return r;
}

Collapse_report collapse_base_complex_sheet(Hex_map& h, const Base_complex& bc,
                                            const Base_complex_sheet& bsheet) {
  Collapse_report total;
  total.hexes_before = h.number_of_hexes();
  total.vertices_before = h.number_of_vertices();
  Hex_mesh before = export_hex_mesh(h);
  const std::vector<Dart> chain = edge_chain(bc, h, bsheet.sheet.edges.front());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const Collapse_report r = collapse_sheet(h, sheet_of(h, chain[i]));
    if (!r.done) {
      total.reason = "hex sheet " + std::to_string(i + 1) + " of " + std::to_string(chain.size()) +
                     ": " + r.reason;
      total.rebuilt = r.rebuilt || i > 0;
      if (i > 0) build_hex_map(before, h);  // all or nothing
      break;
    }
  }
  total.done = total.reason.empty();
  total.hexes_after = h.number_of_hexes();
  total.vertices_after = h.number_of_vertices();
  return total;
}

Removal_trace remove_candidates(Hex_map& h, std::size_t max_removals, double alpha) {
  Removal_trace trace;
  // Candidates whose collapse failed, by their hexes (ids survive a rebuild).
  std::set<std::vector<std::uint32_t>> failed;
  for (;;) {
    const Singularity_structure s = extract_singularity(h);
    Base_complex bc;
    extract_base_complex(h, s, bc);
    if (!bc.error.empty()) {
      trace.stopped = "base-complex: " + bc.error;
      break;
    }
    if (trace.steps.empty()) trace.components_before = bc.components;
    else trace.steps.back().components_after = bc.components;
    trace.components_after = bc.components;
    if (trace.steps.size() >= max_removals) {
      trace.stopped = "reached the limit of " + std::to_string(max_removals) + " removals";
      break;
    }
    const auto sheets = base_complex_sheets(bc, h, s, alpha);
    std::size_t candidates = 0;
    for (const auto& b : sheets) candidates += b.candidate;
    if (trace.steps.empty() && failed.empty()) trace.candidates_at_start = candidates;
    bool removed = false, rebuilt = false;
    for (const auto& b : sheets) {
      if (!b.candidate) break;  // ranked: candidates first
      std::vector<std::uint32_t> key;
      for (const std::uint32_t block : b.sheet.hexes)
        for (const Dart d : block_hexes(bc, h, block)) key.push_back(hex_id(h.lcc, d));
      std::sort(key.begin(), key.end());
      if (failed.count(key)) continue;
      const Collapse_report r = collapse_base_complex_sheet(h, bc, b);
      if (r.done) {
        trace.steps.push_back({b.width, h.number_of_hexes(), 0, b.weight});
        removed = true;
        break;
      }
      failed.insert(key);
      if (r.rebuilt) {  // bc's darts are stale: detect again
        rebuilt = true;
        break;
      }
    }
    if (!removed && !rebuilt) {
      trace.stopped = candidates ? "no candidate could be collapsed" : "no candidate left";
      break;
    }
  }
  return trace;
}

}  // namespace hexcmap
