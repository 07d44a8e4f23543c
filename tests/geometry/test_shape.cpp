#include <gtest/gtest.h>

#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/geometry/smooth.h"

namespace hexcmap {
namespace {

/// A grid with its interior vertices shaken by up to `amount` of an edge
/// (no hex inverted) and the centres of its faces slid along them.
Hex_mesh shaken_grid(int n, double amount, std::uint64_t seed) {
  Hex_mesh m = generate::grid(n, n, n);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> d(-amount, amount);
  for (auto& p : m.points) {
    const int at_boundary = (p[0] == 0 || p[0] == n) + (p[1] == 0 || p[1] == n) + (p[2] == 0 || p[2] == n);
    for (int k = 0; k < 3; ++k) {
      const bool on_face = p[k] == 0 || p[k] == n;
      if (at_boundary == 0 || (at_boundary == 1 && !on_face)) p[k] += d(rng);
    }
  }
  return m;
}

TEST(Shape, RaisesTheMeanOfAShakenGridAndKeepsItsBoundary) {
  const Hex_mesh reference = generate::grid(4, 4, 4);
  Hex_mesh m = shaken_grid(4, 0.3, 1);
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const Quality_summary before = summarize_quality(m);
  ASSERT_EQ(before.inverted, 0u);
  const Shape_report r = optimize_shape(m, surface, curves, features.role);
  EXPECT_TRUE(r.ran);
  EXPECT_EQ(r.before.min, before.min);
  EXPECT_GE(r.after.min, before.min);
  EXPECT_GT(r.after.mean, before.mean + 0.05);
  EXPECT_GT(r.after.mean, 0.99);  // the grid is the optimum
  for (std::uint32_t v = 0; v < m.points.size(); ++v) {
    if (features.role[v] == Vertex_role::corner) {
      EXPECT_EQ(m.points[v], reference.points[v]);
    }
    if (features.role[v] != Vertex_role::interior) {
      EXPECT_NEAR(surface.distance(m.points[v]), 0.0, 1e-9);
    }
  }
  EXPECT_NEAR(hausdorff_ratio(m, reference), 0.0, 1e-6);
}

TEST(Shape, LeavesAMeshWithAnInvertedHexAsItIs) {
  const Hex_mesh reference = generate::grid(3, 3, 3);
  Hex_mesh m = reference;
  m.points[(1 * 4 + 1) * 4 + 1] = {2.6, 2.5, 2.4};  // an interior vertex pushed through
  ASSERT_GT(summarize_quality(m).inverted, 0u);
  const Hex_mesh tangled = m;
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const Shape_report r = optimize_shape(m, surface, curves, features.role);
  EXPECT_FALSE(r.ran);
  EXPECT_EQ(m.points, tangled.points);
}

// Mean mode: the mean rises and no hex falls below the minimum at the
// start; the lexicographic rule would raise the minimum first.
TEST(Smooth, MeanModeRaisesTheMeanAndHoldsTheMinimum) {
  const Hex_mesh reference = generate::grid(4, 4, 4);
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    Hex_mesh m = shaken_grid(4, 0.3, seed);
    Smoothing_options o;
    o.hold_minimum = true;
    const Smoothing_report r = smooth(m, surface, curves, features.role, o);
    EXPECT_EQ(r.after.inverted, 0u) << seed;
    EXPECT_GE(r.after.min, r.before.min) << seed;
    EXPECT_GT(r.after.mean, r.before.mean + 0.05) << seed;
    EXPECT_GT(r.moves, 0u) << seed;
  }
}

}  // namespace
}  // namespace hexcmap
