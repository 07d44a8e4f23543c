// The Hausdorff ratio between two meshes' boundaries as hexcmap measures it
// (hausdorff_halves: a barycentric grid of Boundary_surface::hausdorff_steps
// per triangle edge) and on a finer grid, to check that the measure has
// converged; and the old measure (vertices and quad centroids only).
//
//   bench_hausdorff MESH REFERENCE [STEPS]      (STEPS of the finer grid, default 16)
#include <algorithm>
#include <cstdio>
#include <string>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/io/io.h"

namespace {
using namespace hexcmap;
double half(const std::vector<Point3>& samples, const Boundary_surface& b) {
  double worst = 0;
  for (const Point3& p : samples) worst = std::max(worst, b.distance(p));
  return worst;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return std::fprintf(stderr, "usage: bench_hausdorff MESH REFERENCE [STEPS]\n"), 2;
  try {
    const Hex_mesh mesh = io::read_mesh(argv[1]), ref = io::read_mesh(argv[2]);
    const int steps = argc > 3 ? std::stoi(argv[3]) : 16;
    const Boundary_surface a(mesh), b(ref);
    const double diag = b.diagonal();
    const Hausdorff_halves h = hausdorff_halves(a, b);
    const double fine_ab = half(a.fine_samples(steps), b), fine_ba = half(b.fine_samples(steps), a);
    const double old_ab = half(a.samples(), b), old_ba = half(b.samples(), a);
    std::printf("%s: %.4f (mesh->ref %.4f, ref->mesh %.4f); %d steps %.4f; vertices and centroids only %.4f\n", argv[1],
                h.max() / diag, h.a_to_b / diag, h.b_to_a / diag, steps, std::max(fine_ab, fine_ba) / diag,
                std::max(old_ab, old_ba) / diag);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_hausdorff: %s\n", e.what());
    return 1;
  }
  return 0;
}
