// Properties of the Hausdorff measure on generated meshes: it does not
// depend on how the meshes are labelled, its halves swap with the meshes,
// it is unchanged by a rigid motion of both, and it is at least the
// distance of every boundary vertex and quad centroid (what the measure
// sampled before its fine grid) to the other boundary.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"

namespace hexcmap {
namespace {

/// A grid whose boundary vertices are pushed in or out by up to a third of
/// an edge, each by its own random amount and direction.
Hex_mesh bumpy_grid(int nx, int ny, int nz, std::mt19937_64& rng) {
  Hex_mesh m = generate::grid(nx, ny, nz);
  std::uniform_real_distribution<double> d(-1.0 / 3, 1.0 / 3);
  for (auto& p : m.points) {
    const bool boundary = p[0] == 0 || p[0] == nx || p[1] == 0 || p[1] == ny || p[2] == 0 || p[2] == nz;
    if (boundary)
      for (auto& x : p) x += d(rng);
  }
  return m;
}

RC_GTEST_PROP(GeometryProperties, HausdorffIgnoresLabelsSwapsHalvesAndBoundsTheOldSamples, ()) {
  const int nx = *rc::gen::inRange(1, 4), ny = *rc::gen::inRange(1, 4), nz = *rc::gen::inRange(1, 4);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  Hex_mesh a = bumpy_grid(nx, ny, nz, rng), b = bumpy_grid(nx, ny, nz, rng);
  const Boundary_surface sa(a), sb(b);
  const Hausdorff_halves ab = hausdorff_halves(sa, sb), ba = hausdorff_halves(sb, sa);
  RC_ASSERT(std::abs(ab.a_to_b - ba.b_to_a) < 1e-12);
  RC_ASSERT(std::abs(ab.b_to_a - ba.a_to_b) < 1e-12);
  RC_ASSERT(ab.max() >= hausdorff_halves(sa, sb, 1).max() - 1e-12);  // the old samples: the grid of 1 step
  // Relabelled (vertex ids permuted, hexes shuffled) and moved rigidly
  // together: the same distance.
  Hex_mesh a2 = a, b2 = b;
  const std::uint64_t seed = *rc::gen::arbitrary<std::uint64_t>();
  std::mt19937_64 ra(seed), rb(seed);
  generate::random_rigid_transform(a2, ra);
  generate::random_rigid_transform(b2, rb);
  std::mt19937_64 la(seed + 1), lb(seed + 2);
  generate::random_relabeling(a2, la);
  generate::random_relabeling(b2, lb);
  const double moved = hausdorff_halves(Boundary_surface(a2), Boundary_surface(b2)).max();
  RC_ASSERT(std::abs(moved - ab.max()) < 1e-9 * std::max(1.0, ab.max()));
}

}  // namespace
}  // namespace hexcmap
