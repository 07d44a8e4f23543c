#include <gtest/gtest.h>

#include <random>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/cmap/local_hex.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::build_error;

TEST(BuildHexMap, GridCountsAndValidity) {
  Hex_mesh mesh = generate::grid(2, 3, 4);
  Hex_map map;
  ASSERT_TRUE(test::builds(mesh, map));
  EXPECT_VALID_HEX_MAP(map);
  EXPECT_EQ(map.lcc.number_of_darts(), 24u * 24u);
  const Cell_counts c = count_cells(map);
  EXPECT_EQ(c.vertices, 3u * 4u * 5u);
  EXPECT_EQ(c.hexes, 24u);
  EXPECT_EQ(c.edges, 2u * 4 * 5 + 3u * 3 * 5 + 4u * 3 * 4);
  EXPECT_EQ(c.faces, 1u * 4 * 5 * 2 / 2 * 0 + (3u * 3 * 4) + (2u * 4 * 4) + (2u * 3 * 5));
  EXPECT_EQ(c.boundary_faces, 2u * (2 * 3 + 3 * 4 + 2 * 4));
  EXPECT_EQ(c.euler(), 1);
}

TEST(BuildHexMap, SingleHex) {
  Hex_mesh mesh = generate::grid(1, 1, 1);
  Hex_map map;
  ASSERT_TRUE(test::builds(mesh, map));
  EXPECT_VALID_HEX_MAP(map);
  const Cell_counts c = count_cells(map);
  EXPECT_EQ(c.vertices, 8u);
  EXPECT_EQ(c.edges, 12u);
  EXPECT_EQ(c.faces, 6u);
  EXPECT_EQ(c.boundary_faces, 6u);
  EXPECT_EQ(c.euler(), 1);
}

// The local frame reproduces the file's vertex order for every hex, and
// every dart slot runs between the corners the slot table promises: the
// quads are checked face by face against the file order.
void expect_frames_match_file(Hex_mesh& mesh) {
  Hex_map map;
  ASSERT_TRUE(test::builds(mesh, map));
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h) {
    const auto& hv = mesh.hexes[h];
    EXPECT_EQ(hex_corners(map.lcc, map.hex_darts[h]), hv) << "hex " << h;
    const auto corners = hex_corner_darts(map.lcc, map.hex_darts[h]);
    for (int i = 0; i < 8; ++i) EXPECT_EQ(vertex_id(map.lcc, corners[i]), hv[i]);
    int seen = 0;
    for (auto d = map.lcc.darts_of_cell<3>(map.hex_darts[h]).begin();
         d != map.lcc.darts_of_cell<3>(map.hex_darts[h]).end(); ++d, ++seen) {
      const int s = static_cast<int>(map.lcc.info(d).slot);
      EXPECT_EQ(vertex_id(map.lcc, d), hv[local_hex::origin(s)]) << "hex " << h << " slot " << s;
      EXPECT_EQ(vertex_id(map.lcc, map.lcc.beta(d, 1)), hv[local_hex::target(s)])
          << "hex " << h << " slot " << s;
    }
    EXPECT_EQ(seen, 24);
  }
}

TEST(LocalFrame, MatchesFileOrderFaceByFace) {
  Hex_mesh grid = generate::grid(3, 2, 2);
  expect_frames_match_file(grid);
  Hex_mesh column = generate::singular_column(5, 2, 2);
  expect_frames_match_file(column);
  std::mt19937_64 rng(7);
  Hex_mesh framed = generate::grid(2, 2, 2);
  generate::random_hex_frames(framed, rng);
  expect_frames_match_file(framed);
}

TEST(LocalFrame, SlotTablesDescribeAHexahedron) {
  for (int s = 0; s < 24; ++s) {
    EXPECT_EQ(local_hex::beta2[local_hex::beta2[s]], s);
    EXPECT_NE(local_hex::beta2[s] / 4, s / 4);
  }
  // Slot 0 is the frame dart: bottom quad, corner 0 -> 1.
  EXPECT_EQ(local_hex::origin(0), 0);
  EXPECT_EQ(local_hex::target(0), 1);
}

TEST(BuildErrors, VertexOutOfRange) {
  Hex_mesh m = generate::grid(1, 1, 1);
  m.hexes[0][3] = 99;
  EXPECT_NE(build_error(m).find("hex 0: vertex id 99 out of range"), std::string::npos)
      << build_error(m);
}

TEST(BuildErrors, RepeatedVertex) {
  Hex_mesh m = generate::grid(2, 1, 1);
  m.hexes[1][5] = m.hexes[1][0];
  EXPECT_NE(build_error(m).find("hex 1 repeats vertex"), std::string::npos) << build_error(m);
}

TEST(BuildErrors, FaceSharedByThreeHexes) {
  Hex_mesh m = generate::grid(2, 1, 1);
  // A third hex on the shared quad (1 2 6 5): reuse hex 1's vertices, new far side.
  const auto& h1 = m.hexes[1];
  const std::uint32_t base = static_cast<std::uint32_t>(m.points.size());
  for (int i : {0, 3, 4, 7}) {
    auto p = m.points[h1[i]];
    p[1] += 5;
    m.points.push_back(p);
  }
  // hex with left face = quad (1 2 6 5) of the mesh, placed in y beyond.
  m.hexes.push_back({h1[0], base + 0, base + 1, h1[3], h1[4], base + 2, base + 3, h1[7]});
  const std::string e = build_error(m);
  EXPECT_NE(e.find("is shared by 3 hexes: 0, 1, 2"), std::string::npos) << e;
}

TEST(BuildErrors, DuplicateHexes) {
  Hex_mesh m = generate::grid(2, 1, 1);
  m.hexes.push_back(m.hexes[1]);
  const std::string e = build_error(m);
  // Each quad of the duplicated hex now has 2 or 3 users.
  EXPECT_TRUE(e.find("duplicate hexes") != std::string::npos ||
              e.find("is shared by 3 hexes") != std::string::npos)
      << e;
  Hex_mesh lone = generate::grid(1, 1, 1);
  lone.hexes.push_back(lone.hexes[0]);
  EXPECT_NE(build_error(lone).find("hexes 0 and 1 share 6 quads (duplicate hexes)"),
            std::string::npos)
      << build_error(lone);
}

TEST(BuildErrors, MixedOrientationListsTheMirroredHexes) {
  Hex_mesh m = generate::grid(3, 3, 1);
  m.hexes[4] = mirrored(m.hexes[4]);
  const std::string e = build_error(m);
  EXPECT_NE(e.find("1 of 9 hexes"), std::string::npos) << e;
  EXPECT_NE(e.find("mirrored against their neighbours: 4"), std::string::npos) << e;
}

TEST(BuildErrors, WhollyMirroredMeshIsReoriented) {
  Hex_mesh m = generate::grid(2, 2, 2);
  const Hex_mesh original = m;
  for (auto& h : m.hexes) h = mirrored(h);
  Hex_map map;
  const Build_report r = build_hex_map(m, map);
  EXPECT_EQ(r.reoriented_hexes, 8u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("re-oriented"), std::string::npos);
  EXPECT_EQ(m.hexes, original.hexes);
  EXPECT_VALID_HEX_MAP(map);
}

TEST(BuildErrors, TwistedQuad) {
  Hex_mesh m = generate::grid(1, 1, 2);
  std::swap(m.hexes[1][0], m.hexes[1][1]);  // bottom of hex 1 becomes a bow-tie
  const std::string e = build_error(m);
  EXPECT_NE(e.find("twisted quad"), std::string::npos) << e;
}

TEST(BuildErrors, NonManifoldEdge) {
  // Two cubes along the diagonal of a 2x2x1 block: they share edge only.
  Hex_mesh g = generate::grid(2, 2, 1);
  Hex_mesh m{g.points, {g.hexes[0], g.hexes[3]}};
  const std::string e = build_error(m);
  EXPECT_NE(e.find("non-manifold edge"), std::string::npos) << e;
  EXPECT_NE(e.find("hexes 0 and 1"), std::string::npos) << e;
}

TEST(BuildErrors, NonManifoldVertex) {
  // Two cubes of a 2x2x2 block at opposite corners: they share one vertex.
  Hex_mesh g = generate::grid(2, 2, 2);
  Hex_mesh m{g.points, {g.hexes[0], g.hexes[7]}};
  const std::string e = build_error(m);
  EXPECT_NE(e.find("non-manifold vertex 13"), std::string::npos) << e;
}

TEST(BuildErrors, NoHexes) {
  Hex_mesh m;
  m.points.push_back({0, 0, 0});
  EXPECT_NE(build_error(m).find("no hexahedra"), std::string::npos);
}

TEST(BuildHexMap, TangledButConsistentMeshBuilds) {
  Hex_mesh m = generate::grid(3, 3, 3);
  // Push an interior vertex far through its neighbours: hexes invert, order stays.
  m.points[21] = {1.0, 1.0, 2.9};
  Hex_map map;
  ASSERT_TRUE(test::builds(m, map));
  EXPECT_VALID_HEX_MAP(map);
}

}  // namespace
}  // namespace hexcmap
