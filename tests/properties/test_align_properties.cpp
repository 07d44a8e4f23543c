// RapidCheck properties of the whole alignment job (align/align.h) on
// generated meshes under random rigid motions and relabelings: the output
// always passes its own checks, never has more components than the input,
// the offset pillow pair is aligned with the geometry targets met, and the
// collapse geometry's polish only ever raises the minimum; the geometry
// after a greedy collapse moves only the region the collapse changed.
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
#include "hexcmap/reparam/remesh.h"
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
  o.search = *rc::gen::arbitrary<bool>();  // the greedy loop's geometry after each removal, or once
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

TEST(Align, TheGeometryStepMovesOnlyTheRegionTheRemovalChanged) {
  // After one greedy collapse, the vertices farther than
  // collapse_geometry_rings rings of hexes from every hex the collapse
  // changed keep the points the collapse left them at; the removal and the
  // hexes are those of the run without the geometry.  The pair is tall
  // enough that the region is not the whole mesh.
  const Hex_mesh m = generate::offset_pillow_pair(1, 30, 1);
  Align_options o;
  o.geometry = Align_geometry::collapse;  // the collapse geometry's own steps
  o.max_removals = 1;
  o.refine = false;
  o.polish = false;
  Align_options raw = o;
  raw.optimize = false;
  Hex_mesh collapsed, out;
  const Align_report c = align(m, collapsed, raw);
  const Align_report r = align(m, out, o);
  ASSERT_EQ(c.candidates_removed, 1u);
  ASSERT_EQ(r.candidates_removed, 1u);
  EXPECT_EQ(out.hexes, collapsed.hexes);
  EXPECT_TRUE(r.singularity_preserved);
  EXPECT_EQ(r.sj_after.inverted, 0u);
  const std::vector<char> region = within_rings_of_new_hexes(m, collapsed, collapse_geometry_rings);
  EXPECT_LT(std::count(region.begin(), region.end(), 1), static_cast<long>(region.size()));
  EXPECT_EQ(moved_outside(out, collapsed, region), 0u);
  EXPECT_GT(moved_outside(out, collapsed, std::vector<char>(region.size(), 0)), 0u);  // the geometry moved some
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
  EXPECT_NE(problem([](Align_options& o) { o.beam_width = 0; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.beam_width = 3; }), "");  // without search
  EXPECT_EQ(problem([](Align_options& o) { o.beam_width = 3, o.search = true; }), "");
  EXPECT_NE(problem([](Align_options& o) {
              o.target_hexes = 10, o.refine = false, o.geometry = Align_geometry::collapse;
            }),
            "");
  // The re-parameterization's count: target_hexes applies without refine.
  EXPECT_EQ(problem([](Align_options& o) { o.target_hexes = 10, o.refine = false; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.target_hexes = 10, o.optimize = false; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.target_hexes = max_target_hexes + 1; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.search = true, o.removal = Align_removal::correction; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.seed = 1, o.removal = Align_removal::collapse; }), "");
  EXPECT_NE(problem([](Align_options& o) { o.hausdorff_target = -1; }), "");
  Align_options bad;
  bad.alpha = std::numeric_limits<double>::infinity();
  Hex_mesh out;
  EXPECT_THROW(align(generate::grid(1, 1, 1), out, bad), std::invalid_argument);
}

}  // namespace
}  // namespace hexcmap
