#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "hexcmap/generate/generators.h"
#include "hexcmap/sheets/sheets.h"
#include "test_support.h"

namespace hexcmap {
namespace {

TEST(HexSheets, GridHasOneSheetPerLayer) {
  Hex_mesh m = generate::grid(3, 2, 4);
  Hex_map h;
  build_hex_map(m, h);
  const auto sheets = extract_sheets(h);
  EXPECT_EQ(sheets.size(), 3u + 2u + 4u);
  for (const Sheet& s : sheets) {
    EXPECT_TRUE(s.orientable);
    EXPECT_FALSE(s.self_intersecting);
    // The layer of the x-edges holds 2 x 4 hexes and 3 x 5 edges, of the
    // y-edges 3 x 4 hexes and 4 x 5 edges, of the z-edges 3 x 2 and 4 x 3.
    const std::size_t n = s.hexes.size();
    EXPECT_TRUE(n == 8u || n == 12u || n == 6u) << n;
    EXPECT_EQ(s.edges.size(), n == 8u ? 15u : n == 12u ? 20u : 12u);
  }
}

TEST(HexSheets, EdgesOfASheetAreParallelAndDistinct) {
  Hex_mesh m = generate::singular_column(5, 2, 3);
  Hex_map h;
  build_hex_map(m, h);
  for (const Sheet& s : extract_sheets(h)) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> keys;
    for (const Dart d : s.edges) {
      const auto a = vertex_id(h.lcc, d), b = vertex_id(h.lcc, h.lcc.beta(d, 1));
      EXPECT_TRUE(keys.insert({std::min(a, b), std::max(a, b)}).second) << "edge listed twice";
    }
  }
}

TEST(HexSheets, PillowedSheetIsClosedAndOrientable) {
  Hex_mesh m = generate::grid(4, 4, 4);
  ASSERT_TRUE(generate::pillow_box(m, {1, 1, 1}, {3, 3, 3}));
  Hex_map h;
  build_hex_map(m, h);
  // The pillow's connector edges (old vertex -> new vertex) form one sheet
  // of the 24 inserted hexes.
  bool found = false;
  for (const Sheet& s : extract_sheets(h))
    if (s.hexes.size() == 24u && std::all_of(s.hexes.begin(), s.hexes.end(), [](auto x) { return x >= 64u; })) {
      found = true;
      EXPECT_TRUE(s.orientable);
      EXPECT_FALSE(s.self_intersecting);
    }
  EXPECT_TRUE(found);
}

TEST(BaseComplexSheets, GridSheetsAreNoCandidates) {
  // One block: its 3 sheets' B-edges are whole B1 curves (criterion 2).
  test::Complex c(generate::grid(3, 3, 3));
  const auto sheets = base_complex_sheets(c.bc, c.h, c.s);
  ASSERT_EQ(sheets.size(), 3u);
  for (const auto& b : sheets) {
    EXPECT_FALSE(b.candidate);
    EXPECT_NE(b.reason.find("criterion 2"), std::string::npos) << b.reason;
    EXPECT_EQ(b.width, 3u);
    EXPECT_EQ(b.area, 9u);
    EXPECT_EQ(b.outside, 0u);
    EXPECT_DOUBLE_EQ(b.weight, 9 + 6 * 9 + 0);
  }
}

TEST(BaseComplexSheets, RankAndWeights) {
  // A column: the sheets along the axis cross every sector.
  test::Complex c(generate::singular_column(5, 2, 3));
  const auto sheets = base_complex_sheets(c.bc, c.h, c.s, 2.0);
  ASSERT_FALSE(sheets.empty());
  for (std::size_t i = 0; i < sheets.size(); ++i) {
    const auto& b = sheets[i];
    EXPECT_DOUBLE_EQ(b.weight, double(b.area) + 2.0 * double(b.width * b.width) + double(b.outside));
    EXPECT_EQ(b.candidate, b.reason.empty());
    if (i > 0 && sheets[i - 1].candidate && b.candidate) {
      EXPECT_LE(sheets[i - 1].weight, b.weight);
    }
    if (i > 0 && !sheets[i - 1].candidate) {
      EXPECT_FALSE(b.candidate);
    }
  }
  // The layers across the axis hold all 5 blocks: their axis B-edge is the
  // whole I5 curve when there is one layer of blocks.
  bool axis_sheet = false;
  for (const auto& b : sheets)
    if (b.blocks == 5u && b.width == 3u) {
      axis_sheet = true;
      EXPECT_FALSE(b.candidate);
    }
  EXPECT_TRUE(axis_sheet);
}

}  // namespace
}  // namespace hexcmap
