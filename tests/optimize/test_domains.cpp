// The structure optimization of §5.3 on generated meshes: the exponential
// map closes a valence-n fan into a regular one; a singular curve pushed off
// its place is moved back; a pass never inverts a hex, never lowers the
// minimum, moves no boundary vertex and keeps the block structure; the
// parallel pass gives the serial one's mesh.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/optimize/domains.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"

namespace hexcmap {
namespace {

constexpr double pi = 3.14159265358979323846;

double angle_of(const std::array<double, 2>& p) {
  const double a = std::atan2(p[1], p[0]);
  return a < 0 ? a + 2 * pi : a;
}

RC_GTEST_PROP(FanParameter, ClosesAValenceNFanIntoARegularOne, ()) {
  const int n = *rc::gen::element(3, 5, 6);
  const int s = *rc::gen::inRange(0, n);
  const double i = *rc::gen::inRange(1, 400) / 40.0, j = *rc::gen::inRange(1, 400) / 40.0;
  const auto p = fan_parameter(i, j, s, n);
  // The quarter plane of block s becomes the sector [2 pi s / n, 2 pi (s + 1) / n],
  // angles scaled by 4 / n and radii raised to 4 / n (a conformal map).
  const double t = 4.0 / n, phi = std::atan2(j, i);
  RC_ASSERT(std::abs(std::hypot(p[0], p[1]) - std::pow(std::hypot(i, j), t)) < 1e-12);
  const double expected = t * phi + 2 * pi * s / n;
  RC_ASSERT(std::abs(std::remainder(angle_of(p) - expected, 2 * pi)) < 1e-12);
  // Neighbours agree on the face they share: block s's x = 0 face is block s + 1's y = 0 face.
  const auto left = fan_parameter(0, j, s, n), right = fan_parameter(j, 0, (s + 1) % n, n);
  RC_ASSERT(std::abs(left[0] - right[0]) < 1e-12);
  RC_ASSERT(std::abs(left[1] - right[1]) < 1e-12);
  // The two faces of a block meet at 2 pi / n, the angle of a regular n-fan's sector.
  const double opening = std::remainder(angle_of(fan_parameter(0, 1, s, n)) - angle_of(fan_parameter(1, 0, s, n)), 2 * pi);
  RC_ASSERT(std::abs(opening - 2 * pi / n) < 1e-12);
}

TEST(FanParameter, IsARotationForValenceFour) {
  for (int s = 0; s < 4; ++s) {
    const auto p = fan_parameter(3, 2, s, 4);
    const double c = std::cos(s * pi / 2), d = std::sin(s * pi / 2);
    EXPECT_NEAR(p[0], 3 * c - 2 * d, 1e-12);
    EXPECT_NEAR(p[1], 3 * d + 2 * c, 1e-12);
  }
}

/// The mesh re-sampled from its own base-complex (as remesh does it), with
/// the lattices the optimization takes.
Reparam_result resampled(Hex_mesh mesh, std::size_t target = 0) {
  const Base_complex_info b = analyze_base_complex(mesh);
  EXPECT_TRUE(b.valid) << b.validity;
  Reparam_options o;
  o.target_hexes = target;
  Reparam_report r;
  return reparameterize(mesh, b.block_lattices, o, r);
}

std::set<std::uint32_t> boundary_vertices(const Hex_mesh& mesh) {
  std::set<std::uint32_t> out;
  for (const auto& q : boundary_quads(mesh)) out.insert(q.begin(), q.end());
  return out;
}

struct Structure {
  std::size_t nodes, edges, faces, components;
  std::string signature;
  bool operator==(const Structure&) const = default;
};
Structure structure_of(Hex_mesh mesh) {
  const Base_complex_info b = analyze_base_complex(mesh);
  return {b.nodes, b.edges, b.faces, b.components, b.singularity_signature};
}

TEST(OptimizeDomains, FindsTheEdgeAndFaceDomainsOfAColumn) {
  for (const int n : {3, 5, 6}) {
    Reparam_result r = resampled(generate::singular_column(n, 2, 3));
    const Domain_report d = optimize_domains(r.mesh, r.blocks);
    EXPECT_EQ(d.edge_domains, 1u) << "valence " << n;  // the axis; the rim curves lie on the boundary
    EXPECT_EQ(d.face_domains, static_cast<std::size_t>(n)) << "valence " << n;  // the n faces between sectors
  }
}

TEST(OptimizeDomains, MovesAPushedSingularCurveBack) {
  for (const int n : {3, 5}) {
    Reparam_result r = resampled(generate::singular_column(n, 3, 4));
    Hex_mesh& m = r.mesh;
    // Push the axis' inner points towards the first sector by 0.4 of its edge length.
    const Block_lattice& first = r.blocks.front();
    std::vector<std::uint32_t> axis;
    for (std::uint32_t v = 0; v < m.points.size(); ++v) {
      std::size_t blocks_holding = 0;
      for (const Block_lattice& l : r.blocks) blocks_holding += std::count(l.vertices.begin(), l.vertices.end(), v) > 0;
      if (blocks_holding == static_cast<std::size_t>(n)) axis.push_back(v);
    }
    ASSERT_GE(axis.size(), 2u);
    const Point3 centre = m.points[first.at(1, 1, 1)];
    const Quality_summary placed = summarize_quality(m);
    std::vector<Point3> original;
    for (const std::uint32_t v : axis) original.push_back(m.points[v]);
    const std::set<std::uint32_t> boundary = boundary_vertices(m);
    for (const std::uint32_t v : axis) {
      if (boundary.count(v)) continue;
      for (int d = 0; d < 2; ++d) m.points[v][d] += 0.4 * (centre[d] - m.points[v][d]);
    }
    const Quality_summary pushed = summarize_quality(m);
    ASSERT_LT(pushed.min, placed.min);
    const Domain_report d = optimize_domains(m, r.blocks);
    EXPECT_GT(d.taken, 0u);
    EXPECT_GT(d.after.min, pushed.min + 0.5 * (placed.min - pushed.min)) << "valence " << n;
    for (std::size_t a = 0; a < axis.size(); ++a) {
      if (boundary.count(axis[a])) continue;
      const double back = std::hypot(m.points[axis[a]][0] - original[a][0], m.points[axis[a]][1] - original[a][1]);
      const double off = 0.4 * std::hypot(centre[0] - original[a][0], centre[1] - original[a][1]);
      EXPECT_LT(back, 0.5 * off) << "valence " << n << ", axis point " << a;
    }
  }
}

RC_GTEST_PROP(OptimizeDomains, NeverInvertsMovesTheBoundaryOrChangesTheStructure, ()) {
  const int kind = *rc::gen::inRange(0, 3);
  Hex_mesh start = kind == 0   ? generate::singular_column(*rc::gen::element(3, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 4))
                   : kind == 1 ? generate::rotated_edge_slab(7, 5, *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 3))
                               : generate::offset_pillow_pair(2, 2, *rc::gen::inRange(0, 2));
  Reparam_result r = resampled(std::move(start));
  Hex_mesh& m = r.mesh;
  // Jitter the inner vertices: the singular curves and B-faces leave their places.
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  const std::set<std::uint32_t> boundary = boundary_vertices(m);
  double shortest = 1e300;
  for (const auto& h : m.hexes)
    for (const auto& e : hex_edges) {
      const Point3 &a = m.points[h[e[0]]], &b = m.points[h[e[1]]];
      shortest = std::min(shortest, std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]));
    }
  std::uniform_real_distribution<double> jitter(-0.15 * shortest, 0.15 * shortest);
  for (std::uint32_t v = 0; v < m.points.size(); ++v)
    if (!boundary.count(v))
      for (double& x : m.points[v]) x += jitter(rng);
  const Structure before = structure_of(m);
  const std::vector<double> sj_before = scaled_jacobians(m);
  const Hex_mesh copy = m;
  const Domain_report d = optimize_domains(m, r.blocks);
  RC_ASSERT(m.hexes == copy.hexes);
  for (const std::uint32_t v : boundary) RC_ASSERT(m.points[v] == copy.points[v]);
  const std::set<std::uint32_t> boundary_after = boundary_vertices(m);
  RC_ASSERT(boundary_after == boundary);
  const std::vector<double> sj_after = scaled_jacobians(m);
  for (std::size_t h = 0; h < sj_after.size(); ++h)
    if (sj_before[h] > 0) RC_ASSERT(sj_after[h] > 0);
  RC_ASSERT(d.after.min >= d.before.min);
  RC_ASSERT(summarize_quality(m).min >= summarize_quality(copy).min);
  RC_ASSERT(structure_of(m) == before);
}

TEST(OptimizeDomains, TheParallelPassGivesTheSerialMesh) {
  Reparam_result r = resampled(generate::rotated_edge_slab(9, 6, 3, 2), 900);
  std::mt19937_64 rng(7);
  const std::set<std::uint32_t> boundary = boundary_vertices(r.mesh);
  std::uniform_real_distribution<double> jitter(-0.03, 0.03);
  for (std::uint32_t v = 0; v < r.mesh.points.size(); ++v)
    if (!boundary.count(v))
      for (double& x : r.mesh.points[v]) x += jitter(rng);
  Hex_mesh serial = r.mesh, parallel = r.mesh;
  Domain_options one, two;
  one.threads = 1, two.threads = 2;
  const Domain_report a = optimize_domains(serial, r.blocks, one), b = optimize_domains(parallel, r.blocks, two);
  EXPECT_GT(a.taken, 0u);
  EXPECT_EQ(a.taken, b.taken);
  EXPECT_EQ(serial.points, parallel.points);
}

TEST(OptimizeDomains, RefusesANegativePassCount) {
  Reparam_result r = resampled(generate::singular_column(3, 1, 1));
  Domain_options o;
  o.max_passes = -1;
  EXPECT_THROW(optimize_domains(r.mesh, r.blocks, o), std::invalid_argument);
}

}  // namespace
}  // namespace hexcmap
