#include <gtest/gtest.h>

#include <random>

#include <tbb/global_control.h>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {
namespace {

/// An n^3 grid whose inner vertices are shaken by up to `amount` in each
/// coordinate (hexes fold); `fixed` gets its boundary vertices.
Hex_mesh tangled_grid(int n, double amount, std::uint64_t seed, std::vector<char>& fixed) {
  Hex_mesh m = generate::grid(n, n, n);
  fixed.assign(m.points.size(), 0);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> shake(-amount, amount);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const auto& p = m.points[v];
    fixed[v] = p[0] == 0 || p[1] == 0 || p[2] == 0 || p[0] == n || p[1] == n || p[2] == n;
    if (!fixed[v])
      for (auto& x : m.points[v]) x += shake(rng);
  }
  return m;
}

TEST(Untangle, RandomlyTangledInteriorIsFreedWithTheBoundaryHeld) {
  std::vector<char> fixed;
  Hex_mesh m = tangled_grid(5, 0.9, 9, fixed);
  const Hex_mesh before = m;
  ASSERT_GT(summarize_quality(m).inverted, 10u);
  const Untangle_report r = untangle(m, fixed);
  EXPECT_GT(r.inverted_corners_before, 0u);
  EXPECT_EQ(r.inverted_corners_after, 0u);
  EXPECT_EQ(summarize_quality(m).inverted, 0u);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    if (fixed[v]) {
      EXPECT_EQ(m.points[v], before.points[v]);
    }
  }
}

// The energy's hex terms are evaluated in parallel and summed in hex order:
// one thread and all cores give the same points, bit for bit.
TEST(Untangle, OneThreadAndAllCoresGiveTheSameMesh) {
  std::vector<char> fixed;
  Hex_mesh m = tangled_grid(12, 0.8, 4, fixed);
  ASSERT_GT(summarize_quality(m).inverted, 10u);
  Hex_mesh serial = m, parallel = m;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    untangle(serial, fixed);
  }
  untangle(parallel, fixed);
  EXPECT_EQ(serial.points, parallel.points);
  EXPECT_NE(serial.points, m.points);
}

/// `reference` (a box with features f) with its vertices but the corners
/// pushed by up to 0.3 along their faces and off them.
Hex_mesh shaken_box(const Boundary_features& f, const Hex_mesh& reference) {
  Hex_mesh m = reference;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> shake(-0.3, 0.3);
  for (auto& p : m.points)
    for (double& x : p) x += shake(rng);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (f.role[v] == Vertex_role::corner) m.points[v] = reference.points[v];
  return m;
}

TEST(Untangle, SlidingBoundaryStaysOnTheReferenceAndCornersStay) {
  // With sliding the pushed vertices end on the reference surface (or
  // edges), the 8 corners where they were, and nothing inverted; with the
  // slides refreshed once per outer iteration and every 10 L-BFGS steps.
  const Hex_mesh reference = generate::grid(4, 4, 4);
  const Boundary_features f = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, f);
  for (const int refresh : {0, 10}) {
    Hex_mesh m = shaken_box(f, reference);
    Untangle_options o;
    o.sliding_weight = 1000;
    o.coverage_weight = 3;
    o.slide_refresh_iterations = refresh;
    untangle_sliding(m, surface, curves, f.role, o);
    EXPECT_EQ(summarize_quality(m).inverted, 0u);
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      if (f.role[v] == Vertex_role::corner) {
        EXPECT_EQ(m.points[v], reference.points[v]);
      }
      if (f.role[v] == Vertex_role::surface) {
        EXPECT_LT(surface.distance(m.points[v]), 1e-9);
      }
      if (f.role[v] == Vertex_role::curve) {
        const Point3 c = curves.closest_point(m.points[v]);
        EXPECT_NEAR(c[0], m.points[v][0], 1e-9);
        EXPECT_NEAR(c[1], m.points[v][1], 1e-9);
        EXPECT_NEAR(c[2], m.points[v][2], 1e-9);
      }
    }
    EXPECT_LT(hausdorff_ratio(m, reference), 1e-9);  // the same box again
  }
}

// The slides and the coverage attractors are refreshed in parallel: one
// thread and all cores give the same points.
TEST(Untangle, SlidingOnOneThreadAndAllCoresGivesTheSameMesh) {
  const Hex_mesh reference = generate::grid(10, 10, 10);
  const Boundary_features f = detect_features(reference);
  const Boundary_surface surface(reference);
  const Feature_curves curves(reference, f);
  const Hex_mesh m = shaken_box(f, reference);
  Untangle_options o;
  o.sliding_weight = 1000;
  o.coverage_weight = 3;
  o.slide_refresh_iterations = 10;
  Hex_mesh serial = m, parallel = m;
  {
    const tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    untangle_sliding(serial, surface, curves, f.role, o);
  }
  untangle_sliding(parallel, surface, curves, f.role, o);
  EXPECT_EQ(serial.points, parallel.points);
  EXPECT_NE(serial.points, m.points);
}

// A vertex pushed through its neighbours and held there: the energy cannot
// untangle its hexes.  Once an outer iteration ends where it started, with
// the same e, the untangling stops instead of repeating it.
TEST(Untangle, StopsWhenAnIterationCanMoveNothing) {
  Hex_mesh m = generate::grid(4, 4, 4);
  std::vector<char> fixed(m.points.size(), 1);
  const auto id = [](int x, int y, int z) { return static_cast<std::size_t>((z * 5 + y) * 5 + x); };
  m.points[id(2, 2, 2)] = {2.2, 2.1, 3.6};
  fixed[id(1, 2, 2)] = 0;  // a neighbour free to move, which cannot undo the fold
  const Untangle_report r = untangle(m, fixed);
  EXPECT_GT(r.inverted_corners_after, 0u);
  EXPECT_LT(r.outer_iterations, Untangle_options{}.outer_iterations);
}

TEST(Untangle, LeavesAGoodMeshGood) {
  Hex_mesh m = generate::singular_column(5, 2, 3);
  std::vector<char> fixed(m.points.size(), 0);
  const Untangle_report r = untangle(m, fixed);
  EXPECT_EQ(r.inverted_corners_before, 0u);
  EXPECT_EQ(r.inverted_corners_after, 0u);
  EXPECT_GT(summarize_quality(m).min, 0.3);
}

}  // namespace
}  // namespace hexcmap
