// Orientation faults the builder names: a vertex order mirrored against the
// neighbours (flipping the hex mends it) and a fold, hexes overlapping on
// one side of their shared quad (no vertex order mends it).
#include <gtest/gtest.h>

#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::build_error;

/// grid(3, 1, 1) with hex 2 folded back over hex 1: its far side (x = 3)
/// moved to x = 1.5, its vertex order mirrored so that it is positively
/// oriented in its own order.  It shares quad x = 2 with hex 1, both on the
/// side x < 2.
Hex_mesh folded_row() {
  Hex_mesh m = generate::grid(3, 1, 1);
  for (auto& p : m.points)
    if (p[0] == 3) p[0] = 1.5;
  m.hexes[2] = mirrored(m.hexes[2]);
  return m;
}

TEST(OrientationErrors, FoldedHexesAreNamedAsOverlapping) {
  const Hex_mesh m = folded_row();
  const std::string e = build_error(m);
  EXPECT_NE(e.find("hexes 2 and 1 overlap"), std::string::npos) << e;
  EXPECT_NE(e.find("same side of their shared quad (2 6 14 10)"), std::string::npos) << e;
  EXPECT_NE(e.find("1 of 3 hexes of a connected part fold over their neighbours this way: 2"), std::string::npos)
      << e;
  EXPECT_EQ(e.find("mirrored against"), std::string::npos) << e;
  // The same under renumbering and motion: still a fold, never "mirrored".
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::string t = build_error(test::transformed(m, seed));
    EXPECT_NE(t.find("overlap: both lie on the same side of their shared quad"), std::string::npos) << t;
    EXPECT_NE(t.find("1 of 3 hexes"), std::string::npos) << t;
  }
}

TEST(OrientationErrors, AFoldedLayerListsItsHexes) {
  // The top layer of a 2 x 2 x 2 grid folded down onto the bottom one.
  Hex_mesh m = generate::grid(2, 2, 2);
  for (auto& p : m.points)
    if (p[2] == 2) p[2] = 0.5;
  for (std::size_t h = 4; h < 8; ++h) m.hexes[h] = mirrored(m.hexes[h]);
  const std::string e = build_error(m);
  EXPECT_NE(e.find("overlap"), std::string::npos) << e;
  EXPECT_NE(e.find("4 of 8 hexes of a connected part fold over their neighbours this way: 4, 5, 6, 7"),
            std::string::npos)
      << e;
}

TEST(OrientationErrors, AMirroredOrderIsStillNamedMirrored) {
  // Hex 2 in place with its order mirrored: flipping it mends the mesh.
  Hex_mesh m = generate::grid(3, 1, 1);
  m.hexes[2] = mirrored(m.hexes[2]);
  const std::string e = build_error(m);
  EXPECT_NE(e.find("1 of 3 hexes of a connected part have a vertex order mirrored against their neighbours: 2"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("overlap"), std::string::npos) << e;
}

}  // namespace
}  // namespace hexcmap
