#include "hexcmap/singularity/singularity.h"

#include "hexcmap/cmap/edge_ring.h"
#include "hexcmap/cmap/hex_index.h"

#include <algorithm>
#include <sstream>
#include <unordered_map>

namespace hexcmap {

Edge_valence edge_valence(const Lcc& m, Dart_const d) {
  Edge_valence e{0, false};
  e.boundary = for_each_around_edge(m, d, [&](Dart_const) { ++e.valence; });
  return e;
}

std::string valence_key(const Edge_valence& e) {
  std::string key(1, e.boundary ? 'B' : 'I');  // not "B" + ...: GCC 12 -Wrestrict false positive
  return key += std::to_string(e.valence);
}

namespace {

struct Irregular_edge {
  Dart dart;  // runs a -> b
  std::uint32_t a, b;
  Edge_valence type;
  bool used = false;
};

bool same_type(const Edge_valence& x, const Edge_valence& y) {
  return x.valence == y.valence && x.boundary == y.boundary;
}

}  // namespace

Singularity_structure extract_singularity(Hex_map& map) {
  Lcc& m = map.lcc;
  Singularity_structure s;
  std::vector<Irregular_edge> edges;
  // Each edge once: walk its <beta2, beta3> ring on the index form of H
  // (cache-resident), counting the hexes on the way.
  const std::vector<Hex_index::Idx> beta3 = index_beta3(map);
  const Hex_index_view g(beta3);
  std::vector<std::uint8_t> seen(beta3.size(), 0);
  for (Hex_index::Idx d = 0; d < beta3.size(); ++d) {
    if (seen[d]) continue;
    Hex_index::Idx start = d;
    for (Hex_index::Idx x = d; !g.free3(x);) {
      x = g.b2(g.b3(x));
      if (x == d) break;
      start = x;
    }
    Edge_valence e{0, g.free3(start)};
    for (Hex_index::Idx x = start;;) {
      ++e.valence;
      seen[x] = seen[g.b2(x)] = 1;
      const Hex_index::Idx y = g.b2(x);
      if (g.free3(y)) break;
      x = g.b3(y);
      if (x == start) break;
    }
    if (!e.irregular()) continue;
    ++s.histogram[valence_key(e)];
    const Dart it = dart_of(map, d);
    edges.push_back({it, vertex_id(m, it), vertex_id(m, m.beta(it, 1)), e});
  }
  s.irregular_edges = edges.size();

  // Irregular edges at each vertex (few vertices have any: a hash map).
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> at;
  for (std::uint32_t i = 0; i < edges.size(); ++i) {
    at[edges[i].a].push_back(i);
    at[edges[i].b].push_back(i);
  }
  auto is_node = [&](std::uint32_t v) {
    const auto& inc = at.at(v);
    return inc.size() != 2 || !same_type(edges[inc[0]].type, edges[inc[1]].type);
  };
  std::unordered_map<std::uint32_t, Singularity_graph::vertex_descriptor> node_of;
  auto node = [&](std::uint32_t v, Dart d) {
    auto [pos, fresh] = node_of.try_emplace(v);
    if (fresh) pos->second = boost::add_vertex(Singular_node{v, d, false}, s.graph);
    return pos->second;
  };
  // Walk from vertex `from` along irregular edge i until a node, or back to start.
  auto trace = [&](std::uint32_t from, std::uint32_t i, Singular_curve& c) {
    std::uint32_t v = from;
    c.type = edges[i].type;
    c.vertices.push_back(v);
    for (;;) {
      Irregular_edge& e = edges[i];
      e.used = true;
      const bool forward = e.a == v;
      c.darts.push_back(forward ? e.dart : m.beta(e.dart, 2));  // beta2 reverses the edge
      v = forward ? e.b : e.a;
      c.vertices.push_back(v);
      if (v == from || is_node(v)) return v;
      const auto& inc = at.at(v);
      i = inc[0] == i ? inc[1] : inc[0];
      if (edges[i].used) return v;
    }
  };
  std::vector<std::uint32_t> starts;
  for (const auto& [v, inc] : at)
    if (is_node(v)) starts.push_back(v);
  std::sort(starts.begin(), starts.end());  // deterministic numbering
  for (const std::uint32_t v : starts)
    for (const std::uint32_t i : at.at(v)) {
      if (edges[i].used) continue;
      Singular_curve c;
      const std::uint32_t end = trace(v, i, c);
      const auto u = node(v, c.darts.front());
      const auto w = node(end, m.beta(c.darts.back(), 2));
      boost::add_edge(u, w, std::move(c), s.graph);
      ++s.open_curves;
    }
  s.singular_nodes = boost::num_vertices(s.graph);
  for (std::uint32_t i = 0; i < edges.size(); ++i) {
    if (edges[i].used) continue;
    Singular_curve c;
    trace(edges[i].a, i, c);
    c.closed = true;
    const auto anchor = boost::add_vertex(Singular_node{c.vertices.front(), c.darts.front(), true}, s.graph);
    boost::add_edge(anchor, anchor, std::move(c), s.graph);
    ++s.closed_curves;
  }
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
    const Singular_curve& c = s.graph[*e];
    ++s.curves_by_type[valence_key(c.type) + (c.closed ? " closed" : " open")];
  }
  return s;
}

std::string signature(const Singularity_structure& s, bool with_lengths) {
  const auto& g = s.graph;
  std::vector<std::string> curves, nodes;
  for (auto [e, end] = boost::edges(g); e != end; ++e) {
    const Singular_curve& c = g[*e];
    std::ostringstream t;
    t << valence_key(c.type) << (c.closed ? " closed" : " open");
    if (!c.closed) {
      auto d1 = boost::degree(boost::source(*e, g), g), d2 = boost::degree(boost::target(*e, g), g);
      t << " deg " << std::min(d1, d2) << '-' << std::max(d1, d2);
    }
    if (with_lengths) t << " len " << c.darts.size();
    curves.push_back(t.str());
  }
  for (auto [v, end] = boost::vertices(g); v != end; ++v)
    if (!g[*v].ring_anchor) nodes.push_back(std::to_string(boost::degree(*v, g)));
  std::sort(curves.begin(), curves.end());
  std::sort(nodes.begin(), nodes.end());
  std::ostringstream out;
  for (const auto& c : curves) out << c << "; ";
  out << "| nodes:";
  for (const auto& n : nodes) out << ' ' << n;
  return out.str();
}

}  // namespace hexcmap
