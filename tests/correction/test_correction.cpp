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
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

/// A corrected candidate's B' as the tests require it: the middle blocks
/// gone, a block structure, and re-parameterized a mesh whose base-complex
/// is B' with fewer components, the signature kept and the singular curves
/// where they were (closer than `drift_bound`).
void expect_b_prime_reparameterizes(const Hex_mesh& m, const Base_complex_info& b, const Correction_result& r,
                                    double drift_bound) {
  ASSERT_EQ(r.report.problem, "");
  EXPECT_EQ(r.report.blocks_after, r.report.blocks_before - r.report.middle_blocks);
  EXPECT_GT(r.report.surface_quads, 0u);
  ASSERT_EQ(r.block_of_hex.size(), m.hexes.size());
  EXPECT_EQ(*std::max_element(r.block_of_hex.begin(), r.block_of_hex.end()) + 1, r.report.blocks_after);
  const Block_partition partition{r.block_of_hex, {}};
  EXPECT_EQ(block_structure_problem(m, partition), "");
  Reparam_report rr;
  Hex_mesh out = reparameterize(m, partition, {}, rr).mesh;
  const Base_complex_info a = analyze_base_complex(out);
  EXPECT_TRUE(a.valid) << a.validity;
  EXPECT_EQ(a.blocks, r.report.blocks_after);
  EXPECT_LT(a.components, b.components);
  EXPECT_EQ(a.singularity_signature, b.singularity_signature);
  EXPECT_LT(singular_curve_drift(m, out), drift_bound);
}

TEST(Correction, CorrectsTheOffsetRotationsByDiagonalPatches) {
  Hex_mesh m = generate::rotated_edge_slab(10, 8, 3, 5);
  const Base_complex_info b = analyze_base_complex(m);
  const Sheets_info s = analyze_sheets(m);
  ASSERT_EQ(s.candidates, 2u);
  for (const Sheet_row& row : s.sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, b.block_lattices, row.edge);
    EXPECT_EQ(r.report.diagonal, 1u);  // the patch between the two rotations' singular curves
    EXPECT_EQ(r.report.trigonal, 0u);
    EXPECT_GE(r.report.diagonal_edges, 1u);
    expect_b_prime_reparameterizes(m, b, r, 1e-9 * 12);
  }
}

/// Three pillowed boxes in a 6 x 6 x 6 grid: the sheets between them carry
/// singular curves on both sides at offsets that leave one block with three
/// corners at one end and one at the other.
Hex_mesh three_pillowed_boxes() {
  Hex_mesh m = generate::grid(6, 6, 6);
  EXPECT_TRUE(generate::pillow_box(m, {0.5, 0.5, 4.5}, {1.5, 4.5, 4.5}));
  EXPECT_TRUE(generate::pillow_box(m, {1.5, 2.5, 0.5}, {3.5, 4.5, 5.5}));
  EXPECT_TRUE(generate::pillow_box(m, {4.5, 2.5, 1.5}, {5.5, 2.5, 5.5}));
  return m;
}

TEST(Correction, CorrectsAPillowedGridByATrigonalPatch) {
  Hex_mesh m = three_pillowed_boxes();
  const Base_complex_info b = analyze_base_complex(m);
  std::size_t trigonal = 0;
  for (const Sheet_row& row : analyze_sheets(m).sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, b.block_lattices, row.edge);
    if (!r.report.problem.empty() || r.report.trigonal == 0) continue;
    ++trigonal;
    std::size_t three_one = 0;  // the trigonal patches' corners: three at one end
    for (const Component_patch& p : r.report.patches)
      if (p.type == Patch_type::trigonal) {
        three_one += std::count(p.right.begin(), p.right.end(), true) % 2 == 1;
        EXPECT_GT(p.left_hexes, 0u);  // the patch cuts its block: hexes go to both sides
        EXPECT_GT(p.right_hexes, 0u);
      }
    EXPECT_EQ(three_one, r.report.trigonal);
    expect_b_prime_reparameterizes(m, b, r, 1e-9 * Boundary_surface(m).diagonal());
  }
  EXPECT_GE(trigonal, 1u);
}

TEST(Correction, RefusesWithAReason) {
  // The pillowed boxes' sheets: Condition 1 sends a middle block's corners
  // to both ends (faces on the boundary, singular ends), or a side is too
  // thin for its diagonal: refused, nothing returned.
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

/// Block l cut in two at lattice coordinate c along axis a.
std::array<Block_lattice, 2> cut_block(const Block_lattice& l, int a, int c) {
  std::array<Block_lattice, 2> parts;
  for (int s = 0; s < 2; ++s) {
    Block_lattice& part = parts[s];
    part.size = l.size;
    part.size[a] = s == 0 ? c : l.size[a] - c;
    for (int k = 0; k <= part.size[2]; ++k)
      for (int j = 0; j <= part.size[1]; ++j)
        for (int i = 0; i <= part.size[0]; ++i) {
          std::array<int, 3> at{i, j, k};
          at[a] += s * c;
          part.vertices.push_back(l.at(at[0], at[1], at[2]));
        }
  }
  return parts;
}

TEST(Correction, SkipsACandidateWhoseBPrimeHasATJunction) {
  // The slab's block structure with block 0 cut in two across z: the cut
  // face ends on the faces of block 0's neighbours, so B' has a T-junction
  // there; the candidates that reach it are refused with the reason, and
  // nothing is returned.
  Hex_mesh m = generate::rotated_edge_slab(10, 8, 3, 5);
  const Base_complex_info b = analyze_base_complex(m);
  std::vector<Block_lattice> blocks = b.block_lattices;
  ASSERT_GE(blocks[0].size[2], 2);
  const auto parts = cut_block(blocks[0], 2, blocks[0].size[2] / 2);
  blocks[0] = parts[0];
  blocks.push_back(parts[1]);
  std::size_t t_junctions = 0;
  for (const Sheet_row& row : analyze_sheets(m).sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, blocks, row.edge);
    if (r.report.problem.rfind("B' has a T-junction of blocks at mesh edge ", 0) == 0) {
      ++t_junctions;
      EXPECT_TRUE(r.block_of_hex.empty());
    }
  }
  EXPECT_GE(t_junctions, 1u);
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

// Every mesh kept comes with its features, carried from the input's through
// the refinement and the removal: on this slab with planar sides they are
// what detection on the mesh itself finds.
TEST(CorrectionRemoval, KeepsEachMeshsFeaturesCarriedFromTheInput) {
  Hex_mesh m = generate::rotated_edge_slab(9, 6, 2, 2);
  Correction_removal_options o;
  o.keep_meshes = true;
  const Correction_removal_report r = remove_by_correction(m, o);
  EXPECT_GE(r.refinements, 1u);
  ASSERT_GE(r.meshes.size(), 1u);
  ASSERT_EQ(r.features.size(), r.meshes.size());
  for (std::size_t i = 0; i < r.meshes.size(); ++i) {
    const Boundary_features detected = detect_features(r.meshes[i]);
    EXPECT_EQ(r.features[i].role, detected.role) << "mesh " << i;
    EXPECT_EQ(r.features[i].edges.size(), detected.edges.size()) << "mesh " << i;
    EXPECT_EQ(r.features[i].corners, 8u) << "mesh " << i;
  }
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
  o.feature_angle = 181;
  EXPECT_NE(correction_removal_options_problem(o), "");
  o.feature_angle = std::nan("");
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

// On pillowed grids (one to three random boxes): every candidate is either
// refused with a reason, nothing returned, or corrected into a B' that is a
// block structure with no block twisted (Condition 2); the removal loop (with its refinements) keeps the
// singularity signature and the singular curves where they were.
RC_GTEST_PROP(Correction, GivesAValidBPrimeOrARefusalOnPillowedGrids, ()) {
  // Sizes and boxes uniform from one drawn seed (a quarter of these meshes
  // have a removal, an eighth a trigonal patch kept).
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const auto pick = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const int nx = pick(5, 8), ny = pick(4, 7), nz = pick(3, 6);
  Hex_mesh m = generate::grid(nx, ny, nz);
  for (int k = pick(1, 3); k > 0; --k) {
    const int x = pick(0, nx - 2), y = pick(0, ny - 2), z = pick(0, nz - 2);
    const int dx = pick(0, nx - 1 - x), dy = pick(0, ny - 1 - y), dz = pick(0, nz - 1 - z);
    generate::pillow_box(m, {x + 0.5, y + 0.5, z + 0.5}, {x + dx + 0.5, y + dy + 0.5, z + dz + 0.5});
  }
  const Base_complex_info b = analyze_base_complex(m);
  RC_PRE(b.valid);
  for (const Sheet_row& row : analyze_sheets(m).sheets) {
    if (!row.candidate) continue;
    const Correction_result r = correct_candidate(m, b.block_lattices, row.edge);
    if (!r.report.problem.empty()) {
      RC_ASSERT(r.block_of_hex.empty());
      continue;
    }
    RC_ASSERT(block_structure_problem(m, Block_partition{r.block_of_hex, {}}) == "");
    for (const Component_patch& p : r.report.patches)  // Condition 2: no twisted block
      RC_ASSERT(!(p.right[0] == p.right[2] && p.right[1] == p.right[3] && p.right[0] != p.right[1]));
  }
  Hex_mesh out = m;
  const Correction_removal_report r = remove_by_correction(out);
  const Base_complex_info a = analyze_base_complex(out);
  RC_ASSERT(a.valid);
  RC_ASSERT(a.components == r.components_after);
  RC_ASSERT(r.components_after <= b.components);
  RC_ASSERT(a.singularity_signature == b.singularity_signature);
  RC_ASSERT(singular_curve_drift(m, out) <= 1e-9 * Boundary_surface(m).diagonal());
  std::size_t trigonal = 0;
  for (const Correction_step& step : r.steps) trigonal += step.correction.trigonal;
  RC_TAG(r.steps.empty() ? "nothing removed" : "removed", trigonal > 0 ? "trigonal" : "no trigonal");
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
