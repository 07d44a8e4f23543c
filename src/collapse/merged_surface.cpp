// src/collapse/merged_surface.cpp -- where the merged vertices of a
// base-complex sheet go when its T hex sheets are collapsed: the sheet's
// columns (chains of T parallel edges through its layers L_0 .. L_T), the
// height field over them that ramps between curves held on opposite sides,
// and the placement of the merged vertices on it (collapse_steps.h).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "collapse_steps.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/collapse/collapse.h"

namespace hexcmap::collapse_detail {
namespace {

/// The columns of a base-complex sheet of width T: the chains of T
/// parallel edges through its layers L_0 .. L_T, by vertex id, from L_0;
/// and which columns are neighbours (a hex edge of the first hex sheet,
/// between L_0 and L_1, joins their L_0 vertices).
struct Sheet_columns {
  std::vector<std::vector<std::uint32_t>> columns;
  std::unordered_map<std::uint32_t, std::size_t> column_of;  ///< L_0 vertex -> column
  std::vector<std::vector<std::size_t>> neighbours;
};

/// False when the columns cannot be followed from L_0 to L_T.
bool sheet_columns(Hex_map& h, const std::vector<Dart>& chain, const std::vector<char>& forward, Sheet_columns& sc) {
  Lcc& m = h.lcc;
  const std::size_t width = chain.size();
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> next(width);
  std::vector<std::uint32_t> starts, first_hexes;
  for (std::size_t i = 0; i < width; ++i) {
    const Sheet sheet = sheet_of(h, chain[i]);
    for (const Dart e : sheet.edges) {
      std::uint32_t a = vertex_id(m, e), b = vertex_id(m, m.beta(e, 1));
      if (!forward[i]) std::swap(a, b);
      next[i][a] = b;
      if (i == 0) starts.push_back(a);
    }
    if (i == 0) first_hexes = sheet.hexes;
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
  for (const std::uint32_t hex : first_hexes) {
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

/// lambda of the merged heights: how fast the surface returns to the
/// middle layer away from the held curves (about 1 / sqrt(lambda) columns).
constexpr double merged_surface_stiffness = 0.05;

/// The heights h in [0, T] of the merged surface over the columns of a
/// sheet of width T: a column whose highest placement_rank is held by some
/// of its vertices only is fixed at that vertex (the one nearest the
/// middle), the others take the heights that minimise sum over
/// neighbouring columns of (h_a - h_b)^2 + lambda sum (h_c - T/2)^2, so
/// that the surface ramps between curves held on opposite sides instead of
/// stepping, and is the middle layer L_{T/2} away from them.
std::vector<double> merged_heights(Hex_map& h, const Sheet_columns& sc, std::size_t width) {
  Lcc& m = h.lcc;
  const double lambda = merged_surface_stiffness;
  const std::size_t n = sc.columns.size();
  const double middle = static_cast<double>(width) / 2;
  std::vector<double> height(n, middle);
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
      double sum = lambda * middle;
      for (const std::size_t k : sc.neighbours[c]) sum += height[k];
      const double hc = sum / (static_cast<double>(sc.neighbours[c].size()) + lambda);
      change = std::max(change, std::abs(hc - height[c]));
      height[c] = hc;
    }
    if (change < 1e-4) break;
  }
  for (double& x : height) x = std::clamp(x, 0.0, static_cast<double>(width));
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

}  // namespace

bool place_merged_surface(Hex_map& h, const std::vector<Dart>& chain, const std::vector<char>& forward) {
  Lcc& m = h.lcc;
  Sheet_columns sc;
  if (!sheet_columns(h, chain, forward, sc)) return false;
  const std::size_t width = chain.size();
  const std::vector<double> height = merged_heights(h, sc, width);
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

}  // namespace hexcmap::collapse_detail
