// End-to-end tests on multi-block hex meshes that gmsh generates at test time
// from the .geo files beside this one (transfinite + recombined volumes, and
// a sweep by Extrude with Layers and Recombine).  The published meshes cannot
// be committed, so these are CI's meshes beyond the built-in generators.
// Every expected count is derived by hand from the block layout, in the
// comments; the .geo parameters (-setnumber) are the variables of the
// formulas.  Skipped when gmsh is not on PATH (CI installs Debian's gmsh).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct Command_run {
  int status = -1;
  std::string out;
};

Command_run run(const std::string& cmd) {
  Command_run r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

bool gmsh_on_path() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream dirs(path);
  for (std::string d; std::getline(dirs, d, ':');)
    if (!d.empty() && ::access((fs::path(d) / "gmsh").c_str(), X_OK) == 0) return true;
  return false;
}

/// (blocks, T, candidate) of every base-complex sheet of `sheets --json`, sorted.
using Sheet_row = std::tuple<int, int, bool>;
std::vector<Sheet_row> sheet_rows(const json& j) {
  std::vector<Sheet_row> rows;
  for (const auto& s : j["sheets"]) rows.emplace_back(s["blocks"].get<int>(), s["T"].get<int>(), s["candidate"].get<bool>());
  std::sort(rows.begin(), rows.end());
  return rows;
}

class Gmsh : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!gmsh_on_path()) GTEST_SKIP() << "gmsh is not on PATH (Debian: apt-get install gmsh); the gmsh mesh tests need it";
    dir_ = fs::temp_directory_path() / ("hexcmap-gmsh-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Meshes tests/gmsh/`geo` with `-setnumber` `numbers` ("N 4 M 3 ...")
  /// into `out` (format by extension: .mesh MEDIT, .vtk legacy VTK); its path.
  std::string mesh(const std::string& geo, const std::string& numbers, const std::string& out) const {
    std::string set;
    std::stringstream ss(numbers);
    for (std::string name, value; ss >> name >> value;) set += " -setnumber " + name + " " + value;
    const std::string path = (dir_ / out).string();
    const std::string format = out.substr(out.rfind('.') + 1);
    const Command_run r = run("gmsh -3 " + std::string(HEXCMAP_GMSH_DIR) + "/" + geo + set + " -format " + format + " -o " +
                      path + " 2>&1");
    EXPECT_EQ(r.status, 0) << r.out;
    EXPECT_TRUE(fs::exists(path)) << r.out;
    return path;
  }

  /// `hexcmap <args> --json`, parsed; fails the test on a non-zero exit.
  json cli(const std::string& args) const {
    const Command_run r = run(std::string(HEXCMAP_EXE) + " " + args + " --json 2>" + (dir_ / "stderr.txt").string());
    EXPECT_EQ(r.status, 0) << args << "\n" << r.out;
    if (r.status != 0) return json::object();
    return json::parse(r.out);
  }

  fs::path dir_;
};

// Butterfly (O-grid) cylinder: a centre box of N x N cells and 4 blocks of
// N (around) x M (radial) cells around it, L cells along the axis; five
// Transfinite Volumes.
TEST_F(Gmsh, ButterflyCylinderHasFiveBlocksAndFourValenceThreeAxes) {
  const int N = 4, M = 3, L = 5;
  const std::string m = mesh("butterfly_cylinder.geo", "N 4 M 3 L 5", "cyl.mesh");

  const json info = cli("info " + m);
  // A section has N^2 + 4 N M quads; L layers of them.
  EXPECT_EQ(info["hexes"], (N * N + 4 * N * M) * L);
  // Section vertices: (N+1)^2 in the centre box, then M rings of 4N around
  // it; L+1 sections.  (gmsh also writes the two circle centres as points no
  // hex uses; hexcmap drops them.)
  EXPECT_EQ(info["vertices"], ((N + 1) * (N + 1) + 4 * N * M) * (L + 1));
  EXPECT_EQ(info["unused_vertices_dropped"], 2);
  // A solid cylinder is a ball: V - E + F - C = 1.
  EXPECT_EQ(info["euler"], 1);
  EXPECT_TRUE(info["valid"].get<bool>());
  // Each corner of the centre square is an interior vertex of 3 section
  // quads (the centre box and two outer blocks): 4 interior valence-3 axes
  // of L edges.  The top and bottom rims (4N edges each) have one hex per
  // edge: B1.  Every other edge is regular (the side of the cylinder is
  // smooth: its vertical edges have 2 hexes).
  EXPECT_EQ(info["valence_histogram"], (json{{"I3", 4 * L}, {"B1", 2 * 4 * N}}));
  // Curves: the 4 axes, open, each ending on the top and bottom faces (8
  // nodes); the two rims, closed, meet no other curve (no node on them).
  EXPECT_EQ(info["singular_curves"], 6);
  EXPECT_EQ(info["open_curves"], 4);
  EXPECT_EQ(info["closed_curves"], 2);
  EXPECT_EQ(info["singular_nodes"], 8);
  EXPECT_EQ(info["inverted"], 0);

  const json bc = cli("base-complex " + m);
  // The separation surfaces from each I3 axis are its 3 interior faces
  // continued: two along the square's sides, one radially to the cylinder's
  // side, all vertical.  They cut out the 5 blocks of the .geo, no more: the
  // rims are boundary edges (no interior face) and no surface is horizontal.
  EXPECT_EQ(bc["components"], 5);
  EXPECT_EQ(bc["blocks"], 5);
  EXPECT_EQ(bc["cut_surfaces"], 0);
  // The section's block layout has 8 vertices (4 square corners, 4 on the
  // circle), 12 edges (4 square sides, 4 radial, 4 arcs), 5 faces; B is it
  // times the axis: nodes 2*8, edges 2*12 + 8 vertical, faces 2*5 + 12.
  EXPECT_EQ(bc["nodes"], 16);
  EXPECT_EQ(bc["edges"], 32);
  EXPECT_EQ(bc["faces"], 22);
  // Singular B-edges: the 4 axes and the 2 x 4 rim arcs.
  EXPECT_EQ(bc["singular_edges"], 4 + 8);
  EXPECT_EQ(bc["regular_edges"], 32 - 12);
  EXPECT_EQ(bc["euler"], 16 - 32 + 22 - 5);
  EXPECT_TRUE(bc["valid"].get<bool>());

  // Sheets: the section's chords (left-centre-right and bottom-centre-top,
  // 3 blocks, width N; the ring through the 4 outer blocks, width M) swept
  // along the axis, and the horizontal layer of all 5 blocks (width L).
  // None is a candidate: each chord's B-edges include a square side, a
  // regular B-edge between two axes' ends (criterion 1), the ring's radial
  // B-edges join an axis to a rim (criterion 1), and the layer holds the
  // axes, each a whole I3 curve (criterion 2).
  const json sh = cli("sheets " + m);
  EXPECT_EQ(sh["candidates"], 0);
  EXPECT_EQ(sheet_rows(sh), (std::vector<Sheet_row>{{3, N, false}, {3, N, false}, {4, M, false}, {5, L, false}}));

  // No candidate: align removes nothing and the mesh keeps its structure.
  const json al = cli("align " + m + " -o " + (dir_ / "aligned.mesh").string());
  EXPECT_EQ(al["candidates_at_start"], 0);
  EXPECT_EQ(al["candidates_removed"], 0);
  EXPECT_EQ(al["components_before"], 5);
  EXPECT_EQ(al["components_after"], 5);
  EXPECT_EQ(al["hexes_after"], info["hexes"]);
  EXPECT_TRUE(al["singularity_preserved"].get<bool>());
  EXPECT_EQ(al["inverted_after"], 0);

  // gmsh's legacy VTK of the same mesh (also its points, lines and quads,
  // which hexcmap skips) reads as the same mesh.
  const json vtk = cli("info " + mesh("butterfly_cylinder.geo", "N 4 M 3 L 5", "cyl.vtk"));
  for (const char* key : {"hexes", "vertices", "euler", "valence_histogram", "singular_curves", "singular_nodes"})
    EXPECT_EQ(vtk[key], info[key]) << key;
}

// A square plate with a round hole: 4 blocks of N (around) x M (radial) x L
// (thickness) cells between the hole and the square; the square's corners
// are the ends of the diagonal block sides.
TEST_F(Gmsh, OGridAroundAHoleIsOnePeriodicComponentCutTwice) {
  const int N = 4, M = 3, L = 2;
  const std::string m = mesh("ogrid_hole.geo", "N 4 M 3 L 2", "hole.mesh");

  const json info = cli("info " + m);
  EXPECT_EQ(info["hexes"], 4 * N * M * L);
  // A section has M+1 rings of 4N vertices; L+1 sections.
  EXPECT_EQ(info["vertices"], 4 * N * (M + 1) * (L + 1));
  // A plate with a hole is a solid torus: Euler characteristic 0.
  EXPECT_EQ(info["euler"], 0);
  EXPECT_TRUE(info["valid"].get<bool>());
  // Irregular edges: the hole's two rims and the square's two rims (4N
  // edges each) are B1.  The square's vertical corner edges have 2 hexes
  // (the blocks meet there), regular however sharp the corner; all section
  // vertices have 4 quads.
  EXPECT_EQ(info["valence_histogram"], (json{{"B1", 4 * 4 * N}}));
  // 4 closed curves and no node (no curve meets another).
  EXPECT_EQ(info["singular_curves"], 4);
  EXPECT_EQ(info["closed_curves"], 4);
  EXPECT_EQ(info["singular_nodes"], 0);

  const json bc = cli("base-complex " + m);
  // Only boundary singular edges: no separation surface, one component, a
  // ring (periodic around the hole, period 4N).  The cut rule adds two cut
  // surfaces, at steps 0 and 4N/2 of the walk around: 2 blocks, each half
  // the ring (2N cells around).
  EXPECT_EQ(bc["components"], 1);
  EXPECT_EQ(bc["cut_surfaces"], 2);
  EXPECT_EQ(bc["blocks"], 2);
  // Each cut face has 4 corners (hole/square x top/bottom): 8 nodes; edges:
  // 4 per cut face + 4 around per block (on the rims) = 16, the 8 on the rims
  // singular; faces: the 2 cuts + hole side, square side, top, bottom per
  // block = 10.
  EXPECT_EQ(bc["nodes"], 8);
  EXPECT_EQ(bc["edges"], 16);
  EXPECT_EQ(bc["singular_edges"], 8);
  EXPECT_EQ(bc["regular_edges"], 8);
  EXPECT_EQ(bc["faces"], 10);
  EXPECT_EQ(bc["euler"], 8 - 16 + 10 - 2);
  EXPECT_TRUE(bc["valid"].get<bool>());

  // Sheets of B: per block, the one crossing its 4 rim arcs (1 block, width
  // 2N); the ring crossing the radial B-edges (2 blocks, width M) and the
  // layer crossing the vertical ones (2 blocks, width L).  The per-block
  // sheets are candidates (each arc is singular and half of its closed rim:
  // a proper part, criterion 2); the other two are not (their B-edges join
  // two rims: regular with both ends singular, criterion 1).
  const json sh = cli("sheets " + m);
  EXPECT_EQ(sh["candidates"], 2);
  EXPECT_EQ(sheet_rows(sh),
            (std::vector<Sheet_row>{{1, 2 * N, true}, {1, 2 * N, true}, {2, L, false}, {2, M, false}}));
  // W = A + 6 T^2 + N: A the cut face's M x L quads, T = 2N, no component
  // outside.
  for (const auto& s : sh["sheets"]) {
    if (s["candidate"].get<bool>()) {
      EXPECT_EQ(s["W"].get<double>(), M * L + 6.0 * (2 * N) * (2 * N) + 0);
    }
  }

  // One removal by collapse (-p 1): half the ring, 2N hex sheets of M x L
  // hexes, goes; the component count stays 1 and the singular curves stay.
  const json al = cli("align " + m + " -p 1 --removal collapse -o " + (dir_ / "aligned.mesh").string());
  EXPECT_EQ(al["candidates_at_start"], 2);
  EXPECT_EQ(al["candidates_removed"], 1);
  EXPECT_EQ(al["hexes_after_removals"], 4 * N * M * L - 2 * N * M * L);
  // The re-parameterization then re-meshes it with the input's hex count.
  EXPECT_NEAR(al["hexes_after"].get<double>(), 4 * N * M * L, 0.1 * 4 * N * M * L);
  EXPECT_EQ(al["components_before"], 1);
  EXPECT_EQ(al["components_after"], 1);
  EXPECT_TRUE(al["singularity_preserved"].get<bool>());
  EXPECT_EQ(al["inverted_after"], 0);  // the loop keeps no removal that leaves hexes inverted
}

// Two boxes glued with an offset (the .geo's picture): box A of 2 unit
// blocks A1 = [0,1]x[0,1]x[0,1], A2 = [1,2]x.., box B of B1 = [1,2]x[0,1]x
// [1,2] on A2 and B2 = [2,3]x.. beside it; N x M x L cells per unit block
// (along x, y, z).  In the xz profile: (0,0) (2,0) (2,1) (3,1) (3,2) (1,2)
// (1,1) (0,1), convex at 6 corners, concave at (1,1) and (2,1).
TEST_F(Gmsh, OffsetBoxesAreCutByTheirTJunctions) {
  const int N = 3, M = 2, L = 4;
  const std::string m = mesh("offset_boxes.geo", "N 3 M 2 L 4", "offset.mesh");

  const json info = cli("info " + m);
  EXPECT_EQ(info["hexes"], 4 * N * M * L);
  // 4 blocks of (N+1)(M+1)(L+1) vertices, minus the three shared faces
  // (A1|A2 and B1|B2: (M+1)(L+1), A2|B1: (N+1)(M+1)).
  EXPECT_EQ(info["vertices"], 4 * (N + 1) * (M + 1) * (L + 1) - 2 * (M + 1) * (L + 1) - (N + 1) * (M + 1));
  EXPECT_EQ(info["unused_vertices_dropped"], 0);
  EXPECT_EQ(info["euler"], 1);
  EXPECT_TRUE(info["valid"].get<bool>());
  // B3: the two concave edges along y (3 hexes each), M edges each.  B1: the
  // 6 convex edges along y (M each) and the profile's whole outline on the
  // front and back faces (2N + L + N + L + 2N + L + N + L = 6N + 4L each).
  EXPECT_EQ(info["valence_histogram"], (json{{"B1", 6 * M + 2 * (6 * N + 4 * L)}, {"B3", 2 * M}}));
  // Curves: 2 B3 and 6 B1 lines along y, and each outline cut at its 8
  // corners (8 B1 curves per face); the nodes are the 8 corners of each face.
  EXPECT_EQ(info["singular_curves"], 2 + 6 + 2 * 8);
  EXPECT_EQ(info["open_curves"], 24);
  EXPECT_EQ(info["singular_nodes"], 16);
  EXPECT_EQ(info["scaled_jacobian"]["min"].get<double>(), 1.0);  // boxes

  const json bc = cli("base-complex " + m);
  // From the concave edge at (1,1): its interior faces continue as x = 1
  // down through A (A1|A2) and z = 1 across to (2,1) (A2|B1); from (2,1):
  // z = 1 and x = 2 up through B (B1|B2).  Two boxes, four components.
  EXPECT_EQ(bc["components"], 4);
  EXPECT_EQ(bc["blocks"], 4);
  // The profile's layout: 10 vertices, 13 edges (4 + 3 + 3 + 3), 4 faces;
  // times y: nodes 2*10, edges 2*13 + 10, faces 2*4 + 13.
  EXPECT_EQ(bc["nodes"], 20);
  EXPECT_EQ(bc["edges"], 36);
  EXPECT_EQ(bc["faces"], 21);
  // Regular B-edges: the 3 inner profile edges on both faces, and the y
  // edges at (1,0) and (2,2), mid-side points; all others are singular.
  EXPECT_EQ(bc["regular_edges"], 2 * 3 + 2);
  EXPECT_EQ(bc["singular_edges"], 36 - 8);
  EXPECT_EQ(bc["euler"], 20 - 36 + 21 - 4);
  EXPECT_TRUE(bc["valid"].get<bool>());

  // Sheets: the profile's chords swept along y -- x-edges crossed: A1 alone
  // (width N), A2+B1 (N), B2 alone (N); z-edges crossed: A1+A2 (L), B1+B2
  // (L) -- and the y layer through all 4 (width M).  No candidate: A1's
  // chord crosses the edge (0,1)-(1,1), a whole B1 curve between two
  // corners (criterion 2), B2's the edge (2,2)-(3,2) likewise, A2+B1 crosses
  // the inner edge (1,1)-(2,1) with both ends on B3 curves (criterion 1),
  // the rows cross the whole B1 curves (0,0)-(0,1) and (3,1)-(3,2), the
  // layer holds both B3 curves whole.
  const json sh = cli("sheets " + m);
  EXPECT_EQ(sh["candidates"], 0);
  EXPECT_EQ(sheet_rows(sh), (std::vector<Sheet_row>{
                                {1, N, false}, {1, N, false}, {2, N, false}, {2, L, false}, {2, L, false}, {4, M, false}}));

  const json al = cli("align " + m + " -o " + (dir_ / "aligned.mesh").string());
  EXPECT_EQ(al["candidates_at_start"], 0);
  EXPECT_EQ(al["candidates_removed"], 0);
  EXPECT_EQ(al["components_after"], 4);
  EXPECT_EQ(al["hexes_after"], info["hexes"]);
  EXPECT_TRUE(al["singularity_preserved"].get<bool>());
}

// A swept part: an L-shaped section of three N x N patches P1 = [1,2]x[0,1],
// P2 = [2,3]x[0,1], P3 = [1,2]x[1,2] (x, y), turned a quarter about the y
// axis by Extrude with K Layers and Recombine.  Section corners: convex at
// (1,0) (3,0) (3,1) (2,2) (1,2), concave at (2,1).
TEST_F(Gmsh, SweptElbowKeepsItsSectionBlocks) {
  const int N = 2, K = 6;
  const std::string m = mesh("swept_elbow.geo", "N 2 K 6", "elbow.mesh");

  const json info = cli("info " + m);
  EXPECT_EQ(info["hexes"], 3 * N * N * K);
  // Section vertices: 3 (N+1)^2 minus the two shared patch sides (N+1 each).
  EXPECT_EQ(info["vertices"], (3 * (N + 1) * (N + 1) - 2 * (N + 1)) * (K + 1));
  EXPECT_EQ(info["euler"], 1);
  EXPECT_TRUE(info["valid"].get<bool>());
  // B3: the sweep of the concave corner (K edges).  B1: the sweeps of the 5
  // convex corners (5K) and the section's outline on both end faces
  // (perimeter 8N each).
  EXPECT_EQ(info["valence_histogram"], (json{{"B1", 5 * K + 2 * 8 * N}, {"B3", K}}));
  // Curves: 6 corner sweeps (1 B3, 5 B1) and each end outline cut at its 6
  // corners; nodes: the 6 corners on each end face.
  EXPECT_EQ(info["singular_curves"], 6 + 2 * 6);
  EXPECT_EQ(info["singular_nodes"], 12);
  EXPECT_EQ(info["inverted"], 0);

  const json bc = cli("base-complex " + m);
  // The concave sweep's interior faces are the sweeps of the patch sides
  // P1|P2 and P1|P3: the three swept patches are the components.
  EXPECT_EQ(bc["components"], 3);
  EXPECT_EQ(bc["blocks"], 3);
  // Section layout: 8 vertices, 10 edges, 3 faces; swept: nodes 2*8, edges
  // 2*10 + 8, faces 2*3 + 10.
  EXPECT_EQ(bc["nodes"], 16);
  EXPECT_EQ(bc["edges"], 28);
  EXPECT_EQ(bc["faces"], 16);
  // Regular B-edges: the two inner patch sides on both end faces, and the
  // sweeps of the mid-side points (2,0) and (1,1).
  EXPECT_EQ(bc["regular_edges"], 2 * 2 + 2);
  EXPECT_EQ(bc["singular_edges"], 28 - 6);
  EXPECT_EQ(bc["euler"], 16 - 28 + 16 - 3);
  EXPECT_TRUE(bc["valid"].get<bool>());

  // Sheets: the section's chords swept (P1+P2 and P1+P3, 2 blocks; P2 and
  // P3 alone; all width N) and the sweep's layer through all three (width
  // K).  No candidate: the two-block chords cross an inner patch side with
  // both ends singular (criterion 1), P2's chord the whole B1 curve
  // (2,1)-(3,1), P3's the whole (2,1)-(2,2) (criterion 2), and the layer
  // holds the whole B3 curve.
  const json sh = cli("sheets " + m);
  EXPECT_EQ(sh["candidates"], 0);
  EXPECT_EQ(sheet_rows(sh),
            (std::vector<Sheet_row>{{1, N, false}, {1, N, false}, {2, N, false}, {2, N, false}, {3, K, false}}));

  const json al = cli("align " + m + " -o " + (dir_ / "aligned.mesh").string());
  EXPECT_EQ(al["candidates_at_start"], 0);
  EXPECT_EQ(al["components_after"], 3);
  EXPECT_EQ(al["hexes_after"], info["hexes"]);
  EXPECT_TRUE(al["singularity_preserved"].get<bool>());
}

// The .geo parameters are live: a finer butterfly (N = 6) changes the
// counts by the formulas above, so a .geo whose -setnumber is ignored (no
// Exists guard) would fail here.
TEST_F(Gmsh, ButterflyCylinderFollowsItsParameters) {
  const int N = 6, M = 2, L = 3;
  const json info = cli("info " + mesh("butterfly_cylinder.geo", "N 6 M 2 L 3", "fine.mesh"));
  EXPECT_EQ(info["hexes"], (N * N + 4 * N * M) * L);
  EXPECT_EQ(info["vertices"], ((N + 1) * (N + 1) + 4 * N * M) * (L + 1));
  EXPECT_EQ(info["valence_histogram"], (json{{"I3", 4 * L}, {"B1", 2 * 4 * N}}));
}

}  // namespace
