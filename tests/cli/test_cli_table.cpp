// End-to-end tests of `hexcmap table`: the rows of Table 1 from align's own reports.
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_fixture.h"

namespace hexcmap::cli_test {
namespace {

using Json = nlohmann::json;

/// Lines of `text`, without their line breaks.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) out.push_back(line);
  return out;
}

std::size_t commas(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), ',')); }

class CliTable : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    // The table's temporary folder goes here, so that the tests see it removed.
    std::filesystem::create_directories(path("tmp"));
    const char* old = std::getenv("TMPDIR");
    old_tmpdir_ = old ? std::optional<std::string>(old) : std::nullopt;
    ::setenv("TMPDIR", path("tmp").c_str(), 1);
    ASSERT_EQ(run("generate pillow-pair 3 3 1 -o " + path("pair.mesh")).status, 0);  // 2 removals
    ASSERT_EQ(run("generate column 5 2 3 -o " + path("column.mesh")).status, 0);     // none
  }
  void TearDown() override {
    if (old_tmpdir_)
      ::setenv("TMPDIR", old_tmpdir_->c_str(), 1);
    else
      ::unsetenv("TMPDIR");
    Cli::TearDown();
  }

  /// Nothing is left in the temporary directory, and the test's folder holds
  /// only what the test wrote.
  void expect_nothing_left() const {
    EXPECT_TRUE(std::filesystem::is_empty(path("tmp")));
    for (const auto& e : std::filesystem::directory_iterator(dir_)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "tmp" || name == "stderr.txt" || name.ends_with(".mesh")) << name;
    }
  }

  std::optional<std::string> old_tmpdir_;
};

/// The row's numbers are those of align --json on the mesh alone.
void expect_row_is_align(const Json& row, const Json& alone) {
  for (const char* key : {"hexes_before", "hexes_after", "candidates_at_start", "candidates_removed",
                          "components_before", "components_after", "inverted_after", "singularity_preserved"})
    EXPECT_EQ(row[key], alone[key]) << key;
  for (const char* key : {"ar", "hausdorff_ratio"}) EXPECT_NEAR(row[key].get<double>(), alone[key].get<double>(), 1e-12) << key;
  for (const char* sj : {"sj_before", "sj_after"})
    for (const char* m : {"min", "mean"}) EXPECT_NEAR(row[sj][m].get<double>(), alone[sj][m].get<double>(), 1e-12) << sj << m;
  EXPECT_EQ(row["align"]["components_after"], alone["components_after"]);  // the raw report rides along
}

TEST_F(CliTable, JsonRowsAreTheAlignsOfEachMeshAlone) {
  const Cli_run t = run("table --json -j 2 " + path("pair.mesh") + " " + path("column.mesh"));
  ASSERT_EQ(t.status, 0) << t.err;
  const Json j = Json::parse(t.out);
  EXPECT_EQ(j["jobs"], 2);
  ASSERT_EQ(j["rows"].size(), 2u);
  const std::vector<std::string> meshes = {"pair", "column"};
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Json& row = j["rows"][i];  // in the order given, whatever order they finished in
    EXPECT_EQ(row["model"], meshes[i]);
    EXPECT_EQ(row["file"], path(meshes[i] + ".mesh"));
    EXPECT_EQ(row["status"], "ok");
    EXPECT_EQ(row["exit_status"], 0);
    EXPECT_FALSE(row.contains("error"));
    const Cli_run a = run("align --json " + path(meshes[i] + ".mesh") + " -o " + path(meshes[i] + "-aligned.mesh"));
    ASSERT_EQ(a.status, 0) << a.err;
    expect_row_is_align(row, Json::parse(a.out));
  }
  EXPECT_EQ(j["rows"][0]["components_before"], 95);  // the pair's known count (scripts/demo.sh)
  EXPECT_LT(j["rows"][0]["components_after"].get<int>(), 95);
  // Progress on stderr, one line per mesh as it finishes.
  EXPECT_NE(t.err.find("[1/2] "), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("[2/2] "), std::string::npos) << t.err;
  EXPECT_NE(t.err.find("pair.mesh done in"), std::string::npos) << t.err;
  expect_nothing_left();
}

TEST_F(CliTable, CsvMarkdownAndTextHaveOneLinePerMesh) {
  const std::string meshes = " " + path("pair.mesh") + " " + path("column.mesh");
  const Cli_run csv = run("table --csv" + meshes);
  ASSERT_EQ(csv.status, 0) << csv.err;
  const auto lines = lines_of(csv.out);
  ASSERT_EQ(lines.size(), 3u) << csv.out;
  EXPECT_EQ(lines[0].rfind("model,file,status,exit_status,hexes_before,hexes_after,", 0), 0u) << lines[0];
  for (const std::size_t i : {1, 2}) EXPECT_EQ(commas(lines[i]), commas(lines[0])) << lines[i];
  EXPECT_EQ(lines[1].rfind("pair," + path("pair.mesh") + ",ok,0,378,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[2].rfind("column," + path("column.mesh") + ",ok,0,60,60,0,0,", 0), 0u) << lines[2];

  const Cli_run md = run("table --markdown -q" + meshes);
  ASSERT_EQ(md.status, 0) << md.err;
  EXPECT_TRUE(md.err.empty()) << md.err;  // -q: no progress
  const auto rows = lines_of(md.out);
  ASSERT_EQ(rows.size(), 4u) << md.out;
  EXPECT_EQ(rows[0].rfind("| model | hexes before -> after | candidates | removed | S.J. mean/min before |", 0), 0u);
  EXPECT_EQ(rows[1].rfind("|---|---:|", 0), 0u) << rows[1];
  EXPECT_EQ(rows[2].rfind("| pair | 378 -> ", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find(" | 95 -> "), std::string::npos) << rows[2];
  EXPECT_EQ(rows[3].rfind("| column | 60 -> 60 | 0 | 0 | ", 0), 0u) << rows[3];
  EXPECT_NE(rows[3].find(" | 5 -> 5 | 0% | 0 | "), std::string::npos) << rows[3];

  const Cli_run text = run("table" + meshes);
  ASSERT_EQ(text.status, 0) << text.err;
  const auto table = lines_of(text.out);
  ASSERT_EQ(table.size(), 3u) << text.out;
  EXPECT_EQ(table[0].rfind("model ", 0), 0u) << table[0];
  EXPECT_NE(table[1].find(" 95 -> "), std::string::npos) << table[1];
  EXPECT_EQ(table[1].size(), table[0].size()) << text.out;  // the columns line up
  expect_nothing_left();
}

TEST_F(CliTable, AFailedAlignGetsAFailedRowAndTheOthersStillPrint) {
  const Cli_run t = run("table --json " + path("missing.mesh") + " " + path("column.mesh"));
  EXPECT_EQ(t.status, 1) << t.err;  // align's own status for an unreadable input
  const Json j = Json::parse(t.out);
  ASSERT_EQ(j["rows"].size(), 2u);
  const Json& failed = j["rows"][0];
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_EQ(failed["exit_status"], 1);
  EXPECT_NE(failed["error"].get<std::string>().find("missing.mesh"), std::string::npos) << failed;
  EXPECT_TRUE(failed["align"].is_null());
  EXPECT_EQ(j["rows"][1]["status"], "ok");
  EXPECT_EQ(j["rows"][1]["components_after"], 5);
  EXPECT_NE(t.err.find("missing.mesh failed in"), std::string::npos) << t.err;

  const Cli_run text = run("table " + path("missing.mesh") + " " + path("column.mesh"));
  EXPECT_EQ(text.status, 1);
  const auto lines = lines_of(text.out);
  ASSERT_EQ(lines.size(), 3u) << text.out;
  EXPECT_EQ(lines[1].rfind("missing ", 0), 0u) << lines[1];
  EXPECT_NE(lines[1].find("failed (exit 1): "), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("5 -> 5"), std::string::npos) << lines[2];
  expect_nothing_left();
}

TEST_F(CliTable, AlignOptionsArePassedThrough) {
  const Cli_run t = run("table --json -p 1 " + path("pair.mesh"));
  ASSERT_EQ(t.status, 0) << t.err;
  const Json j = Json::parse(t.out);
  EXPECT_EQ(j["align_options"], Json::array({"-p", "1"}));
  EXPECT_EQ(j["rows"][0]["candidates_removed"], 1);
  EXPECT_EQ(j["rows"][0]["align"]["p"], 1);
  const Cli_run a = run("align --json -p 1 " + path("pair.mesh") + " -o " + path("pair-1.mesh"));
  ASSERT_EQ(a.status, 0) << a.err;
  expect_row_is_align(j["rows"][0], Json::parse(a.out));
}

TEST_F(CliTable, TheReadingOptionsArePassedToEachAlign) {
  // The tool's reading options, before or after `table`: a limit the mesh
  // exceeds fails its align as it fails align alone.
  for (const std::string args : {"--max-input-tokens 10 table --json ", "table --json --max-input-tokens 10 "}) {
    const Cli_run t = run(args + path("pair.mesh"));
    EXPECT_EQ(t.status, 1) << args << t.err;
    const Json j = Json::parse(t.out);
    EXPECT_EQ(j["align_options"], Json::array({"--max-input-tokens", "10"})) << args;
    EXPECT_NE(j["rows"][0]["error"].get<std::string>().find("--max-input-tokens"), std::string::npos) << j["rows"][0];
  }
  expect_nothing_left();
}

// With -j N each align gets its share of the cores (--threads cores / N,
// at least 1), so that the aligns do not compete for them; the tool's
// --threads goes to each align as given.  The rows are the aligns' alone
// whatever their threads (JsonRowsAreTheAlignsOfEachMeshAlone).
TEST_F(CliTable, EachAlignGetsItsShareOfTheCores) {
  const std::string meshes = " " + path("pair.mesh") + " " + path("column.mesh");
  const Cli_run two = run("table --json -j 2" + meshes);
  ASSERT_EQ(two.status, 0) << two.err;
  const unsigned share = std::max(1u, std::thread::hardware_concurrency() / 2);
  EXPECT_EQ(Json::parse(two.out)["align_options"], Json::array({"--threads", std::to_string(share)}));
  const Cli_run one = run("table --json" + meshes);
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(Json::parse(one.out)["align_options"], Json::array());
  for (const std::string args : {"--threads 3 table --json -j 2", "table --json -j 2 --threads 3"}) {
    const Cli_run given = run(args + meshes);
    ASSERT_EQ(given.status, 0) << args << given.err;
    EXPECT_EQ(Json::parse(given.out)["align_options"], Json::array({"--threads", "3"})) << args;
  }
  expect_nothing_left();
}

TEST_F(CliTable, PaperRowsGoUnderTheModelsOfTable1) {
  ASSERT_EQ(run("generate column 5 2 3 -o " + path("Rod.mesh")).status, 0);  // named as a model of Table 1
  const std::string meshes = " " + path("Rod.mesh") + " " + path("column.mesh");
  const Cli_run md = run("table --markdown --paper" + meshes);
  ASSERT_EQ(md.status, 0) << md.err;
  const auto rows = lines_of(md.out);
  ASSERT_EQ(rows.size(), 5u) << md.out;  // header, rule, Rod, Rod (paper), column
  EXPECT_EQ(rows[2].rfind("| Rod | 60 -> 60 |", 0), 0u) << rows[2];
  EXPECT_EQ(rows[3], "| Rod (paper) | 6k -> 7k | - | 1 | 0.947/0.658 | 0.937/0.527 | 66 -> 33 | 50% | - | - | - |");
  EXPECT_EQ(rows[4].rfind("| column | ", 0), 0u) << rows[4];

  const Cli_run j = run("table --json --paper" + meshes);
  ASSERT_EQ(j.status, 0) << j.err;
  const Json t = Json::parse(j.out);
  EXPECT_EQ(t["rows"][0]["paper"]["components_after"], 33);
  EXPECT_EQ(t["rows"][0]["paper"]["candidates_removed"], 1);
  EXPECT_TRUE(t["rows"][1]["paper"].is_null());
  EXPECT_EQ(run("table --csv --paper" + meshes).status, 2);
  expect_nothing_left();
}

TEST_F(CliTable, BadArgumentsAreUsageErrorsBeforeAnyRow) {
  const std::string mesh = path("column.mesh");
  for (const std::string bad : {"-j 0", "-j -1", "-j x", "-j 100000", "-j", "--json --csv", "--csv --markdown",
                                "--no-such-option", "-p x", "--order sideways", "--target-hexes 0", "--threads 0",
                                "--threads x",
                                "--removal collapse --seed 3" /* refused by align itself: a correction option */}) {
    const Cli_run r = run("table " + mesh + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << bad << ": " << r.out;
    EXPECT_FALSE(r.err.empty()) << bad;
  }
  const Cli_run none = run("table --json");
  EXPECT_EQ(none.status, 2);
  expect_nothing_left();
}

}  // namespace
}  // namespace hexcmap::cli_test
