// build_dart_glued_hex_map: hexes glued dart by dart, which may repeat a
// vertex and be glued to themselves (base-complex blocks).
#include <gtest/gtest.h>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/cmap/local_hex.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

constexpr std::uint32_t none = 0xffffffffu;

/// One hex whose top quad is glued to its bottom quad, corner i + 4 on
/// corner i shifted by `shift` (0: straight; others break the vertex ids).
std::vector<std::uint32_t> top_on_bottom(int shift) {
  std::vector<std::uint32_t> b3(24, none);
  for (int s = 0; s < 4; ++s)
    for (int t = 4; t < 8; ++t)
      if ((local_hex::origin(s) + shift) % 4 == local_hex::target(t) % 4 &&
          (local_hex::target(s) + shift) % 4 == local_hex::origin(t) % 4)
        b3[s] = static_cast<std::uint32_t>(t), b3[t] = static_cast<std::uint32_t>(s);
  return b3;
}

Hex_mesh one_periodic_hex() {
  Hex_mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.hexes = {{0, 1, 2, 3, 0, 1, 2, 3}};
  return m;
}

TEST(BuildDartGlued, HexGluedToItselfIsASolidTorus) {
  Hex_map map;
  const Build_report r = build_dart_glued_hex_map(one_periodic_hex(), top_on_bottom(0), map);
  EXPECT_EQ(r.boundary_faces, 4u);
  EXPECT_EQ(r.interior_faces, 1u);
  EXPECT_VALID_HEX_MAP(map);
  const Cell_counts c = count_cells(map);
  EXPECT_EQ(c.vertices, 4u);
  EXPECT_EQ(c.edges, 8u);
  EXPECT_EQ(c.faces, 5u);
  EXPECT_EQ(c.euler(), 0);
}

TEST(BuildDartGlued, SameMapAsTheVertexMatchingOnGeneratedMeshes) {
  for (Hex_mesh m : {generate::grid(3, 2, 2), generate::singular_column(5, 1, 2),
                     generate::singular_torus(3, 1, 4), test::transformed(generate::grid(2, 2, 2), 7)}) {
    Hex_map matched, glued;
    build_hex_map(m, matched);
    build_dart_glued_hex_map(m, index_beta3(matched), glued);
    EXPECT_VALID_HEX_MAP(glued);
    EXPECT_EQ(index_beta3(glued), index_beta3(matched));
    const Cell_counts a = count_cells(matched), b = count_cells(glued);
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.edges, b.edges);
    EXPECT_EQ(a.faces, b.faces);
    EXPECT_EQ(a.boundary_faces, b.boundary_faces);
  }
}

std::string glued_error(const Hex_mesh& m, const std::vector<std::uint32_t>& b3) {
  Hex_map map;
  try {
    build_dart_glued_hex_map(m, b3, map);
  } catch (const Build_error& e) {
    return e.what();
  }
  return "";
}

TEST(BuildDartGlued, RejectsWhatIsNotAGluing) {
  const Hex_mesh m = one_periodic_hex();
  EXPECT_NE(glued_error(m, top_on_bottom(1)).find("do not join the same vertices"), std::string::npos)
      << glued_error(m, top_on_bottom(1));
  auto b3 = top_on_bottom(0);
  b3[0] = none;  // the partner still points back
  EXPECT_NE(glued_error(m, b3).find("3-free but the next dart"), std::string::npos) << glued_error(m, b3);
  b3 = top_on_bottom(0);
  std::swap(b3[b3[0]], b3[b3[1]]);  // the partners of darts 0 and 1 swapped on one side only
  EXPECT_NE(glued_error(m, b3).find("not symmetric"), std::string::npos) << glued_error(m, b3);
  // Two vertices of the gluing under one id: a 2-hex stack whose ends share ids but are not glued.
  Hex_mesh two = generate::grid(1, 1, 1);
  const std::vector<std::uint32_t> free3(24, none);
  EXPECT_EQ(glued_error(two, free3), "");
  two.hexes.push_back(two.hexes[0]);
  EXPECT_NE(glued_error(two, std::vector<std::uint32_t>(48, none)).find("is two vertices of the gluing"),
            std::string::npos);
  EXPECT_NE(glued_error(m, std::vector<std::uint32_t>(23, none)).find("wrong size"), std::string::npos);
}

}  // namespace
}  // namespace hexcmap
