// Example 02: the singularity structure (§3.1) of a column around a
// valence-5 edge.  Expected: one interior I5 curve along the axis, 5
// vertical B1 curves at the sector corners, 5 B1 curves on each rim, and
// 2*5 + 2 singular nodes.  Exits non-zero when a count differs.
#include <cstdio>

#include "hexcmap/cmap/build.h"
#include "hexcmap/singularity/singularity.h"
#include "hexcmap/generate/generators.h"

int main() {
  using namespace hexcmap;
  const int n = 5, s = 2, layers = 4;
  Hex_mesh mesh = generate::singular_column(n, s, layers);
  Hex_map map;
  build_hex_map(mesh, map);
  const Singularity_structure st = extract_singularity(map);

  std::printf("irregular edges:");
  for (const auto& [key, count] : st.histogram) std::printf(" %s %zu", key.c_str(), count);
  std::printf("\ncurves: %zu open, %zu closed; nodes %zu\n", st.open_curves, st.closed_curves,
              st.singular_nodes);
  for (auto [e, end] = boost::edges(st.graph); e != end; ++e) {
    const Singular_curve& c = st.graph[*e];
    if (!c.type.boundary)
      std::printf("axis: %s, %zu edges, vertex %u -> %u\n", valence_key(c.type).c_str(),
                  c.darts.size(), c.vertices.front(), c.vertices.back());
  }
  const bool ok = st.histogram.at("I5") == layers && st.histogram.at("B1") == n * layers + 4 * n * s &&
                  st.open_curves == 3 * n + 1 && st.closed_curves == 0 &&
                  st.singular_nodes == 2 * n + 2;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
