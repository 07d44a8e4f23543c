#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <utility>

#include "hexcmap/cmap/topology.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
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

TEST(Generators, OffsetPillowPairHasItsStatedCounts) {
  // w = 2, h = 4: the cases offset 0 (aligned), 0 < offset < h, = h, > h.
  const std::pair<int, std::size_t> cases[] = {{0, 57}, {1, 95}, {2, 95}, {4, 72}, {5, 87}};
  for (const auto& [k, components] : cases) {
    test::Complex c(generate::offset_pillow_pair(2, 4, k));
    const std::size_t cells = 7u * 4u * static_cast<std::size_t>(k + 6);
    EXPECT_EQ(c.mesh.hexes.size(), cells + 2u * (8u + 32u)) << k;
    EXPECT_EQ(c.mesh.points.size(), 8u * 5u * static_cast<std::size_t>(k + 7) + 2u * (9u * 5u - 3u)) << k;
    EXPECT_VALID_HEX_MAP(c.h);
    EXPECT_EQ(count_cells(c.h).euler(), 1) << k;
    EXPECT_GT(summarize_quality(c.mesh).min, 0.0) << k;
    const std::map<std::string, std::size_t> curves = {{"B1 open", 12}, {"I3 open", 40}, {"I5 open", 24}};
    EXPECT_EQ(c.s.curves_by_type, curves) << k;
    EXPECT_EQ(c.s.singular_nodes, 8u + 32u) << k;
    EXPECT_EQ(c.bc.components, components) << k;
    EXPECT_TRUE(check_base_complex(c.bc, c.h, c.s).ok()) << k;
  }
  // The aligned mesh is where the greedy loop stops (57 is its minimum);
  // with offset < h < 2 offset it stops early, at 72 (B's bottom on A's top).
  for (const auto& [k, h, after] : {std::tuple{0, 4, 57u}, std::tuple{2, 3, 72u}}) {
    Hex_mesh m = generate::offset_pillow_pair(2, h, k);
    Hex_map map;
    ASSERT_TRUE(test::builds(m, map));
    const Removal_trace t = remove_candidates(map, 1000);
    EXPECT_EQ(t.components_after, std::size_t{after}) << k << " " << h;
    EXPECT_EQ(t.steps.size(), k == 0 ? 0u : 1u) << k << " " << h;
  }
  EXPECT_THROW(generate::offset_pillow_pair(0, 1, 0), std::invalid_argument);
  EXPECT_THROW(generate::offset_pillow_pair(1, 1, -1), std::invalid_argument);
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

// Only the chosen vertices move, each by at most `amount` of its shortest
// edge per coordinate, and no hex is inverted, even by shakes as large as
// the edges.
TEST(Generators, ShakeVerticesMovesTheChosenOnesAndInvertsNothing) {
  const Hex_mesh grid = generate::grid(3, 3, 3);
  for (const double amount : {0.2, 1.0}) {
    Hex_mesh m = grid;
    std::vector<char> moves(m.points.size(), 0);
    for (std::size_t v = 0; v < moves.size(); v += 2) moves[v] = 1;
    std::mt19937_64 rng(3);
    const std::size_t moved = generate::shake_vertices(m, moves, amount, rng);
    EXPECT_GT(moved, 0u);
    std::size_t changed = 0;
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      if (!moves[v]) {
        EXPECT_EQ(m.points[v], grid.points[v]) << v;
      }
      for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(m.points[v][k] - grid.points[v][k]), amount) << v;
      changed += m.points[v] != grid.points[v];
    }
    EXPECT_EQ(changed, moved);
    EXPECT_EQ(summarize_quality(m).inverted, 0u);
  }
}

}  // namespace
}  // namespace hexcmap
