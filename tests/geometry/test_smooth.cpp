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

// The reference has a bump (the centre of its top face raised by 0.25); the
// mesh is the flat grid, which leaves the bump's tip uncovered.  Coverage
// repair lifts the centre vertex onto the tip; with a quality bound that
// no move can meet it moves nothing.
TEST(CoverReference, LiftsAVertexOntoAnUncoveredTipUnlessQualityForbids) {
  const Hex_mesh flat = generate::grid(4, 4, 4);
  Hex_mesh reference = flat;
  const std::uint32_t centre = (4 * 5 + 2) * 5 + 2;  // (2,2,4)
  reference.points[centre][2] = 4.25;
  const Boundary_features features = detect_features(reference);
  ASSERT_EQ(features.role[centre], Vertex_role::surface);
  const Boundary_surface surface(reference);
  const double tolerance = 0.01 * surface.diagonal();
  ASSERT_GT(hausdorff_ratio(flat, surface) * surface.diagonal(), tolerance);

  Hex_mesh refused = flat;
  EXPECT_EQ(cover_reference(refused, surface, features.role, tolerance, 1.0), 0u);
  EXPECT_EQ(refused.points, flat.points);

  Hex_mesh m = flat;
  EXPECT_GE(cover_reference(m, surface, features.role, tolerance, 0.25), 1u);
  EXPECT_LE(hausdorff_ratio(m, surface) * surface.diagonal(), tolerance);
  EXPECT_NEAR(m.points[centre][2], 4.25, 1e-9);
  const Quality_summary q = summarize_quality(m);
  EXPECT_EQ(q.inverted, 0u);
  EXPECT_GE(q.min, 0.25);
}

}  // namespace
}  // namespace hexcmap
