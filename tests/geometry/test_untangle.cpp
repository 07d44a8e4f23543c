#include <gtest/gtest.h>

#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {
namespace {

TEST(Untangle, RandomlyTangledInteriorIsFreedWithTheBoundaryHeld) {
  Hex_mesh m = generate::grid(5, 5, 5);
  std::vector<char> fixed(m.points.size(), 0);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> shake(-0.9, 0.9);
  for (std::size_t v = 0; v < m.points.size(); ++v) {
    const auto& p = m.points[v];
    const bool boundary = p[0] == 0 || p[1] == 0 || p[2] == 0 || p[0] == 5 || p[1] == 5 || p[2] == 5;
    fixed[v] = boundary;
    if (!boundary)
      for (auto& x : m.points[v]) x += shake(rng);
  }
  const Hex_mesh before = m;
  ASSERT_GT(summarize_quality(m).inverted, 10u);
  const Untangle_report r = untangle(m, fixed);
  EXPECT_GT(r.inverted_corners_before, 0u);
  EXPECT_EQ(r.inverted_corners_after, 0u);
  EXPECT_EQ(summarize_quality(m).inverted, 0u);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (fixed[v]) EXPECT_EQ(m.points[v], before.points[v]);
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
