// Published meshes of the HexaLab archive beyond Li et al. 2012 that once
// broke hexcmap.  Run only when HEXCMAP_DATASETS names the archive's
// datasets/ folder (copyrighted: never committed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/split_nonmanifold.h"
#include "hexcmap/io/io.h"
#include "hexcmap/report/mesh_info.h"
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

// A genuine non-manifold edge: refused by the builder; split, it is a valid
// manifold mesh whose base-complex and sheets can be read.
TEST(HexalabArchive, RockarmSplitNonmanifold) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  const auto path = dataset(root, "2019 - Dual Sheet Meshing - An Interactive Approach to Robust Hexahedralization",
                            "rockarm.vtk");
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  Hex_mesh mesh = io::read_mesh(path.string());
  try {
    Hex_map map;
    build_hex_map(mesh, map);
    ADD_FAILURE() << "rockarm.vtk built without a split";
  } catch (const Build_error& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold edge (1697 2165)"), std::string::npos) << e.what();
  }
  const std::size_t points = mesh.points.size();
  const Split_report r = split_nonmanifold(mesh);
  // A chain of 8 pinched edges through 9 vertices, each in two fans.
  EXPECT_EQ(r.split_vertices.size(), 9u) << r.summary();
  EXPECT_EQ(r.copy_of.size(), 9u);
  EXPECT_EQ(r.pinched_edges.size(), 8u);
  EXPECT_EQ(mesh.points.size(), points + r.copy_of.size());
  EXPECT_NE(std::find(r.pinched_edges.begin(), r.pinched_edges.end(), std::make_pair(1697u, 2165u)),
            r.pinched_edges.end());
  Hex_mesh copy = mesh;
  const Mesh_info info = analyze_mesh(copy);
  EXPECT_TRUE(info.valid) << info.validity;
  copy = mesh;
  const Base_complex_info b = analyze_base_complex(copy);
  EXPECT_TRUE(b.valid) << b.validity;
  EXPECT_EQ(b.euler, b.euler_mesh);
  EXPECT_EQ(b.components, 119u);
  EXPECT_EQ(b.blocks, 119u);
  EXPECT_EQ(b.nodes, 227u);
  EXPECT_EQ(b.edges, 559u);
  EXPECT_EQ(b.faces, 451u);
  EXPECT_EQ(b.euler, 0);
  copy = mesh;
  const Sheets_info s = analyze_sheets(copy);
  EXPECT_TRUE(s.error.empty()) << s.error;
}

// Hexes folded over their neighbours, each positively oriented in its own
// order: named as overlapping, not as a mirrored vertex order.
TEST(HexalabArchive, KittenWithBifur3IsAFold) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  const auto path = dataset(root, "2016 - Structured Volume Decomposition via Generalized Sweeping",
                            "hex_mesh/kitten_with_bifur/kitten_with_bifur_3.mesh");
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  Hex_mesh mesh = io::read_mesh(path.string());
  try {
    Hex_map map;
    build_hex_map(mesh, map);
    ADD_FAILURE() << "kitten_with_bifur_3 built";
  } catch (const Build_error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("hexes 8064 and 8223 overlap: both lie on the same side of their shared quad"),
              std::string::npos) << w;
    EXPECT_NE(w.find("40 of 34880 hexes of a connected part fold over their neighbours"), std::string::npos) << w;
    EXPECT_EQ(w.find("mirrored"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace hexcmap
