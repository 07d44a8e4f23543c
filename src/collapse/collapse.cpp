// src/collapse/collapse.cpp -- the collapse operations as dart operations
// on H: a hex sheet (collapse_sheet: contractions, renumbering,
// postconditions, rollback) and a base-complex sheet (its T hex sheets one
// after the other, placed by merged_surface.cpp, all or nothing).
#include "hexcmap/collapse/collapse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/edge_ring.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/singularity/singularity.h"
#include "collapse_steps.h"

namespace hexcmap {


using collapse_detail::place_merged_surface;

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

namespace {

/// What the postconditions compare, and the arrays and vertex tags to roll
/// back to.  Also flags the vertices on singular curves or the boundary
/// (Vertex_data), so that merges can keep them where they are; the feature
/// flags set by the caller are kept.
struct Snapshot {
  Hex_mesh arrays;
  Vertex_tags tags;
  std::int64_t euler = 0;
  std::string signature;
};

Snapshot take_snapshot(Hex_map& map) {
  Lcc& m = map.lcc;
  Snapshot snap{export_hex_mesh(map), vertex_tags(map), count_cells(map).euler(), {}};
  const Singularity_structure s = extract_singularity(map);
  snap.signature = signature(s, false);
  for (const Vertex_handle v : map.vertices) m.info_of_attribute<0>(v).flags &= ~(on_boundary | on_singular_curve);
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
    for (const std::uint32_t v : s.graph[*e].vertices) m.info_of_attribute<0>(map.vertices[v]).flags |= on_singular_curve;
  for (auto it = m.darts().begin(); it != m.darts().end(); ++it)
    if (m.is_free(it, 3)) m.info<0>(it).flags |= on_boundary;
  return snap;
}

}  // namespace

int placement_rank(std::uint32_t flags) {
  const bool boundary = flags & on_boundary, singular = flags & on_singular_curve;
  if (flags & feature_corner) return 4;
  if ((flags & on_feature_curve) || (boundary && singular)) return 3;
  if (boundary) return 2;
  return singular ? 1 : 0;
}

namespace {

/// Which end of each positively signed edge of a sheet a merged vertex
/// takes the position and origin of, when both ends have the same
/// placement_rank.
enum class Tie { midpoint, source, target };

/// Contracts the sheet's edges, digons and pillows and renumbers the map.
/// \pre collapse_refusal(map, sheet) is empty.  Returns "" or what failed
/// (the map is then broken: the caller rolls back).
std::string contract_sheet(Hex_map& map, const Sheet& sheet, Tie tie = Tie::midpoint) {
  Lcc& m = map.lcc;
  // Merged positions and flags, decided before the vertices merge, by old id
  // of both ends: whichever attribute survives the merge carries one of them.
  struct Merged {
    Point3 p;
    std::uint32_t flags, origin;
  };
  std::map<std::uint32_t, Merged> merged;
  for (const Dart e : sheet.edges) {
    const Vertex_handle va = m.vertex_attribute(e), vb = m.vertex_attribute(m.beta(e, 1));
    const auto& a = m.point_of_vertex_attribute(va);
    const auto& b = m.point_of_vertex_attribute(vb);
    const Vertex_data &da = m.info_of_attribute<0>(va), &db = m.info_of_attribute<0>(vb);
    const int ra = placement_rank(da.flags), rb = placement_rank(db.flags);
    const Point3 pa{a.x(), a.y(), a.z()}, pb{b.x(), b.y(), b.z()};
    const bool keep_a = ra > rb || (ra == rb && tie == Tie::source);
    const bool keep_b = rb > ra || (ra == rb && tie == Tie::target);
    const Point3 p = keep_a ? pa : keep_b ? pb : Point3{(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2};
    merged[da.id] = merged[db.id] = {p, da.flags | db.flags, keep_b ? db.origin : da.origin};
  }
  // Darts that survive each stage: per side quad (2-cell) its perpendicular
  // dart; per sheet hex a dart of a cap quad.
  std::vector<Dart> sides, volumes;
  std::unordered_set<const void*> side_seen;
  std::set<std::uint32_t> volume_seen;
  for (const Dart e : sheet.edges) {
    // Every dart of the edge's ring lies in a side quad of a sheet hex.
    for_each_around_edge(m, e, [&](Dart x) {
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
    });
  }
  for (const Dart e : sheet.edges) m.contract_cell<1>(e);
  for (const Dart f : sides) {
    if (!m.is_contractible<2>(f)) return "a side quad did not become a digon";
    m.contract_cell<2>(f);
  }
  for (const Dart v : volumes) {
    if (!m.is_contractible<3>(v)) return "a sheet hex did not become a pillow";
    m.contract_cell<3>(v);
  }
  for (auto it = m.vertex_attributes().begin(); it != m.vertex_attributes().end(); ++it)
    if (const auto g = merged.find(m.info_of_attribute<0>(it).id); g != merged.end()) {
      m.point_of_vertex_attribute(it) = Map_point(g->second.p[0], g->second.p[1], g->second.p[2]);
      m.info_of_attribute<0>(it).flags = g->second.flags;
      m.info_of_attribute<0>(it).origin = g->second.origin;
    }
  renumber(map, std::unordered_set<std::uint32_t>(sheet.hexes.begin(), sheet.hexes.end()));
  return "";
}

/// The postconditions of a removal of `removed` hexes; "" when they hold.
std::string check_after(Hex_map& map, const Snapshot& snap, std::size_t removed) {
  const Validity_report v = check_validity(map);
  if (!v.ok()) return "the map is not valid after the collapse: " + v.to_string();
  if (map.number_of_hexes() + removed != snap.arrays.hexes.size())
    return "the hex count did not drop by the sheet's hexes";
  if (count_cells(map).euler() != snap.euler) return "the Euler characteristic changed";
  if (signature(extract_singularity(map), false) != snap.signature) return "the singularity structure changed";
  // A map can be valid and still not be a hex mesh: two quads (or edges)
  // on the same vertices.  The result must write and read back.
  try {
    Hex_mesh arrays = export_hex_mesh(map);
    Hex_map probe;
    build_hex_map(arrays, probe);
  } catch (const Build_error& e) {
    return std::string("the result is not a hex mesh that can be written: ") + e.what();
  }
  return "";
}

/// Ends a removal: on failure rebuilds the map from the snapshot.
Collapse_report finish(Hex_map& map, Snapshot& snap, std::string reason, std::size_t vertices_before) {
  Collapse_report r;
  r.hexes_before = snap.arrays.hexes.size();
  r.vertices_before = vertices_before;
  r.reason = std::move(reason);
  if (!r.reason.empty()) {
    rebuild_hex_map(map, snap.arrays, snap.tags);  // roll back: the map as it was
    r.rebuilt = true;
  }
  r.done = r.reason.empty();
  r.hexes_after = map.number_of_hexes();
  r.vertices_after = map.number_of_vertices();
  return r;
}

}  // namespace

Collapse_report collapse_sheet(Hex_map& map, const Sheet& sheet) {
  Collapse_report refused;
  refused.hexes_before = refused.hexes_after = map.number_of_hexes();
  refused.vertices_before = refused.vertices_after = map.number_of_vertices();
  refused.reason = collapse_refusal(map, sheet);
  if (!refused.reason.empty()) return refused;
  const std::size_t vertices = map.number_of_vertices();
  Snapshot snap = take_snapshot(map);
  std::string reason = contract_sheet(map, sheet);
  if (reason.empty()) reason = check_after(map, snap, sheet.hexes.size());
  return finish(map, snap, std::move(reason), vertices);
}

std::string collapse_sheet_unchecked(Hex_map& map, const Sheet& sheet) {
  const std::string refused = collapse_refusal(map, sheet);
  if (!refused.empty()) return refused;
  take_snapshot(map);  // the vertex flags that contract_sheet's placement reads
  return contract_sheet(map, sheet);
}

Collapse_report collapse_base_complex_sheet(Hex_map& h, const Base_complex& bc, const Base_complex_sheet& bsheet) {
  const std::size_t vertices = h.number_of_vertices();
  const std::vector<Dart> chain = edge_chain(bc, h, bsheet.sheet.edges.front());
  Snapshot snap = take_snapshot(h);  // also flags the boundary and singular vertices
  // The chain's vertices are the layers L_0 .. L_T of the sheet, and
  // forward[i] says whether chain[i] points from L_i to L_{i+1}.
  const std::size_t width = chain.size();
  std::vector<char> forward(width, 1);
  std::vector<std::array<std::uint32_t, 2>> ends(width);  // of chain[i], by vertex id
  for (std::size_t i = 0; i < width; ++i)
    ends[i] = {vertex_id(h.lcc, chain[i]), vertex_id(h.lcc, h.lcc.beta(chain[i], 1))};
  for (std::size_t i = 0; i < width; ++i) {
    if (i + 1 < width) forward[i] = ends[i][1] == ends[i + 1][0] || ends[i][1] == ends[i + 1][1];
    else if (i > 0) forward[i] = ends[i][0] == ends[i - 1][0] || ends[i][0] == ends[i - 1][1];
  }
  // Where the ends of an edge rank alike, the merged surface takes the
  // middle layer L_{T/2}: hex sheet i keeps its end toward it (sheet_of
  // makes chain[i] positive), so a merged vertex is a vertex of the mesh
  // before, at its place, not a point on a chord across the T layers (for
  // an odd T, L_{(T-1)/2} and L_{(T+1)/2} meet halfway, one edge apart).
  const std::size_t middle = width / 2;
  std::vector<Tie> tie(width);
  for (std::size_t i = 0; i < width; ++i) tie[i] = (i < middle) == bool(forward[i]) ? Tie::target : Tie::source;
  if (width % 2 == 1) tie[middle] = Tie::midpoint;
  // The T hex sheets, each collapsed with its tie rule; `untouched` when
  // the first was refused before any change.
  bool untouched = false;
  // `ramp`: the merged surface is first placed as a height field (ramps
  // between curves held on opposite sides), once the first hex sheet may
  // be collapsed; the tie rules then only choose which vertex survives at
  // each (already merged) point.
  const auto collapse_chain = [&](const std::vector<Dart>& darts, const std::vector<Tie>& ties, std::size_t& removed,
                                  bool ramp) {
    std::string why;
    removed = 0;
    for (std::size_t i = 0; i < darts.size() && why.empty(); ++i) {
      // The chain's other edges lie in other hex sheets: their darts survive.
      const Sheet sheet = sheet_of(h, darts[i]);
      why = collapse_refusal(h, sheet);
      if (why.empty() && i == 0 && ramp) place_merged_surface(h, darts, forward);
      if (why.empty()) why = contract_sheet(h, sheet, ties[i]);
      if (!why.empty()) {
        why = "hex sheet " + std::to_string(i + 1) + " of " + std::to_string(darts.size()) + ": " + why;
        untouched = i == 0 && why.find("did not become") == std::string::npos;
      }
      removed += sheet.hexes.size();
    }
    return why;
  };
  std::size_t removed = 0;
  std::string reason = collapse_chain(chain, tie, removed, true);
  if (untouched) {
    Collapse_report r;  // refused before any change: nothing to roll back
    r.hexes_before = r.hexes_after = h.number_of_hexes();
    r.vertices_before = r.vertices_after = vertices;
    r.reason = reason;
    return r;
  }
  if (reason.empty()) reason = check_after(h, snap, removed);
  // The height field can leave hexes flat or inverted where the midpoint
  // rule does not (a pillow's slanted columns): then the removal is done
  // again with midpoints, from the map as it was, and the result with fewer
  // inverted hexes kept (the height field on a tie).
  bool on_height_field = reason.empty(), rebuilt = false;
  if (reason.empty() && width > 1) {
    Hex_mesh middle_arrays = export_hex_mesh(h);
    const std::size_t inverted_middle = summarize_quality(middle_arrays).inverted;
    if (inverted_middle > 0) {
      const Vertex_tags middle_tags = vertex_tags(h);
      rebuild_hex_map(h, snap.arrays, snap.tags);
      rebuilt = true;
      Snapshot again = take_snapshot(h);  // flags the boundary and singular vertices again
      // The chain's darts in the rebuilt map, by their ends' ids (kept by
      // the rebuild), in the direction they had.
      const auto directed = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
      std::unordered_map<std::uint64_t, std::size_t> chain_index;
      for (std::size_t i = 0; i < width; ++i) chain_index.emplace(directed(ends[i][0], ends[i][1]), i);
      std::vector<Dart> darts(width);
      std::size_t found = 0;
      for (auto d = h.lcc.darts().begin(); d != h.lcc.darts().end(); ++d) {
        const auto key = directed(vertex_id(h.lcc, d), vertex_id(h.lcc, h.lcc.beta(d, 1)));
        if (const auto it = chain_index.find(key); it != chain_index.end()) {
          darts[it->second] = d;
          chain_index.erase(it);
          ++found;
        }
      }
      std::size_t removed_midpoint = 0;
      std::string why = found == width ? collapse_chain(darts, std::vector<Tie>(width, Tie::midpoint), removed_midpoint, false)
                                       : "a chain edge was not found after the rebuild";
      if (why.empty()) why = check_after(h, again, removed_midpoint);
      if (why.empty() && summarize_quality(export_hex_mesh(h)).inverted < inverted_middle) {
        on_height_field = false;
      } else {
        rebuild_hex_map(h, middle_arrays, middle_tags);
      }
    }
  }
  Collapse_report r = finish(h, snap, std::move(reason), vertices);
  r.rebuilt = r.rebuilt || rebuilt;
  r.height_field = on_height_field;
  return r;
}

}  // namespace hexcmap
