#include <gtest/gtest.h>

#include <random>

#include "hexcmap/generate/generators.h"
#include "hexcmap/singularity/singularity.h"
#include "test_support.h"

namespace hexcmap {
namespace {

Singularity_structure singularity_of(Hex_mesh mesh) {
  Hex_map map;
  build_hex_map(mesh, map);
  return extract_singularity(map);
}

TEST(EdgeValence, GridEdges) {
  Hex_mesh mesh = generate::grid(2, 2, 2);
  Hex_map map;
  build_hex_map(mesh, map);
  // Frame dart of hex 0 runs 0 -> 1 on a box edge: boundary valence 1.
  const Edge_valence corner = edge_valence(map.lcc, map.hex_darts[0]);
  EXPECT_TRUE(corner.boundary);
  EXPECT_EQ(corner.valence, 1);
  EXPECT_EQ(valence_key(corner), "B1");
  EXPECT_TRUE(corner.irregular());
  // Vertex ids: (k*3 + j)*3 + i.  Edge (1,0,0)-(1,0,1) = 1-10 lies in the
  // face y = 0: boundary valence 2.  Edge (1,1,0)-(1,1,1) = 4-13 is the
  // interior axis of the bottom layer: valence 4.
  int checked = 0;
  for (auto it = map.lcc.one_dart_per_cell<1>().begin(); it != map.lcc.one_dart_per_cell<1>().end(); ++it) {
    const auto a = vertex_id(map.lcc, it), b = vertex_id(map.lcc, map.lcc.beta(it, 1));
    const auto lo = std::min(a, b), hi = std::max(a, b);
    const Edge_valence e = edge_valence(map.lcc, it);
    if (lo == 1 && hi == 10) {
      EXPECT_TRUE(e.boundary);
      EXPECT_EQ(e.valence, 2);
      EXPECT_FALSE(e.irregular());
      ++checked;
    }
    if (lo == 4 && hi == 13) {
      EXPECT_FALSE(e.boundary);
      EXPECT_EQ(e.valence, 4);
      EXPECT_FALSE(e.irregular());
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST(Singularity, GridHasTwelveBoxEdgeCurves) {
  const Singularity_structure s = singularity_of(generate::grid(3, 4, 5));
  EXPECT_EQ(s.histogram.size(), 1u);
  EXPECT_EQ(s.histogram.at("B1"), 4u * (3 + 4 + 5));
  EXPECT_EQ(s.open_curves, 12u);
  EXPECT_EQ(s.closed_curves, 0u);
  EXPECT_EQ(s.singular_nodes, 8u);
  for (auto [v, end] = boost::vertices(s.graph); v != end; ++v)
    EXPECT_EQ(boost::degree(*v, s.graph), 3u);
}

class ColumnTest : public ::testing::TestWithParam<std::tuple<int, int, int>> {};

TEST_P(ColumnTest, KnownStructure) {
  const auto [n, sub, layers] = GetParam();
  const Singularity_structure s = singularity_of(generate::singular_column(n, sub, layers));
  const std::size_t B1 = static_cast<std::size_t>(n * layers + 4 * n * sub);
  if (n == 4) {
    EXPECT_EQ(s.histogram.count("I4"), 0u);
  } else {
    EXPECT_EQ(s.histogram.at(std::string("I") += std::to_string(n)), static_cast<std::size_t>(layers));
  }
  EXPECT_EQ(s.histogram.at("B1"), B1);
  EXPECT_EQ(s.open_curves, static_cast<std::size_t>(3 * n + (n == 4 ? 0 : 1)));
  EXPECT_EQ(s.singular_nodes, static_cast<std::size_t>(2 * n + (n == 4 ? 0 : 2)));
  EXPECT_EQ(s.closed_curves, 0u);
  if (n != 4) {
    EXPECT_EQ(s.curves_by_type.at(std::string("I") += std::to_string(n) + " open"), 1u);
    // The axis curve runs through all layers.
    for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
      if (!s.graph[*e].type.boundary) {
        EXPECT_EQ(s.graph[*e].darts.size(), static_cast<std::size_t>(layers));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Valences, ColumnTest,
                         ::testing::Values(std::make_tuple(3, 1, 1), std::make_tuple(3, 2, 3),
                                           std::make_tuple(4, 1, 2), std::make_tuple(5, 1, 2),
                                           std::make_tuple(5, 3, 2), std::make_tuple(6, 2, 4),
                                           std::make_tuple(8, 1, 1)));

TEST(Singularity, CurveDartsRunAlongTheCurve) {
  Hex_mesh mesh = generate::singular_column(5, 2, 3);
  Hex_map map;
  build_hex_map(mesh, map);
  const Singularity_structure s = extract_singularity(map);
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
    const Singular_curve& c = s.graph[*e];
    ASSERT_EQ(c.vertices.size(), c.darts.size() + 1);
    for (std::size_t i = 0; i < c.darts.size(); ++i) {
      EXPECT_EQ(vertex_id(map.lcc, c.darts[i]), c.vertices[i]);
      EXPECT_EQ(vertex_id(map.lcc, map.lcc.beta(c.darts[i], 1)), c.vertices[i + 1]);
      const Edge_valence v = edge_valence(map.lcc, c.darts[i]);
      EXPECT_EQ(v.valence, c.type.valence);
      EXPECT_EQ(v.boundary, c.type.boundary);
    }
  }
}

TEST(Singularity, PillowedBoxHasKnownStructure) {
  // Pillowing the box [1,3]^3 inside a 4^3 grid: each of its 12 box edges
  // (2 mesh edges each) becomes an I5 on the old side and an I3 on the new
  // side; the 8 corner connectors (old corner -> new corner) are I3.
  Hex_mesh m = generate::grid(4, 4, 4);
  ASSERT_TRUE(generate::pillow_box(m, {1, 1, 1}, {3, 3, 3}));
  EXPECT_EQ(m.hexes.size(), 64u + 6u * 4u);
  const Singularity_structure s = singularity_of(m);
  EXPECT_EQ(s.histogram.at("I5"), 24u);
  EXPECT_EQ(s.histogram.at("I3"), 32u);
  EXPECT_EQ(s.histogram.at("B1"), 48u);
  EXPECT_EQ(s.open_curves, 12u + 12u + 8u + 12u);
  EXPECT_EQ(s.singular_nodes, 8u + 8u + 8u);
  EXPECT_EQ(s.closed_curves, 0u);
}

TEST(Singularity, TorusHasClosedRingsAndNoNode) {
  for (const int n : {3, 5}) {
    const Singularity_structure s = singularity_of(generate::singular_torus(n, 1, 6));
    EXPECT_EQ(s.singular_nodes, 0u);
    EXPECT_EQ(s.open_curves, 0u);
    EXPECT_EQ(s.closed_curves, static_cast<std::size_t>(n + 1));
    EXPECT_EQ(s.histogram.at(std::string("I") += std::to_string(n)), 6u);
    EXPECT_EQ(s.histogram.at("B1"), 6u * n);
    EXPECT_EQ(boost::num_vertices(s.graph), static_cast<std::size_t>(n + 1));  // ring anchors
    for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
      const Singular_curve& c = s.graph[*e];
      EXPECT_TRUE(c.closed);
      EXPECT_EQ(c.vertices.front(), c.vertices.back());
      EXPECT_EQ(c.darts.size(), 6u);
    }
  }
}

TEST(Singularity, SignatureIsInvariantUnderRelabeling) {
  Hex_mesh m = generate::singular_column(5, 2, 2);
  const std::string before = signature(singularity_of(m));
  std::mt19937_64 rng(3);
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  EXPECT_EQ(signature(singularity_of(m)), before);
}

}  // namespace
}  // namespace hexcmap
