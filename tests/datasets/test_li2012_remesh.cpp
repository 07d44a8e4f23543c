// `remesh` on the 12 meshes of Li et al. 2012 (issue: re-parameterization
// and discretization): with the input's hex count the output keeps the
// base-complex and singularity signature, holds the count within 10%, has
// no inverted hex, a scaled Jacobian minimum of at least min(0.3, the
// input's) and a mean within 0.05 of the input's, and a Hausdorff ratio of
// at most 0.01; Hanger at 1,000, 10,000 and 50,000 hexes (the paper's Fig. 14).
// Runs only when HEXCMAP_DATASETS is set.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "hexcmap/io/io.h"
#include "hexcmap/reparam/remesh.h"

namespace hexcmap {
namespace {

std::filesystem::path li2012(const std::string& file) {
  return std::filesystem::path(std::getenv("HEXCMAP_DATASETS")) /
         "2012 - All-Hex Meshing using Singularity-Restricted Field" / file;
}

class Li2012Remesh : public ::testing::TestWithParam<const char*> {};

void expect_remeshed(const std::string& file, std::size_t target) {
  Hex_mesh in = io::read_mesh(li2012(file).string()), out;
  Remesh_options o;
  o.target_hexes = target;
  const Remesh_report r = remesh(in, out, o);
  const double n = static_cast<double>(target ? target : r.hexes_before);
  EXPECT_EQ(r.problem, "") << file;
  EXPECT_EQ(r.structure_after, r.structure_before) << file;
  EXPECT_EQ(out.hexes.size(), r.hexes_after);
  EXPECT_LE(std::abs(static_cast<double>(r.hexes_after) - n), 0.1 * n) << file << ": " << r.hexes_after;
  EXPECT_EQ(r.sj_after.inverted, 0u) << file;
  EXPECT_GE(r.sj_after.min, std::min(0.3, r.sj_before.min)) << file;
  EXPECT_GE(r.sj_after.mean, r.sj_before.mean - 0.05) << file;
  EXPECT_LE(r.hausdorff_ratio, 0.01) << file;
}

TEST_P(Li2012Remesh, KeepsTheStructureCountAndQuality) {
  if (!std::getenv("HEXCMAP_DATASETS")) GTEST_SKIP() << "HEXCMAP_DATASETS is not set";
  expect_remeshed(GetParam(), 0);
}

INSTANTIATE_TEST_SUITE_P(Meshes, Li2012Remesh,
                         ::testing::Values("fandisk/fandisk.mesh", "bone/bone.mesh", "rod/rod.mesh", "hanger/hanger.mesh",
                                           "joint/joint.mesh", "sculpture/sculpture-A.mesh",
                                           "sculpture/sculpture-B.mesh", "impeller/impeller.mesh",
                                           "rockerarm/rockerarm.mesh", "fertility/fertility.mesh",
                                           "double torus/double torus.mesh", "ellipsoid/ellipsoid-A.mesh"));

TEST(Li2012RemeshCounts, HangerAtThePapersThreeCounts) {
  if (!std::getenv("HEXCMAP_DATASETS")) GTEST_SKIP() << "HEXCMAP_DATASETS is not set";
  for (const std::size_t n : {1000, 10000, 50000}) expect_remeshed("hanger/hanger.mesh", n);
}

}  // namespace
}  // namespace hexcmap
