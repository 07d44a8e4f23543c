// src/collapse/merged_surface.cpp -- where the merged vertices of a
// base-complex sheet go when its T hex sheets are collapsed: the sheet's
// columns (chains of T parallel edges through its layers L_0 .. L_T), the
// height field over them that ramps between curves held on opposite sides,
// and its two placements (collapse_steps.h): on the height field, or
// stretched, the blocks beside the sheet re-sampled to fill the removed
// layers.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "collapse_steps.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/collapse/collapse.h"

namespace hexcmap::collapse_detail {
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

}  // namespace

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

}  // namespace hexcmap::collapse_detail
