// Properties on generated meshes of the Hausdorff measure (it does not
// depend on how the meshes are labelled, its halves swap with the meshes,
// it is unchanged by a rigid motion of both, and it is at least the
// distance of every boundary vertex and quad centroid, what the measure
// sampled before its fine grid, to the other boundary) and of the shape
// optimization (geometry/shape.h).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/quality/scaled_jacobian.h"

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

// On grids, singular columns and pillowed grids, moved rigidly and
// relabelled, with their interiors shaken: the shape optimization never
// lowers the minimum nor inverts a hex, keeps the corners where they are
// and the boundary on the reference, and leaves the hexes' vertex ids.
RC_GTEST_PROP(GeometryProperties, ShapeOptimizationNeverLowersTheMinimumAndKeepsTheBoundary, ()) {
  const int kind = *rc::gen::inRange(0, 3);
  Hex_mesh reference;
  if (kind == 0) {
    reference = generate::grid(*rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4), *rc::gen::inRange(1, 4));
  } else if (kind == 1) {
    reference = generate::singular_column(*rc::gen::element(3, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 3));
  } else {
    reference = generate::grid(4, 4, 3);
    RC_PRE(generate::pillow_box(reference, {1, 1, 1}, {3, 3, 2}));
  }
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(reference, rng);
  generate::random_relabeling(reference, rng);
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const std::vector<Vertex_role>& role = features.role;  // a curve vertex has a feature edge: curves is not empty
  Hex_mesh m = reference;
  std::vector<char> inner(m.points.size(), 0);
  for (std::size_t v = 0; v < inner.size(); ++v) inner[v] = role[v] == Vertex_role::interior;
  generate::shake_vertices(m, inner, *rc::gen::element(0.1, 0.3, 0.45), rng);
  const Quality_summary before = summarize_quality(m);
  RC_PRE(before.inverted == 0u);
  const Hex_mesh start = m;
  const Shape_report r = optimize_shape(m, surface, curves, role);
  RC_ASSERT(r.ran);
  RC_ASSERT(r.after.inverted == 0u);
  RC_ASSERT(r.after.min >= before.min);
  RC_ASSERT(std::abs(summarize_quality(m).min - r.after.min) < 1e-12);
  RC_ASSERT(m.hexes == start.hexes);
  const double scale = surface.diagonal();
  for (std::uint32_t v = 0; v < m.points.size(); ++v) {
    if (role[v] == Vertex_role::corner) RC_ASSERT(m.points[v] == start.points[v]);
    if (role[v] != Vertex_role::interior) RC_ASSERT(surface.distance(m.points[v]) <= 1e-9 * scale);
  }
}

}  // namespace
}  // namespace hexcmap
