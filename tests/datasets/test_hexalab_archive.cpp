// Published meshes of the HexaLab archive beyond Li et al. 2012 that once
// broke hexcmap.  Run only when HEXCMAP_DATASETS names the archive's
// datasets/ folder (copyrighted: never committed).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "hexcmap/io/io.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

std::filesystem::path dataset(const char* root, const std::string& folder, const std::string& file) {
  return std::filesystem::path(root) / folder / file;
}

// A ring with no node whose tube closes up turned: its cut makes a block
// glued to itself, two of whose corners are one node.
TEST(HexalabArchive, KPDloekrBaseComplexAndSheets) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  for (const char* file : {"KPDloekr-hex.mesh", "KPDloekr-hex.vtk"}) {
    SCOPED_TRACE(file);
    const auto path = dataset(root, "2016 - All-Hex Meshing Using Closed-Form Induced Polycube", file);
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    Hex_mesh mesh = io::read_mesh(path.string());
    const Base_complex_info b = analyze_base_complex(mesh);
    EXPECT_TRUE(b.valid) << b.validity;
    EXPECT_EQ(b.components, 2u);
    EXPECT_EQ(b.blocks, 5u);
    EXPECT_EQ(b.cut_surfaces, 1u);
    EXPECT_EQ(b.nodes, 8u);
    EXPECT_EQ(b.edges, 20u);
    EXPECT_EQ(b.faces, 17u);
    EXPECT_EQ(b.euler, 0);
    EXPECT_EQ(b.euler_mesh, 0);
    mesh = io::read_mesh(path.string());
    const Sheets_info s = analyze_sheets(mesh);
    EXPECT_TRUE(s.error.empty()) << s.error;
    EXPECT_FALSE(s.sheets.empty());
  }
}

}  // namespace
}  // namespace hexcmap
