#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>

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

// The sweep's classes run in parallel: one thread and all cores must give
// the same points, in both modes.
TEST(Smooth, OneThreadAndAllCoresGiveTheSameMesh) {
  const Hex_mesh reference = generate::grid(12, 12, 12);
  const Boundary_features features = detect_features(reference);
  Hex_mesh m = reference;
  std::vector<char> moves(m.points.size());
  for (std::size_t v = 0; v < moves.size(); ++v) moves[v] = features.role[v] != Vertex_role::corner;
  std::mt19937_64 rng(5);
  ASSERT_GT(generate::shake_vertices(m, moves, 0.45, rng), 1000u);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  for (const bool hold_minimum : {false, true}) {
    Smoothing_options o;
    o.hold_minimum = hold_minimum;
    Hex_mesh serial = m, parallel = m;
    {
      const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
      smooth(serial, surface, curves, features.role, o);
    }
    const Smoothing_report r = smooth(parallel, surface, curves, features.role, o);
    EXPECT_GT(r.moves, 100u);
    EXPECT_EQ(serial.points, parallel.points);
  }
}

// Interior vertices of a 4x4x4 grid pushed along x in alternate layers: no
// hex is inverted, but the minimum is low.  The polish lifts it without
// moving corners off the input or boundary vertices off its surface.
TEST(Polish, LiftsTheMinimumAndKeepsTheBoundary) {
  const Hex_mesh reference = generate::grid(4, 4, 4);
  Hex_mesh m = reference;
  const auto id = [](int x, int y, int z) { return static_cast<std::uint32_t>((z * 5 + y) * 5 + x); };
  for (int z = 1; z < 4; ++z)
    for (int y = 1; y < 4; ++y)
      for (int x = 1; x < 4; ++x) m.points[id(x, y, z)][0] += z % 2 ? 0.45 : -0.45;
  // A surface vertex slid along its face (it stays on the surface).
  m.points[id(2, 2, 0)] = {2.45, 2.4, 0.0};
  const Boundary_features features = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, features);
  const Quality_summary before = summarize_quality(m);
  ASSERT_EQ(before.inverted, 0u);
  ASSERT_LT(before.min, 0.5);
  const Smoothing_report r = polish(m, surface, curves, features.role);
  EXPECT_EQ(r.before.min, before.min);
  EXPECT_EQ(r.after.inverted, 0u);
  EXPECT_GT(r.after.min, before.min + 0.2);
  EXPECT_GT(r.moves, 0u);
  for (std::uint32_t v = 0; v < m.points.size(); ++v) {
    if (features.role[v] == Vertex_role::corner) {
      EXPECT_EQ(m.points[v], reference.points[v]);
    }
    if (features.role[v] != Vertex_role::interior) {
      EXPECT_NEAR(surface.distance(m.points[v]), 0.0, 1e-12);
    }
  }
  EXPECT_NEAR(hausdorff_ratio(m, reference), 0.0, 1e-9);
}

// Hexes at or above `below` are not worked on: a uniformly sheared grid
// (scaled Jacobian 0.8 everywhere) is left exactly as it is, and with
// `below` above 0.8 it is still never made worse.
TEST(Polish, LeavesHexesAboveTheThresholdAloneAndNeverWorsens) {
  Hex_mesh m = generate::grid(3, 3, 3);
  for (Point3& p : m.points) p[0] += 0.75 * p[2];  // shear: cos = 0.8
  const Hex_mesh sheared = m;
  const Boundary_features features = detect_features(sheared);
  const Boundary_surface surface(sheared);
  const Feature_curves curves(sheared, features);
  ASSERT_NEAR(summarize_quality(m).min, 0.8, 1e-9);
  const Smoothing_report r = polish(m, surface, curves, features.role);
  EXPECT_EQ(r.moves, 0u);
  EXPECT_EQ(m.points, sheared.points);
  Polish_options o;
  o.below = 0.95;
  const Smoothing_report r2 = polish(m, surface, curves, features.role, o);
  EXPECT_GE(r2.after.min, r2.before.min);
  EXPECT_EQ(r2.after.inverted, 0u);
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
