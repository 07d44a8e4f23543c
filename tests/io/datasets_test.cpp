// The published meshes, when available: HEXCMAP_DATASETS names the folder that
// holds "2012 - All-Hex Meshing using Singularity-Restricted Field".
#include <cstdlib>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

std::string dataset_dir() {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root || !*root) return {};
  return (std::filesystem::path(root) / "2012 - All-Hex Meshing using Singularity-Restricted Field")
      .string();
}

TEST(Datasets, FandiskMeshAndVtkAgree) {
  const std::string dir = dataset_dir();
  if (dir.empty()) GTEST_SKIP() << "HEXCMAP_DATASETS is not set; skipping the published meshes";
  Read_report rm, rv;
  const Hex_mesh m = read_mesh(dir + "/fandisk/fandisk.mesh", &rm);
  const Hex_mesh v = read_mesh(dir + "/fandisk/fandisk.vtk", &rv);
  EXPECT_EQ(m.points.size(), 614u);
  EXPECT_EQ(m.hexes.size(), 357u);
  EXPECT_EQ(rm.format, "medit");
  EXPECT_EQ(rv.format, "vtk-ascii");
  EXPECT_EQ(m.hexes, v.hexes);
  ASSERT_EQ(m.points.size(), v.points.size());
  // The two files print the coordinates with different digits (6 significant
  // vs 17): equal to the precision of the coarser one.
  for (std::size_t i = 0; i < m.points.size(); ++i)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m.points[i][c], v.points[i][c], 1e-5) << i;
}

TEST(Datasets, FandiskRoundTripsExactly) {
  const std::string dir = dataset_dir();
  if (dir.empty()) GTEST_SKIP() << "HEXCMAP_DATASETS is not set; skipping the published meshes";
  const Hex_mesh m = read_mesh(dir + "/fandisk/fandisk.vtk");
  Temp_dir tmp;
  write_mesh(tmp.file("f.mesh"), m);
  write_mesh(tmp.file("f.vtk"), m);
  for (const char* f : {"f.mesh", "f.vtk"}) {
    const Hex_mesh back = read_mesh(tmp.file(f));
    EXPECT_EQ(back.points, m.points) << f;  // operator== on doubles: exact
    EXPECT_EQ(back.hexes, m.hexes) << f;
  }
}

}  // namespace
}  // namespace hexcmap::io::test
