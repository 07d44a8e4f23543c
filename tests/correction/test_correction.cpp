// Tests of the candidate correction (correction/correction.h, §4.4) and of
// its removal loop (correction/remove.h) on generated meshes.
#include "hexcmap/correction/correction.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <unordered_map>

#include "hexcmap/correction/remove.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

/// The irregular edges of a mesh as segments (vertex pairs).
std::vector<std::array<std::uint32_t, 2>> irregular_edges(const Hex_mesh& m) {
  std::unordered_map<std::uint64_t, int> around;
  std::map<std::array<std::uint32_t, 4>, int> quads;
  const auto key = [](const Hex_vertices& h, const std::array<int, 4>& f) {
    std::array<std::uint32_t, 4> k{h[f[0]], h[f[1]], h[f[2]], h[f[3]]};
    std::sort(k.begin(), k.end());
    return k;
  };
  for (const Hex_vertices& h : m.hexes) {
    for (const auto& e : hex_edges) ++around[edge_key(h[e[0]], h[e[1]])];
    for (const auto& f : hex_faces_outward) ++quads[key(h, f)];
  }
  std::set<std::uint64_t> boundary;
  for (const Hex_vertices& h : m.hexes)
    for (const auto& f : hex_faces_outward)
      if (quads[key(h, f)] == 1)
        for (int i = 0; i < 4; ++i) boundary.insert(edge_key(h[f[i]], h[f[(i + 1) % 4]]));
  std::vector<std::array<std::uint32_t, 2>> out;
  for (const auto& [e, n] : around)
    if (n != (boundary.count(e) ? 2 : 4))
      out.push_back({static_cast<std::uint32_t>(e >> 32), static_cast<std::uint32_t>(e & 0xffffffffu)});
  return out;
}

double segment_distance(const Point3& p, const Point3& a, const Point3& b) {
  const Point3 ab = sub(b, a), ap = sub(p, a);
  const double t = std::clamp(dot(ap, ab) / std::max(dot(ab, ab), 1e-300), 0.0, 1.0);
  return distance(p, Point3{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]});
}

/// The largest distance from a vertex of an irregular edge of `out` to the
/// irregular edges of `in`.
double singular_curve_drift(const Hex_mesh& in, const Hex_mesh& out) {
  const auto segments = irregular_edges(in);
  double worst = 0;
  for (const auto& e : irregular_edges(out))
    for (const std::uint32_t v : e) {
      double best = HUGE_VAL;
      for (const auto& s : segments)
        best = std::min(best, segment_distance(out.points[v], in.points[s[0]], in.points[s[1]]));
      worst = std::max(worst, best);
    }
  return worst;
}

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
