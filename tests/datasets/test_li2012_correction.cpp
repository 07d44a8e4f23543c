// align --removal correction on the published meshes of Li et al. 2012
// (skipped unless HEXCMAP_DATASETS is set): the components the README's
// correction table gives, with the quality bars of the re-parameterization.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "hexcmap/align/align.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/io/read_mesh.h"
#include "singular_drift.h"

namespace hexcmap {
namespace {

struct Case {
  const char* file;
  std::size_t components_at_most;
  double sj_min_at_least;          ///< the quality bar met
};

class Li2012Correction : public ::testing::TestWithParam<Case> {
 protected:
  /// The case's mesh, aligned by correction: false (and the test skipped)
  /// without HEXCMAP_DATASETS.
  bool align_case(bool optimize, Hex_mesh& input, Hex_mesh& out, Align_report& r) {
    const char* dir = std::getenv("HEXCMAP_DATASETS");
    if (!dir) return false;
    input = io::read_mesh(std::string(dir) + "/2012 - All-Hex Meshing using Singularity-Restricted Field/" +
                          GetParam().file);
    Align_options o;
    o.removal = Align_removal::correction;
    o.optimize = optimize;
    r = align(input, out, o);
    return true;
  }
};

TEST_P(Li2012Correction, ReachesTheTableWithAValidGeometry) {
  Hex_mesh input, out;
  Align_report r;
  if (!align_case(true, input, out, r)) GTEST_SKIP() << "HEXCMAP_DATASETS is not set";
  EXPECT_TRUE(r.singularity_preserved);
  EXPECT_TRUE(r.components_confirmed);
  EXPECT_LE(r.components_after, GetParam().components_at_most);
  EXPECT_EQ(r.sj_after.inverted, 0u);
  EXPECT_GE(r.sj_after.min, GetParam().sj_min_at_least);
  EXPECT_LE(r.hausdorff_ratio, 0.01);
  EXPECT_LE(std::abs(static_cast<double>(out.hexes.size()) - input.hexes.size()), 0.1 * input.hexes.size());
}

// As sampled (no geometry step), the singular curves have not moved: every
// vertex of an irregular edge lies on an irregular edge of the input.
TEST_P(Li2012Correction, AsSampledTheSingularCurvesStayOnTheInputs) {
  Hex_mesh input, out;
  Align_report r;
  if (!align_case(false, input, out, r)) GTEST_SKIP() << "HEXCMAP_DATASETS is not set";
  EXPECT_TRUE(r.singularity_preserved);
  const double diagonal = Boundary_surface(input).diagonal();  // every point is within the boundary's box
  const double drift = singular_curve_drift(input, out);
  RecordProperty("drift_over_diagonal", std::to_string(drift / diagonal));
  EXPECT_LE(drift, 1e-9 * diagonal);
}

INSTANTIATE_TEST_SUITE_P(Meshes, Li2012Correction,
                         ::testing::Values(Case{"fandisk/fandisk.mesh", 30, 0.25}, Case{"bone/bone.mesh", 48, 0.25},
                                           Case{"rod/rod.mesh", 33, 0.25}, Case{"hanger/hanger.mesh", 41, 0.25},
                                           Case{"joint/joint.mesh", 59, 0.25},
                                           Case{"sculpture/sculpture-A.mesh", 21, 0.25}));

}  // namespace
}  // namespace hexcmap
