#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"

namespace hexcmap {
namespace {

TEST(BoundarySurface, GridBoundary) {
  const Hex_mesh g = generate::grid(2, 3, 4);
  EXPECT_EQ(boundary_quads(g).size(), 2u * (2 * 3 + 3 * 4 + 2 * 4));
  const Boundary_surface s(g);
  EXPECT_NEAR(s.diagonal(), std::sqrt(4.0 + 9.0 + 16.0), 1e-12);
  // A point inside projects to the nearest box face; one outside to the box.
  const Point3 c = s.closest_point({1.0, 1.5, 0.25});
  EXPECT_NEAR(c[2], 0.0, 1e-12);
  EXPECT_NEAR(s.distance({1.0, 1.5, -2.0}), 2.0, 1e-12);
  EXPECT_NEAR(s.distance({3.0, 1.5, 2.0}), 1.0, 1e-12);
}

TEST(BoundarySurface, HausdorffRatio) {
  Hex_mesh a = generate::grid(3, 3, 3);
  EXPECT_DOUBLE_EQ(hausdorff_ratio(a, a), 0.0);
  // The same box meshed differently has the same boundary.
  EXPECT_NEAR(hausdorff_ratio(generate::grid(1, 1, 1), [] {
                Hex_mesh g = generate::grid(2, 2, 2);
                for (auto& p : g.points)
                  for (auto& x : p) x /= 2;
                return g;
              }()),
              0.0, 1e-12);
  // Moving one boundary vertex out by 0.3 moves the boundary by 0.3.
  Hex_mesh b = a;
  b.points[0] = {-0.3, 0, 0};  // corner (0,0,0) pushed out along -x
  EXPECT_NEAR(hausdorff_ratio(b, a), 0.3 / std::sqrt(27.0), 1e-12);
  // The distance (not the bounding box) is invariant under a rigid motion of both.
  std::mt19937_64 rng(2);
  Hex_mesh a2 = a, b2 = b;
  std::mt19937_64 rng2(2);
  generate::random_rigid_transform(a2, rng);
  generate::random_rigid_transform(b2, rng2);
  EXPECT_NEAR(hausdorff_ratio(b2, a2) * Boundary_surface(a2).diagonal(), 0.3, 1e-9);
}

TEST(BoundarySurface, HausdorffSamplesBetweenVerticesAndCentroids) {
  // b: the box [0,2]x[0,1]x[0,1] as two hexes; a: the same with the two top
  // vertices at x = 1 raised to a ridge at z = 1.5.  b's edge (1, y, 1) lies
  // 1/sqrt(5) below a's roof, farther than any of b's vertices or quad
  // centroids (its top centroids lie 0.5/sqrt(5) below it).
  const Hex_mesh b = generate::grid(2, 1, 1);
  Hex_mesh a = b;
  for (auto& p : a.points)
    if (p[0] == 1 && p[2] == 1) p[2] = 1.5;
  const Boundary_surface sa(a), sb(b);
  const Hausdorff_halves h = hausdorff_halves(sa, sb);
  EXPECT_NEAR(h.b_to_a, 1 / std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(h.farthest_of_b[0], 1.0, 1e-9);
  EXPECT_NEAR(h.farthest_of_b[2], 1.0, 1e-9);
  EXPECT_NEAR(h.a_to_b, 0.5, 1e-9);  // the ridge
  // What vertices and centroids alone see (samples(): the grid of 1 step).
  double old = 0;
  for (const Point3& p : sb.samples()) old = std::max(old, sa.distance(p));
  EXPECT_DOUBLE_EQ(hausdorff_halves(sa, sb, 1).b_to_a, old);
  EXPECT_LT(old, h.b_to_a - 0.1);
  // The coarser grid of the geometry step's comparisons holds the midpoint too.
  EXPECT_NEAR(hausdorff_halves(sa, sb, Hausdorff_steps::search).b_to_a, 1 / std::sqrt(5.0), 1e-9);
  EXPECT_EQ(sb.fine_samples(2).size(), boundary_quads(b).size() * 4 * 6);
}

TEST(BoundarySurface, TrianglesBothSurfacesHoldAreNotSampled) {
  // A high-valence column: before, every sample near its axis visited every
  // cap triangle (a valence-2000 column took 100 s); shared triangles are at
  // distance 0 and are skipped, and the measure is unchanged.
  const Hex_mesh m = generate::singular_column(40, 2, 3);
  Hex_mesh moved = m;
  moved.points[0][2] += 0.05;
  const Boundary_surface a(m), b(m), c(moved);
  EXPECT_TRUE(a.fine_samples(8, &b).empty());
  EXPECT_EQ(hausdorff_halves(a, b).max(), 0.0);
  const std::vector<Point3> changed = c.fine_samples(8, &a), all = c.fine_samples(8);
  EXPECT_GT(changed.size(), 0u);
  EXPECT_LT(changed.size() * 10, all.size());
  double brute = 0;  // the measure over every sample of both surfaces
  for (const Point3& p : all) brute = std::max(brute, a.distance(p));
  for (const Point3& p : a.fine_samples(8)) brute = std::max(brute, c.distance(p));
  EXPECT_GT(brute, 0.0);
  EXPECT_EQ(hausdorff_halves(c, a).max(), brute);
}

TEST(BoundarySurface, HausdorffHalvesAreTheSerialMeasure) {
  // hausdorff_halves chains each query from the previous closest point and
  // splits the samples over threads; it must give exactly what one plain
  // query per sample, in order, gives: both maxima and the first farthest
  // sample of b.  6 x 5 x 4 grids: 148 quads, 26 640 samples at 8 steps,
  // more than one chunk.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> push(-0.3, 0.3);
  Hex_mesh a = generate::grid(6, 5, 4), b = generate::grid(6, 5, 4);
  for (auto& p : b.points)
    for (auto& x : p) x += push(rng);
  const Boundary_surface sa(a), sb(b);
  for (const int steps : {1, 4, 8}) {
    double a_to_b = 0, b_to_a = 0;
    Point3 farthest{};
    for (const Point3& p : sa.fine_samples(steps)) a_to_b = std::max(a_to_b, sb.distance(p));
    for (const Point3& p : sb.fine_samples(steps))
      if (const double d = sa.distance(p); d > b_to_a) b_to_a = d, farthest = p;
    const Hausdorff_halves h = hausdorff_halves(sa, sb, steps);
    EXPECT_EQ(h.a_to_b, a_to_b) << steps;
    EXPECT_EQ(h.b_to_a, b_to_a) << steps;
    EXPECT_EQ(h.farthest_of_b, farthest) << steps;
    EXPECT_GT(h.max(), 0.05) << steps;
  }
}

}  // namespace
}  // namespace hexcmap
