#include <gtest/gtest.h>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/smooth.h"

namespace hexcmap {
namespace {

TEST(Smooth, PullsATangledVertexBackAndKeepsTheBoundary) {
  const Hex_mesh reference = generate::grid(4, 4, 4);
  Hex_mesh m = reference;
  // Interior vertex (2,2,2) pushed through its neighbours: hexes invert.
  const std::uint32_t v = (2 * 5 + 2) * 5 + 2;
  m.points[v] = {2.2, 2.1, 3.6};
  // A boundary vertex moved off the surface, and one fixed vertex.
  const std::uint32_t b = (0 * 5 + 2) * 5 + 2;  // (2,2,0) on the bottom face
  m.points[b] = {2.3, 2.0, 0.0};
  // A vertex of a box edge moved off it: it slides back onto the edge.
  const std::uint32_t c = 2;  // (2,0,0)
  m.points[c] = {2.3, 0.2, -0.1};
  const Boundary_features features = detect_features(reference);
  ASSERT_EQ(features.role[0], Vertex_role::corner);
  ASSERT_EQ(features.role[c], Vertex_role::curve);
  ASSERT_EQ(features.role[b], Vertex_role::surface);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const Smoothing_report r = smooth(m, surface, curves, features.role);
  EXPECT_GT(r.before.inverted, 0u);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.after.min, r.before.min);
  EXPECT_GT(r.after.min, 0.5);
  EXPECT_EQ(m.points[0], reference.points[0]);               // a corner
  EXPECT_NEAR(m.points[c][1], 0.0, 1e-12);                   // on its edge
  EXPECT_NEAR(m.points[c][2], 0.0, 1e-12);
  EXPECT_NEAR(surface.distance(m.points[b]), 0.0, 1e-12);    // on the surface
  EXPECT_NEAR(m.points[b][2], 0.0, 1e-12);
  EXPECT_NEAR(hausdorff_ratio(m, reference), 0.0, 1e-9);     // same box
}

TEST(Smooth, NeverMakesAGoodMeshWorse) {
  Hex_mesh m = generate::singular_column(5, 2, 3);
  const Hex_mesh reference = m;
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const Smoothing_report r = smooth(m, surface, curves, features.role);
  EXPECT_GE(r.after.min, r.before.min - 1e-9);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_LT(hausdorff_ratio(m, reference), 0.02);
}

}  // namespace
}  // namespace hexcmap
