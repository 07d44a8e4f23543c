// The Hausdorff ratio between two meshes' boundaries as hexcmap measures it
// (hausdorff_halves on a barycentric grid of Hausdorff_steps::measure per
// triangle edge) and on a finer grid, to check that the measure has
// converged; and the old measure (vertices and quad centroids only: the
// grid of 1 step).
//
//   bench_hausdorff MESH REFERENCE [STEPS]      (STEPS of the finer grid, default 16)
#include <cstdio>
#include <string>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/io/io.h"

int main(int argc, char** argv) {
  using namespace hexcmap;
  if (argc < 3) return std::fprintf(stderr, "usage: bench_hausdorff MESH REFERENCE [STEPS]\n"), 2;
  try {
    const Hex_mesh mesh = io::read_mesh(argv[1]), ref = io::read_mesh(argv[2]);
    const int steps = argc > 3 ? std::stoi(argv[3]) : 16;
    if (steps < 1) return std::fprintf(stderr, "bench_hausdorff: STEPS must be at least 1, not %d\n", steps), 2;
    const Boundary_surface a(mesh), b(ref);
    const double diag = b.diagonal();
    const Hausdorff_halves h = hausdorff_halves(a, b);
    const double fine = hausdorff_halves(a, b, steps).max(), old = hausdorff_halves(a, b, 1).max();
    std::printf("%s: %.4f (mesh->ref %.4f, ref->mesh %.4f); %d steps %.4f; vertices and centroids only %.4f\n", argv[1],
                h.max() / diag, h.a_to_b / diag, h.b_to_a / diag, steps, fine / diag, old / diag);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_hausdorff: %s\n", e.what());
    return 1;
  }
  return 0;
}
