// hexcmap/graph/yen_ksp.h -- Yen's k shortest loopless paths on a Boost.Graph.
//
// Written by hand: Boost.Graph has no k-shortest-loopless-paths algorithm
// (not in 1.74, the version hexcmap builds with, nor, as far as we know, in
// any release).  It is built on two Boost pieces: every spur search is a
// boost::dijkstra_shortest_paths run (its _no_init form, so that a search
// touches only the vertices it reaches), on a boost::filtered_graph whose
// predicates hide the root path's vertices and the deviated edges.
//
// Algorithm (J. Y. Yen, "Finding the k shortest loopless paths in a
// network", Management Science 17(11), 1971), with two standard
// refinements that change the cost, not the result:
//  - Lawler's: a path that deviated from its parent at position j is spurred
//    only at positions >= j (the earlier spurs were its parent's);
//  - goal-directed spur searches: Dijkstra runs on the reduced weights
//    w(u,v) + h(v) - h(u), h(v) the distance from v to t in the whole graph
//    (one reverse Dijkstra per query).  Hiding vertices and edges only makes
//    distances longer, so h stays a consistent lower bound and the reduced
//    weights stay non-negative; a spur search then runs almost straight to t.
//    h is computed for undirected and bidirectional graphs; for a directed
//    graph that is only an IncidenceGraph, h = 0 (plain Dijkstra);
//  - the same reverse Dijkstra gives a tree of shortest paths to t: when a
//    spur's cheapest allowed first edge leads onto a tree path that misses
//    the hidden vertices, that is the spur path and Dijkstra is not run.
//
// Used for the diagonal B-edges of the correction (paper §4.4.2,
// correction/correction.h): the shortest *valid* path is the first of Yen's
// paths that a test accepts (shortest_accepted_path below).
#pragma once

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/graph/reverse_graph.hpp>
#include <boost/property_map/property_map.hpp>

namespace hexcmap {

/// A path of a graph: vertices[0] -> ... -> vertices.back(), edges[i] the
/// edge taken from vertices[i] to vertices[i + 1], length the sum of the
/// edges' weights (in double, summed from the first edge).
/// \invariant vertices.size() == edges.size() + 1; source(edges[i], g) ==
///   vertices[i] and target(edges[i], g) == vertices[i + 1] (for an
///   undirected graph too: the descriptors are those out_edges(vertices[i], g)
///   gives).
template <class Graph>
struct Weighted_path {
  using Vertex = typename boost::graph_traits<Graph>::vertex_descriptor;  ///< the graph's vertex
  using Edge = typename boost::graph_traits<Graph>::edge_descriptor;      ///< the graph's edge
  std::vector<Edge> edges;        ///< in order from the source
  std::vector<Vertex> vertices;   ///< from the source to the target
  double length = 0;              ///< the sum of the edges' weights
};

namespace yen_detail {

inline constexpr double infinity = std::numeric_limits<double>::infinity();

template <class Graph, class WeightMap>
double path_length(const std::vector<typename boost::graph_traits<Graph>::edge_descriptor>& edges,
                   WeightMap w) {
  double length = 0;
  for (const auto& e : edges) length += static_cast<double>(get(w, e));
  return length;
}

/// Reduced weights w(u,v) + h(v) - h(u) of a Dijkstra run toward t: zero on
/// the edges of shortest paths to t in the whole graph, never negative for a
/// consistent h.  Clamped at 0 against rounding.
template <class Graph, class WeightMap, class IndexMap>
struct Reduced_weight_map {
  using key_type = typename boost::graph_traits<Graph>::edge_descriptor;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;
  const Graph* g = nullptr;
  WeightMap w;
  IndexMap index;
  const std::vector<double>* h = nullptr;
  friend double get(const Reduced_weight_map& m, const key_type& e) {
    const double hu = (*m.h)[get(m.index, source(e, *m.g))], hv = (*m.h)[get(m.index, target(e, *m.g))];
    return std::max(0.0, (static_cast<double>(get(m.w, e)) + hv) - hu);
  }
};

/// A weight map of reverse_graph<Graph>: the weight of the underlying edge.
template <class ReverseGraph, class WeightMap>
struct Reversed_weight_map {
  using key_type = typename boost::graph_traits<ReverseGraph>::edge_descriptor;
  using value_type = typename boost::property_traits<WeightMap>::value_type;
  using reference = value_type;
  using category = boost::readable_property_map_tag;
  const ReverseGraph* rg = nullptr;
  WeightMap w;
  friend value_type get(const Reversed_weight_map& m, const key_type& e) {
    return get(m.w, get(boost::edge_underlying, *m.rg, e));
  }
};

/// Ends a Dijkstra run once t is settled (the Boost.Graph way to stop a
/// search early is to throw from the visitor).
struct Target_reached {};

/// Dijkstra visitor: records the tree edge into each vertex, the vertices it
/// touches (so that they alone are reset) and stops at the target.
template <class Graph, class IndexMap>
struct Spur_visitor : boost::default_dijkstra_visitor {
  using Vertex = typename boost::graph_traits<Graph>::vertex_descriptor;
  using Edge = typename boost::graph_traits<Graph>::edge_descriptor;
  IndexMap index;
  Vertex goal;
  std::vector<Edge>* pred = nullptr;
  std::vector<Vertex>* touched = nullptr;
  template <class G>
  void discover_vertex(Vertex u, const G&) const {
    touched->push_back(u);
  }
  template <class G>
  void edge_relaxed(const Edge& e, const G& fg) const {
    (*pred)[get(index, target(e, fg))] = e;
  }
  template <class G>
  void examine_vertex(Vertex u, const G&) const {
    if (u == goal) throw Target_reached{};
  }
};

/// The state of one k-shortest-paths query: the graph, the weights, the
/// potential h and the reusable arrays of the spur searches.
template <class Graph, class WeightMap, class IndexMap>
class Yen_search {
 public:
  using Traits = boost::graph_traits<Graph>;
  using Vertex = typename Traits::vertex_descriptor;
  using Edge = typename Traits::edge_descriptor;
  Yen_search(const Graph& g, Vertex t, WeightMap w, IndexMap index)
      : g_(g), t_(t), w_(w), index_(index), n_(num_vertices(g)),
        h_(n_, infinity), dist_(n_, infinity), color_(n_, boost::white_color), pred_(n_), tree_(n_),
        tree_next_(n_), hidden_(n_, 0) {
    compute_potential();
  }

  /// Whether some path from u reaches t (in the whole graph, when h is known;
  /// always true when h = 0 is used).
  bool may_reach_target(Vertex u) const { return h_[get(index_, u)] != infinity; }

  /// The shortest path from `spur` to t that avoids the hidden vertices and
  /// the edges in `removed`, as edges in order; nullopt when there is none.
  std::optional<std::vector<Edge>> spur_path(Vertex spur, const std::vector<Edge>& removed) {
    if (auto path = tree_spur_path(spur, removed)) return path;
    const Edge_predicate ep{&removed};
    const Vertex_predicate vp{&hidden_, index_};
    const boost::filtered_graph<Graph, Edge_predicate, Vertex_predicate> fg(g_, ep, vp);
    Spur_visitor<Graph, IndexMap> vis;
    vis.index = index_;
    vis.goal = t_;
    vis.pred = &pred_;
    vis.touched = &touched_;
    touched_.clear();
    const Reduced_weight_map<Graph, WeightMap, IndexMap> reduced{&g_, w_, index_, &h_};
    dist_[get(index_, spur)] = 0;
    bool reached = false;
    try {
      boost::dijkstra_shortest_paths_no_init(
          fg, spur, boost::dummy_property_map(), boost::make_iterator_property_map(dist_.begin(), index_), reduced,
          index_, std::less<double>(), std::plus<double>(), 0.0, vis,
          boost::make_iterator_property_map(color_.begin(), index_));
    } catch (const Target_reached&) {
      reached = true;
    }
    std::optional<std::vector<Edge>> path;
    if (reached) {
      path.emplace();
      for (Vertex v = t_; v != spur; v = source(path->back(), g_)) path->push_back(pred_[get(index_, v)]);
      std::reverse(path->begin(), path->end());
    }
    dist_[get(index_, spur)] = infinity;
    color_[get(index_, spur)] = boost::white_color;
    for (const Vertex u : touched_) {
      dist_[get(index_, u)] = infinity;
      color_[get(index_, u)] = boost::white_color;
    }
    return path;
  }

  /// The shortcut that spares most Dijkstra runs: of the allowed edges out
  /// of `spur`, one of least reduced weight (the first in out_edges order),
  /// followed by the tree path to t from its target, when that tree path is
  /// free of hidden vertices and of spur.  Every tree edge has reduced weight
  /// 0 and every path out of spur costs at least the least reduced weight of
  /// its first edge, so this path is a shortest one.  nullopt: no such edge,
  /// or its tree path is blocked (Dijkstra decides).
  std::optional<std::vector<Edge>> tree_spur_path(Vertex spur, const std::vector<Edge>& removed) {
    if (!tree_known_) return std::nullopt;
    const Reduced_weight_map<Graph, WeightMap, IndexMap> reduced{&g_, w_, index_, &h_};
    double least = infinity;
    for (const Edge& e : boost::make_iterator_range(out_edges(spur, g_))) {
      const Vertex v = target(e, g_);
      if (v == spur || hidden_[get(index_, v)] || std::find(removed.begin(), removed.end(), e) != removed.end())
        continue;
      least = std::min(least, get(reduced, e));
    }
    if (least == infinity) return std::nullopt;
    hidden_[get(index_, spur)] = 1;
    std::optional<std::vector<Edge>> path;
    for (const Edge& e : boost::make_iterator_range(out_edges(spur, g_))) {
      const Vertex v = target(e, g_);
      if (v == spur || hidden_[get(index_, v)] || get(reduced, e) != least ||
          std::find(removed.begin(), removed.end(), e) != removed.end())
        continue;
      bool clear = true;
      for (Vertex u = v; u != t_ && clear; u = tree_next_[get(index_, u)])
        clear = !hidden_[get(index_, tree_next_[get(index_, u)])];
      if (!clear) continue;
      path.emplace();
      path->push_back(e);
      for (Vertex u = v; u != t_; u = tree_next_[get(index_, u)]) path->push_back(oriented_tree_edge(u));
      break;
    }
    hidden_[get(index_, spur)] = 0;
    return path;
  }

  void hide(Vertex u) { hidden_[get(index_, u)] = 1; }
  void show(Vertex u) { hidden_[get(index_, u)] = 0; }

 private:
  struct Edge_predicate {
    const std::vector<Edge>* removed = nullptr;
    bool operator()(const Edge& e) const {
      return std::find(removed->begin(), removed->end(), e) == removed->end();
    }
  };
  struct Vertex_predicate {
    const std::vector<char>* hidden = nullptr;
    IndexMap index;
    bool operator()(const Vertex& u) const { return !(*hidden)[get(index, u)]; }
  };

  /// h = the distance to t in the whole graph, and a tree of shortest paths
  /// to t: Dijkstra from t on g (undirected) or on reverse_graph<g>
  /// (bidirectional); h = 0 and no tree otherwise.  Vertices that cannot
  /// reach t are hidden for good.
  void compute_potential() {
    using Directed = typename Traits::directed_category;
    using Traversal = typename Traits::traversal_category;
    auto h = boost::make_iterator_property_map(h_.begin(), index_);
    if constexpr (std::is_convertible_v<Directed, boost::undirected_tag>) {
      // Tree edges come as out-edges of the vertex nearer t; oriented_tree_edge
      // turns them round.
      const auto rec = tree_recorder([this](const Edge& e) { return std::pair{target(e, g_), e}; });
      boost::dijkstra_shortest_paths(
          g_, t_, boost::distance_map(h).weight_map(w_).vertex_index_map(index_).visitor(rec));
    } else if constexpr (std::is_convertible_v<Traversal, boost::bidirectional_graph_tag>) {
      const boost::reverse_graph<Graph> rg(g_);
      const Reversed_weight_map<boost::reverse_graph<Graph>, WeightMap> rw{&rg, w_};
      const auto rec = tree_recorder([&rg](const auto& re) {
        const Edge e = get(boost::edge_underlying, rg, re);
        return std::pair{source(e, rg.m_g), e};
      });
      boost::dijkstra_shortest_paths(
          rg, t_, boost::distance_map(h).weight_map(rw).vertex_index_map(index_).visitor(rec));
    } else {
      std::fill(h_.begin(), h_.end(), 0.0);
      tree_known_ = false;
    }
    // Boost's named-parameter Dijkstra writes numeric_limits<double>::max()
    // for unreached vertices; treat it as infinity.
    for (std::size_t i = 0; i < n_; ++i) {
      if (h_[i] == std::numeric_limits<double>::max()) h_[i] = infinity;
      if (h_[i] == infinity) hidden_[i] = 1;
    }
  }

  /// Dijkstra visitor of compute_potential: for each vertex v it reaches,
  /// the tree edge and the next vertex from v toward t.
  template <class Orient>
  struct Tree_recorder : boost::default_dijkstra_visitor {
    Yen_search* self;
    Orient orient;
    template <class E, class G>
    void edge_relaxed(const E& e, const G&) const {
      const auto [v, edge] = orient(e);
      const auto i = get(self->index_, v);
      self->tree_[i] = edge;
      self->tree_next_[i] = source(edge, self->g_) == v ? target(edge, self->g_) : source(edge, self->g_);
    }
  };
  template <class Orient>
  Tree_recorder<Orient> tree_recorder(Orient orient) {
    return {{}, this, orient};
  }

  /// The tree edge out of u as out_edges(u, g) gives it (for an undirected
  /// graph the recorded descriptor may point the other way).
  Edge oriented_tree_edge(Vertex u) const {
    const Edge& e = tree_[get(index_, u)];
    if (source(e, g_) == u) return e;
    for (const Edge& f : boost::make_iterator_range(out_edges(u, g_)))
      if (f == e) return f;
    return e;  // not reached: e is incident to u
  }

  const Graph& g_;
  Vertex t_;
  WeightMap w_;
  IndexMap index_;
  std::size_t n_;
  std::vector<double> h_, dist_;
  std::vector<boost::default_color_type> color_;
  std::vector<Edge> pred_, tree_;
  std::vector<Vertex> tree_next_;
  bool tree_known_ = true;
  std::vector<char> hidden_;
  std::vector<Vertex> touched_;
};

/// A path found and not yet reported, with the position at which it left
/// the path it was spurred from (Lawler: its own spurs start there).
template <class Graph>
struct Candidate {
  Weighted_path<Graph> path;
  mutable std::size_t deviation = 0;
};

/// The order in which candidates are taken: by length, then by the
/// sequence of vertex indices (lexicographically), then, for paths through
/// the same vertices (parallel edges), by the position of each edge in the
/// out_edges order of its source.  Two candidates compare equal exactly
/// when they are the same path (the same edge sequence).
template <class Graph, class IndexMap>
struct Candidate_less {
  const Graph* g = nullptr;
  IndexMap index;
  bool operator()(const Candidate<Graph>& a, const Candidate<Graph>& b) const {
    const auto& p = a.path;
    const auto& q = b.path;
    if (p.length != q.length) return p.length < q.length;
    const std::size_t n = std::min(p.vertices.size(), q.vertices.size());
    for (std::size_t i = 0; i < n; ++i) {
      const auto ip = get(index, p.vertices[i]), iq = get(index, q.vertices[i]);
      if (ip != iq) return ip < iq;
    }
    if (p.vertices.size() != q.vertices.size()) return p.vertices.size() < q.vertices.size();
    for (std::size_t i = 0; i < p.edges.size(); ++i) {
      if (p.edges[i] == q.edges[i]) continue;
      for (const auto& e : boost::make_iterator_range(out_edges(p.vertices[i], *g))) {
        if (e == p.edges[i]) return true;
        if (e == q.edges[i]) return false;
      }
    }
    return false;
  }
};

}  // namespace yen_detail

/// Yen's k shortest loopless paths from s to t, reported one by one to
/// `visit` in nondecreasing length, each path at most once; stops after k
/// paths, when there is no further path, or when visit returns true.
/// Paths are computed lazily: path i + 1 is searched for only after visit
/// has seen path i, so stopping early saves the rest of the work.
///
/// - A path is a sequence of edges (Weighted_path); loopless: no vertex
///   twice.  Parallel edges make distinct paths: two paths through the same
///   vertices by different parallel edges are both reported.
/// - Undirected graphs: an edge may be taken either way; Weighted_path
///   records the direction taken.
/// - s == t: the single path with no edge (length 0) is reported, if k >= 1.
/// - t unreachable from s: nothing is reported.
/// - k larger than the number of loopless paths: all of them are reported.
/// - Ties: the order is deterministic (a function of the graph's vertex
///   indices and out-edge order, the weights, s, t), not arbitrary: of the
///   candidates at hand, the one first by (length, vertex index sequence
///   lexicographically, out-edge position of each edge) is taken.  Which of
///   several equally short spur paths becomes a candidate is decided by the
///   shortest-path tree and Dijkstra's heap, deterministically too.  It is
///   not a global lexicographic order among equal lengths (a path of the
///   same length may be found only as a deviation of a later one).
/// - Lengths are summed in double from s; with weights whose partial sums
///   are exact (integers below 2^53) the order is exact, otherwise it is up
///   to rounding (a spur search compares reduced weights).
///
/// Complexity: with L the number of edges of the longest path reported, at
/// most k L spur searches, each one Dijkstra run on the filtered graph,
/// O((V + E) log V) in the worst case, plus one Dijkstra over the whole
/// graph for h.  In practice most spur searches are the tree shortcut,
/// O(deg + L), and a goal-directed run settles few vertices besides its
/// path and resets only the vertices it touched; on the 104 544-edge edge
/// graph of a 32^3 grid, k = 10 takes about 10-15 ms, most of it the one
/// Dijkstra for h (bench/bench_yen.cpp).  Memory O(V + k L) plus the
/// candidates (at most k L paths of at most V vertices).
///
/// \param g the graph.
/// \param s the source vertex.
/// \param t the target vertex.
/// \param k the most paths reported.
/// \tparam Graph an IncidenceGraph and VertexListGraph (e.g.
///   adjacency_list<vecS, vecS, undirectedS | directedS | bidirectionalS,
///   ...>); with undirectedS or bidirectionalS the spur searches are goal
///   directed, with directedS they are plain Dijkstra runs.
/// \param w a readable edge property map of non-negative weights
///   convertible to double.
/// \param index a vertex index map onto [0, num_vertices(g)).
/// \param visit called as visit(const Weighted_path<Graph>&) -> bool
///   (true: stop).
/// \pre every weight is >= 0 and not NaN; \throws boost::negative_edge when
///   a search meets a negative weight.
/// \returns the number of paths reported.
template <class Graph, class WeightMap, class VertexIndexMap, class Visitor>
std::size_t for_each_k_shortest_path(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor s,
                                     typename boost::graph_traits<Graph>::vertex_descriptor t, std::size_t k,
                                     WeightMap w, VertexIndexMap index, Visitor visit) {
  using Path = Weighted_path<Graph>;
  using Edge = typename boost::graph_traits<Graph>::edge_descriptor;
  using Candidate = yen_detail::Candidate<Graph>;
  if (k == 0) return 0;
  if (s == t) {
    Path empty;
    empty.vertices.push_back(s);
    visit(static_cast<const Path&>(empty));
    return 1;
  }
  yen_detail::Yen_search<Graph, WeightMap, VertexIndexMap> search(g, t, w, index);
  if (!search.may_reach_target(s)) return 0;

  std::set<Candidate, yen_detail::Candidate_less<Graph, VertexIndexMap>> candidates(
      yen_detail::Candidate_less<Graph, VertexIndexMap>{&g, index});
  const auto add_candidate = [&](Path&& p, std::size_t deviation) {
    p.length = yen_detail::path_length<Graph>(p.edges, w);
    const auto [it, inserted] = candidates.insert(Candidate{std::move(p), deviation});
    if (!inserted) it->deviation = std::min(it->deviation, deviation);
  };
  {
    const std::vector<Edge> none;
    auto first = search.spur_path(s, none);
    if (!first) return 0;
    Path p;
    p.edges = std::move(*first);
    p.vertices.push_back(s);
    for (const auto& e : p.edges) p.vertices.push_back(target(e, g));
    add_candidate(std::move(p), 0);
  }

  std::vector<Path> accepted;
  std::vector<std::size_t> sharing;  // accepted paths with the current root
  std::vector<Edge> removed;
  while (accepted.size() < k && !candidates.empty()) {
    auto node = candidates.extract(candidates.begin());
    const std::size_t deviation = node.value().deviation;
    accepted.push_back(std::move(node.value().path));
    if (visit(static_cast<const Path&>(accepted.back()))) break;
    if (accepted.size() == k) break;

    const Path& p = accepted.back();
    // The root is p's first j edges; the accepted paths that share it
    // (vertices and edges) have had their next edge taken already, so it is
    // removed, and the root's vertices but the spur are hidden.
    sharing.clear();
    for (std::size_t a = 0; a < accepted.size(); ++a) {
      const Path& q = accepted[a];
      if (q.edges.size() < deviation + 1) continue;
      if (std::equal(p.edges.begin(), p.edges.begin() + static_cast<std::ptrdiff_t>(deviation), q.edges.begin()))
        sharing.push_back(a);
    }
    for (std::size_t i = 0; i < deviation; ++i) search.hide(p.vertices[i]);
    for (std::size_t j = deviation; j < p.edges.size(); ++j) {
      removed.clear();
      for (const std::size_t a : sharing) removed.push_back(accepted[a].edges[j]);
      if (auto spur = search.spur_path(p.vertices[j], removed)) {
        Path c;
        c.edges.assign(p.edges.begin(), p.edges.begin() + static_cast<std::ptrdiff_t>(j));
        c.edges.insert(c.edges.end(), spur->begin(), spur->end());
        c.vertices.assign(p.vertices.begin(), p.vertices.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        for (const auto& e : *spur) c.vertices.push_back(target(e, g));
        add_candidate(std::move(c), j);
      }
      search.hide(p.vertices[j]);
      // Accepted paths are loopless and end at t, so one that shares p's
      // first j + 1 edges has at least j + 2 of them (p has, unless j + 1 is
      // its last edge, and then the loop ends).
      std::erase_if(sharing, [&](std::size_t a) {
        const Path& q = accepted[a];
        return !(q.edges[j] == p.edges[j]) || q.edges.size() < j + 2;
      });
    }
    for (std::size_t i = 0; i < p.edges.size(); ++i) search.show(p.vertices[i]);
  }
  return accepted.size();
}

/// for_each_k_shortest_path with the graph's own vertex_index map.
template <class Graph, class WeightMap, class Visitor>
std::size_t for_each_k_shortest_path(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor s,
                                     typename boost::graph_traits<Graph>::vertex_descriptor t, std::size_t k,
                                     WeightMap w, Visitor visit) {
  return for_each_k_shortest_path(g, s, t, k, w, get(boost::vertex_index, g), visit);
}

/// Up to k shortest loopless paths from s to t, written to `out` as
/// Weighted_path<Graph> in nondecreasing length; all the rules of
/// for_each_k_shortest_path (ties, parallel edges, s == t, no path) hold.
/// \returns out past the last path written.
template <class Graph, class WeightMap, class VertexIndexMap, class OutputIterator>
OutputIterator yen_k_shortest_paths(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor s,
                                    typename boost::graph_traits<Graph>::vertex_descriptor t, std::size_t k,
                                    WeightMap w, VertexIndexMap index, OutputIterator out) {
  for_each_k_shortest_path(g, s, t, k, w, index, [&](const Weighted_path<Graph>& p) {
    *out++ = p;
    return false;
  });
  return out;
}

/// yen_k_shortest_paths with the graph's own vertex_index map.
template <class Graph, class WeightMap, class OutputIterator>
OutputIterator yen_k_shortest_paths(const Graph& g, typename boost::graph_traits<Graph>::vertex_descriptor s,
                                    typename boost::graph_traits<Graph>::vertex_descriptor t, std::size_t k,
                                    WeightMap w, OutputIterator out) {
  return yen_k_shortest_paths(g, s, t, k, w, get(boost::vertex_index, g), out);
}

/// The shortest loopless path from s to t that `accept` accepts, among the
/// k shortest (tried in the order of for_each_k_shortest_path); nullopt when
/// none of them is accepted.  E.g. the shortest path of a mesh's edge graph
/// with no three edges in one hex (§4.4.2).
/// \param g, s, t, k, w as for for_each_k_shortest_path (with the graph's
///   own vertex_index map).
/// \param accept called as accept(const Weighted_path<Graph>&) -> bool.
template <class Graph, class WeightMap, class Predicate>
std::optional<Weighted_path<Graph>> shortest_accepted_path(const Graph& g,
                                                           typename boost::graph_traits<Graph>::vertex_descriptor s,
                                                           typename boost::graph_traits<Graph>::vertex_descriptor t,
                                                           std::size_t k, WeightMap w, Predicate accept) {
  std::optional<Weighted_path<Graph>> found;
  for_each_k_shortest_path(g, s, t, k, w, [&](const Weighted_path<Graph>& p) {
    if (!accept(p)) return false;
    found = p;
    return true;
  });
  return found;
}

}  // namespace hexcmap
