// End-to-end tests of the README's guarantees: output rules, reader limits,
// checked values, exit codes and messages.  Each test names the fault it
// guards against.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <thread>

#include "cli_fixture.h"

namespace {

using hexcmap::cli_test::Cli;
using hexcmap::cli_test::Cli_run;
using hexcmap::cli_test::file_contents;
namespace fs = std::filesystem;


bool has(const std::string& text, const std::string& piece) { return text.find(piece) != std::string::npos; }

// ---- the format follows the extension; reading back gives the same arrays ---

TEST_F(Cli, EveryWrittenFileReadsBackWithTheSameHexesAndPoints) {
  ASSERT_EQ(run("generate pillow-pair 1 3 1 -o " + path("in.mesh")).status, 0);
  for (const std::string ext : {".mesh", ".vtk"}) {
    const std::string info = path("info" + ext), base = path("base" + ext), conv = path("conv" + ext);
    ASSERT_EQ(run("info " + path("in.mesh") + " -o " + info).status, 0);
    ASSERT_EQ(run("base-complex " + path("in.mesh") + " -o " + base).status, 0);
    ASSERT_EQ(run("convert " + path("in.mesh") + " " + conv).status, 0);
    for (const std::string& f : {info, base, conv}) {
      // info on the file itself: the singular curves (8-point poly-lines in
      // VTK, Edges in MEDIT) are not taken as hexes.
      const Cli_run r = run("info --json " + f);
      ASSERT_EQ(r.status, 0) << f << ": " << r.err;
      EXPECT_EQ(nlohmann::json::parse(r.out)["valid"], true) << f;
      expect_same_arrays("in.mesh", fs::path(f).filename().string());
    }
    EXPECT_EQ(has(file_contents(info), "MeshVersionFormatted"), ext == ".mesh") << "info -o " << ext;
    EXPECT_EQ(has(file_contents(base), "Edges"), ext == ".mesh");
    const std::string aligned = path("al" + ext), pv = path("pv" + ext);
    ASSERT_EQ(run("align " + path("in.mesh") + " -o " + aligned + " --paraview " + pv).status, 0);
    expect_same_arrays(fs::path(aligned).filename().string(), fs::path(pv).filename().string());
    ASSERT_EQ(run("generate grid 2 2 2 -o " + path("gen" + ext)).status, 0);
    ASSERT_EQ(run("info " + path("gen" + ext)).status, 0);
  }
}

TEST_F(Cli, AnOutputNamedLikeNoFormatIsAUsageErrorBeforeAnyWork) {
  ASSERT_EQ(run("generate grid 2 2 2 -o " + path("g.mesh")).status, 0);
  for (const std::string cmd : {"info IN -o OUT", "base-complex IN -o OUT", "align IN -o OUT", "convert IN OUT",
                                "align IN -o x.mesh --paraview OUT"}) {
    std::string c = cmd;
    c.replace(c.find("IN"), 2, path("g.mesh"));
    c.replace(c.find("OUT"), 3, path("out.txt"));
    c = std::regex_replace(c, std::regex(" x\\.mesh"), " " + path("x.mesh"));
    const Cli_run r = run(c);
    EXPECT_EQ(r.status, 2) << c;
    EXPECT_TRUE(has(r.err, "out.txt") && has(r.err, ".mesh or .vtk")) << r.err;
    EXPECT_FALSE(fs::exists(path("out.txt")));
    EXPECT_FALSE(fs::exists(path("x.mesh")));
  }
  EXPECT_EQ(run("generate grid 1 1 1 -o " + path("g.txt")).status, 2);
}

TEST_F(Cli, AnOutputOverTheInputOrAnotherOutputIsRefusedUnlessForced) {
  ASSERT_EQ(run("generate pillow-pair 1 3 1 -o " + path("in.mesh")).status, 0);
  const std::string before = file_contents(path("in.mesh"));
  for (const std::string cmd : {"info", "base-complex", "align"}) {
    const Cli_run r = run(cmd + " " + path("in.mesh") + " -o " + path("in.mesh"));
    EXPECT_EQ(r.status, 2) << cmd;
    EXPECT_TRUE(has(r.err, "is the input") && has(r.err, "--force")) << r.err;
  }
  EXPECT_EQ(run("convert " + path("in.mesh") + " " + path("in.mesh")).status, 2);
  // The same file by another name: a symbolic link, or ./ in the path.
  fs::create_symlink(path("in.mesh"), path("link.mesh"));
  EXPECT_EQ(run("info " + path("in.mesh") + " -o " + path("link.mesh")).status, 2);
  EXPECT_EQ(run("info " + path("in.mesh") + " -o " + (dir_ / "." / "in.mesh").string()).status, 2);
  EXPECT_EQ(file_contents(path("in.mesh")), before);
  const Cli_run twice = run("align " + path("in.mesh") + " -o " + path("a.vtk") + " --paraview " + path("a.vtk"));
  EXPECT_EQ(twice.status, 2);
  EXPECT_TRUE(has(twice.err, "--paraview")) << twice.err;
  EXPECT_FALSE(fs::exists(path("a.vtk")));
  // --force: written, and still a readable mesh.
  ASSERT_EQ(run("align " + path("in.mesh") + " -o " + path("in.mesh") + " --force").status, 0);
  EXPECT_EQ(run("info " + path("in.mesh")).status, 0);
}

TEST_F(Cli, ABadOutputPathIsFoundBeforeTheInputIsRead) {
  // The input is unreadable too: exit 2 (the path) shows nothing ran first.
  std::ofstream(path("bad.mesh")) << "garbage\n";
  std::ofstream(path("plain")) << "x";
  fs::create_directory(path("dir.mesh"));
  for (const std::string& out : {path("no/such/dir/x.mesh"), std::string("/proc/x.mesh"), path("dir.mesh"),
                                path("plain/x.mesh")}) {
    const Cli_run r = run("align " + path("bad.mesh") + " -o " + out);
    EXPECT_EQ(r.status, 2) << out << ": " << r.err;
    EXPECT_TRUE(has(r.err, "cannot write") && has(r.err, out)) << r.err;
  }
}

TEST_F(Cli, AReplacedFileKeepsItsModeAndASymlinkIsWrittenThrough) {
  ASSERT_EQ(run("generate grid 1 1 1 -o " + path("m.mesh")).status, 0);
  ::chmod(path("m.mesh").c_str(), 0640);
  ASSERT_EQ(run("generate grid 2 1 1 -o " + path("m.mesh")).status, 0);
  struct stat st {};
  ASSERT_EQ(::stat(path("m.mesh").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);

  fs::create_directory(path("real"));
  ASSERT_EQ(run("generate grid 1 1 1 -o " + path("real/t.mesh")).status, 0);
  fs::create_symlink("real/t.mesh", path("link.mesh"));  // relative to the link's folder
  ASSERT_EQ(run("generate grid 3 1 1 -o " + path("link.mesh")).status, 0);
  EXPECT_TRUE(fs::is_symlink(path("link.mesh")));
  EXPECT_EQ(hexcmap::io::read_mesh(path("real/t.mesh")).hexes.size(), 3u);
}

// ---- signals: the temporary file goes with the process ---------------------

TEST_F(Cli, ASignalDuringAWriteLeavesNoTemporaryFile) {
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    const std::string out = path("big.mesh");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::execl(HEXCMAP_EXE, HEXCMAP_EXE, "generate", "grid", "120", "120", "120", "-o", out.c_str(),
              static_cast<char*>(nullptr));
      ::_exit(127);
    }
    // Wait for the temporary to appear (the grid is made first: seconds
    // under the sanitizers), then signal.
    bool seen = false, ended = false;
    int status = 0;
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
    while (!seen && !ended && std::chrono::steady_clock::now() < give_up) {
      for (const auto& e : fs::directory_iterator(dir_))
        if (has(e.path().filename().string(), "big.mesh.tmp.")) seen = true;
      if (!seen) {
        ended = ::waitpid(pid, &status, WNOHANG) == pid;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    }
    if (!ended) {
      ::kill(pid, sig);
      ::waitpid(pid, &status, 0);
    }
    EXPECT_TRUE(seen) << "signal " << sig << ": the writer finished before it was signalled";
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << "ended by the signal, not by exit()";
    std::size_t left = 0;
    for (const auto& e : fs::directory_iterator(dir_))
      if (has(e.path().filename().string(), ".tmp.")) ++left;
    EXPECT_EQ(left, 0u) << "signal " << sig;
    fs::remove(out);
  }
}

TEST_F(Cli, TheProcessKeepsItsNameWhileItRuns) {
  // No re-execution through /proc/self/exe: ps, pgrep and top see "hexcmap".
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::execl(HEXCMAP_EXE, HEXCMAP_EXE, "generate", "grid", "100", "100", "100", "-o", path("g.mesh").c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  const std::string comm = file_contents("/proc/" + std::to_string(pid) + "/comm");
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_EQ(comm, "hexcmap\n");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

// ---- reader limits ----------------------------------------------------------

TEST_F(Cli, AnEndlessInputFailsFastNamingTheFile) {
  fs::create_symlink("/dev/zero", path("zero.mesh"));
  fs::create_symlink("/dev/zero", path("zero.vtk"));
  fs::create_symlink("/dev/urandom", path("random.mesh"));
  for (const std::string f : {"zero.mesh", "zero.vtk", "random.mesh"}) {
    const Cli_run r = run("info " + path(f));
    EXPECT_EQ(r.status, 1) << f;
    EXPECT_TRUE(has(r.err, f)) << r.err;
  }
  // Endless text through a pipe: the byte limit stops it.
  ASSERT_EQ(::mkfifo(path("fifo.mesh").c_str(), 0600), 0);
  ::signal(SIGPIPE, SIG_IGN);  // the writer learns of the reader's exit by EPIPE
  std::thread writer([fifo = path("fifo.mesh")] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    const std::string line(4096, ' ');
    while (fd >= 0 && ::write(fd, line.data(), line.size()) > 0) {
    }
    if (fd >= 0) ::close(fd);
  });
  const Cli_run r = run("info --max-input-mib 1 " + path("fifo.mesh"));
  writer.join();
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(has(r.err, "fifo.mesh") && has(r.err, "limit")) << r.err;
}

TEST_F(Cli, ReaderLimitsAreCheckedAndOverridable) {
  ASSERT_EQ(run("generate grid 40 40 40 -o " + path("g.mesh")).status, 0);  // about 3 MiB
  const Cli_run big = run("info --max-input-mib 1 " + path("g.mesh"));
  EXPECT_EQ(big.status, 1);
  EXPECT_TRUE(has(big.err, "g.mesh") && has(big.err, "--max-input-mib")) << big.err;
  const Cli_run tokens = run("info --max-input-tokens 1000 " + path("g.mesh"));
  EXPECT_EQ(tokens.status, 1);
  EXPECT_TRUE(has(tokens.err, "g.mesh") && has(tokens.err, "Vertices") && has(tokens.err, "--max-input-tokens"))
      << tokens.err;
  EXPECT_EQ(run("info --max-input-mib 64 --max-input-tokens 100000000 " + path("g.mesh")).status, 0);
}

// ---- values ---------------------------------------------------------------

TEST_F(Cli, EveryNumericValueIsChecked) {
  ASSERT_EQ(run("generate pillow-pair 1 3 1 -o " + path("in.mesh")).status, 0);
  for (const std::string bad :
       {"--alpha nan", "--alpha inf", "--alpha -5", "--feature-angle nan", "--feature-angle -10",
        "--feature-angle 999", "-p -1", "-p 99999999999999999999", "-p 1.5", "--seed -1", "--target-hexes -1",
        "--target-hexes 0",
        // refused by the library (align_options_problem): an option where it does not apply
        "--target-hexes 100 --no-optimize", "--removal collapse --seed 2", "--removal correction --order search"}) {
    const Cli_run r = run("align " + path("in.mesh") + " -o " + path("out.mesh") + " " + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("out.mesh"))) << bad;
  }
  EXPECT_EQ(run("sheets --alpha nan " + path("in.mesh")).status, 2);
  EXPECT_EQ(run("align --order search " + path("in.mesh") + " -o " + path("out.mesh")).status, 0);
}

// ---- messages and exit codes -------------------------------------------------

TEST_F(Cli, UnclearMessagesNameTheRealFault) {
  const Cli_run sub = run("frobnicate x.mesh");
  EXPECT_EQ(sub.status, 2);
  EXPECT_TRUE(has(sub.err, "unknown subcommand 'frobnicate'") && has(sub.err, "base-complex")) << sub.err;

  for (const std::string sizes : {"100000 100000 100000", "2147483647 1 1"}) {
    const Cli_run r = run("generate grid " + sizes + " -o " + path("g.mesh"));
    EXPECT_EQ(r.status, 2) << sizes;
    EXPECT_TRUE(has(r.err, "hexes, more than")) << r.err;
  }

  // A binary MEDIT file (.meshb content behind a .mesh name).
  std::string meshb("\1\0\0\0\2\0\0\0", 8);
  meshb += std::string(64, '\0');
  std::ofstream(path("b.mesh"), std::ios::binary) << meshb;
  const Cli_run b = run("info " + path("b.mesh"));
  EXPECT_EQ(b.status, 1);
  EXPECT_TRUE(has(b.err, "binary MEDIT file (.meshb")) << b.err;
}

TEST_F(Cli, AWhollyMirroredMeshIsReorientedByAlignAsByInfo) {
  hexcmap::Hex_mesh m = hexcmap::generate::offset_pillow_pair(1, 3, 1);
  for (auto& h : m.hexes) h = hexcmap::mirrored(h);
  hexcmap::io::write_medit(path("mirror.mesh"), m);
  const Cli_run r = run("align --json " + path("mirror.mesh") + " -o " + path("out.mesh"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["sj_before"]["min"].get<double>(), 0.5);
  EXPECT_EQ(j["inverted_before"], 0);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_TRUE(has(j["warnings"][0].get<std::string>(), "re-oriented"));
}

TEST_F(Cli, AHugeCoordinateIsRefusedNotReportedAsInverted) {
  // (write_medit refuses to write it: the file is made by hand.)
  std::ofstream(path("huge.mesh")) << "MeshVersionFormatted 2\nDimension 3\nVertices\n8\n1e308 0 0 0\n1 0 0 0\n"
                                      "1 1 0 0\n0 1 0 0\n0 0 1 0\n1 0 1 0\n1 1 1 0\n0 1 1 0\n"
                                      "Hexahedra\n1\n1 2 3 4 5 6 7 8 0\nEnd\n";
  const Cli_run r = run("info " + path("huge.mesh"));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(has(r.err, "huge.mesh") && has(r.err, "vertex 1") && has(r.err, "1e+308")) << r.err;
}

}  // namespace

namespace {

using hexcmap::cli_test::Cli;
using hexcmap::cli_test::Cli_run;

TEST_F(Cli, SplitNonmanifoldReadsAPinchedEdgeAsTwo) {
  // Two unit cubes sharing only the edge x = y = 1: refused by default,
  // read as two edges (and 2 more vertices) with --split-nonmanifold.
  hexcmap::Hex_mesh m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1},
              {0, 1, 1}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}};
  m.hexes = {{0, 1, 2, 3, 4, 5, 6, 7}, {2, 8, 9, 10, 6, 11, 12, 13}};  // vertices 2 and 6 shared
  hexcmap::io::write_medit(path("pinched.mesh"), m);
  const Cli_run refused = run("info " + path("pinched.mesh"));
  EXPECT_EQ(refused.status, 1);
  EXPECT_NE(refused.err.find("non-manifold"), std::string::npos) << refused.err;
  for (const std::string cmd : {"info", "base-complex", "sheets"}) {
    const Cli_run r = run(cmd + " --json --split-nonmanifold " + path("pinched.mesh"));
    ASSERT_EQ(r.status, 0) << cmd << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    if (cmd == "info") {
      EXPECT_EQ(j["vertices"], 16);
      ASSERT_EQ(j["warnings"].size(), 1u);
      EXPECT_NE(j["warnings"][0].get<std::string>().find("split"), std::string::npos);
    }
    if (cmd == "base-complex") {
      EXPECT_EQ(j["components"], 2);
    }
  }
  const Cli_run c = run("convert --split-nonmanifold " + path("pinched.mesh") + " " + path("split.mesh"));
  EXPECT_EQ(c.status, 0) << c.err;
  EXPECT_NE(c.err.find("warning"), std::string::npos) << c.err;  // the file differs from its input: say why
  const Cli_run a = run("align --split-nonmanifold " + path("pinched.mesh") + " -o " + path("out.mesh"));
  EXPECT_EQ(a.status, 0) << a.err;
  EXPECT_NE(a.err.find("warning"), std::string::npos) << a.err;
  EXPECT_EQ(hexcmap::io::read_mesh(path("out.mesh")).points.size(), 16u);
}

}  // namespace
