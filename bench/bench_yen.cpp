// Benchmark of Yen's k shortest loopless paths (graph/yen_ksp.h) on a
// mesh-sized graph: the edge graph of a hex mesh (vertices = mesh points,
// edges = hex edges without duplicates, weight = edge length times
// 1 + p r, r in [-1, 1] a deterministic hash of the edge).
//
//   bench_yen [--grid N] [--perturbation P] [--k K] [MESH]
//
// Default: the edge graph of generate::grid(32, 32, 32) (35 937 vertices,
// 104 544 edges), P = 0.01, K = 10; with MESH, that mesh's edge graph
// instead.  Reports, each the best of 3 runs: one Dijkstra over the whole
// graph (for scale), K paths between two far corners (the points nearest the
// bounding box's min and max corners), and K paths between each of 5 random
// pairs (fixed seed).  The bar (issue 20): K = 10 on a 100k-edge
// graph in at most 50 ms.  Run it from an optimized build.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <unordered_set>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "bench_support.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/graph/yen_ksp.h"
#include "hexcmap/io/io.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {

using Edge_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;

/// A deterministic value in [-1, 1] for an edge key (splitmix64).
double edge_noise(std::uint64_t key) {
  key += 0x9e3779b97f4a7c15ULL;
  key = (key ^ (key >> 30)) * 0xbf58476d1ce4e5b9ULL;
  key = (key ^ (key >> 27)) * 0x94d049bb133111ebULL;
  key ^= key >> 31;
  return static_cast<double>(key >> 11) / static_cast<double>(1ULL << 53) * 2 - 1;
}

Edge_graph edge_graph(const Hex_mesh& mesh, double perturbation) {
  Edge_graph g(mesh.points.size());
  std::unordered_set<std::uint64_t> seen;
  seen.reserve(mesh.hexes.size() * 4);
  for (const auto& h : mesh.hexes)
    for (const auto& [i, j] : hex_edges) {
      const std::uint32_t a = h[static_cast<std::size_t>(i)], b = h[static_cast<std::size_t>(j)];
      if (!seen.insert(edge_key(a, b)).second) continue;
      const Point3 &p = mesh.points[a], &q = mesh.points[b];
      const double length = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      add_edge(a, b, length * (1 + perturbation * edge_noise(edge_key(a, b))), g);
    }
  return g;
}

/// The point nearest to c.
std::size_t nearest(const Hex_mesh& mesh, const Point3& c) {
  std::size_t best = 0;
  double d = 1e300;
  for (std::size_t i = 0; i < mesh.points.size(); ++i) {
    const Point3& p = mesh.points[i];
    const double e = std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
    if (e < d) d = e, best = i;
  }
  return best;
}

struct Query_result {
  double seconds = 0;
  std::size_t paths = 0, edges_first = 0;
  double first = 0, last = 0;
};

Query_result time_query(const Edge_graph& g, std::size_t s, std::size_t t, std::size_t k) {
  Query_result r;
  r.seconds = best_of(3, [&] {
    std::vector<Weighted_path<Edge_graph>> paths;
    yen_k_shortest_paths(g, s, t, k, get(boost::edge_weight, g), std::back_inserter(paths));
    r.paths = paths.size();
    if (!paths.empty()) {
      r.first = paths.front().length;
      r.last = paths.back().length;
      r.edges_first = paths.front().edges.size();
    }
  });
  return r;
}

void print(const char* what, std::size_t s, std::size_t t, const Query_result& r) {
  std::printf("  %-14s %7zu -> %-7zu %2zu paths, %3zu edges, length %.4f .. %.4f: %8.2f ms\n", what, s, t, r.paths,
              r.edges_first, r.first, r.last, r.seconds * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 32;
  double perturbation = 0.01;
  std::size_t k = 10;
  std::string mesh_path;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--grid") && i + 1 < argc) n = std::stoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--perturbation") && i + 1 < argc) perturbation = std::stod(argv[++i]);
    else if (!std::strcmp(argv[i], "--k") && i + 1 < argc) k = std::stoul(argv[++i]);
    else if (argv[i][0] != '-') mesh_path = argv[i];
    else return std::fprintf(stderr, "usage: bench_yen [--grid N] [--perturbation P] [--k K] [MESH]\n"), 2;
  }
  try {
    const Hex_mesh mesh = mesh_path.empty() ? generate::grid(n, n, n) : io::read_mesh(mesh_path);
    const Edge_graph g = edge_graph(mesh, perturbation);
    const std::string name = mesh_path.empty() ? "grid " + std::to_string(n) + "^3" : mesh_path;
    std::printf("%s: edge graph of %zu vertices, %zu edges; weight = length x (1 + %.3g r), k = %zu\n", name.c_str(),
                num_vertices(g), num_edges(g), perturbation, k);

    std::vector<double> dist(num_vertices(g));
    const double dijkstra = best_of(3, [&] {
      boost::dijkstra_shortest_paths(g, std::size_t{0}, boost::distance_map(dist.data()));
    });
    std::printf("  one Dijkstra over the whole graph: %.2f ms\n", dijkstra * 1e3);

    Point3 lo = mesh.points[0], hi = mesh.points[0];
    for (const auto& p : mesh.points)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    const std::size_t a = nearest(mesh, lo), b = nearest(mesh, hi);
    double worst = 0;
    const Query_result corners = time_query(g, a, b, k);
    print("far corners", a, b, corners);
    worst = std::max(worst, corners.seconds);

    std::mt19937_64 rng(20);
    std::uniform_int_distribution<std::size_t> pick(0, num_vertices(g) - 1);
    for (int i = 0; i < 5; ++i) {
      const std::size_t s = pick(rng), t = pick(rng);
      const Query_result r = time_query(g, s, t, k);
      print("random pair", s, t, r);
      worst = std::max(worst, r.seconds);
    }
    std::printf("  slowest query: %.2f ms (bar: 50 ms for k = 10 on 100k edges)\n", worst * 1e3);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_yen: %s\n", e.what());
    return 1;
  }
  return 0;
}
