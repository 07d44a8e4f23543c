#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hexcmap/cmap/topology.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "test_support.h"

namespace hexcmap {
namespace {

TEST(Generators, GridSizes) {
  const Hex_mesh m = generate::grid(3, 2, 1);
  EXPECT_EQ(m.points.size(), 4u * 3u * 2u);
  EXPECT_EQ(m.hexes.size(), 6u);
  EXPECT_DOUBLE_EQ(summarize_quality(m).min, 1.0);
  EXPECT_THROW(generate::grid(0, 1, 1), std::invalid_argument);
}

TEST(Generators, ColumnsArePositiveAndValid) {
  for (const int n : {3, 4, 5, 6, 8}) {
    Hex_mesh m = generate::singular_column(n, 2, 3);
    EXPECT_EQ(m.hexes.size(), static_cast<std::size_t>(n * 4 * 3));
    EXPECT_GT(summarize_quality(m).min, 0.0) << n;
    Hex_map map;
    ASSERT_TRUE(test::builds(m, map));
    EXPECT_VALID_HEX_MAP(map);
    EXPECT_EQ(count_cells(map).euler(), 1);
  }
}

TEST(Generators, TorusIsASolidTorus) {
  Hex_mesh m = generate::singular_torus(5, 1, 8);
  EXPECT_GT(summarize_quality(m).min, 0.0);
  Hex_map map;
  const Build_report r = build_hex_map(m, map);
  EXPECT_TRUE(r.warnings.empty());  // generated with positive orientation
  EXPECT_VALID_HEX_MAP(map);
  EXPECT_EQ(count_cells(map).euler(), 0);
}

TEST(Generators, PillowKeepsEulerAndAddsOneHexPerInterfaceQuad) {
  Hex_mesh m = generate::grid(3, 3, 3);
  ASSERT_TRUE(generate::pillow_box(m, {-1, -1, -1}, {1.5, 1.5, 1.5}));  // a corner block touching the boundary
  EXPECT_EQ(m.hexes.size(), 27u + 12u);  // the 2x2x2 corner block's 3 inner sides
  Hex_map map;
  ASSERT_TRUE(test::builds(m, map));
  EXPECT_VALID_HEX_MAP(map);
  EXPECT_EQ(count_cells(map).euler(), 1);
  EXPECT_GT(summarize_quality(m).min, 0.0);
  // Empty or full regions are refused and leave the mesh alone.
  Hex_mesh g = generate::grid(2, 2, 2);
  EXPECT_FALSE(generate::pillow_box(g, {10, 10, 10}, {11, 11, 11}));
  EXPECT_FALSE(generate::pillow_box(g, {-1, -1, -1}, {5, 5, 5}));
  EXPECT_EQ(g.hexes.size(), 8u);
}

TEST(Generators, NonManifoldInterfaceIsRefused) {
  // Rotate a 2x2x1 grid by -45 degrees about z: a thin box along x then
  // holds the diagonal hexes 0 and 3 only, whose interface pinches at the
  // centre edge (4 interface quads there).
  Hex_mesh m = generate::grid(2, 2, 1);
  const double c = std::sqrt(0.5);
  generate::rigid_transform(m, {{{c, c, 0}, {-c, c, 0}, {0, 0, 1}}}, {0, 0, 0});
  const Hex_mesh before = m;
  EXPECT_FALSE(generate::pillow_box(m, {-5, -0.3, -5}, {5, 0.3, 5}));
  EXPECT_EQ(m.hexes, before.hexes);
  EXPECT_EQ(m.points, before.points);
}

TEST(Generators, RandomTransformsKeepQualityAndRelabelingKeepsCounts) {
  std::mt19937_64 rng(11);
  Hex_mesh m = generate::singular_column(5, 2, 2);
  const Quality_summary before = summarize_quality(m);
  generate::random_rigid_transform(m, rng);
  EXPECT_NEAR(summarize_quality(m).min, before.min, 1e-9);
  EXPECT_NEAR(summarize_quality(m).mean, before.mean, 1e-9);
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  EXPECT_NEAR(summarize_quality(m).mean, before.mean, 1e-9);
  Hex_map map;
  const Build_report r = build_hex_map(m, map);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_VALID_HEX_MAP(map);
}

}  // namespace
}  // namespace hexcmap
