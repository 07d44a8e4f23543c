#include <gtest/gtest.h>

#include <random>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::Complex;

#define EXPECT_BASE_COMPLEX_VALID(c)                                  \
  do {                                                                \
    const auto r_ = check_base_complex((c).bc, (c).h, (c).s);         \
    EXPECT_TRUE(r_.ok()) << r_.failed;                                \
  } while (0)

TEST(Frames, NeighbourFramesFollowTheGrid) {
  const int n = 3;
  Hex_mesh mesh = generate::grid(n, n, n);
  Hex_map h;
  build_hex_map(mesh, h);
  auto id = [&](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Dart f = h.hex_darts[id(i, j, k)];
        for (int axis = 0; axis < 3; ++axis)
          for (const int sign : {-1, 1}) {
            const Direction d = static_cast<Direction>(2 * axis + (sign > 0));
            int to[3] = {i, j, k};
            to[axis] += sign;
            const Dart side = side_dart(h.lcc, f, d);
            if (to[axis] < 0 || to[axis] >= n) {
              EXPECT_TRUE(h.lcc.is_free(side, 3));
              continue;
            }
            EXPECT_EQ(hex_id(h.lcc, h.lcc.beta(side, 3)), static_cast<std::uint32_t>(id(to[0], to[1], to[2])));
            // Grid hexes share one orientation: the transported frame is the file frame.
            EXPECT_EQ(neighbour_frame(h.lcc, f, d), h.hex_darts[id(to[0], to[1], to[2])]);
          }
      }
}

TEST(BaseComplex, GridIsOneBlock) {
  Complex c(generate::grid(4, 3, 2));
  EXPECT_TRUE(c.bc.error.empty()) << c.bc.error;
  EXPECT_EQ(c.bc.components, 1u);
  ASSERT_EQ(c.bc.blocks.size(), 1u);
  EXPECT_EQ(c.bc.nodes, 8u);
  EXPECT_EQ(c.bc.edges, 12u);
  EXPECT_EQ(c.bc.faces, 6u);
  EXPECT_EQ(c.bc.singular_edges, 12u);  // the box edges are B1 curves
  EXPECT_EQ(c.bc.euler, 1);
  const auto size = c.bc.blocks[0].size;
  EXPECT_EQ(size[0] * size[1] * size[2], 24);
  EXPECT_BASE_COMPLEX_VALID(c);
}

class ColumnComplex : public ::testing::TestWithParam<int> {};

TEST_P(ColumnComplex, OneBlockPerSector) {
  const int n = GetParam();
  Complex c(generate::singular_column(n, 2, 3));
  EXPECT_EQ(c.bc.components, static_cast<std::size_t>(n));
  EXPECT_EQ(c.bc.blocks.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(c.bc.cut_surfaces, 0u);
  // Nodes: axis ends + sector corners and spoke ends on both rims.
  EXPECT_EQ(c.bc.nodes, static_cast<std::size_t>(2 + 4 * n));
  EXPECT_EQ(c.bc.edges, static_cast<std::size_t>(8 * n + 1));
  EXPECT_EQ(c.bc.faces, static_cast<std::size_t>(5 * n));
  EXPECT_EQ(c.bc.euler, 1);
  for (const Block& b : c.bc.blocks) {
    EXPECT_EQ(b.size[0] * b.size[1] * b.size[2], 2 * 2 * 3);
  }
  EXPECT_BASE_COMPLEX_VALID(c);
}

INSTANTIATE_TEST_SUITE_P(Valences, ColumnComplex, ::testing::Values(3, 5, 6));

TEST(BaseComplex, RingWithoutNodeIsCut) {
  for (const int n : {3, 5}) {
    Complex c(generate::singular_torus(n, 1, 8));
    EXPECT_TRUE(c.bc.error.empty()) << c.bc.error;
    EXPECT_EQ(c.bc.components, static_cast<std::size_t>(n));
    EXPECT_EQ(c.bc.cut_surfaces, 2u);
    EXPECT_EQ(c.bc.blocks.size(), static_cast<std::size_t>(2 * n));
    EXPECT_EQ(c.bc.euler, 0);
    EXPECT_BASE_COMPLEX_VALID(c);
  }
}

TEST(BaseComplex, PillowedBoxKeepsInvariants) {
  Hex_mesh m = generate::grid(5, 5, 5);
  ASSERT_TRUE(generate::pillow_box(m, {1, 1, 1}, {3, 3, 3}));
  Complex c(std::move(m));
  EXPECT_TRUE(c.bc.error.empty()) << c.bc.error;
  EXPECT_EQ(c.bc.euler, 1);
  EXPECT_BASE_COMPLEX_VALID(c);
  std::size_t hexes = 0;
  for (const Block& b : c.bc.blocks) hexes += static_cast<std::size_t>(b.size[0]) * b.size[1] * b.size[2];
  EXPECT_EQ(hexes, c.h.number_of_hexes());
}

TEST(BaseComplex, DartLinksWalkTheRightCells) {
  Complex c(generate::singular_column(5, 2, 3));
  Lcc& b = c.bc.map.lcc;
  for (auto d = b.darts().begin(); d != b.darts().end(); ++d) {
    const Dart hd = h_dart(c.bc, c.h, d);
    EXPECT_EQ(vertex_id(c.h.lcc, hd), c.bc.node_vertex[vertex_id(b, d)]);
    const auto chain = edge_chain(c.bc, c.h, d);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      EXPECT_EQ(vertex_id(c.h.lcc, c.h.lcc.beta(chain[i], 1)), vertex_id(c.h.lcc, chain[i + 1]));
    // The chain ends at the B-edge's other node.
    EXPECT_EQ(vertex_id(c.h.lcc, c.h.lcc.beta(chain.back(), 1)), c.bc.node_vertex[vertex_id(b, b.beta(d, 1))]);
    const auto quads = face_quads(c.bc, c.h, d);
    EXPECT_FALSE(quads.empty());
    for (const Dart q : quads) {
      const auto& flags = c.bc.quad_flags[6 * std::size_t(c.h.lcc.info(q).hex) + c.h.lcc.info(q).slot / 4];
      EXPECT_NE(flags, 0) << "a B-face quad is neither separation nor boundary";
    }
  }
}

TEST(BaseComplex, CountsDoNotDependOnNumbering) {
  Complex a(generate::singular_column(6, 2, 2));
  std::mt19937_64 rng(5);
  Hex_mesh m = generate::singular_column(6, 2, 2);
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  generate::random_rigid_transform(m, rng);
  Complex b(std::move(m));
  EXPECT_EQ(a.bc.components, b.bc.components);
  EXPECT_EQ(a.bc.nodes, b.bc.nodes);
  EXPECT_EQ(a.bc.edges, b.bc.edges);
  EXPECT_EQ(a.bc.faces, b.bc.faces);
  EXPECT_BASE_COMPLEX_VALID(b);
}

TEST(BaseComplexInvariants, ReportNamesTheBrokenInvariant) {
  Complex c(generate::singular_column(3, 2, 2));
  c.bc.hex_block[0] = c.bc.hex_block[0] == 0 ? 1 : 0;
  auto r = check_base_complex(c.bc, c.h, c.s);
  EXPECT_EQ(r.failed.substr(0, 2), "B3") << r.failed;
  Complex d(generate::singular_column(3, 2, 2));
  d.bc.euler += 1;
  r = check_base_complex(d.bc, d.h, d.s);
  EXPECT_EQ(r.failed.substr(0, 2), "B2") << r.failed;
  Complex e(generate::singular_column(3, 2, 2));
  e.bc.error = "simulated";
  EXPECT_EQ(check_base_complex(e.bc, e.h, e.s).failed.substr(0, 2), "B1");
}

}  // namespace
}  // namespace hexcmap
