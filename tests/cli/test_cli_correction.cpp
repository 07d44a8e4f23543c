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
  for (const std::string bad : {"--removal correction --order search", "--removal correction --geometry collapse",
                                "--seed 3", "--removal sideways"}) {
    const Cli_run r = run("align " + path("s.mesh") + " -o " + path("x.mesh") + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("x.mesh"))) << bad;
  }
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
