// End-to-end tests of `hexcmap remesh` and of align's --geometry.
#include "cli_fixture.h"

namespace hexcmap::cli_test {
namespace {

TEST_F(Cli, RemeshKeepsTheStructureAtTheTargetCount) {
  ASSERT_EQ(run("generate column 5 2 3 -o " + path("c.mesh")).status, 0);
  for (const int target : {60, 400}) {
    const Cli_run r = run("remesh --json " + path("c.mesh") + " -o " + path("r.vtk") + " --target-hexes " +
                          std::to_string(target));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["structure_kept"].get<bool>());
    EXPECT_EQ(j["structure_after"], j["structure_before"]);
    const auto& p = j["reparameterization"];
    for (const char* key : {"blocks", "sheet_groups", "w", "estimated_hexes", "hexes", "folded_tets", "clamped_points",
                            "seconds"})
      EXPECT_TRUE(p.contains(key)) << key;
    EXPECT_EQ(p["hexes"], j["hexes_after"]);
    EXPECT_LE(std::abs(j["hexes_after"].get<double>() - target), 0.1 * target) << target;
    EXPECT_EQ(j["inverted_after"], 0);
    // The written file is the mesh the report describes, with the input's structure.
    const Hex_mesh back = io::read_mesh(path("r.vtk"));
    EXPECT_EQ(back.hexes.size(), j["hexes_after"].get<std::size_t>());
    const Cli_run b = run("base-complex --json " + path("r.vtk"));
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(nlohmann::json::parse(b.out)["components"], j["structure_before"]["components"]);
  }
}

TEST_F(Cli, RemeshTextReportAndBadArguments) {
  ASSERT_EQ(run("generate grid 3 3 3 -o " + path("g.mesh")).status, 0);
  const Cli_run r = run("remesh " + path("g.mesh") + " -o " + path("r.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("structure kept:     yes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hexes:              27 -> 27"), std::string::npos) << r.out;
  for (const std::string bad : {"--target-hexes 0", "--target-hexes -3", "--target-hexes x", "--feature-angle 200"}) {
    const Cli_run b = run("remesh " + path("g.mesh") + " -o " + path("x.mesh") + " " + bad);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_FALSE(std::filesystem::exists(path("x.mesh"))) << bad;
  }
  EXPECT_EQ(run("remesh " + path("g.mesh") + " -o " + path("g.mesh")).status, 2);  // the input itself
}

TEST_F(Cli, AlignReportsBothGeometriesOnTheSameRemovals) {
  // The collapse removal: the output is the re-parameterization, and the
  // report gives the collapse geometry's numbers on the same removals.
  ASSERT_EQ(run("generate pillow-pair 3 3 1 -o " + path("p.mesh")).status, 0);
  const Cli_run re = run("align --json --removal collapse " + path("p.mesh") + " -o " + path("a.mesh"));
  ASSERT_EQ(re.status, 0) << re.err;
  const auto j = nlohmann::json::parse(re.out);
  ASSERT_TRUE(j.contains("reparameterization"));
  ASSERT_TRUE(j.contains("collapse_geometry"));
  EXPECT_EQ(j["geometry"], "reparameterization");
  EXPECT_GT(j["collapse_geometry"]["hexes"].get<int>(), 0);
  EXPECT_EQ(j["collapse_geometry"]["inverted"], 0);
  EXPECT_TRUE(j["singularity_preserved"].get<bool>());
  EXPECT_LE(std::abs(j["hexes_after"].get<double>() - j["hexes_before"].get<double>()),
            0.1 * j["hexes_before"].get<double>());
  // Without the geometry stages there is no re-parameterization, and no
  // hex count to aim at.
  const Cli_run raw = run("align --json --removal collapse --no-optimize " + path("p.mesh") + " -o " + path("r.mesh"));
  ASSERT_EQ(raw.status, 0) << raw.err;
  const auto k = nlohmann::json::parse(raw.out);
  EXPECT_FALSE(k.contains("reparameterization"));
  EXPECT_EQ(k["components_after"], j["components_after"]);
  EXPECT_EQ(run("align --target-hexes 500 --no-optimize " + path("p.mesh") + " -o " + path("x.mesh")).status, 2);
  EXPECT_FALSE(std::filesystem::exists(path("x.mesh")));
}

}  // namespace
}  // namespace hexcmap::cli_test
