// The base-complex of rings with no node whose tube closes up turned
// (generate::twisted_ogrid_ring): a block glued to itself, two of whose
// corners are one node.  Before B was glued dart by dart, its map could not
// be built ("hex 0 repeats vertex 0").
#include <gtest/gtest.h>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::Complex;

struct Twisted_counts {
  int quarter_turns;
  std::size_t i3_curves, components, blocks, cuts, nodes, edges, faces;
};

TEST(TwistedOgridRing, KnownSingularityAndBaseComplex) {
  // One cut where the turn makes steps 0 and L/2 one cross-section.
  const Twisted_counts rows[] = {{0, 4, 5, 10, 2, 16, 40, 34},
                                 {1, 1, 2, 5, 1, 8, 20, 17},
                                 {2, 2, 3, 5, 1, 8, 20, 17},
                                 {3, 1, 2, 5, 1, 8, 20, 17}};
  for (const auto& r : rows) {
    SCOPED_TRACE("quarter_turns " + std::to_string(r.quarter_turns));
    Hex_mesh m = generate::twisted_ogrid_ring(2, 1, 6, r.quarter_turns);
    Hex_map h;
    const Build_report built = build_hex_map(m, h);
    EXPECT_EQ(built.reoriented_hexes, 0u);
    EXPECT_VALID_HEX_MAP(h);
    const Singularity_structure s = extract_singularity(h);
    EXPECT_EQ(s.singular_nodes, 0u);
    EXPECT_EQ(s.open_curves, 0u);
    EXPECT_EQ(s.closed_curves, r.i3_curves);
    EXPECT_EQ(s.histogram, (std::map<std::string, std::size_t>{{"I3", 4 * 6}}));
    EXPECT_EQ(count_cells(h).euler(), 0);
    Base_complex bc;
    extract_base_complex(h, s, bc);
    ASSERT_TRUE(bc.error.empty()) << bc.error;
    const Cell_counts cells = count_cells(h);
    const Base_complex_report check = check_base_complex(bc, h, s, &cells);
    EXPECT_TRUE(check.ok()) << check.failed;
    EXPECT_EQ(bc.components, r.components);
    EXPECT_EQ(bc.blocks.size(), r.blocks);
    EXPECT_EQ(bc.cut_surfaces, r.cuts);
    EXPECT_EQ(bc.nodes, r.nodes);
    EXPECT_EQ(bc.edges, r.edges);
    EXPECT_EQ(bc.faces, r.faces);
    EXPECT_EQ(bc.euler, 0);
  }
}

TEST(TwistedOgridRing, TurnedTubeIsOneBlockGluedToItself) {
  Complex c(generate::twisted_ogrid_ring(2, 2, 5, 1));
  ASSERT_TRUE(c.bc.error.empty()) << c.bc.error;
  const Block& tube = c.bc.blocks[c.bc.hex_block[0]];  // hex 0 is in the square's tube
  EXPECT_EQ(tube.size[0] * tube.size[1] * tube.size[2], 2 * 2 * 5);
  // Two of its corners are one node (and one mesh vertex).
  std::set<std::uint32_t> corners;
  for (int i = 0; i < 8; ++i) corners.insert(hex_corners(c.h.lcc, tube.corner_frames[i])[i]);
  EXPECT_EQ(corners.size(), 4u);
  const auto r = check_base_complex(c.bc, c.h, c.s);
  EXPECT_TRUE(r.ok()) << r.failed;
  // Each node is one mesh vertex, each at a distinct one.
  EXPECT_EQ(std::set<std::uint32_t>(c.bc.node_vertex.begin(), c.bc.node_vertex.end()).size(),
            c.bc.node_vertex.size());
}

TEST(TwistedOgridRing, CountsDoNotDependOnNumbering) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    Complex c(test::transformed(generate::twisted_ogrid_ring(2, 1, 4, 1), seed));
    ASSERT_TRUE(c.bc.error.empty()) << c.bc.error;
    EXPECT_EQ(c.bc.components, 2u);
    EXPECT_EQ(c.bc.nodes, 8u);
    EXPECT_EQ(c.bc.edges, 20u);
    EXPECT_EQ(c.bc.faces, 17u);
    const auto r = check_base_complex(c.bc, c.h, c.s);
    EXPECT_TRUE(r.ok()) << r.failed;
  }
}

TEST(ExtractChecked, ThrowsInternalErrorWhenAnInvariantFails) {
  Hex_mesh m = generate::twisted_ogrid_ring(2, 1, 4, 1);
  Hex_map h;
  build_hex_map(m, h);
  const Singularity_structure s = extract_singularity(h);
  Base_complex bc;
  EXPECT_NO_THROW(extract_checked_base_complex(h, s, bc));
  EXPECT_EQ(bc.components, 2u);
  Cell_counts wrong = count_cells(h);
  ++wrong.vertices;  // chi(H) off by one: B2 cannot hold
  try {
    extract_checked_base_complex(h, s, bc, &wrong);
    ADD_FAILURE() << "no Internal_error";
  } catch (const Internal_error& e) {
    EXPECT_NE(std::string(e.what()).find("B2"), std::string::npos) << e.what();
    const std::logic_error& base = e;  // not a Build_error: not the input's fault
    EXPECT_NE(std::string(base.what()).find("base-complex"), std::string::npos);
  }
}

}  // namespace
}  // namespace hexcmap
