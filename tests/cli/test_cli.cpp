// End-to-end tests of the hexcmap command-line tool: run the real binary.
#include "cli_fixture.h"

namespace {

using hexcmap::cli_test::Cli;
using hexcmap::cli_test::Cli_run;
namespace fs = std::filesystem;

TEST_F(Cli, InfoJsonOnAGeneratedColumn) {
  ASSERT_EQ(run("generate column 5 2 3 -o " + path("c.mesh")).status, 0);
  const Cli_run r = run("info --json " + path("c.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hexes"], 5 * 4 * 3);
  EXPECT_EQ(j["vertices"], (1 + 5 * 2 + 5 * 4) * 4);
  EXPECT_EQ(j["valence_histogram"]["I5"], 3);
  EXPECT_EQ(j["valence_histogram"]["B1"], 5 * 3 + 4 * 5 * 2);
  EXPECT_EQ(j["singular_curves"], 16);
  EXPECT_EQ(j["singular_nodes"], 12);
  EXPECT_EQ(j["euler"], 1);
  EXPECT_EQ(j["inverted"], 0);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_GT(j["scaled_jacobian"]["min"].get<double>(), 0.0);
  EXPECT_LE(j["scaled_jacobian"]["mean"].get<double>(), 1.0);
  for (const char* stage : {"read", "build", "validity", "singularity", "quality"})
    EXPECT_TRUE(j["seconds"].contains(stage)) << stage;
}

TEST_F(Cli, InfoTextAndParaViewOutput) {
  ASSERT_EQ(run("generate grid 3 3 3 -o " + path("g.vtk")).status, 0);
  const Cli_run r = run("info " + path("g.vtk") + " -o " + path("out.vtk"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Euler characteristic 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("B1 36"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("map: valid"), std::string::npos) << r.out;
  std::ifstream f(path("out.vtk"));
  std::stringstream s;
  s << f.rdbuf();
  const std::string vtk = s.str();
  EXPECT_NE(vtk.find("SCALARS valence"), std::string::npos);
  EXPECT_NE(vtk.find("SCALARS scaled_jacobian"), std::string::npos);
  // 27 hexes + 12 curves.
  EXPECT_NE(vtk.find("CELL_TYPES 39"), std::string::npos);
}

TEST_F(Cli, ConvertRoundTripKeepsArrays) {
  ASSERT_EQ(run("generate column 3 1 2 -o " + path("a.mesh")).status, 0);
  ASSERT_EQ(run("convert " + path("a.mesh") + " " + path("b.vtk")).status, 0);
  ASSERT_EQ(run("convert " + path("b.vtk") + " " + path("c.mesh")).status, 0);
  expect_same_arrays("a.mesh", "c.mesh");
}

TEST_F(Cli, MissingFileIsAnInputError) {
  const Cli_run r = run("info " + path("nope.mesh"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("nope.mesh"), std::string::npos) << r.err;
}

TEST_F(Cli, MirroredHexIsReportedWithItsId) {
  hexcmap::Hex_mesh m = hexcmap::generate::grid(3, 3, 1);
  m.hexes[4] = hexcmap::mirrored(m.hexes[4]);
  hexcmap::io::write_medit(path("bad.mesh"), m);
  const Cli_run r = run("info " + path("bad.mesh"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.mesh"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mirrored against their neighbours: 4"), std::string::npos) << r.err;
  // convert refuses too and writes nothing.
  EXPECT_EQ(run("convert " + path("bad.mesh") + " " + path("out.vtk")).status, 1);
  EXPECT_FALSE(fs::exists(path("out.vtk")));
}

TEST_F(Cli, WhollyMirroredMeshIsReorientedWithAWarning) {
  hexcmap::Hex_mesh m = hexcmap::generate::grid(2, 2, 2);
  for (auto& h : m.hexes) h = hexcmap::mirrored(h);
  hexcmap::io::write_medit(path("mirror.mesh"), m);
  const Cli_run r = run("info --json " + path("mirror.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("re-oriented"), std::string::npos);
  EXPECT_EQ(j["inverted"], 0);
}

TEST_F(Cli, TangledMeshIsNotAnErrorButReportsInvertedHexes) {
  hexcmap::Hex_mesh m = hexcmap::generate::grid(2, 2, 2);
  m.points[13] = {1, 1, 2.5};
  hexcmap::io::write_medit(path("tangled.mesh"), m);
  const Cli_run r = run("info --json " + path("tangled.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(nlohmann::json::parse(r.out)["inverted"].get<int>(), 0);
}

TEST_F(Cli, BaseComplexJsonAndParaViewOutput) {
  ASSERT_EQ(run("generate column 5 2 3 -o " + path("c.mesh")).status, 0);
  const Cli_run r = run("base-complex --json " + path("c.mesh") + " -o " + path("bc.vtk"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["components"], 5);
  EXPECT_EQ(j["blocks"], 5);
  EXPECT_EQ(j["nodes"], 22);
  EXPECT_EQ(j["edges"], 41);
  EXPECT_EQ(j["faces"], 25);
  EXPECT_EQ(j["euler"], 1);
  EXPECT_EQ(j["singular_edges"].get<int>() + j["regular_edges"].get<int>(), 41);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_TRUE(j["seconds"].contains("base-complex"));
  std::ifstream f(path("bc.vtk"));
  std::stringstream s;
  s << f.rdbuf();
  EXPECT_NE(s.str().find("SCALARS component"), std::string::npos);
  EXPECT_NE(s.str().find("SCALARS singular"), std::string::npos);
  EXPECT_NE(s.str().find("CELL_TYPES " + std::to_string(60 + 41)), std::string::npos);  // hexes + B-edges
}

TEST_F(Cli, BaseComplexOfATorusReportsCuts) {
  ASSERT_EQ(run("generate torus 3 1 6 -o " + path("t.vtk")).status, 0);
  const Cli_run r = run("base-complex " + path("t.vtk"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3 components, 6 blocks (2 cut surfaces added)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("invariants: valid"), std::string::npos) << r.out;
}

TEST_F(Cli, SheetsListsEverySheetWithItsStatus) {
  ASSERT_EQ(run("generate grid 3 3 3 -o " + path("g.mesh")).status, 0);
  const Cli_run r = run("sheets --json --alpha 2 " + path("g.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["alpha"], 2.0);
  EXPECT_EQ(j["candidates"], 0);
  ASSERT_EQ(j["sheets"].size(), 3u);
  for (const auto& s : j["sheets"]) {
    EXPECT_FALSE(s["candidate"].get<bool>());
    EXPECT_NE(s["reason"].get<std::string>().find("criterion 2"), std::string::npos);
    EXPECT_EQ(s["A"], 9);
    EXPECT_EQ(s["T"], 3);
    EXPECT_EQ(s["N"], 0);
    EXPECT_EQ(s["W"], 9 + 2 * 9);
  }
  const Cli_run text = run("sheets " + path("g.mesh"));
  EXPECT_NE(text.out.find("3 base-complex sheets, 0 candidates"), std::string::npos) << text.out;
}

TEST_F(Cli, AlignRemovesAnOffsetPairAndTheWrittenMeshChecksOut) {
  // Two pillowed boxes 2 layers apart (generate::offset_pillow_pair): 95
  // components, 57 once aligned.
  ASSERT_EQ(run("generate pillow-pair 2 5 2 -o " + path("pair.mesh")).status, 0);
  const Cli_run r = run("align --json " + path("pair.mesh") + " -o " + path("aligned.mesh") + " --paraview " +
                        path("aligned.vtk"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"hexes_before", "hexes_after", "candidates_removed", "components_before",
                          "components_after", "ar", "sj_before", "sj_after", "singularity_preserved",
                          "hausdorff_ratio", "seconds"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["components_before"], 95);
  EXPECT_EQ(j["components_after"], 57);
  EXPECT_EQ(j["candidates_removed"], 2);
  EXPECT_TRUE(j["singularity_preserved"].get<bool>());
  EXPECT_EQ(j["inverted_after"], 0);
  EXPECT_GE(j["sj_after"]["min"].get<double>(), 0.25);
  EXPECT_LE(j["hausdorff_ratio"].get<double>(), 0.01);
  EXPECT_NEAR(j["ar"].get<double>(), (95.0 - 57.0) / 95.0, 1e-12);
  // A progress line per removal on stderr, each once (the loop retries
  // refused candidates after the last removal: they print nothing).
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = r.err.find(what); at != std::string::npos; at = r.err.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("removal 1:"), 1u) << r.err;
  EXPECT_EQ(count("removal 2:"), 1u) << r.err;
  EXPECT_EQ(count("removal 3:"), 0u) << r.err;
  // Re-read the written file: same singular curves, the components claimed.
  const auto before = nlohmann::json::parse(run("info --json " + path("pair.mesh")).out);
  const Cli_run info = run("info --json " + path("aligned.mesh"));
  ASSERT_EQ(info.status, 0) << info.err;
  const auto after = nlohmann::json::parse(info.out);
  EXPECT_EQ(after["hexes"], j["hexes_after"]);
  EXPECT_EQ(after["singular_curves_by_type"], before["singular_curves_by_type"]);
  EXPECT_EQ(after["singular_nodes"], before["singular_nodes"]);
  EXPECT_EQ(after["inverted"], 0);
  const Cli_run bc = run("base-complex --json " + path("aligned.mesh"));
  ASSERT_EQ(bc.status, 0) << bc.err;
  EXPECT_EQ(nlohmann::json::parse(bc.out)["components"], 57);
  std::ifstream vtk(path("aligned.vtk"));
  std::stringstream text;
  text << vtk.rdbuf();
  EXPECT_NE(text.str().find("component"), std::string::npos);
}

TEST_F(Cli, AlignHelpListsAtMostFifteenOptionsByStage) {
  // The stages' groups in data-flow order, each option once; the reading
  // options are the tool's (hexcmap --help), given before or after the
  // subcommand.
  const Cli_run h = run("align --help");
  ASSERT_EQ(h.status, 0) << h.err;
  int options = 0;
  std::istringstream lines(h.out);
  std::vector<std::string> groups;
  std::string option_lines;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  -", 0) == 0) ++options, option_lines += line + "\n";
    if (!line.empty() && line.back() == ':' && line[0] != ' ') groups.push_back(line);
  }
  EXPECT_LE(options, 15) << h.out;
  EXPECT_EQ(groups, (std::vector<std::string>{"Positionals:", "Options:", "Removal:", "Geometry:", "Output:"})) << h.out;
  for (const char* gone : {"--retry-stretched", "--removal-sj-floor", "--geometry-once", "--geometry-rings",
                           "--no-refine", "--no-polish", "--beam", "--budget", "--max-input-mib"})
    EXPECT_EQ(option_lines.find(gone), std::string::npos) << gone;
  const Cli_run top = run("--help");
  EXPECT_NE(top.out.find("--max-input-mib"), std::string::npos) << top.out;
  ASSERT_EQ(run("generate grid 2 2 2 -o " + path("g.mesh")).status, 0);
  EXPECT_EQ(run("--max-input-mib 1 info " + path("g.mesh")).status, 0);
  EXPECT_EQ(run("info " + path("g.mesh") + " --max-input-mib 1").status, 0);
  EXPECT_EQ(run("info --max-input-tokens 10 " + path("g.mesh")).status, 1);
  EXPECT_EQ(run("align --retry-stretched " + path("g.mesh") + " -o " + path("x.mesh")).status, 2);
  EXPECT_FALSE(fs::exists(path("x.mesh")));
}

TEST_F(Cli, AlignWithPZeroChangesNothingAndPIsMonotone) {
  ASSERT_EQ(run("generate pillow-pair 1 3 1 -o " + path("pair.mesh")).status, 0);
  const Cli_run zero = run("align --json -p 0 " + path("pair.mesh") + " -o " + path("same.mesh"));
  ASSERT_EQ(zero.status, 0) << zero.err;
  expect_same_arrays("pair.mesh", "same.mesh");
  EXPECT_EQ(nlohmann::json::parse(zero.out)["candidates_removed"], 0);
  std::size_t last = 1u << 30;
  for (int p = 0; p <= 3; ++p) {
    const Cli_run r = run("align --json -p " + std::to_string(p) + " " + path("pair.mesh") + " -o " + path("p.mesh"));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::size_t c = nlohmann::json::parse(r.out)["components_after"];
    EXPECT_LE(c, last) << "p = " << p;
    last = c;
  }
  EXPECT_EQ(last, 57u);
}

TEST_F(Cli, AlignSearchIsNeverWorseThanGreedy) {
  ASSERT_EQ(run("generate pillow-pair 1 3 1 -o " + path("pair.mesh")).status, 0);
  const Cli_run g = run("align --json " + path("pair.mesh") + " -o " + path("g.mesh"));
  const Cli_run s = run("align --json --order search " + path("pair.mesh") + " -o " + path("s.mesh"));
  ASSERT_EQ(g.status, 0) << g.err;
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(nlohmann::json::parse(s.out)["order"], "search");
  EXPECT_LE(nlohmann::json::parse(s.out)["components_after"], nlohmann::json::parse(g.out)["components_after"]);
}

TEST_F(Cli, AlignOnBadInputWritesNothing) {
  std::ofstream(path("bad.mesh")) << "MeshVersionFormatted 1\nDimension 3\nVertices\n2\n0 0 0 0\n";
  const Cli_run r = run("align " + path("bad.mesh") + " -o " + path("out.mesh"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.mesh"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("out.mesh")));
  EXPECT_EQ(run("align " + path("bad.mesh")).status, 2);  // -o is required
}

TEST_F(Cli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("info").status, 2);
  EXPECT_EQ(run("frobnicate x").status, 2);
  EXPECT_EQ(run("generate cone 1 2 3 -o " + path("x.mesh")).status, 2);
}

TEST_F(Cli, UnwritableOutputLeavesNothing) {
  ASSERT_EQ(run("generate grid 1 1 1 -o " + path("g.mesh")).status, 0);
  const Cli_run r = run("convert " + path("g.mesh") + " " + path("no/such/dir/out.vtk"));
  EXPECT_EQ(r.status, 2);  // found before reading the input
  EXPECT_NE(r.err.find("out.vtk"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("no")));
}

}  // namespace
