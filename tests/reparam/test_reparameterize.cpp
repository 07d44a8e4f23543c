// The re-parameterization on generated meshes: an affine grid is sampled by
// its affine map, the sizing rounds as reparameterize.h says, folds are
// counted and fall back, the structure is kept, and the result does not
// depend on how the mesh is placed or labelled.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <Eigen/Dense>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hex_volume.h"

namespace hexcmap {
namespace {

Reparam_result reparameterize_own(Hex_mesh& mesh, std::size_t target, Reparam_report& r) {
  const Base_complex_info b = analyze_base_complex(mesh);
  EXPECT_TRUE(b.valid) << b.validity;
  Reparam_options o;
  o.target_hexes = target;
  return reparameterize(mesh, b.block_lattices, o, r);
}

using test::hex_volume;

RC_GTEST_PROP(Reparameterize, AnAffineGridIsSampledByItsAffineMap, ()) {
  const int a = *rc::gen::inRange(1, 5), b = *rc::gen::inRange(1, 5), c = *rc::gen::inRange(1, 5);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> entry(-0.4, 0.4);
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) += entry(rng);
  if (A.determinant() < 0) A.col(0) *= -1;
  RC_PRE(A.determinant() > 0.2);
  Hex_mesh m = generate::grid(a, b, c);
  for (Point3& p : m.points) {
    const Eigen::Vector3d q = A * Eigen::Vector3d(p.data());
    p = {q[0] + 3, q[1] - 1, q[2] + 2};
  }
  const std::size_t target = *rc::gen::inRange<std::size_t>(1, 400);
  Reparam_report r;
  const Reparam_result out = reparameterize_own(m, target, r);
  RC_ASSERT(out.blocks.size() == 1u);
  const auto& n = out.blocks[0].size;
  RC_ASSERT(out.mesh.hexes.size() == static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  RC_ASSERT(r.folded_tets == 0u && r.clamped_points == 0u);
  // Back in grid coordinates, every output point is a lattice point of the
  // box [0,a]x[0,b]x[0,c] cut into n hexes along each of the block's axes
  // (the block frame is one of the grid's frames: its axes in some order).
  const Eigen::Matrix3d inv = A.inverse();
  const auto grid_point = [&](std::uint32_t v) {
    const Point3& p = out.mesh.points[v];
    return Eigen::Vector3d(inv * Eigen::Vector3d(p[0] - 3, p[1] + 1, p[2] - 2));
  };
  const Block_lattice& l = out.blocks[0];
  const Eigen::Vector3d origin = grid_point(l.at(0, 0, 0));
  Eigen::Matrix3d step;
  step.col(0) = (grid_point(l.at(n[0], 0, 0)) - origin) / n[0];
  step.col(1) = (grid_point(l.at(0, n[1], 0)) - origin) / n[1];
  step.col(2) = (grid_point(l.at(0, 0, n[2])) - origin) / n[2];
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i)
        RC_ASSERT((grid_point(l.at(i, j, k)) - origin - step * Eigen::Vector3d(i, j, k)).norm() < 1e-9);
  for (int axis = 0; axis < 3; ++axis) {  // each step is along one grid axis
    int nonzero = 0;
    for (int d = 0; d < 3; ++d) nonzero += std::abs(step(d, axis)) > 1e-9;
    RC_ASSERT(nonzero == 1);
  }
  for (const Hex_vertices& h : out.mesh.hexes) RC_ASSERT(hex_volume(out.mesh, h) > 0);
}

TEST(Remesh, TheLibraryRefusesOptionsOutOfRange) {
  EXPECT_EQ(remesh_options_problem({}), "");
  const auto problem = [](auto change) {
    Remesh_options o;
    change(o);
    return remesh_options_problem(o);
  };
  EXPECT_NE(problem([](Remesh_options& o) { o.target_hexes = max_target_hexes + 1; }), "");
  EXPECT_NE(problem([](Remesh_options& o) { o.feature_angle = std::nan(""); }), "");
  EXPECT_NE(problem([](Remesh_options& o) { o.feature_angle = 200; }), "");
  EXPECT_NE(problem([](Remesh_options& o) { o.hausdorff_target = -1; }), "");
  EXPECT_EQ(problem([](Remesh_options& o) { o.target_hexes = max_target_hexes; }), "");
  Hex_mesh m = generate::grid(2, 2, 2), out;
  Remesh_options bad;
  bad.feature_angle = -1;
  EXPECT_THROW(remesh(m, out, bad), std::invalid_argument);
}

TEST(Reparameterize, SizingTakesTheCountClosestToTheTarget) {
  Hex_mesh m = generate::grid(10, 10, 10);  // one block, one group per axis, delta = 10
  Reparam_report r;
  Reparam_result out = reparameterize_own(m, 8000, r);
  EXPECT_EQ(out.mesh.hexes.size(), 8000u);  // w = 2: 20 per axis
  EXPECT_NEAR(r.w_eq3, 2.0, 1e-12);
  EXPECT_EQ(r.sheet_groups, 3u);
  // N = 1500: w from eq. 3 is cbrt(1.5) = 1.145; 11^3 = 1331 is 169 away,
  // 12^3 = 1728 is 228 away: the bisection keeps 11 per axis. The three
  // groups have one length, so they move together, and 12^3 is farther:
  // the cube stays a cube.
  out = reparameterize_own(m, 1500, r);
  EXPECT_NEAR(r.w_eq3, std::cbrt(1.5), 1e-12);
  EXPECT_EQ(out.mesh.hexes.size(), 1331u);
  // A 10 x 10 x 11 grid: w = cbrt(1500 / 1100) = 1.109 gives 11 x 11 x 12 =
  // 1452 (48 away); 13 along z gives 1573 (73 away), 12 along x and y 1728:
  // it stops at 1452.
  Hex_mesh box = generate::grid(10, 10, 11);
  out = reparameterize_own(box, 1500, r);
  EXPECT_EQ(r.estimated_hexes, 1452u);
  EXPECT_EQ(out.mesh.hexes.size(), 1452u);
  // A 10 x 10 x 30 grid, N = 3400: at w = 1.05 the counts jump together
  // from 10 x 10 x 31 = 3100 to 11 x 11 x 32 = 3872; the bisection keeps
  // 3100 (300 away), then z moves by one three times: 3200, 3300, 3400.
  Hex_mesh slab = generate::grid(10, 10, 30);
  out = reparameterize_own(slab, 3400, r);
  EXPECT_EQ(out.mesh.hexes.size(), 3400u);
  // The least the sizing gives is one hex per B-edge.
  out = reparameterize_own(m, 1, r);
  EXPECT_EQ(out.mesh.hexes.size(), 1u);
}

TEST(Reparameterize, AFoldedBlockIsCountedAndSolvedAgainWithUniformWeights) {
  // An interior vertex of a 4^3 grid pushed past its neighbour: its hexes
  // invert, the mean value map folds there; uniform weights on a block
  // whose boundary is the cube's give the lattice itself, without folds.
  Hex_mesh m = generate::grid(4, 4, 4);
  for (Point3& p : m.points)
    if (p == Point3{1, 1, 1}) p = {2.6, 1, 1};
  Reparam_report r;
  const Reparam_result out = reparameterize_own(m, 64, r);
  EXPECT_GT(r.folded_tets_mean_value, 0u);
  EXPECT_EQ(r.fallback_blocks, 1u);
  EXPECT_EQ(r.folded_tets, 0u);
  EXPECT_EQ(out.mesh.hexes.size(), 64u);
}

TEST(Reparameterize, FoldedFacesAreCountedAndSolvedAgainWithUniformWeights) {
  // Mean value weights on a face are positive, yet over 8 neighbours (both
  // diagonals of each quad) the map can fold where the face is tangled:
  // the inner vertices of a 4 x 4 x 1 grid's two faces moved at random by
  // up to 1.5 edges.  Some of the first 50 such meshes fold; on each, the
  // uniform 4-neighbour weights (a Tutte map onto the square) leave none.
  std::size_t folding = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Hex_mesh m = generate::grid(4, 4, 1);
    std::mt19937_64 rng(seed);
    const auto shift = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53 * 3 - 1.5; };
    for (Point3& p : m.points)
      if (p[0] > 0 && p[0] < 4 && p[1] > 0 && p[1] < 4) p[0] += shift(), p[1] += shift();
    Reparam_report r;
    reparameterize_own(m, 16, r);
    if (r.folded_triangles_mean_value == 0) continue;
    ++folding;
    EXPECT_GE(r.fallback_faces, 1u) << seed;
    EXPECT_EQ(r.folded_triangles, 0u) << seed;
  }
  EXPECT_GT(folding, 0u);
}

TEST(Reparameterize, ABlockStructureWithAWrongLatticeIsRefused) {
  Hex_mesh m = generate::grid(2, 2, 2);
  Base_complex_info b = analyze_base_complex(m);
  Reparam_report r;
  std::vector<Block_lattice> blocks = b.block_lattices;
  blocks[0].vertices.pop_back();
  EXPECT_THROW(reparameterize(m, blocks, {}, r), Block_structure_error);
  blocks = b.block_lattices;
  blocks[0].vertices[0] = static_cast<std::uint32_t>(m.points.size());
  EXPECT_THROW(reparameterize(m, blocks, {}, r), Block_structure_error);
}

TEST(Remesh, ASingularColumnKeepsItsStructureAtSeveralCounts) {
  for (const std::size_t target : {0, 200, 3000}) {
    Hex_mesh m = generate::singular_column(5, 2, 4), out;
    Remesh_options o;
    o.target_hexes = target;
    const Remesh_report r = remesh(m, out, o);
    EXPECT_EQ(r.problem, "") << "target " << target;
    EXPECT_EQ(r.structure_after, r.structure_before);
    const double n = target ? static_cast<double>(target) : static_cast<double>(r.hexes_before);
    EXPECT_LE(std::abs(static_cast<double>(r.hexes_after) - n), 0.1 * n) << "target " << target;
    EXPECT_EQ(r.sj_after.inverted, 0u);
    EXPECT_GE(r.sj_after.min, std::min(0.3, r.sj_before.min) - 1e-12);
  }
}

/// A feature edge list with each edge's ends in order, sorted.
std::vector<std::array<std::uint32_t, 2>> normalized(std::vector<std::array<std::uint32_t, 2>> edges) {
  for (auto& e : edges)
    if (e[0] > e[1]) std::swap(e[0], e[1]);
  std::sort(edges.begin(), edges.end());
  return edges;
}

// The output's roles and feature edges come from the input's.  On a slab of
// one layer with planar sides, detection on the output is exact, and the
// derived features must equal it: corners stay corners, the hex edges along
// the input's feature curves are the output's, and the B-faces across the
// slab, all of whose vertices lie on the boundary, are sampled inside
// (role interior) once the layer is split.
TEST(Reparameterize, CarriesTheInputsFeaturesToTheOutput) {
  Hex_mesh m = generate::rotated_edge_slab(9, 6, 1, 2);
  const Boundary_features in = detect_features(m);
  const Base_complex_info b = analyze_base_complex(m);
  ASSERT_TRUE(b.valid) << b.validity;
  Reparam_options o;
  o.target_hexes = 8 * m.hexes.size();
  o.features = &in;
  Reparam_report rr;
  const Reparam_result r = reparameterize(m, b.block_lattices, o, rr);
  const Boundary_features detected = detect_features(r.mesh);
  ASSERT_EQ(r.features.role.size(), r.mesh.points.size());
  EXPECT_EQ(r.features.role, detected.role);
  EXPECT_EQ(r.features.corners, 8u);
  EXPECT_EQ(r.features.corners, detected.corners);
  EXPECT_EQ(r.features.curve_vertices, detected.curve_vertices);
  EXPECT_EQ(normalized(r.features.edges), normalized(detected.edges));
  EXPECT_GT(std::count(r.features.role.begin(), r.features.role.end(), Vertex_role::interior), 0);
  Reparam_report plain_report;
  EXPECT_TRUE(reparameterize(m, b.block_lattices, {}, plain_report).features.role.empty());
}

/// Rigid-motion invariants of a mesh, in a canonical order: its hexes'
/// volumes and scaled Jacobians, each sorted.
std::pair<std::vector<double>, std::vector<double>> invariants(const Hex_mesh& m) {
  std::vector<double> volumes, sj = scaled_jacobians(m);
  for (const Hex_vertices& h : m.hexes) volumes.push_back(hex_volume(m, h));
  std::sort(volumes.begin(), volumes.end());
  std::sort(sj.begin(), sj.end());
  return {volumes, sj};
}

// Groups of one length up to rounding get one count, and ties go the same
// way in every frame and labelling: the cases RapidCheck found (66 hexes one
// way and 68 the other for 67; 76 and 84 for 79).
TEST(Reparameterize, SizesDoNotDependOnTheLabellingOrFrame) {
  for (const int valence : {5, 6}) {
    const Hex_mesh m = generate::singular_column(valence, 2, 1);
    for (std::uint64_t seed = 0; seed < 20; ++seed)
      for (const std::size_t target : {67u, 79u, 130u, 301u}) {
        Hex_mesh a = m, moved = m;
        std::mt19937_64 rng(seed);
        generate::random_rigid_transform(moved, rng);
        generate::random_relabeling(moved, rng);
        generate::random_hex_frames(moved, rng);
        Reparam_report r1, r2;
        const Reparam_result x = reparameterize_own(a, target, r1), y = reparameterize_own(moved, target, r2);
        EXPECT_EQ(x.mesh.hexes.size(), y.mesh.hexes.size()) << "valence " << valence << ", seed " << seed << ", target " << target;
        // The column's sectors are congruent: every block gets one size.
        std::set<std::array<int, 3>> block_sizes;
        for (const Block_lattice& l : x.blocks) {
          std::array<int, 3> size = l.size;
          std::sort(size.begin(), size.end());
          block_sizes.insert(size);
        }
        EXPECT_EQ(block_sizes.size(), 1u) << "valence " << valence << ", target " << target;
      }
  }
}

RC_GTEST_PROP(Reparameterize, IsEquivariantUnderRigidMotionsAndRelabelings, ()) {
  const int n = *rc::gen::element(3, 5, 6), s = *rc::gen::inRange(1, 3), layers = *rc::gen::inRange(1, 4);
  Hex_mesh m = generate::singular_column(n, s, layers);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  Hex_mesh moved = m;
  generate::random_rigid_transform(moved, rng);
  generate::random_relabeling(moved, rng);
  generate::random_hex_frames(moved, rng);
  const std::size_t target = *rc::gen::inRange<std::size_t>(1, 600);
  Reparam_report r1, r2;
  const Reparam_result a = reparameterize_own(m, target, r1), b = reparameterize_own(moved, target, r2);
  RC_ASSERT(a.mesh.hexes.size() == b.mesh.hexes.size());
  RC_ASSERT(r1.sheet_groups == r2.sheet_groups);
  const auto ia = invariants(a.mesh), ib = invariants(b.mesh);
  for (std::size_t i = 0; i < ia.first.size(); ++i) {
    RC_ASSERT(std::abs(ia.first[i] - ib.first[i]) < 1e-8 * std::max(1.0, std::abs(ia.first[i])));
    RC_ASSERT(std::abs(ia.second[i] - ib.second[i]) < 1e-8);
  }
}

}  // namespace
}  // namespace hexcmap
