#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/sheets/sheets.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::sheet_through;

TEST(Collapse, MiddleLayerOfAGridGivesTheSmallerGrid) {
  Hex_mesh m = generate::grid(3, 3, 3);
  Hex_map h;
  build_hex_map(m, h);
  // Vertical edge (0,0,1)-(0,0,2): ids 16 -> 32; its sheet is the middle z-layer.
  const Sheet s = sheet_through(h, 16, 32);
  ASSERT_EQ(s.hexes.size(), 9u);
  EXPECT_TRUE(is_collapsible(h, s)) << collapse_refusal(h, s);
  const Collapse_report r = collapse_sheet(h, s);
  ASSERT_TRUE(r.done) << r.reason;
  EXPECT_EQ(r.hexes_after, 18u);
  EXPECT_EQ(r.vertices_after, 48u);
  EXPECT_VALID_HEX_MAP(h);
  Hex_mesh smaller = generate::grid(3, 3, 2);
  Hex_map expected;
  build_hex_map(smaller, expected);
  EXPECT_TRUE(h.lcc.is_isomorphic_to(expected.lcc, false, false, false));
  EXPECT_EQ(count_cells(h).euler(), 1);
}

TEST(Collapse, BoundaryLayerMergesBoundaryVertices) {
  Hex_mesh m = generate::grid(2, 2, 3);
  Hex_map h;
  build_hex_map(m, h);
  // Edge (0,0,0)-(0,0,1) = 0 -> 9: the bottom layer.
  const Sheet s = sheet_through(h, 0, 9);
  const Collapse_report r = collapse_sheet(h, s);
  ASSERT_TRUE(r.done) << r.reason;
  EXPECT_EQ(r.hexes_after, 8u);
  EXPECT_VALID_HEX_MAP(h);
  // Merged positions by placement_rank: the centre pair (1,1,0)-(1,1,1) has
  // one end on the boundary (rank 2, z = 0) and one inside; the pairs at the
  // middle of the bottom's sides have their bottom end on a boundary B1
  // curve (rank 3) and their top end on a face (rank 2): they stay at z = 0.
  // The 4 corner pairs have both ends on B1 curves and meet at z = 0.5.
  const Hex_mesh after = export_hex_mesh(h);
  int at_zero = 0, at_half = 0;
  for (const auto& p : after.points) {
    at_zero += p[2] == 0.0;
    at_half += p[2] == 0.5;
  }
  EXPECT_EQ(at_zero, 5);
  EXPECT_EQ(at_half, 4);
}

TEST(Collapse, FeatureFlagsAndOriginsSurviveACollapseAndItsRollback) {
  Hex_mesh m = generate::grid(2, 2, 3);
  Hex_map h;
  build_hex_map(m, h);
  // Mark vertex 4 ((1,1,0), bottom centre) a feature corner: it keeps its
  // place and gives its origin to the merged vertex.
  h.lcc.info_of_attribute<0>(h.vertices[4]).flags |= feature_corner;
  const Collapse_report r = collapse_sheet(h, sheet_through(h, 0, 9));
  ASSERT_TRUE(r.done) << r.reason;
  const Vertex_tags t = vertex_tags(h);
  std::size_t corners = 0;
  for (std::size_t v = 0; v < t.flags.size(); ++v)
    if (t.flags[v] & feature_corner) {
      ++corners;
      EXPECT_EQ(t.origin[v], 4u);
      EXPECT_EQ(export_hex_mesh(h).points[v], (Point3{1, 1, 0}));
    }
  EXPECT_EQ(corners, 1u);
  // A refused-and-rolled-back removal (the only hex) keeps the tags too.
  Hex_mesh one = generate::grid(1, 1, 1);
  Hex_map g;
  build_hex_map(one, g);
  g.lcc.info_of_attribute<0>(g.vertices[3]).flags |= on_feature_curve;
  const Collapse_report back = collapse_sheet(g, extract_sheets(g).front());
  ASSERT_FALSE(back.done);
  EXPECT_TRUE(vertex_tags(g).flags[3] & on_feature_curve);
  EXPECT_EQ(vertex_tags(g).origin[3], 3u);
}

TEST(Collapse, RemovingAPillowIsRolledBack) {
  // The pillow's own sheet carries the singular curves it created: removing
  // it would change S, so the collapse is undone and says why.
  Hex_mesh m = generate::grid(4, 4, 4);
  ASSERT_TRUE(generate::pillow_box(m, {1, 1, 1}, {3, 3, 3}));
  Hex_map h;
  build_hex_map(m, h);
  const Hex_mesh before = export_hex_mesh(h);
  Sheet pillow;
  for (const Sheet& s : extract_sheets(h))
    if (s.hexes.size() == 24u && s.hexes.front() >= 64u) pillow = s;
  ASSERT_EQ(pillow.hexes.size(), 24u);
  const Collapse_report r = collapse_sheet(h, pillow);
  EXPECT_FALSE(r.done);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_VALID_HEX_MAP(h);
  const Hex_mesh after = export_hex_mesh(h);
  EXPECT_EQ(after.hexes, before.hexes);
  EXPECT_EQ(after.points, before.points);
}

TEST(Collapse, PredicateNamesWhyNot) {
  Hex_mesh m = generate::grid(2, 2, 2);
  Hex_map h;
  build_hex_map(m, h);
  Sheet s = sheet_through(h, 0, 1);
  EXPECT_EQ(collapse_refusal(h, s), "");
  s.orientable = false;
  EXPECT_EQ(collapse_refusal(h, s), "the sheet is non-orientable");
  s.orientable = true;
  s.self_intersecting = true;
  EXPECT_EQ(collapse_refusal(h, s), "the sheet is self-intersecting");
}

TEST(Collapse, RemovingTheOnlyHexIsRolledBack) {
  // Nothing would be left: the Euler characteristic changes, so it is undone.
  Hex_mesh m = generate::grid(1, 1, 1);
  Hex_map h;
  build_hex_map(m, h);
  const Collapse_report r = collapse_sheet(h, sheet_through(h, 0, 1));
  EXPECT_FALSE(r.done);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(h.number_of_hexes(), 1u);
  EXPECT_VALID_HEX_MAP(h);
}

TEST(Collapse, RemovalLoopPassesOverSkippedCandidates) {
  // The first removal names its candidate (its hexes); skipped, the loop
  // removes another one; with both skipped, neither is removed.
  const Hex_mesh pair = generate::offset_pillow_pair(1, 5, 2);
  test::Complex first(pair);
  const Removal_trace t = remove_candidates(first.h, 1);
  ASSERT_EQ(t.steps.size(), 1u);
  const Candidate_key key = t.steps[0].candidate;
  ASSERT_FALSE(key.empty());
  EXPECT_TRUE(std::is_sorted(key.begin(), key.end()));
  EXPECT_EQ(first.h.number_of_hexes() + key.size(), pair.hexes.size());
  test::Complex second(pair);
  const Removal_trace u = remove_candidates(second.h, 1, 6.0, {}, {key});
  ASSERT_EQ(u.steps.size(), 1u);
  EXPECT_NE(u.steps[0].candidate, key);
  EXPECT_EQ(u.candidates_at_start, t.candidates_at_start);
  test::Complex third(pair);
  const Removal_trace v = remove_candidates(third.h, 1, 6.0, {}, {key, u.steps[0].candidate});
  for (const Removal_step& step : v.steps) {
    EXPECT_NE(step.candidate, key);
    EXPECT_NE(step.candidate, u.steps[0].candidate);
  }
}

TEST(Collapse, BaseComplexSheetMergesOntoARampBetweenItsHeldCurves) {
  // The pair offset by 4 layers: the slab between the two boxes' bottoms is
  // 4 layers wide; A's bottom curves are held on its lower side, B's on its
  // upper side.  The merged surface is a height field over the slab's
  // columns: held columns stay at their held vertex, the others take heights
  // between (a ramp), on the columns of the mesh before.
  test::Complex c(generate::offset_pillow_pair(2, 10, 4));
  const auto sheets = base_complex_sheets(c.bc, c.h, c.s);
  const auto slab = std::find_if(sheets.begin(), sheets.end(), [](const auto& b) { return b.candidate && b.width == 4; });
  ASSERT_NE(slab, sheets.end());
  const Hex_mesh before = export_hex_mesh(c.h);
  std::set<std::array<double, 3>> old_points(before.points.begin(), before.points.end());
  const std::vector<Dart> chain = edge_chain(c.bc, c.h, slab->sheet.edges.front());
  ASSERT_EQ(chain.size(), 4u);
  std::vector<std::array<double, 3>> layer;  // the chain's vertices, L_0 .. L_4
  for (const Dart d : chain) layer.push_back(before.points[vertex_id(c.h.lcc, d)]);
  layer.push_back(before.points[vertex_id(c.h.lcc, c.h.lcc.beta(chain.back(), 1))]);
  int axis = 0;
  for (int k = 0; k < 3; ++k)
    if (std::abs(layer[4][k] - layer[0][k]) > std::abs(layer[4][axis] - layer[0][axis])) axis = k;
  const double lo = std::min(layer[0][axis], layer[4][axis]), hi = std::max(layer[0][axis], layer[4][axis]);
  const Collapse_report r = collapse_base_complex_sheet(c.h, c.bc, *slab);
  ASSERT_TRUE(r.done) << r.reason;
  EXPECT_TRUE(r.height_field);
  const Hex_mesh after = export_hex_mesh(c.h);
  std::size_t ramp = 0;
  for (const auto& p : after.points) {
    if (old_points.count(p)) continue;
    ++ramp;
    // A new point lies inside the slab, on an old column (same place
    // across the axis as an old point).
    EXPECT_GT(p[axis], lo);
    EXPECT_LT(p[axis], hi);
    bool on_column = false;
    for (const auto& o : before.points) {
      double d = 0;
      for (int k = 0; k < 3; ++k)
        if (k != axis) d = std::max(d, std::abs(o[k] - p[k]));
      on_column = on_column || (d < 1e-9 && o[axis] >= lo && o[axis] <= hi);
    }
    EXPECT_TRUE(on_column) << p[0] << " " << p[1] << " " << p[2];
  }
  EXPECT_GT(ramp, 0u);  // the curves on opposite sides are joined by a ramp, not a step
}

TEST(Collapse, MiddleLayerFallsBackToMidpointsWhereItInvertsHexes) {
  // The pair offset by 2 layers, 5 high: merging a slab onto its middle
  // layer flattens a pillow hex there (its columns are slanted); the
  // removal is then done with midpoints, which leave none inverted.
  bool fell_back = false;
  for (std::size_t k = 0;; ++k) {
    test::Complex c(generate::offset_pillow_pair(1, 5, 2));
    const auto sheets = base_complex_sheets(c.bc, c.h, c.s);
    std::size_t seen = 0;
    auto slab = sheets.begin();
    for (; slab != sheets.end(); ++slab)
      if (slab->candidate && slab->width == 2 && seen++ == k) break;
    if (slab == sheets.end()) break;
    const Collapse_report r = collapse_base_complex_sheet(c.h, c.bc, *slab);
    if (!r.done) continue;
    EXPECT_EQ(summarize_quality(export_hex_mesh(c.h)).inverted, 0u) << "slab " << k;
    EXPECT_VALID_HEX_MAP(c.h);
    fell_back = fell_back || !r.height_field;
  }
  EXPECT_TRUE(fell_back);
}


}  // namespace
}  // namespace hexcmap
