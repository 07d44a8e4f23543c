// Example 03: the base-complex (§3.2) of a column around a valence-6 edge.
// The 6 separation surfaces of the axis split the column into 6 blocks;
// B is a second 3-map with one hexahedron per block, and each B dart leads
// to its hex-mesh darts.  Exits non-zero when a count or invariant differs.
#include <cstdio>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/generate/generators.h"

int main() {
  using namespace hexcmap;
  const int n = 6;
  Hex_mesh mesh = generate::singular_column(n, 2, 4);
  Hex_map h;
  build_hex_map(mesh, h);
  const Singularity_structure s = extract_singularity(h);
  Base_complex bc;
  extract_base_complex(h, s, bc);
  const Base_complex_report r = check_base_complex(bc, h, s);

  std::printf("components %zu, blocks %zu: %zu nodes, %zu edges (%zu singular), %zu faces, chi %lld\n",
              bc.components, bc.blocks.size(), bc.nodes, bc.edges, bc.singular_edges, bc.faces,
              static_cast<long long>(bc.euler));
  for (std::size_t b = 0; b < bc.blocks.size(); ++b)
    std::printf("block %zu: %d x %d x %d hexes\n", b, bc.blocks[b].size[0], bc.blocks[b].size[1],
                bc.blocks[b].size[2]);
  // The B-edge along the axis: its chain of hex edges, found from a B dart.
  std::size_t axis_edges = 0;
  for (auto d = bc.map.lcc.darts().begin(); d != bc.map.lcc.darts().end(); ++d) {
    const auto chain = edge_chain(bc, h, d);
    if (edge_valence(h.lcc, chain.front()).valence == n && !edge_valence(h.lcc, chain.front()).boundary)
      axis_edges = chain.size();
  }
  std::printf("axis B-edge: %zu hex edges of valence %d\ninvariants: %s\n", axis_edges, n,
              r.ok() ? "hold" : r.failed.c_str());
  const bool ok = r.ok() && bc.components == n && bc.blocks.size() == n && bc.nodes == 2 + 4 * n &&
                  bc.edges == 8 * n + 1 && bc.faces == 5 * n && bc.euler == 1 && axis_edges == 4;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
