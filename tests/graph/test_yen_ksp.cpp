// Yen's k shortest loopless paths (graph/yen_ksp.h): against a brute-force
// enumeration of all simple paths on random small graphs (directed,
// bidirectional and undirected; parallel edges, self-loops, zero and tied
// weights, disconnected pairs, s == t, k beyond the number of paths), and
// on known examples.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <iterator>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "hexcmap/graph/yen_ksp.h"

namespace hexcmap {
namespace {

using Weight = boost::property<boost::edge_weight_t, int>;
using Directed = boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS, boost::no_property, Weight>;
using Bidirectional =
    boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS, boost::no_property, Weight>;
using Undirected = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property, Weight>;

struct Edge_spec {
  int u, v, w;
};

template <class Graph>
Graph make_graph(int n, const std::vector<Edge_spec>& edges) {
  Graph g(static_cast<std::size_t>(n));
  for (const auto& e : edges) add_edge(static_cast<std::size_t>(e.u), static_cast<std::size_t>(e.v), Weight(e.w), g);
  return g;
}

template <class Graph>
std::vector<Weighted_path<Graph>> yen(const Graph& g, std::size_t s, std::size_t t, std::size_t k) {
  std::vector<Weighted_path<Graph>> paths;
  yen_k_shortest_paths(g, s, t, k, get(boost::edge_weight, g), std::back_inserter(paths));
  return paths;
}

/// Every simple path from s to t, as edge sequences, by depth-first search.
template <class Graph>
void all_simple_paths(const Graph& g, std::size_t u, std::size_t t, std::vector<char>& on_path,
                      Weighted_path<Graph>& current, std::vector<Weighted_path<Graph>>& out) {
  if (u == t) {
    out.push_back(current);
    return;
  }
  on_path[u] = 1;
  for (const auto& e : boost::make_iterator_range(out_edges(u, g))) {
    const std::size_t v = target(e, g);
    if (on_path[v]) continue;
    current.edges.push_back(e);
    current.vertices.push_back(v);
    current.length += get(boost::edge_weight, g, e);
    all_simple_paths(g, v, t, on_path, current, out);
    current.length -= get(boost::edge_weight, g, e);
    current.vertices.pop_back();
    current.edges.pop_back();
  }
  on_path[u] = 0;
}

template <class Graph>
std::vector<Weighted_path<Graph>> brute_force(const Graph& g, std::size_t s, std::size_t t) {
  std::vector<Weighted_path<Graph>> out;
  std::vector<char> on_path(num_vertices(g), 0);
  Weighted_path<Graph> current;
  current.vertices.push_back(s);
  all_simple_paths(g, s, t, on_path, current, out);
  return out;
}

/// The path is loopless, goes from s to t edge after edge, and its length
/// is the sum of its weights.
template <class Graph>
bool is_valid_path(const Graph& g, const Weighted_path<Graph>& p, std::size_t s, std::size_t t) {
  if (p.vertices.size() != p.edges.size() + 1 || p.vertices.front() != s || p.vertices.back() != t) return false;
  double length = 0;
  for (std::size_t i = 0; i < p.edges.size(); ++i) {
    if (source(p.edges[i], g) != p.vertices[i] || target(p.edges[i], g) != p.vertices[i + 1]) return false;
    length += get(boost::edge_weight, g, p.edges[i]);
  }
  std::vector<std::size_t> sorted(p.vertices.begin(), p.vertices.end());
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end() && length == p.length;
}

template <class Graph>
bool same_path(const Weighted_path<Graph>& a, const Weighted_path<Graph>& b) {
  return a.vertices == b.vertices && a.edges == b.edges;
}

template <class Graph>
std::vector<std::size_t> vertex_list(const Weighted_path<Graph>& p) {
  return {p.vertices.begin(), p.vertices.end()};
}

/// A random graph of up to 8 vertices and n + extra edges (or, sparse, up to
/// extra edges; self-loops and parallel edges allowed), weights 0..4 (many
/// ties), a random pair s, t and a k up to max_k.
struct Random_case {
  int n;
  std::vector<Edge_spec> edges;
  std::size_t s, t, k;
};

/// A value of [lo, hi) drawn at a fixed size: RapidCheck's inRange narrows
/// its range at small sizes, which would make most cases one or two vertices.
template <class T>
T pick(T lo, T hi) {
  return *rc::gen::resize(100, rc::gen::inRange<T>(lo, hi));
}

Random_case random_case(int extra, std::size_t max_k, bool sparse = false) {
  Random_case c;
  c.n = pick(1, 9);
  const int m = sparse ? pick(0, extra + 1) : pick(c.n, c.n + extra + 1);
  for (int i = 0; i < m; ++i) c.edges.push_back({pick(0, c.n), pick(0, c.n), pick(0, 5)});
  c.s = static_cast<std::size_t>(pick(0, c.n));
  c.t = static_cast<std::size_t>(pick(0, c.n));
  if (c.n > 1 && c.s == c.t && pick(0, 4) != 0)  // s == t in about 1 case in 10
    c.t = (c.s + 1 + static_cast<std::size_t>(pick(0, c.n - 1))) % static_cast<std::size_t>(c.n);
  c.k = pick<std::size_t>(0, max_k + 1);
  return c;
}

/// The property of the issue: Yen's first min(k, #paths) paths have the
/// lengths of the brute force's shortest ones, in nondecreasing order, each
/// valid and loopless, none twice.
template <class Graph>
void check_against_brute_force(const Random_case& c) {
  const Graph g = make_graph<Graph>(c.n, c.edges);
  RC_LOG() << c.n << " vertices, s = " << c.s << ", t = " << c.t << ", k = " << c.k << ", edges (u v w):";
  for (const auto& e : c.edges) RC_LOG() << " (" << e.u << " " << e.v << " " << e.w << ")";
  RC_LOG() << "\n";
  const auto got = yen(g, c.s, c.t, c.k);
  const auto all = brute_force(g, c.s, c.t);
  RC_TAG(all.empty() ? "no path" : c.k >= all.size() ? "k >= #paths" : "k < #paths");
  if (c.s == c.t) RC_TAG("s == t");
  const std::size_t expected = std::min(c.k, all.size());
  RC_ASSERT(got.size() == expected);
  std::vector<double> want;
  for (const auto& p : all) want.push_back(p.length);
  std::sort(want.begin(), want.end());
  want.resize(expected);
  std::vector<double> lengths;
  for (const auto& p : got) {
    RC_ASSERT(is_valid_path(g, p, c.s, c.t));
    lengths.push_back(p.length);
  }
  RC_ASSERT(std::is_sorted(lengths.begin(), lengths.end()));
  RC_ASSERT(lengths == want);
  for (std::size_t i = 0; i < got.size(); ++i)
    for (std::size_t j = i + 1; j < got.size(); ++j) RC_ASSERT(!same_path(got[i], got[j]));
}

RC_GTEST_PROP(YenKsp, DirectedMatchesBruteForce, ()) { check_against_brute_force<Directed>(random_case(20, 12)); }

RC_GTEST_PROP(YenKsp, BidirectionalMatchesBruteForce, ()) {
  check_against_brute_force<Bidirectional>(random_case(20, 12));
}

RC_GTEST_PROP(YenKsp, UndirectedMatchesBruteForce, ()) { check_against_brute_force<Undirected>(random_case(10, 12)); }

// Sparse graphs and a large k: every simple path, exactly once.
RC_GTEST_PROP(YenKsp, LargeKGivesEveryPath, ()) {
  Random_case c = random_case(10, 0, true);
  c.k = 100000;
  check_against_brute_force<Undirected>(c);
  check_against_brute_force<Directed>(c);
}

// Stopping after j paths reports exactly the first j paths of a full run,
// and two runs give the same sequence (the tie order is deterministic).
RC_GTEST_PROP(YenKsp, EarlyStopReportsAPrefixOfTheFullRun, ()) {
  const Random_case c = random_case(10, 12);
  const Undirected g = make_graph<Undirected>(c.n, c.edges);
  const auto full = yen(g, c.s, c.t, c.k), again = yen(g, c.s, c.t, c.k);
  RC_ASSERT(full.size() == again.size());
  for (std::size_t i = 0; i < full.size(); ++i) RC_ASSERT(same_path(full[i], again[i]));
  const std::size_t stop = *rc::gen::inRange<std::size_t>(0, full.size() + 1);
  std::vector<Weighted_path<Undirected>> seen;
  const std::size_t reported =
      for_each_k_shortest_path(g, c.s, c.t, c.k, get(boost::edge_weight, g), [&](const Weighted_path<Undirected>& p) {
        seen.push_back(p);
        return seen.size() == stop;
      });
  RC_ASSERT(reported == seen.size());
  RC_ASSERT(seen.size() == (stop == 0 ? full.size() : stop));
  for (std::size_t i = 0; i < seen.size(); ++i) RC_ASSERT(same_path(seen[i], full[i]));
}

// Wikipedia's example of Yen's algorithm: C D E F G H = 0..5.
const std::vector<Edge_spec> wikipedia = {{0, 1, 3}, {0, 2, 2}, {1, 3, 4}, {2, 1, 1}, {2, 3, 2},
                                          {2, 4, 3}, {3, 4, 2}, {3, 5, 1}, {4, 5, 2}};

TEST(YenKsp, WikipediaExampleThreeShortest) {
  const Directed g = make_graph<Directed>(6, wikipedia);
  const auto paths = yen(g, 0, 5, 3);
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(vertex_list(paths[0]), (std::vector<std::size_t>{0, 2, 3, 5}));  // C E F H
  EXPECT_EQ(paths[0].length, 5);
  EXPECT_EQ(vertex_list(paths[1]), (std::vector<std::size_t>{0, 2, 4, 5}));  // C E G H
  EXPECT_EQ(paths[1].length, 7);
  // Three paths of length 8; the candidates at hand are C-D-F-H, C-E-F-G-H
  // and C-E-D-F-H, taken by vertex sequence.
  EXPECT_EQ(vertex_list(paths[2]), (std::vector<std::size_t>{0, 1, 3, 5}));  // C D F H
  EXPECT_EQ(paths[2].length, 8);
}

TEST(YenKsp, WikipediaExampleAllSevenPaths) {
  const Directed g = make_graph<Directed>(6, wikipedia);
  const auto paths = yen(g, 0, 5, 10);
  std::vector<double> lengths;
  for (const auto& p : paths) lengths.push_back(p.length);
  EXPECT_EQ(lengths, (std::vector<double>{5, 7, 8, 8, 8, 11, 11}));
  EXPECT_EQ(vertex_list(paths[3]), (std::vector<std::size_t>{0, 2, 1, 3, 5}));     // C E D F H
  EXPECT_EQ(vertex_list(paths[4]), (std::vector<std::size_t>{0, 2, 3, 4, 5}));     // C E F G H
  // The same on the undirected graph has more paths, the shortest unchanged.
  const Undirected u = make_graph<Undirected>(6, wikipedia);
  const auto upaths = yen(u, 0, 5, 1);
  ASSERT_EQ(upaths.size(), 1u);
  EXPECT_EQ(upaths[0].length, 5);
}

TEST(YenKsp, TiesAreAllReportedOnceInADeterministicOrder) {
  // A 2 x 3 grid of unit edges, corner to corner: 3 shortest paths of 3
  // edges (monotone), then the longer ones.
  //   0 - 1 - 2
  //   |   |   |
  //   3 - 4 - 5
  const std::vector<Edge_spec> grid = {{0, 1, 1}, {1, 2, 1}, {3, 4, 1}, {4, 5, 1}, {0, 3, 1}, {1, 4, 1}, {2, 5, 1}};
  const Undirected g = make_graph<Undirected>(6, grid);
  const auto paths = yen(g, 0, 5, 100);
  ASSERT_EQ(paths.size(), brute_force(g, 0, 5).size());
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(paths[i].length, 3);
  EXPECT_GT(paths[3].length, 3);
  const auto again = yen(g, 0, 5, 100);
  for (std::size_t i = 0; i < paths.size(); ++i) EXPECT_TRUE(same_path(paths[i], again[i]));
  // After the first (Dijkstra's), the two other length-3 paths come by
  // vertex sequence.
  EXPECT_LT(vertex_list(paths[1]), vertex_list(paths[2]));
}

TEST(YenKsp, ParallelEdgesMakeDistinctPaths) {
  const Undirected g = make_graph<Undirected>(3, {{0, 1, 1}, {0, 1, 1}, {1, 2, 2}, {0, 1, 5}});
  const auto paths = yen(g, 0, 2, 10);
  ASSERT_EQ(paths.size(), 3u);
  for (const auto& p : paths) EXPECT_EQ(vertex_list(p), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(paths[0].length, 3);
  EXPECT_EQ(paths[1].length, 3);
  EXPECT_EQ(paths[2].length, 7);
  EXPECT_FALSE(paths[0].edges[0] == paths[1].edges[0]);
}

TEST(YenKsp, DisconnectedPairHasNoPath) {
  // 0 -> 1   2 -> 3, and 3 -> 0: t = 3 is reachable backwards only.
  const Directed g = make_graph<Directed>(4, {{0, 1, 1}, {2, 3, 1}, {3, 0, 1}});
  EXPECT_TRUE(yen(g, 0, 3, 5).empty());
  EXPECT_TRUE(yen(make_graph<Bidirectional>(4, {{0, 1, 1}, {2, 3, 1}, {3, 0, 1}}), 0, 3, 5).empty());
  EXPECT_TRUE(yen(make_graph<Undirected>(4, {{0, 1, 1}, {2, 3, 1}}), 0, 3, 5).empty());
  EXPECT_EQ(yen(g, 2, 1, 5).size(), 1u);  // 2 -> 3 -> 0 -> 1
}

TEST(YenKsp, KZeroReportsNothing) {
  const Directed g = make_graph<Directed>(6, wikipedia);
  EXPECT_TRUE(yen(g, 0, 5, 0).empty());
  EXPECT_TRUE(yen(g, 0, 0, 0).empty());
}

TEST(YenKsp, SourceEqualsTargetIsTheEmptyPath) {
  const Undirected g = make_graph<Undirected>(6, wikipedia);
  const auto paths = yen(g, 2, 2, 10);
  ASSERT_EQ(paths.size(), 1u);
  EXPECT_TRUE(paths[0].edges.empty());
  EXPECT_EQ(vertex_list(paths[0]), (std::vector<std::size_t>{2}));
  EXPECT_EQ(paths[0].length, 0);
}

TEST(YenKsp, EarlyStopByTheCallback) {
  const Directed g = make_graph<Directed>(6, wikipedia);
  int calls = 0;
  const std::size_t reported = for_each_k_shortest_path(g, 0, 5, 10, get(boost::edge_weight, g),
                                                        [&](const Weighted_path<Directed>&) { return ++calls == 2; });
  EXPECT_EQ(reported, 2u);
  EXPECT_EQ(calls, 2);
  // The shortest path that avoids E (2): C D F H, the third overall.
  const auto no_e = shortest_accepted_path(g, 0, 5, 10, get(boost::edge_weight, g), [](const Weighted_path<Directed>& p) {
    return std::find(p.vertices.begin(), p.vertices.end(), 2u) == p.vertices.end();
  });
  ASSERT_TRUE(no_e.has_value());
  EXPECT_EQ(vertex_list(*no_e), (std::vector<std::size_t>{0, 1, 3, 5}));
  // Among the first 2 paths none avoids E.
  EXPECT_FALSE(shortest_accepted_path(g, 0, 5, 2, get(boost::edge_weight, g), [](const Weighted_path<Directed>& p) {
                 return std::find(p.vertices.begin(), p.vertices.end(), 2u) == p.vertices.end();
               }).has_value());
}

TEST(YenKsp, NegativeWeightThrows) {
  const Undirected g = make_graph<Undirected>(3, {{0, 1, 1}, {1, 2, -1}});
  EXPECT_THROW(yen(g, 0, 2, 3), boost::negative_edge);
}

}  // namespace
}  // namespace hexcmap
