// RapidCheck properties of the whole alignment job (align/align.h) on
// generated meshes under random rigid motions and relabelings: the output
// always passes its own checks, never has more components than the input,
// the offset pillow pair is aligned with the geometry targets met, and a
// removal rolled back after the geometry step leaves the input untouched.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "hexcmap/align/align.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

/// The offset pillow pair of width 1 (each case costs up to 4 geometry
/// steps), offset k in 1..2 and height 2k + 1..2 (h > 2k: the greedy order
/// aligns it), under a random rigid motion and relabeling.
Hex_mesh moved_narrow_pair() {
  const int k = *rc::gen::inRange(1, 3), h = 2 * k + *rc::gen::inRange(1, 3);
  Hex_mesh m = generate::offset_pillow_pair(1, h, k);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);
  return m;
}

/// The vertices of `now` within `rings` rings of hexes of a hex of `now`
/// whose 8 points (as a set) are not those of a hex of `before`.
std::vector<char> within_rings_of_new_hexes(const Hex_mesh& before, const Hex_mesh& now, int rings) {
  const auto points = [](const Hex_mesh& m, const Hex_vertices& hv) {
    std::array<Point3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = m.points[hv[i]];
    std::sort(p.begin(), p.end());
    return p;
  };
  std::set<std::array<Point3, 8>> old;
  for (const auto& hv : before.hexes) old.insert(points(before, hv));
  std::vector<char> in(now.points.size(), 0);
  for (const auto& hv : now.hexes)
    if (!old.count(points(now, hv)))
      for (const auto v : hv) in[v] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<char> next = in;
    for (const auto& hv : now.hexes)
      if (std::any_of(hv.begin(), hv.end(), [&](std::uint32_t v) { return in[v]; }))
        for (const auto v : hv) next[v] = 1;
    in = std::move(next);
  }
  return in;
}

/// Vertices outside `region` whose point differs between a and b.
std::size_t moved_outside(const Hex_mesh& a, const Hex_mesh& b, const std::vector<char>& region) {
  std::size_t n = 0;
  for (std::size_t v = 0; v < region.size(); ++v) n += !region[v] && a.points[v] != b.points[v];
  return n;
}

RC_GTEST_PROP(AlignProperties, OutputAlwaysPassesItsChecks, ()) {
  Hex_mesh m;
  switch (*rc::gen::inRange(0, 3)) {
    case 0:
      m = generate::singular_torus(*rc::gen::element(3, 5), *rc::gen::inRange(1, 3), *rc::gen::inRange(4, 7));
      break;
    case 1:
      m = generate::singular_column(*rc::gen::element(3, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(2, 5));
      break;
    default: {
      const int k = *rc::gen::inRange(0, 3);
      m = generate::offset_pillow_pair(*rc::gen::inRange(1, 3), *rc::gen::inRange(k + 1, k + 4), k);
    }
  }
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);
  Align_options o;
  o.max_removals = *rc::gen::inRange<std::size_t>(0, 4);
  Hex_mesh out;
  const Align_report r = align(m, out, o);
  test::or_write_counterexample(r.singularity_preserved && r.components_confirmed &&
                                    r.components_after <= r.components_before,
                                m, "hexcmap_align_property.vtk");
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.components_confirmed);
  RC_ASSERT(r.components_after <= r.components_before);
  RC_ASSERT(r.candidates_removed <= o.max_removals);
  Hex_map again;
  build_hex_map(out, again);  // throws if the output is no hex mesh
  if (o.max_removals == 0) {
    RC_ASSERT(out.hexes == m.hexes);
    RC_ASSERT(out.points == m.points);
  }
}

RC_GTEST_PROP(AlignProperties, OffsetPillowPairIsAlignedWithGoodGeometry, ()) {
  // h > 2k: the greedy order reaches the aligned count (generators.h).
  const int k = *rc::gen::inRange(1, 3), w = *rc::gen::inRange(1, 3), h = 2 * k + *rc::gen::inRange(1, 3);
  Hex_mesh m = generate::offset_pillow_pair(w, h, k);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);
  Hex_mesh out;
  const Align_report r = align(m, out);
  test::or_write_counterexample(r.components_after == 57 && r.sj_after.inverted == 0 && r.sj_after.min >= 0.25 &&
                                    r.hausdorff_ratio <= 0.01,
                                m, "hexcmap_align_pair.vtk");
  RC_ASSERT(r.components_before == 95u);
  RC_ASSERT(r.components_after == 57u);
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.sj_after.inverted == 0u);
  RC_ASSERT(r.sj_after.min >= 0.25);
  RC_ASSERT(r.hausdorff_ratio <= 0.01);
}

RC_GTEST_PROP(AlignProperties, RemovalsBelowTheSjFloorAreRolledBack, ()) {
  // Align_options::removal_sj_floor: a removal whose geometry step leaves
  // the scaled Jacobian min below the floor is rolled back (the map rebuilt
  // from its arrays).  Above every removal's result (0.99) nothing is kept;
  // whenever nothing is kept the output is the input, array for array, and
  // whatever is kept meets the floor.
  const Hex_mesh m = moved_narrow_pair();
  Align_options o;
  o.removal_sj_floor = *rc::gen::element(0.3, 0.5, 0.99);
  Hex_mesh out;
  const Align_report r = align(m, out, o);
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.components_confirmed);
  RC_ASSERT(r.sj_after.inverted == 0u);
  if (o.removal_sj_floor > 0.9) RC_ASSERT(r.candidates_removed == 0u);
  RC_ASSERT(r.rolled_back > 0u || r.candidates_removed > 0u);
  if (r.rolled_back > 0u) RC_ASSERT(r.stopped.find("rolled back") != std::string::npos);
  if (r.candidates_removed == 0u) {
    RC_ASSERT(r.components_after == r.components_before);
    RC_ASSERT(out.hexes == m.hexes);
    RC_ASSERT(out.points == m.points);
  } else {
    RC_ASSERT(r.sheets_split > 0u || r.sj_after.min >= o.removal_sj_floor);
  }
}

RC_GTEST_PROP(AlignProperties, StretchedRetriesKeepEveryInvariant, ()) {
  // Align_options::retry_stretched: a removal that misses the floor is done
  // again with the stretched placement before it is rolled back.  Whatever
  // is kept, either way, keeps the singularity structure and the floor; a
  // removal kept on its retry is counted and said; where none is, the run
  // is the run without retries, array for array.
  const Hex_mesh m = moved_narrow_pair();
  Align_options o;
  o.removal_sj_floor = *rc::gen::element(0.3, 0.5);
  o.refine = false;  // the floor is then checked on the result itself
  Hex_mesh plain_out, out;
  const Align_report plain = align(m, plain_out, o);
  o.retry_stretched = true;
  const Align_report r = align(m, out, o);
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.components_confirmed);
  RC_ASSERT(r.sj_after.inverted == 0u);
  RC_ASSERT(r.kept_stretched <= r.candidates_removed);
  if (r.kept_stretched > 0u) RC_ASSERT(r.stopped.find("stretched placement") != std::string::npos);
  if (r.candidates_removed > 0u) RC_ASSERT(r.sj_after.min >= o.removal_sj_floor);
  RC_ASSERT(plain.kept_stretched == 0u);
  RC_TAG(r.kept_stretched > 0u ? "a removal kept stretched" : "none kept stretched");
  if (r.kept_stretched == 0u) {
    RC_ASSERT(out.hexes == plain_out.hexes);
    RC_ASSERT(out.points == plain_out.points);
  }
}

RC_GTEST_PROP(AlignProperties, PolishOnlyEverRaisesTheMinimum, ()) {
  // Align_options::polish (step 3c) runs after the removals: the removals
  // are those of the run without it; its result is kept only when it
  // raises the scaled Jacobian minimum, inverts nothing and keeps the
  // Hausdorff ratio within the larger of the run's and the target; where
  // it is not kept the output is the run's without it, array for array.
  const Hex_mesh m = moved_narrow_pair();
  Align_options o;
  o.geometry = Align_geometry::collapse;  // the collapse geometry's own steps
  o.max_removals = *rc::gen::inRange<std::size_t>(1, 3);
  o.check_each_removal = *rc::gen::arbitrary<bool>();
  o.refine = false;
  o.polish = false;
  Hex_mesh plain_out, out;
  const Align_report plain = align(m, plain_out, o);
  o.polish = true;
  const Align_report r = align(m, out, o);
  RC_ASSERT(!plain.polished);
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.components_confirmed);
  RC_ASSERT(r.candidates_removed == plain.candidates_removed);
  RC_ASSERT(r.components_after == plain.components_after);
  RC_ASSERT(out.hexes == plain_out.hexes);
  RC_ASSERT(r.sj_after.min >= plain.sj_after.min);
  RC_TAG(r.polished ? "polished" : "not polished");
  if (r.polished) {
    RC_ASSERT(r.sj_after.min > plain.sj_after.min);
    RC_ASSERT(r.sj_after.inverted == 0u);
    RC_ASSERT(r.hausdorff_ratio <= std::max(plain.hausdorff_ratio, o.hausdorff_target));
  } else {
    RC_ASSERT(out.points == plain_out.points);
  }
}

RC_GTEST_PROP(AlignProperties, TheGeometryStepMovesOnlyTheRegionTheRemovalChanged, ()) {
  // Align_options::geometry_rings: after one removal, the vertices farther
  // than that many rings of hexes from every hex the collapse changed keep
  // the points the collapse left them at; the removal and the hexes are
  // those of the run without the geometry step.
  const Hex_mesh m = moved_narrow_pair();
  Align_options o;
  o.geometry = Align_geometry::collapse;  // the collapse geometry's own steps
  o.max_removals = 1;
  o.refine = false;
  o.polish = false;
  o.geometry_rings = *rc::gen::inRange(0, 3);
  Align_options raw = o;
  raw.optimize = false;
  raw.geometry_rings = Align_options{}.geometry_rings;  // no geometry step: the rings do not apply
  Hex_mesh collapsed, out;
  const Align_report c = align(m, collapsed, raw);
  const Align_report r = align(m, out, o);
  RC_PRE(r.candidates_removed == 1u);
  RC_ASSERT(c.candidates_removed == 1u);
  RC_ASSERT(out.hexes == collapsed.hexes);
  RC_ASSERT(r.singularity_preserved);
  RC_ASSERT(r.sj_after.inverted == 0u);
  const std::vector<char> region = within_rings_of_new_hexes(m, collapsed, o.geometry_rings);
  RC_ASSERT(moved_outside(out, collapsed, region) == 0u);
  RC_TAG(std::count(region.begin(), region.end(), 1) < static_cast<long>(region.size()) ? "some vertices held"
                                                                                      : "every vertex free");
}

TEST(Align, TheLibraryRefusesOptionsOutOfRangeOrOutOfTheirMode) {
  EXPECT_EQ(align_options_problem(Align_options{}), "");
  const auto problem = [](auto change) {
    Align_options o;
    change(o);
    return align_options_problem(o);
  };
  EXPECT_NE(problem([](Align_options& o) { o.alpha = std::nan(""); }), "");
  EXPECT_NE(problem([](Align_options& o) { o.alpha = -5; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.feature_angle = 999; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.removal_sj_floor = std::nan(""); }), "");
  EXPECT_NE(problem([](Align_options& o) { o.beam_width = 0; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.beam_width = 3; }), "");  // without search
  EXPECT_EQ(problem([](Align_options& o) { o.beam_width = 3, o.search = true; }), "");
  EXPECT_NE(problem([](Align_options& o) {
              o.target_hexes = 10, o.refine = false, o.geometry = Align_geometry::collapse;
            }),
            "");
  // The re-parameterization's count: target_hexes applies without refine.
  EXPECT_EQ(problem([](Align_options& o) { o.target_hexes = 10, o.refine = false; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.retry_stretched = true, o.search = true; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.geometry_rings = 3, o.optimize = false; }), "");
  Align_options bad;
  bad.alpha = std::numeric_limits<double>::infinity();
  Hex_mesh out;
  EXPECT_THROW(align(generate::grid(1, 1, 1), out, bad), std::invalid_argument);
}

TEST(Align, TheGeometryStepMovesEveryVertexWithNegativeRings) {
  // The same pair with geometry_rings -1 moves vertices outside the region
  // of 0 rings, which with 0 rings stay: the region is what holds them.
  const Hex_mesh m = generate::offset_pillow_pair(2, 7, 2);
  Align_options o;
  o.geometry = Align_geometry::collapse;  // the collapse geometry's own steps
  o.max_removals = 1;
  o.refine = false;
  o.polish = false;
  Align_options raw = o;
  raw.optimize = false;
  Hex_mesh collapsed, held, free;
  ASSERT_EQ(align(m, collapsed, raw).candidates_removed, 1u);
  o.geometry_rings = 0;
  ASSERT_EQ(align(m, held, o).candidates_removed, 1u);
  o.geometry_rings = -1;
  ASSERT_EQ(align(m, free, o).candidates_removed, 1u);
  const std::vector<char> region = within_rings_of_new_hexes(m, collapsed, 0);
  EXPECT_LT(std::count(region.begin(), region.end(), 1), static_cast<long>(region.size()));
  EXPECT_EQ(moved_outside(held, collapsed, region), 0u);
  EXPECT_GT(moved_outside(free, collapsed, region), 0u);
}

TEST(Align, GeometryAfterEachRemovalKeepsTheRemovalsItUntangles) {
  // On the pair every removal can be untangled: restoring the geometry
  // after each one (the default) and once at the end remove the same
  // candidates, and neither leaves a hex inverted.
  const Hex_mesh m = generate::offset_pillow_pair(1, 5, 2);
  Hex_mesh each_out, once_out;
  const Align_report each = align(m, each_out);
  Align_options once;
  once.check_each_removal = false;
  const Align_report at_end = align(m, once_out, once);
  EXPECT_EQ(each.candidates_removed, at_end.candidates_removed);
  EXPECT_EQ(each.components_after, 57u);
  EXPECT_EQ(at_end.components_after, 57u);
  EXPECT_EQ(each.sj_after.inverted, 0u);
  EXPECT_EQ(at_end.sj_after.inverted, 0u);
  EXPECT_EQ(each.stopped.find("rolled back"), std::string::npos) << each.stopped;
  EXPECT_TRUE(each.singularity_preserved);
}

}  // namespace
}  // namespace hexcmap
