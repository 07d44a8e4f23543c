// End-to-end tests of `hexcmap align --removal correction` and of the
// correction columns of `hexcmap sheets`.
#include "cli_fixture.h"

namespace hexcmap::cli_test {
namespace {

TEST_F(Cli, AlignByCorrectionRemovesTheOffsetRotations) {
  ASSERT_EQ(run("generate slab 10 3 5 -o " + path("s.mesh")).status, 0);
  for (const std::string extra : {"", " --no-optimize"}) {
    const Cli_run r = run("align --json --removal correction " + path("s.mesh") + " -o " + path("a.vtk") + extra);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["removal"], "correction");
    EXPECT_LT(j["components_after"].get<int>(), j["components_before"].get<int>()) << extra;
    EXPECT_TRUE(j["singularity_preserved"].get<bool>());
    EXPECT_TRUE(j["components_confirmed"].get<bool>());
    EXPECT_EQ(j["inverted_after"], 0) << extra;
    const auto& c = j["correction"];
    ASSERT_GE(c["steps"].size(), 1u);
    EXPECT_GE(c["steps"][0]["configurations"]["diagonal"].get<int>(), 1);
    EXPECT_GT(c["steps"][0]["surface_quads"].get<int>(), 0);
    // The written mesh has the components the report gives.
    const Cli_run b = run("base-complex --json " + path("a.vtk"));
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(nlohmann::json::parse(b.out)["components"], j["components_after"]);
  }
  const Cli_run t = run("align --removal correction " + path("s.mesh") + " -o " + path("t.mesh"));
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_NE(t.out.find("removal: correction"), std::string::npos) << t.out;
}

TEST_F(Cli, CorrectionOptionsThatDoNotApplyAreRefused) {
  ASSERT_EQ(run("generate slab 10 3 5 -o " + path("s.mesh")).status, 0);
  for (const std::string bad : {"--removal correction --order search", "--removal collapse --seed 3", "--removal sideways"}) {
    const Cli_run r = run("align " + path("s.mesh") + " -o " + path("x.mesh") + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("x.mesh"))) << bad;
  }
}

TEST_F(Cli, TheDefaultRemovalIsTheCorrectionAndFallsBackToTheCollapse) {
  // The pillow pair: the correction removes its candidates.
  ASSERT_EQ(run("generate pillow-pair 3 3 1 -o " + path("p.mesh")).status, 0);
  const Cli_run p = run("align --json " + path("p.mesh") + " -o " + path("pa.mesh"));
  ASSERT_EQ(p.status, 0) << p.err;
  const auto j = nlohmann::json::parse(p.out);
  EXPECT_EQ(j["removal_asked"], "auto");
  EXPECT_EQ(j["removal"], "correction");
  EXPECT_EQ(j["components_after"], 57);
  EXPECT_TRUE(j.contains("correction"));
  // The torus: the correction removes none of its candidates, so the collapse
  // removal runs, and the report keeps what the correction tried.
  ASSERT_EQ(run("generate torus 5 2 6 -o " + path("t.mesh")).status, 0);
  const Cli_run t = run("align --json " + path("t.mesh") + " -o " + path("ta.mesh"));
  ASSERT_EQ(t.status, 0) << t.err;
  const auto k = nlohmann::json::parse(t.out);
  EXPECT_EQ(k["removal"], "collapse");
  ASSERT_TRUE(k.contains("correction"));
  EXPECT_FALSE(k["correction"]["skipped"].empty());
  bool said = false;
  for (const auto& w : k["warnings"]) said = said || w.get<std::string>().find("the collapse removal ran") != std::string::npos;
  EXPECT_TRUE(said) << k["warnings"];
  // The search order is the collapse's: it asks for the collapse.
  const Cli_run c = run("align --json --order search " + path("p.mesh") + " -o " + path("pc.mesh"));
  ASSERT_EQ(c.status, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["removal"], "collapse");
}

TEST_F(Cli, SheetsReportWhatTheCorrectionMakesOfEachCandidate) {
  ASSERT_EQ(run("generate slab 10 3 5 -o " + path("s.mesh")).status, 0);
  const Cli_run r = run("sheets --json " + path("s.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  int corrected = 0;
  for (const auto& row : j["sheets"]) {
    EXPECT_EQ(row.contains("correction"), row["candidate"].get<bool>());
    if (row.contains("correction") && row["correction"]["problem"] == "") ++corrected;
  }
  EXPECT_EQ(corrected, 2);
  const Cli_run t = run("sheets " + path("s.mesh"));
  EXPECT_NE(t.out.find("diagonal"), std::string::npos) << t.out;
}

}  // namespace
}  // namespace hexcmap::cli_test
