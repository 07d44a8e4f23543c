#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hexcmap
