#include <gtest/gtest.h>

#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/features.h"

namespace hexcmap {
namespace {

std::size_t count(const Boundary_features& f, Vertex_role r) {
  return static_cast<std::size_t>(std::count(f.role.begin(), f.role.end(), r));
}

TEST(Features, BoxHasEightCornersAndTwelveCreases) {
  const Hex_mesh m = generate::grid(4, 3, 2);
  const Boundary_features f = detect_features(m);
  EXPECT_EQ(f.corners, 8u);
  EXPECT_EQ(f.curve_vertices, 4u * (3 + 2 + 1));      // inner vertices of the 12 box edges
  EXPECT_EQ(f.edges.size(), 4u * (4 + 3 + 2));
  EXPECT_EQ(count(f, Vertex_role::interior), 3u * 2 * 1);
  EXPECT_EQ(count(f, Vertex_role::corner), 8u);
}

TEST(Features, SameUnderRigidMotionsAndIndependentOfFineSurfaceCurvature) {
  Hex_mesh m = generate::grid(3, 3, 3);
  std::mt19937_64 rng(7);
  generate::random_rigid_transform(m, rng);
  const Boundary_features f = detect_features(m);
  EXPECT_EQ(f.corners, 8u);
  EXPECT_EQ(f.curve_vertices, 24u);
  // A gentle bend of the top face (5 degrees between quads) is no feature.
  Hex_mesh b = generate::grid(6, 1, 1);
  for (auto& p : b.points) p[2] += 0.04 * (p[0] - 3) * (p[0] - 3);
  EXPECT_EQ(detect_features(b).corners, 8u);
  EXPECT_EQ(detect_features(b).edges.size(), 4u * (6 + 1 + 1));
}

TEST(Features, ProjectsOntoTheNearestCrease) {
  const Hex_mesh m = generate::grid(2, 2, 2);
  const Boundary_features f = detect_features(m);
  const Feature_curves curves(m, f);
  ASSERT_FALSE(curves.empty());
  const Point3 p = curves.closest_point({1.2, -0.3, 0.1});
  EXPECT_NEAR(p[0], 1.2, 1e-12);
  EXPECT_NEAR(p[1], 0.0, 1e-12);
  EXPECT_NEAR(p[2], 0.0, 1e-12);
}

TEST(Features, ColumnRimCornersAreCorners) {
  // A valence-5 column: its boundary singular curves are creases by valence.
  const Hex_mesh m = generate::singular_column(5, 1, 2);
  const Boundary_features f = detect_features(m);
  EXPECT_GE(f.corners, 10u);  // the 5 sector corners on each rim
  EXPECT_GT(f.edges.size(), 0u);
}

}  // namespace
}  // namespace hexcmap
