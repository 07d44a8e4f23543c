// Example 01: a hex mesh as a CGAL 3-map.
// Builds a 3x2x2 grid, checks every validity clause, reads each hex back
// through its local frame, and counts the cells.  Exits non-zero on failure.
#include <cstdio>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/generate/generators.h"

int main() {
  using namespace hexcmap;
  Hex_mesh mesh = generate::grid(3, 2, 2);
  Hex_map map;
  build_hex_map(mesh, map);

  Cell_counts cells;
  const Validity_report validity = check_validity(map, &cells);
  std::printf("map: %s\n", validity.to_string().c_str());

  // The frame dart of hex h gives its 8 corners in file order.
  int frame_errors = 0;
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    frame_errors += hex_corners(map.lcc, map.hex_darts[h]) != mesh.hexes[h];

  std::printf("darts %zu, V %zu, E %zu, F %zu, C %zu, boundary quads %zu, Euler %lld\n",
              map.lcc.number_of_darts(), cells.vertices, cells.edges, cells.faces, cells.hexes,
              cells.boundary_faces, static_cast<long long>(cells.euler()));
  const bool ok = validity.ok() && frame_errors == 0 && map.lcc.number_of_darts() == 24 * 12 &&
                  cells.vertices == 36 && cells.edges == 3 * 3 * 3 + 4 * 2 * 3 + 4 * 3 * 2 &&
                  cells.faces == 4 * 2 * 2 + 3 * 3 * 2 + 3 * 2 * 3 && cells.euler() == 1 &&
                  cells.boundary_faces == 2 * (3 * 2 + 2 * 2 + 3 * 2);
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
