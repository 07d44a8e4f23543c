#include "hexcmap/collapse/collapse.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/quality/scaled_jacobian.h"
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

/// Builds `map` afresh from `arrays` and puts the vertex tags back (flags
/// and origins, which a build starts without).
void rebuild(Hex_map& map, Hex_mesh& arrays, const Vertex_tags& tags) {
  build_hex_map(arrays, map);
  set_vertex_tags(map, tags);
}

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
    rebuild(map, snap.arrays, snap.tags);  // roll back: the map as it was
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

namespace {

/// The columns of a base-complex sheet of width T: the chains of T
/// parallel edges through its layers L_0 .. L_T, by vertex id, from L_0;
/// the hexes of each of its T hex sheets (layer i between L_i and
/// L_{i+1}); and which columns are neighbours (a hex edge of layer 0
/// joins their L_0 vertices).
struct Sheet_columns {
  std::vector<std::vector<std::uint32_t>> columns;
  std::vector<std::vector<std::uint32_t>> layer_hexes;
  std::unordered_map<std::uint32_t, std::size_t> column_of;  ///< L_0 vertex -> column
  std::vector<std::vector<std::size_t>> neighbours;
};

/// False when the columns cannot be followed from L_0 to L_T.
bool sheet_columns(Hex_map& h, const std::vector<Dart>& chain, const std::vector<char>& forward, Sheet_columns& sc) {
  Lcc& m = h.lcc;
  const std::size_t width = chain.size();
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> next(width);
  std::vector<std::uint32_t> starts;
  sc.layer_hexes.assign(width, {});
  for (std::size_t i = 0; i < width; ++i) {
    const Sheet sheet = sheet_of(h, chain[i]);
    for (const Dart e : sheet.edges) {
      std::uint32_t a = vertex_id(m, e), b = vertex_id(m, m.beta(e, 1));
      if (!forward[i]) std::swap(a, b);
      next[i][a] = b;
      if (i == 0) starts.push_back(a);
    }
    sc.layer_hexes[i] = sheet.hexes;
  }
  for (const std::uint32_t a : starts) {
    std::vector<std::uint32_t> column{a};
    for (std::size_t i = 0; i < width; ++i) {
      const auto it = next[i].find(column.back());
      if (it == next[i].end()) return false;
      column.push_back(it->second);
    }
    sc.column_of.emplace(a, sc.columns.size());
    sc.columns.push_back(std::move(column));
  }
  sc.neighbours.assign(sc.columns.size(), {});
  for (const std::uint32_t hex : sc.layer_hexes[0]) {
    const auto corners = hex_corners(m, h.hex_darts[hex]);
    for (const auto& e : hex_edges) {
      const auto a = sc.column_of.find(corners[e[0]]), b = sc.column_of.find(corners[e[1]]);
      if (a == sc.column_of.end() || b == sc.column_of.end()) continue;
      sc.neighbours[a->second].push_back(b->second);
      sc.neighbours[b->second].push_back(a->second);
    }
  }
  for (auto& n : sc.neighbours) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
  return true;
}

/// The heights h in [0, T] of the merged surface over the columns: a
/// column whose highest placement_rank is held by some of its vertices only
/// is fixed at that vertex (the one nearest the middle), the others take
/// the heights that minimise sum over neighbouring columns of
/// (h_a - h_b)^2 + lambda sum (h_c - goal_c)^2, so that the surface ramps
/// between curves held on opposite sides instead of stepping, and goes to
/// the goal heights away from them (about 1 / sqrt(lambda) columns).
std::vector<double> merged_heights(Hex_map& h, const Sheet_columns& sc, const std::vector<double>& goal, double lambda) {
  Lcc& m = h.lcc;
  const std::size_t n = sc.columns.size();
  const double middle = static_cast<double>(sc.layer_hexes.size()) / 2;
  std::vector<double> height = goal;
  std::vector<char> fixed(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<int> rank;
    for (const std::uint32_t v : sc.columns[c]) rank.push_back(placement_rank(m.info_of_attribute<0>(h.vertices[v]).flags));
    const int top = *std::max_element(rank.begin(), rank.end());
    if (std::count(rank.begin(), rank.end(), top) == static_cast<long>(rank.size())) continue;
    double best = -1;
    for (std::size_t i = 0; i < rank.size(); ++i)
      if (rank[i] == top && (best < 0 || std::abs(i - middle) < std::abs(best - middle))) best = static_cast<double>(i);
    height[c] = best;
    fixed[c] = 1;
  }
  for (int sweep = 0; sweep < 4000; ++sweep) {
    double change = 0;
    for (std::size_t c = 0; c < n; ++c) {
      if (fixed[c]) continue;
      double sum = lambda * goal[c];
      for (const std::size_t k : sc.neighbours[c]) sum += height[k];
      const double hc = sum / (static_cast<double>(sc.neighbours[c].size()) + lambda);
      change = std::max(change, std::abs(hc - height[c]));
      height[c] = hc;
    }
    if (change < 1e-4) break;
  }
  const double width = static_cast<double>(sc.layer_hexes.size());
  for (double& x : height) x = std::clamp(x, 0.0, width);
  return height;
}

/// The point at parameter t in [0, n] along a polyline of n edges (vertex
/// ids), linear on each edge.
Map_point point_along(const Hex_map& h, const std::vector<std::uint32_t>& line, double t) {
  const std::size_t n = line.size() - 1;
  t = std::clamp(t, 0.0, static_cast<double>(n));
  const std::size_t low = std::min(static_cast<std::size_t>(t), n - 1);
  const double u = t - static_cast<double>(low);
  const auto& pa = h.lcc.point_of_vertex_attribute(h.vertices[line[low]]);
  const auto& pb = h.lcc.point_of_vertex_attribute(h.vertices[line[low + 1]]);
  return Map_point(pa.x() + u * (pb.x() - pa.x()), pa.y() + u * (pb.y() - pa.y()), pa.z() + u * (pb.z() - pa.z()));
}

/// lambda of the merged heights: how fast the surface returns to its goal
/// away from the held curves (about 1 / sqrt(lambda) columns).
constexpr double merged_surface_stiffness = 0.05;

/// The height-field placement: the merged surface at merged_heights with
/// the middle layer T/2 as goal.  Every vertex of a column is moved to the
/// point at height h along it and takes the origin of the column's vertex
/// nearest h; the collapse then merges equal points.  Returns false (and
/// changes nothing) when the columns cannot be followed (the tie rules
/// alone then place the merged vertices).
bool place_merged_surface(Hex_map& h, const std::vector<Dart>& chain, const std::vector<char>& forward) {
  Lcc& m = h.lcc;
  Sheet_columns sc;
  if (!sheet_columns(h, chain, forward, sc)) return false;
  const std::size_t width = chain.size();
  const std::vector<double> height =
      merged_heights(h, sc, std::vector<double>(sc.columns.size(), static_cast<double>(width) / 2), merged_surface_stiffness);
  for (std::size_t c = 0; c < sc.columns.size(); ++c) {
    const std::vector<std::uint32_t>& column = sc.columns[c];
    const double hc = height[c];
    const std::size_t low = std::min(static_cast<std::size_t>(hc), width - 1);
    const Map_point x = point_along(h, column, hc);
    const std::uint32_t origin = m.info_of_attribute<0>(h.vertices[column[hc - static_cast<double>(low) < 0.5 ? low : low + 1]]).origin;
    for (const std::uint32_t v : column) {
      m.point_of_vertex_attribute(h.vertices[v]) = x;
      m.info_of_attribute<0>(h.vertices[v]).origin = origin;
    }
  }
  return true;
}

/// Per vertex of a layer of the sheet (L_0 or L_T), its lines of edges away
/// from the sheet through the block beside it, to the block's far face:
/// [v, next, ..., far].  A vertex on a singular curve may have several
/// (one per block around it).  False when a line cannot be followed.
bool lines_beyond(const Hex_mesh& arrays, const Base_complex& bc, const std::vector<std::uint32_t>& sheet_hexes,
                  const std::unordered_set<std::uint32_t>& layer,
                  std::unordered_map<std::uint32_t, std::vector<std::vector<std::uint32_t>>>& lines) {
  // The hex across each quad: H's beta3 in index form (dart 24 hex + 4 face
  // + position) as the base-complex extraction left it, still valid: the
  // map is unchanged until the first contraction.
  const Hex_index_view g(bc.h_beta3);
  // The corner of `hex` joined by a hex edge to corner c of face f, on the
  // opposite face.
  const auto across = [&](std::uint32_t hex, int f, int c) {
    const auto& face = hex_faces_outward[f];
    for (const auto& e : hex_edges) {
      const int o = e[0] == c ? e[1] : e[1] == c ? e[0] : -1;
      if (o >= 0 && std::find(face.begin(), face.end(), o) == face.end()) return arrays.hexes[hex][o];
    }
    return arrays.hexes[hex][c];
  };
  for (const std::uint32_t x : sheet_hexes) {
    int face = -1;
    for (int f = 0; f < 6 && face < 0; ++f) {
      bool all = true;
      for (int i = 0; i < 4; ++i) all = all && layer.count(arrays.hexes[x][hex_faces_outward[f][i]]);
      if (all) face = f;
    }
    if (face < 0) return false;
    // The stack of hexes across `face`, within the block of the first.
    std::array<std::uint32_t, 4> front;
    std::array<std::vector<std::uint32_t>, 4> line;
    for (int i = 0; i < 4; ++i) line[i] = {front[i] = arrays.hexes[x][hex_faces_outward[face][i]]};
    std::uint32_t cur = x, block = std::numeric_limits<std::uint32_t>::max();
    for (int in_face = face;;) {
      const Hex_index::Idx twin = g.b3(24 * cur + 4 * static_cast<Hex_index::Idx>(in_face));
      if (twin == Hex_index::no_dart) break;  // the boundary
      const std::uint32_t y = Hex_index_view::hex(twin);
      const int fy = static_cast<int>(twin % 24 / 4);
      if (block == std::numeric_limits<std::uint32_t>::max()) block = bc.hex_block[y];
      else if (bc.hex_block[y] != block) break;  // the block's far face
      for (int i = 0; i < 4; ++i) {
        int c = -1;
        for (const int j : hex_faces_outward[fy])
          if (arrays.hexes[y][j] == front[i]) c = j;
        if (c < 0) return false;
        line[i].push_back(front[i] = across(y, fy, c));
      }
      cur = y;
      in_face = fy ^ 1;  // hex_faces_outward lists opposite faces in pairs
      if (line[0].size() > arrays.hexes.size()) return false;
    }
    for (int i = 0; i < 4; ++i) {
      auto& at = lines[line[i].front()];
      if (std::find(at.begin(), at.end(), line[i]) == at.end()) at.push_back(std::move(line[i]));
    }
  }
  return true;
}

/// The stretched placement: the merged surface at merged_heights whose
/// goal splits the width T in proportion to the thicknesses a_l, a_r of
/// the blocks beside the column (T a_l / (a_l + a_r): both sides stretch
/// alike), and the blocks beside the sheet re-sampled so that they fill
/// the removed layers: on each line of edges from L_0 through the block
/// on that side to its far face (a_l edges), vertex k (0 at L_0) moves to
/// parameter (a_l - k) / a_l (a_l + h) from the far face along the
/// polyline far .. L_0 .. L_T, and likewise on the other side; the far
/// faces stay; a vertex that several lines move goes to the mean of their
/// points.  Origins are kept.  Returns false (and changes nothing) when
/// the columns or lines cannot be followed.
bool place_stretched(Hex_map& h, const Base_complex& bc, const std::vector<Dart>& chain,
                     const std::vector<char>& forward) {
  Lcc& m = h.lcc;
  Sheet_columns sc;
  if (!sheet_columns(h, chain, forward, sc)) return false;
  const std::size_t width = chain.size();
  const double T = static_cast<double>(width);
  const Hex_mesh arrays = export_hex_mesh(h);
  std::unordered_set<std::uint32_t> first_layer, last_layer;
  for (const auto& c : sc.columns) first_layer.insert(c.front()), last_layer.insert(c.back());
  std::unordered_map<std::uint32_t, std::vector<std::vector<std::uint32_t>>> left, right;
  if (!lines_beyond(arrays, bc, sc.layer_hexes.front(), first_layer, left) ||
      !lines_beyond(arrays, bc, sc.layer_hexes.back(), last_layer, right))
    return false;
  const auto mean_edges = [](const std::vector<std::vector<std::uint32_t>>& lines) {
    double sum = 0;
    for (const auto& l : lines) sum += static_cast<double>(l.size() - 1);
    return sum / static_cast<double>(lines.size());
  };
  std::vector<double> goal(sc.columns.size());
  for (std::size_t c = 0; c < sc.columns.size(); ++c) {
    const auto l = left.find(sc.columns[c].front()), r = right.find(sc.columns[c].back());
    if (l == left.end() || r == right.end()) return false;
    const double al = mean_edges(l->second), ar = mean_edges(r->second);
    if (al + ar <= 0) return false;
    goal[c] = T * al / (al + ar);
  }
  const std::vector<double> height = merged_heights(h, sc, goal, merged_surface_stiffness);
  // Per moved vertex the sum of its targets and their count: a vertex two
  // lines reach (where the blocks beside differ in thickness, e.g. next
  // to a pillow) goes to their mean.
  std::unordered_map<std::uint32_t, std::pair<std::array<double, 3>, int>> target;
  const auto assign = [&](std::uint32_t v, const Map_point& p) {
    auto& [sum, count] = target[v];
    sum[0] += p.x(), sum[1] += p.y(), sum[2] += p.z();
    ++count;
  };
  for (std::size_t c = 0; c < sc.columns.size(); ++c) {
    const std::vector<std::uint32_t>& column = sc.columns[c];
    const double hc = height[c];
    const Map_point merged = point_along(h, column, hc);
    for (const std::uint32_t v : column) assign(v, merged);
    for (const auto& l : left.at(column.front())) {  // L_0 .. far
      std::vector<std::uint32_t> poly(l.rbegin(), l.rend());  // far .. L_0 .. L_T
      poly.insert(poly.end(), column.begin() + 1, column.end());
      const double a = static_cast<double>(l.size() - 1);
      for (std::size_t k = 1; k < l.size(); ++k) assign(l[k], point_along(h, poly, (a - static_cast<double>(k)) / a * (a + hc)));
    }
    for (const auto& r : right.at(column.back())) {  // L_T .. far
      std::vector<std::uint32_t> poly(column);  // L_0 .. L_T .. far
      poly.insert(poly.end(), r.begin() + 1, r.end());
      const double a = static_cast<double>(r.size() - 1);
      for (std::size_t k = 1; k < r.size(); ++k)
        assign(r[k], point_along(h, poly, hc + static_cast<double>(k) / a * (T - hc + a)));
    }
  }
  for (const auto& [v, t] : target) {
    const double n = t.second;
    m.point_of_vertex_attribute(h.vertices[v]) = Map_point(t.first[0] / n, t.first[1] / n, t.first[2] / n);
  }
  return true;
}

}  // namespace

Collapse_report collapse_base_complex_sheet(Hex_map& h, const Base_complex& bc, const Base_complex_sheet& bsheet,
                                            Merge_placement placement) {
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
  bool stretched = false;  // placed by place_stretched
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
      if (why.empty() && i == 0 && ramp) {
        stretched = placement == Merge_placement::stretched && place_stretched(h, bc, darts, forward);
        if (!stretched) place_merged_surface(h, darts, forward);
      }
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
  bool on_height_field = reason.empty() && !stretched, rebuilt = false;
  if (reason.empty() && width > 1 && !stretched) {
    Hex_mesh middle_arrays = export_hex_mesh(h);
    const std::size_t inverted_middle = summarize_quality(middle_arrays).inverted;
    if (inverted_middle > 0) {
      const Vertex_tags middle_tags = vertex_tags(h);
      rebuild(h, snap.arrays, snap.tags);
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
        rebuild(h, middle_arrays, middle_tags);
      }
    }
  }
  Collapse_report r = finish(h, snap, std::move(reason), vertices);
  r.rebuilt = r.rebuilt || rebuilt;
  r.height_field = on_height_field;
  r.stretched = r.done && stretched;
  return r;
}

std::set<Candidate_key> keys_after_removal(const std::set<Candidate_key>& keys, const Candidate_key& removed) {
  std::set<Candidate_key> out;
  for (const Candidate_key& key : keys) {
    Candidate_key moved;
    moved.reserve(key.size());
    for (const std::uint32_t x : key) {
      const auto below = std::lower_bound(removed.begin(), removed.end(), x);
      if (below != removed.end() && *below == x) break;  // a removed hex: the key names nothing now
      moved.push_back(x - static_cast<std::uint32_t>(below - removed.begin()));
    }
    if (moved.size() == key.size()) out.insert(std::move(moved));
  }
  return out;
}

Removal_trace remove_candidates(Hex_map& h, std::size_t max_removals, double alpha,
                                const Removal_progress& progress, const std::set<Candidate_key>& skip,
                                Merge_placement placement) {
  Removal_trace trace;
  // Candidates whose collapse failed (ids survive a rebuild), and those the
  // caller skips.
  std::set<Candidate_key> failed = skip;
  std::size_t reported = 0;  // removals already passed to `progress`
  bool counted = false;      // candidates_at_start set
  for (;;) {
    const Singularity_structure s = extract_singularity(h);
    Base_complex bc;
    extract_base_complex(h, s, bc);
    if (!bc.error.empty()) {
      trace.stopped = "base-complex: " + bc.error;
      break;
    }
    if (trace.steps.empty()) {
      trace.components_before = bc.components;
    } else if (reported < trace.steps.size()) {  // once per removal, not per rolled-back retry
      trace.steps.back().components_after = bc.components;
      reported = trace.steps.size();
      if (progress) progress(trace.steps.back(), reported);
    }
    trace.components_after = bc.components;
    if (trace.steps.size() >= max_removals) {
      trace.stopped = "reached the limit of " + std::to_string(max_removals) + " removals";
      break;
    }
    const auto sheets = base_complex_sheets(bc, h, s, alpha);
    std::size_t candidates = 0;
    for (const auto& b : sheets) candidates += b.candidate;
    if (!counted) trace.candidates_at_start = candidates, counted = true;
    bool removed = false, rebuilt = false;
    for (const auto& b : sheets) {
      if (!b.candidate) break;  // ranked: candidates first
      Candidate_key key;
      for (const std::uint32_t block : b.sheet.hexes)
        for (const Dart d : block_hexes(bc, h, block)) key.push_back(hex_id(h.lcc, d));
      std::sort(key.begin(), key.end());
      if (failed.count(key)) continue;
      const Collapse_report r = collapse_base_complex_sheet(h, bc, b, placement);
      if (r.done) {
        trace.steps.push_back({b.width, h.number_of_hexes(), 0, b.weight, std::move(key)});
        failed.clear();  // the removal renumbered the hexes: old keys name nothing now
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

namespace {

struct Search_state {
  Hex_mesh arrays;
  Vertex_tags tags;
  Removal_trace trace;
  double weight_sum = 0;
};

bool better(const Search_state& a, const Search_state& b) {
  if (a.trace.components_after != b.trace.components_after)
    return a.trace.components_after < b.trace.components_after;
  return a.weight_sum < b.weight_sum;
}

}  // namespace

Removal_trace search_removals(Hex_map& h, const Search_options& o) {
  const Hex_mesh start = export_hex_mesh(h);
  const Vertex_tags start_tags = vertex_tags(h);
  // The greedy order first: the search keeps whichever is better.
  Search_state greedy{{}, {}, remove_candidates(h, o.max_removals, o.alpha), 0};
  for (const auto& step : greedy.trace.steps) greedy.weight_sum += step.weight;
  greedy.arrays = export_hex_mesh(h);
  greedy.tags = vertex_tags(h);

  Search_state root{start, start_tags, {}, 0};
  {
    Hex_map m;
    build_hex_map(root.arrays, m);
    const Singularity_structure s = extract_singularity(m);
    Base_complex bc;
    extract_base_complex(m, s, bc);
    root.trace.components_before = root.trace.components_after = bc.components;
    for (const auto& b : base_complex_sheets(bc, m, s, o.alpha)) root.trace.candidates_at_start += b.candidate;
  }
  std::vector<Search_state> beam{root};
  Search_state best = root;
  std::size_t collapses = 0;
  while (!beam.empty() && collapses < o.max_collapses) {
    std::vector<Search_state> children;
    for (Search_state& state : beam) {
      if (state.trace.steps.size() >= o.max_removals) continue;
      Hex_map m;
      build_hex_map(state.arrays, m);
      Singularity_structure s = extract_singularity(m);
      Base_complex bc;
      extract_base_complex(m, s, bc);
      if (!bc.error.empty()) continue;
      std::size_t candidates = 0;
      for (const auto& b : base_complex_sheets(bc, m, s, o.alpha)) candidates += b.candidate;
      for (std::size_t k = 0; k < candidates && collapses < o.max_collapses; ++k) {
        // Each trial on a fresh copy; candidate k of the same ranking.
        Hex_map trial;
        rebuild(trial, state.arrays, state.tags);
        const Singularity_structure ts = extract_singularity(trial);
        Base_complex tbc;
        extract_base_complex(trial, ts, tbc);
        const auto sheets = base_complex_sheets(tbc, trial, ts, o.alpha);
        ++collapses;
        const Collapse_report r = collapse_base_complex_sheet(trial, tbc, sheets[k]);
        if (!r.done) continue;
        const Singularity_structure after_s = extract_singularity(trial);
        Base_complex after;
        extract_base_complex(trial, after_s, after);
        if (!after.error.empty()) continue;
        Search_state child{export_hex_mesh(trial), vertex_tags(trial), state.trace, state.weight_sum + sheets[k].weight};
        child.trace.steps.push_back({sheets[k].width, trial.number_of_hexes(), after.components, sheets[k].weight, {}});
        child.trace.components_after = after.components;
        children.push_back(std::move(child));
      }
    }
    std::sort(children.begin(), children.end(), better);
    if (children.size() > o.beam_width) children.resize(o.beam_width);
    if (o.progress && !children.empty()) o.progress(children.front().trace.steps.back(), children.front().trace.steps.size());
    for (const auto& c : children)
      if (better(c, best)) best = c;
    beam = std::move(children);
  }
  const bool keep_greedy = !better(best, greedy);  // ties go to greedy
  Search_state& chosen = keep_greedy ? greedy : best;
  chosen.trace.greedy_components_after = greedy.trace.components_after;
  chosen.trace.stopped = keep_greedy ? "search: greedy order kept (" + greedy.trace.stopped + ")"
                                            : "search: " + std::to_string(collapses) + " trial collapses";
  rebuild(h, chosen.arrays, chosen.tags);
  return chosen.trace;
}

}  // namespace hexcmap
