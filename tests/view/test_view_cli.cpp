// `hexcmap view` end to end, without a browser: what the page holds, the
// numbers it prints, and bad input (a clear error, a non-zero exit status,
// and never a page, a half-written page or a temporary file left behind).
// The page in a browser: test_view_page.py.
#include "cli_fixture.h"

#include <regex>

namespace {

using hexcmap::cli_test::Cli;
using hexcmap::cli_test::Cli_run;
using hexcmap::cli_test::file_contents;
namespace fs = std::filesystem;


/// Only the test's own files: no "X.tmp.PID.N" temporary left.
void expect_no_temporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST_F(Cli, ViewWritesOneSelfContainedPage) {
  ASSERT_EQ(run("generate column 5 2 3 -o " + path("c.mesh")).status, 0);
  const Cli_run r = run("view " + path("c.mesh") + " -o " + path("c.html") + " --title 'A <column>'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + path("c.html")), std::string::npos) << r.out;
  const std::string page = file_contents(path("c.html"));
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(page.find("</html>"), std::string::npos);
  // Nothing fetched: no external script, style sheet, image or frame.
  for (const char* ref : {"<script src", "<link", "<img", "<iframe", "@import"})
    EXPECT_EQ(page.find(ref), std::string::npos) << ref;
  // three.js inlined, and the viewer's own script.
  EXPECT_NE(page.find("REVISION=\"111\""), std::string::npos);
  EXPECT_NE(page.find("OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("hexcmap view: the page's viewer"), std::string::npos);
  // The title escaped where it is shown, and the mesh's numbers.
  EXPECT_NE(page.find("<title>A &lt;column&gt;</title>"), std::string::npos);
  EXPECT_EQ(page.find("<column>"), std::string::npos);
  EXPECT_NE(page.find("data-key=\"m0.components\" data-value=\"5\""), std::string::npos);
  EXPECT_NE(page.find("data-key=\"m0.hexes\" data-value=\"60\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"table1\""), std::string::npos);  // one mesh: no Table 1 row
  expect_no_temporaries(dir_);
}

TEST_F(Cli, ViewOfAPairHasTheTableOneRowOfAlign) {
  ASSERT_EQ(run("generate pillow-pair 2 2 1 -o " + path("p.mesh")).status, 0);
  const Cli_run a = run("align " + path("p.mesh") + " -o " + path("a.mesh") + " --json");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto aj = nlohmann::json::parse(a.out);
  const Cli_run v = run("view " + path("p.mesh") + " " + path("a.mesh") + " -o " + path("p.html") + " --json");
  ASSERT_EQ(v.status, 0) << v.err;
  const auto vj = nlohmann::json::parse(v.out);
  const auto& t = vj["table1"];
  for (const char* key : {"hexes_before", "hexes_after", "components_before", "components_after"})
    EXPECT_EQ(t[key], aj[key]) << key;
  EXPECT_DOUBLE_EQ(t["ar"].get<double>(), aj["ar"].get<double>());
  EXPECT_DOUBLE_EQ(t["hausdorff_ratio"].get<double>(), aj["hausdorff_ratio"].get<double>());
  for (const char* side : {"sj_before", "sj_after"})
    for (const char* x : {"min", "mean"})
      EXPECT_DOUBLE_EQ(t[side][x].get<double>(), aj[side][x].get<double>()) << side << " " << x;
  ASSERT_EQ(vj["meshes"].size(), 2u);
  EXPECT_EQ(vj["meshes"][1]["components"], aj["components_after"]);
  EXPECT_EQ(vj["bytes"].get<std::size_t>(), fs::file_size(path("p.html")));
  const std::string page = file_contents(path("p.html"));
  EXPECT_NE(page.find("id=\"table1\""), std::string::npos);
  const std::string cell = "data-key=\"components_after\" data-value=\"" + aj["components_after"].dump() + "\"";
  EXPECT_NE(page.find(cell), std::string::npos) << cell;
}

TEST_F(Cli, ViewRefusesBadOutputsBeforeAnyWork) {
  ASSERT_EQ(run("generate grid 2 2 2 -o " + path("g.mesh")).status, 0);
  const Cli_run txt = run("view " + path("g.mesh") + " -o " + path("g.txt"));
  EXPECT_EQ(txt.status, 2);
  EXPECT_NE(txt.err.find(".html"), std::string::npos) << txt.err;
  EXPECT_FALSE(fs::exists(path("g.txt")));
  const Cli_run dir = run("view " + path("g.mesh") + " -o " + path("nowhere/g.html"));
  EXPECT_EQ(dir.status, 2);
  EXPECT_NE(dir.err.find("no such directory"), std::string::npos) << dir.err;
  fs::create_directory(path("d.html"));
  EXPECT_EQ(run("view " + path("g.mesh") + " -o " + path("d.html")).status, 2);
  const Cli_run missing_o = run("view " + path("g.mesh"));
  EXPECT_EQ(missing_o.status, 2);
  // A page at the name of an input (a mesh file named .html): refused
  // without --force.
  fs::copy_file(path("g.mesh"), path("m.html"));
  fs::copy_file(path("g.mesh"), path("g2.mesh"));
  const Cli_run same = run("view " + path("g2.mesh") + " " + path("m.html") + " -o " + path("m.html"));
  EXPECT_EQ(same.status, 2);
  EXPECT_NE(same.err.find("is the input"), std::string::npos) << same.err;
  expect_no_temporaries(dir_);
}

TEST_F(Cli, ViewOfBadInputWritesNothingAndKeepsAnOldPage) {
  ASSERT_EQ(run("generate grid 2 2 2 -o " + path("g.mesh")).status, 0);
  ASSERT_EQ(run("view " + path("g.mesh") + " -o " + path("g.html")).status, 0);
  const std::string before = file_contents(path("g.html"));
  // A missing file, a malformed file, a mesh with a mirrored hex (not a
  // manifold 3-map), as the first or as the aligned mesh: exit 1, the
  // error names the file, the old page stays as it was.
  {
    std::ofstream bad(path("bad.mesh"));
    bad << "MeshVersionFormatted 2\nDimension 3\nVertices\n2\n0 0 0 0\n";
  }
  hexcmap::Hex_mesh m = hexcmap::generate::grid(3, 3, 1);
  m.hexes[4] = hexcmap::mirrored(m.hexes[4]);
  hexcmap::io::write_medit(path("mirrored.mesh"), m);
  for (const std::string culprit : {"nope.mesh", "bad.mesh", "mirrored.mesh"})
    for (const bool second : {false, true}) {
      const std::string args = second ? path("g.mesh") + " " + path(culprit) : path(culprit);
      const Cli_run r = run("view " + args + " -o " + path("g.html"));
      EXPECT_EQ(r.status, 1) << culprit << " " << second << ": " << r.err;
      EXPECT_NE(r.err.find(culprit), std::string::npos) << r.err;
      EXPECT_EQ(file_contents(path("g.html")), before) << culprit;
      const Cli_run fresh = run("view " + args + " -o " + path("new.html"));
      EXPECT_EQ(fresh.status, 1);
      EXPECT_FALSE(fs::exists(path("new.html"))) << culprit;
    }
  expect_no_temporaries(dir_);
}

TEST_F(Cli, ViewIsAListedSubcommand) {
  const Cli_run r = run("vieww x.mesh");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(" view"), std::string::npos) << r.err;
}

}  // namespace
