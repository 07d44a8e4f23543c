// Tests of the candidate correction (correction/correction.h, §4.4) and of
// its removal loop (correction/remove.h) on generated meshes.
#include "hexcmap/correction/correction.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include "hexcmap/correction/remove.h"
#include "singular_drift.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

TEST(Correction, CorrectsTheOffsetRotationsByDiagonalPatches) {
  Hex_mesh m = generate::rotated_edge_slab(10, 8, 3, 5);
  const Base_complex_info b = analyze_base_complex(m);
  const Sheets_info s = analyze_sheets(m);
  ASSERT_EQ(s.candidates, 2u);
  for (const Sheet_row& row : s.sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, b.block_lattices, row.edge);
    ASSERT_EQ(r.report.problem, "");
    EXPECT_EQ(r.report.blocks_after, r.report.blocks_before - r.report.middle_blocks);
    EXPECT_EQ(r.report.diagonal, 1u);  // the patch between the two rotations' singular curves
    EXPECT_GE(r.report.diagonal_edges, 1u);
    EXPECT_GT(r.report.surface_quads, 0u);
    ASSERT_EQ(r.block_of_hex.size(), m.hexes.size());
    EXPECT_EQ(*std::max_element(r.block_of_hex.begin(), r.block_of_hex.end()) + 1, r.report.blocks_after);
    // B' re-parameterized: its base-complex is B', the singular curves
    // stay where they were.
    Reparam_report rr;
    Hex_mesh out = reparameterize(m, Block_partition{r.block_of_hex, {}}, {}, rr).mesh;
    const Base_complex_info a = analyze_base_complex(out);
    EXPECT_TRUE(a.valid) << a.validity;
    EXPECT_EQ(a.blocks, r.report.blocks_after);
    EXPECT_LT(a.components, b.components);
    EXPECT_EQ(a.singularity_signature, b.singularity_signature);
    EXPECT_LT(singular_curve_drift(m, out), 1e-9 * 12);
  }
}

TEST(Correction, RefusesWithAReason) {
  // The pillowed boxes' sheets wrap around a block, or would send hexes
  // across the boundary: refused, nothing returned.
  Hex_mesh m = generate::offset_pillow_pair(2, 4, 1);
  const Base_complex_info b = analyze_base_complex(m);
  std::set<std::string> reasons;
  for (const Sheet_row& row : analyze_sheets(m).sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, b.block_lattices, row.edge);
    EXPECT_NE(r.report.problem, "");
    EXPECT_TRUE(r.block_of_hex.empty());
    reasons.insert(r.report.problem.substr(0, 20));
  }
  EXPECT_GE(reasons.size(), 2u);
  EXPECT_NE(correct_candidate(m, b.block_lattices, {0, 0}).report.problem, "");
}

TEST(Correction, AOneHexThickSheetIsRefinedThenCorrected) {
  // Offset 2: the sheet between the rotations is one hex wide.
  Hex_mesh m = generate::rotated_edge_slab(9, 6, 2, 2);
  const Base_complex_info b = analyze_base_complex(m);
  bool thin = false;
  for (const Sheet_row& row : analyze_sheets(m).sheets)
    if (row.candidate)
      thin = thin || correct_candidate(m, b.block_lattices, row.edge).report.problem.find("one hex thick") != std::string::npos;
  ASSERT_TRUE(thin);
  const Hex_mesh input = m;
  const Correction_removal_report r = remove_by_correction(m);
  EXPECT_GE(r.refinements, 1u);
  ASSERT_GE(r.steps.size(), 1u);
  EXPECT_LT(r.components_after, r.components_before);
  EXPECT_EQ(analyze_base_complex(m).components, r.components_after);
  EXPECT_EQ(analyze_base_complex(m).singularity_signature, b.singularity_signature);
  EXPECT_NEAR(static_cast<double>(m.hexes.size()), static_cast<double>(input.hexes.size()), 0.1 * input.hexes.size());
  EXPECT_LT(singular_curve_drift(input, m), 1e-9 * 12);
}

TEST(CorrectionRemoval, ReachesTheAlignedPillowPairAfterRefining) {
  // The pair's slabs are one hex thick at first; refined, both are
  // corrected and the mesh is the aligned pair's 57 components (the
  // collapse's count, generators.h).
  Hex_mesh m = generate::offset_pillow_pair(2, 4, 1);
  const Hex_mesh input = m;
  const std::string signature = analyze_base_complex(m).singularity_signature;
  const Correction_removal_report r = remove_by_correction(m);
  EXPECT_EQ(r.components_before, 95u);
  EXPECT_EQ(r.components_after, 57u);
  EXPECT_GE(r.refinements, 1u);
  EXPECT_EQ(analyze_base_complex(m).singularity_signature, signature);
  EXPECT_LT(singular_curve_drift(input, m), 1e-9 * 10);
}

TEST(CorrectionRemoval, TheLibraryRefusesOptionsOutOfRange) {
  EXPECT_EQ(correction_removal_options_problem({}), "");
  Correction_removal_options o;
  o.alpha = std::nan("");
  EXPECT_NE(correction_removal_options_problem(o), "");
  o = {};
  o.target_hexes = max_target_hexes + 1;
  EXPECT_NE(correction_removal_options_problem(o), "");
  o = {};
  o.correction.paths = 0;
  EXPECT_NE(correction_removal_options_problem(o), "");
  Hex_mesh m = generate::grid(2, 2, 2);
  EXPECT_THROW(remove_by_correction(m, o), std::invalid_argument);
}

TEST(CorrectionRemoval, StopsAtTheLimitAndKeepsTheInputWithoutCandidates) {
  Hex_mesh m = generate::rotated_edge_slab(10, 8, 3, 5);
  Correction_removal_options o;
  o.max_removals = 1;
  const Correction_removal_report one = remove_by_correction(m, o);
  EXPECT_EQ(one.steps.size(), 1u);
  EXPECT_EQ(one.stopped, "the limit of removals was reached");
  Hex_mesh g = generate::grid(3, 3, 3);
  const Hex_mesh before = g;
  const Correction_removal_report none = remove_by_correction(g);
  EXPECT_TRUE(none.steps.empty());
  EXPECT_EQ(g.points, before.points);
}

// The correction depends on the mesh, not on its frame or labelling.
RC_GTEST_PROP(Correction, IsInvariantUnderRigidMotionsAndRelabelings, ()) {
  const int nx = *rc::gen::inRange(9, 12), offset = *rc::gen::inRange(3, 5), layers = *rc::gen::inRange(1, 3);
  Hex_mesh m = generate::rotated_edge_slab(nx, offset + 3, layers, offset);
  // In general position: equally short diagonal paths (a grid has many)
  // are told apart by the labelling, which is the documented limit.
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (Point3& p : m.points)
    for (double& c : p) c += jitter(rng);
  Hex_mesh moved = m;
  generate::random_rigid_transform(moved, rng);
  generate::random_relabeling(moved, rng);
  generate::random_hex_frames(moved, rng);
  const auto run = [](Hex_mesh mesh) {
    const Base_complex_info b = analyze_base_complex(mesh);
    std::multiset<std::array<std::size_t, 6>> results;
    for (const Sheet_row& row : analyze_sheets(mesh).sheets) {
      if (!row.candidate) continue;
      const Correction_report r = correct_candidate(mesh, b.block_lattices, row.edge).report;
      results.insert({r.middle_blocks, r.original, r.diagonal, r.trigonal, r.surface_quads, r.blocks_after});
    }
    return results;
  };
  RC_ASSERT(run(m) == run(moved));
}

}  // namespace
}  // namespace hexcmap
