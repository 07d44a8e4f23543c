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
  std::vector<char> fixed(m.points.size(), 0), on_boundary(m.points.size(), 0);
  for (const auto& q : boundary_quads(m))
    for (const auto x : q) on_boundary[x] = 1;
  fixed[0] = 1;
  const Boundary_surface surface(reference);
  const Smoothing_report r = smooth(m, surface, fixed, on_boundary);
  EXPECT_GT(r.before.inverted, 0u);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.after.min, r.before.min);
  EXPECT_GT(r.after.min, 0.5);
  EXPECT_EQ(m.points[0], reference.points[0]);               // fixed
  EXPECT_NEAR(surface.distance(m.points[b]), 0.0, 1e-12);    // on the surface
  EXPECT_NEAR(m.points[b][2], 0.0, 1e-12);
  EXPECT_NEAR(hausdorff_ratio(m, reference), 0.0, 1e-9);     // same box
}

TEST(Smooth, NeverMakesAGoodMeshWorse) {
  Hex_mesh m = generate::singular_column(5, 2, 3);
  const Hex_mesh reference = m;
  std::vector<char> fixed(m.points.size(), 0), on_boundary(m.points.size(), 0);
  for (const auto& q : boundary_quads(m))
    for (const auto x : q) on_boundary[x] = 1;
  const Boundary_surface surface(reference);
  const Smoothing_report r = smooth(m, surface, fixed, on_boundary);
  EXPECT_GE(r.after.min, r.before.min - 1e-9);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_LT(hausdorff_ratio(m, reference), 0.02);
}

}  // namespace
}  // namespace hexcmap
