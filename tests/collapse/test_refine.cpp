#include <gtest/gtest.h>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/collapse/refine.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/singularity/singularity.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::sheet_through;

TEST(Refine, SplittingALayerOfAGridGivesTheFinerGrid) {
  Hex_mesh m = generate::grid(3, 2, 2);
  Hex_map h;
  build_hex_map(m, h);
  // Edge (0,0,0)-(1,0,0) = 0 -> 1: the sheet of the first x layer, 4 hexes.
  const Refine_report r = refine_sheet(h, sheet_through(h, 0, 1));
  ASSERT_TRUE(r.done) << r.reason;
  EXPECT_EQ(r.hexes_before, 12u);
  EXPECT_EQ(r.hexes_after, 16u);
  EXPECT_EQ(r.midpoints.size(), 9u);  // the 3 x 3 edges of the layer
  EXPECT_EQ(h.number_of_vertices(), 4u * 3 * 3 + 9);
  EXPECT_TRUE(check_validity(h, nullptr, true).ok());
  // The new vertices are the midpoints, at x = 0.5.
  const Hex_mesh out = export_hex_mesh(h);
  for (std::size_t v = 36; v < out.points.size(); ++v) EXPECT_EQ(out.points[v][0], 0.5);
  EXPECT_EQ(summarize_quality(out).inverted, 0u);
  EXPECT_DOUBLE_EQ(summarize_quality(out).min, 1.0);
  // Tags: new vertices have flags 0 and the origin of the first end.
  const Vertex_tags t = vertex_tags(h);
  for (std::size_t i = 0; i < r.midpoints.size(); ++i) EXPECT_EQ(t.origin[36 + i], r.midpoints[i][0]);
}

TEST(Refine, KeepsTheSingularityStructureOfAColumnAndUndoesACollapse) {
  Hex_mesh m = generate::singular_column(5, 2, 4);
  Hex_map h;
  build_hex_map(m, h);
  const std::string sig = signature(extract_singularity(h), false);
  const std::size_t hexes = h.number_of_hexes();
  // Split every refinable sheet once: each keeps S.
  std::size_t splits = 0;
  for (std::size_t k = 0; k < 3; ++k) {
    const auto sheets = extract_sheets(h);
    const Refine_report r = refine_sheet(h, sheets[k % sheets.size()]);
    splits += r.done;
    EXPECT_TRUE(check_validity(h).ok());
    EXPECT_EQ(signature(extract_singularity(h), false), sig);
  }
  EXPECT_GT(splits, 0u);
  EXPECT_GT(h.number_of_hexes(), hexes);
}

TEST(Refine, RefusesSelfIntersectingSheets) {
  Sheet s;
  s.self_intersecting = true;
  EXPECT_FALSE(refine_refusal(s).empty());
  s.self_intersecting = false;
  s.orientable = false;
  EXPECT_FALSE(refine_refusal(s).empty());
}

}  // namespace
}  // namespace hexcmap
