// The re-parameterization from a general block structure (a partition of
// the hexes, block_structure.h): the lattice path is the general one, zig-zag
// blocks are accepted and sampled on their faces, and a block that is no
// topological cube is refused with the reason.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <string>

#include <Eigen/Dense>

#include "hexcmap/generate/generators.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hex_volume.h"

namespace hexcmap {
namespace {

using test::hex_volume;

/// Cell (i, j, k) of a generate::grid hex, from its lowest corner.
std::array<int, 3> cell_of(const Hex_mesh& m, const Hex_vertices& h) {
  std::array<int, 3> c{1 << 30, 1 << 30, 1 << 30};
  for (const std::uint32_t v : h)
    for (int d = 0; d < 3; ++d) c[d] = std::min(c[d], static_cast<int>(std::lround(m.points[v][d])));
  return c;
}

/// A partition of a grid: block of each hex by its cell.
template <class Fn>
Block_partition partition_of_grid(const Hex_mesh& m, Fn&& block_of_cell) {
  Block_partition p;
  for (const Hex_vertices& h : m.hexes) p.block_of_hex.push_back(block_of_cell(cell_of(m, h)));
  return p;
}

/// The quads between hexes of different blocks, as 4 points each.
std::vector<std::array<Point3, 4>> block_interfaces(const Hex_mesh& m, const Block_partition& p) {
  const std::vector<std::uint32_t> partner = quad_partners(m);
  std::vector<std::array<Point3, 4>> quads;
  for (std::uint32_t q = 0; q < partner.size(); ++q)
    if (partner[q] != ~0u && partner[q] > q && p.block_of_hex[q / 6] != p.block_of_hex[partner[q] / 6]) {
      std::array<Point3, 4> a{};
      for (int c = 0; c < 4; ++c) a[c] = m.points[m.hexes[q / 6][hex_faces_outward[q % 6][c]]];
      quads.push_back(a);
    }
  return quads;
}

/// Distance from x to the nearest of axis-aligned quads.
double distance_to(const Point3& x, const std::vector<std::array<Point3, 4>>& quads) {
  double best = 1e300;
  for (const auto& q : quads) {
    double d2 = 0;
    for (int d = 0; d < 3; ++d) {
      double lo = q[0][d], hi = q[0][d];
      for (const Point3& p : q) lo = std::min(lo, p[d]), hi = std::max(hi, p[d]);
      const double out = std::max({lo - x[d], 0.0, x[d] - hi});
      d2 += out * out;
    }
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

/// Output vertices two blocks' lattices share.
std::vector<std::uint32_t> shared_vertices(const Block_lattice& a, const Block_lattice& b) {
  std::set<std::uint32_t> in_a(a.vertices.begin(), a.vertices.end());
  std::vector<std::uint32_t> shared;
  for (const std::uint32_t v : std::set<std::uint32_t>(b.vertices.begin(), b.vertices.end()))
    if (in_a.count(v)) shared.push_back(v);
  return shared;
}

/// What reparameterize throws on `p` ("" if nothing), checked to be what
/// block_structure_problem (step 1 alone) says.
std::string structure_error(const Hex_mesh& m, const Block_partition& p) {
  Reparam_report r;
  std::string thrown;
  try {
    reparameterize(m, p, {}, r);
  } catch (const Block_structure_error& e) {
    thrown = e.what();
  }
  EXPECT_EQ(block_structure_problem(m, p), thrown);
  return thrown;
}

TEST(BlockPartition, AGridCutByAStaircaseIsSampledOnTheStaircase) {
  // 6 x 6 x 3 cells; block 0 below the staircase j < h(i) = 5, 4, 3, 2, 1, 1:
  // both blocks are topological cubes, their common face a zig-zag patch
  // whose boundary vertices have valence 1 or 3 within it.
  const Hex_mesh m = generate::grid(6, 6, 3);
  constexpr std::array<int, 6> h = {5, 4, 3, 2, 1, 1};
  const Block_partition p = partition_of_grid(m, [&](const std::array<int, 3>& c) { return c[1] < h[c[0]] ? 0u : 1u; });
  EXPECT_EQ(block_structure_problem(m, p), "");
  Reparam_options o;
  o.target_hexes = 108;
  Reparam_report r;
  const Reparam_result out = reparameterize(m, p, o, r);
  EXPECT_EQ(r.blocks, 2u);
  EXPECT_EQ(out.blocks.size(), 2u);
  EXPECT_EQ(r.b_faces, 11u);  // 5 + 5 on the box, 1 between
  EXPECT_EQ(r.nodes, 12u);
  EXPECT_EQ(r.folded_tets, 0u);
  EXPECT_EQ(r.clamped_points, 0u);
  EXPECT_NEAR(static_cast<double>(out.mesh.hexes.size()), 108.0, 0.2 * 108);
  for (const Hex_vertices& hex : out.mesh.hexes) EXPECT_GT(hex_volume(out.mesh, hex), 0);
  const auto staircase = block_interfaces(m, p);
  const std::vector<std::uint32_t> cut = shared_vertices(out.blocks[0], out.blocks[1]);
  EXPECT_GT(cut.size(), 20u);
  for (const std::uint32_t v : cut) EXPECT_LT(distance_to(out.mesh.points[v], staircase), 1e-9) << v;
}

TEST(BlockPartition, ABlockThatIsNoCubeIsRefusedWithTheReason) {
  const Hex_mesh m = generate::grid(4, 4, 1);
  // An L-shaped block around a 2 x 2 one: its two inner sides meet at a
  // regular edge (no B-edge between them), so it has 7 faces.
  EXPECT_EQ(structure_error(m, partition_of_grid(m, [](const std::array<int, 3>& c) {
              return c[0] >= 2 && c[1] >= 2 ? 1u : 0u;
            })),
            "block structure: block 0: 7 faces");
  // A ring around a 2 x 2 core: top and bottom are annuli, the inner side
  // one patch (its corners are regular edges): 7 faces.
  const std::string hole = structure_error(m, partition_of_grid(m, [](const std::array<int, 3>& c) {
    return c[0] >= 1 && c[0] <= 2 && c[1] >= 1 && c[1] <= 2 ? 1u : 0u;
  }));
  EXPECT_EQ(hole, "block structure: block 0: 7 faces");
  // Block numbers must cover 0..B-1; ids must match the hexes.
  Block_partition gap = partition_of_grid(m, [](const std::array<int, 3>& c) { return c[0] < 2 ? 0u : 2u; });
  EXPECT_EQ(structure_error(m, gap), "block structure: block 1: no hexes");
  gap.block_of_hex.pop_back();
  EXPECT_NE(structure_error(m, gap), "");
  // A cut quad on the mesh's boundary is no cut.
  Block_partition one = partition_of_grid(m, [](const std::array<int, 3>&) { return 0u; });
  one.cut_quads = {0};
  EXPECT_NE(structure_error(m, one).find("cut quad 0"), std::string::npos);
}

TEST(BlockPartition, AFaceWithANodeInsideASideIsRefused) {
  // An L-shaped 4 x 4 x 2 grid (cells i < 2, j >= 2 removed): block 0 the
  // corner cells i, j < 2, block 1 the cells i >= 2, j < 2, the arm i, j >= 2
  // cut at z = 1 into blocks 2 and 3.  That cut meets block 0 at one point
  // of its edge along the re-entrant corner, a node: block 0 keeps 6 faces,
  // but two of them have 5 corners.
  const Hex_mesh grid = generate::grid(4, 4, 2);
  Hex_mesh m;
  std::vector<std::uint32_t> id(grid.points.size(), ~0u);
  for (const Hex_vertices& h : grid.hexes) {
    const auto c = cell_of(grid, h);
    if (c[0] < 2 && c[1] >= 2) continue;
    Hex_vertices k{};
    for (int v = 0; v < 8; ++v) {
      if (id[h[v]] == ~0u) id[h[v]] = static_cast<std::uint32_t>(m.points.size()), m.points.push_back(grid.points[h[v]]);
      k[v] = id[h[v]];
    }
    m.hexes.push_back(k);
  }
  const std::string e = structure_error(m, partition_of_grid(m, [](const std::array<int, 3>& c) {
    return c[1] < 2 ? (c[0] < 2 ? 0u : 1u) : (c[2] < 1 ? 2u : 3u);
  }));
  EXPECT_EQ(e.rfind("block structure: block 0: face ", 0), 0u) << e;
  EXPECT_NE(e.find(" has 5 corners"), std::string::npos) << e;
}

TEST(BlockPartition, ABlockGluedToItselfAcrossACutIsSampledOnce) {
  // A grid bent into a solid torus (cell i of nx around the ring, j its
  // height, k its radius), one block cut open at i = 0: its x = 0 and x = 1
  // faces are one B-face, its 4 edges around the ring closed B-edges from
  // a node to itself.  The cut is sampled once: no two output points meet.
  const int nx = 8, ny = 2, nz = 3;
  const Hex_mesh g = generate::grid(nx, ny, nz);
  const double pi = std::acos(-1.0);
  Hex_mesh m;
  const auto id = [&](std::uint32_t v) {
    const std::uint32_t i = v % (nx + 1), rest = v / (nx + 1);
    return rest * nx + i % nx;
  };
  m.points.resize(static_cast<std::size_t>(nx) * (ny + 1) * (nz + 1));
  for (std::uint32_t v = 0; v < g.points.size(); ++v) {
    const Point3& p = g.points[v];
    const double angle = 2 * pi * p[0] / nx, r = 5 + p[2];
    m.points[id(v)] = {r * std::cos(angle), r * std::sin(angle), p[1]};
  }
  Block_partition one;
  for (std::uint32_t h = 0; h < g.hexes.size(); ++h) {
    Hex_vertices k{};
    for (int c = 0; c < 8; ++c) k[c] = id(g.hexes[h][c]);
    m.hexes.push_back(k);
    one.block_of_hex.push_back(0);
    if (h % nx == 0) one.cut_quads.push_back(h * 6 + 4);  // side 4: x = 0
  }
  Reparam_options o;
  o.target_hexes = 2 * m.hexes.size();
  Reparam_report r;
  const Reparam_result out = reparameterize(m, one, o, r);
  EXPECT_EQ(r.blocks, 1u);
  EXPECT_EQ(r.nodes, 4u);
  EXPECT_EQ(r.b_edges, 8u);
  EXPECT_EQ(r.b_faces, 5u);
  EXPECT_EQ(r.folded_tets, 0u);
  EXPECT_NEAR(static_cast<double>(out.mesh.hexes.size()), 2.0 * m.hexes.size(), 0.25 * m.hexes.size());
  for (const Hex_vertices& h : out.mesh.hexes) EXPECT_GT(hex_volume(out.mesh, h), 0);
  std::vector<Point3> p = out.mesh.points;
  std::sort(p.begin(), p.end());
  double closest = 1e300;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size() && p[b][0] - p[a][0] < 1e-3; ++b)
      closest = std::min(closest, (Eigen::Vector3d(p[a].data()) - Eigen::Vector3d(p[b].data())).norm());
  EXPECT_GT(closest, 1e-3);
  // Without the cut the block is a solid torus: no cube.
  one.cut_quads.clear();
  EXPECT_NE(structure_error(m, one), "");
}

/// Points of a mesh in a canonical order, and its hexes' volumes sorted.
std::vector<Point3> sorted_points(const Hex_mesh& m) {
  std::vector<Point3> p = m.points;
  std::sort(p.begin(), p.end());
  return p;
}

void expect_same_points(const Hex_mesh& a, const Hex_mesh& b) {
  RC_ASSERT(a.hexes.size() == b.hexes.size());
  RC_ASSERT(a.points.size() == b.points.size());
  // Sorting by coordinates breaks ties by rounding: match each point of a to its nearest in b.
  const std::vector<Point3> pa = sorted_points(a), pb = sorted_points(b);
  for (const Point3& x : pa) {
    const auto lo = std::lower_bound(pb.begin(), pb.end(), Point3{x[0] - 1e-9, -1e300, -1e300});
    double best = 1e300;
    for (auto it = lo; it != pb.end() && (*it)[0] <= x[0] + 1e-9; ++it) best = std::min(best, (Eigen::Vector3d((*it).data()) - Eigen::Vector3d(x.data())).norm());
    RC_ASSERT(best < 1e-9);
  }
  std::vector<double> va, vb;
  for (const Hex_vertices& h : a.hexes) va.push_back(hex_volume(a, h));
  for (const Hex_vertices& h : b.hexes) vb.push_back(hex_volume(b, h));
  std::sort(va.begin(), va.end());
  std::sort(vb.begin(), vb.end());
  for (std::size_t i = 0; i < va.size(); ++i) RC_ASSERT(std::abs(va[i] - vb[i]) < 1e-9 * std::max(1.0, std::abs(va[i])));
}

RC_GTEST_PROP(BlockPartition, TheGeneralPathOnALatticeStructureIsTheLatticePath, ()) {
  Hex_mesh m = *rc::gen::element(0, 1) == 0
                   ? generate::singular_column(*rc::gen::element(3, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 4))
                   : generate::grid(*rc::gen::inRange(1, 5), *rc::gen::inRange(1, 5), *rc::gen::inRange(1, 5));
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);  // the general path's frames follow the numbering, the lattices' do not
  generate::random_hex_frames(m, rng);
  const Base_complex_info b = analyze_base_complex(m);
  RC_ASSERT(b.valid);
  Reparam_options o;
  o.target_hexes = *rc::gen::inRange<std::size_t>(1, 600);
  Block_partition p = block_partition_of(m, b.block_lattices);
  Reparam_report r1, r2, r3;
  const Reparam_result lattice = reparameterize(m, b.block_lattices, o, r1);
  const Reparam_result general = reparameterize(m, p, o, r2);
  RC_ASSERT(r1.blocks == r2.blocks && r1.b_edges == r2.b_edges && r1.b_faces == r2.b_faces && r1.nodes == r2.nodes);
  RC_ASSERT(r1.sheet_groups == r2.sheet_groups);
  expect_same_points(lattice.mesh, general.mesh);
  // Block numbers in another order: the same points.
  std::vector<std::uint32_t> order(r1.blocks);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  for (std::uint32_t& x : p.block_of_hex) x = order[x];
  const Reparam_result shuffled = reparameterize(m, p, o, r3);
  expect_same_points(general.mesh, shuffled.mesh);
}

RC_GTEST_PROP(BlockPartition, ARandomStaircasePartitionOfAGridIsAccepted, ()) {
  // Cuts a = 0..m-1 at heights j = base_a + step_a(i, k), step_a in {0, 1}
  // monotone (i >= threshold_a(k), thresholds non-increasing in k); bases
  // 3 apart, so the cuts never touch.
  const int cuts = *rc::gen::inRange(1, 4), nx = *rc::gen::inRange(2, 7), nz = *rc::gen::inRange(1, 5);
  const int ny = 3 * cuts + 2;
  std::vector<int> base(cuts);
  std::vector<std::vector<int>> threshold(cuts, std::vector<int>(nz));
  for (int a = 0; a < cuts; ++a) {
    base[a] = 1 + 3 * a;
    int t = *rc::gen::inRange(0, nx + 1);
    for (int k = 0; k < nz; ++k) threshold[a][k] = t = *rc::gen::inRange(0, t + 1);
  }
  const Hex_mesh m = generate::grid(nx, ny, nz);
  const Block_partition p = partition_of_grid(m, [&](const std::array<int, 3>& c) {
    std::uint32_t block = 0;
    for (int a = 0; a < cuts; ++a) block += c[1] >= base[a] + (c[0] >= threshold[a][c[2]] ? 1 : 0);
    return block;
  });
  Reparam_options o;
  o.target_hexes = *rc::gen::inRange<std::size_t>(1, 2 * m.hexes.size());
  Reparam_report r;
  const Reparam_result out = reparameterize(m, p, o, r);
  RC_ASSERT(out.blocks.size() == static_cast<std::size_t>(cuts + 1));
  RC_ASSERT(r.folded_tets == 0u);
  std::size_t hexes = 0;
  for (const Block_lattice& l : out.blocks) hexes += l.hexes();
  RC_ASSERT(out.mesh.hexes.size() == hexes);
  for (const Hex_vertices& h : out.mesh.hexes) RC_ASSERT(hex_volume(out.mesh, h) > 0);
  const auto cut = block_interfaces(m, p);
  for (std::size_t a = 0; a + 1 < out.blocks.size(); ++a)
    for (const std::uint32_t v : shared_vertices(out.blocks[a], out.blocks[a + 1]))
      RC_ASSERT(distance_to(out.mesh.points[v], cut) < 1e-9);
}

}  // namespace
}  // namespace hexcmap
