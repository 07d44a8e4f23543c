// The 12 meshes of Li et al. 2012 (the inputs of the paper's Table 1): used
// vertices, hexes, irregular-edge histogram, Euler characteristic and scaled
// Jacobian to 4 decimals, as listed in ../shared/data/README.md.
// Runs only when HEXCMAP_DATASETS names the folder holding
// "2012 - All-Hex Meshing using Singularity-Restricted Field".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "hexcmap/align/align.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
#include "hexcmap/io/io.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/mesh_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

/// A mesh of the Li et al. 2012 folder under HEXCMAP_DATASETS (`root`).
std::filesystem::path li2012_file(const char* root, const std::string& file) {
  return std::filesystem::path(root) / "2012 - All-Hex Meshing using Singularity-Restricted Field" / file;
}

struct Expected {
  const char* file;
  std::size_t vertices, hexes;
  std::int64_t euler;
  double sj_min, sj_mean;
  std::map<std::string, std::size_t> histogram;
  std::size_t components, nodes, edges, faces;  // base-complex
};

const Expected li2012[] = {
    {"fandisk/fandisk.mesh", 614, 357, 1, 0.6089, 0.9363, {{"B1", 169}, {"B3", 38}, {"I3", 1}, {"I5", 12}}, 49, 119, 270, 201},
    {"bone/bone.mesh", 4266, 3396, 1, 0.6199, 0.9302, {{"I3", 372}, {"I5", 24}}, 87, 136, 342, 294},
    {"rod/rod.mesh", 6679, 5488, -1, 0.6580, 0.9467, {{"B1", 188}, {"B3", 20}, {"I3", 228}, {"I5", 36}}, 66, 120, 302, 247},
    {"hanger/hanger.mesh", 6633, 4539, -1, 0.5988, 0.9637, {{"B1", 472}, {"B3", 148}, {"I3", 2}, {"I5", 2}}, 50, 108, 264, 205},
    {"joint/joint.mesh", 21654, 17784, -1, 0.7288, 0.9839, {{"B1", 525}, {"B3", 57}, {"I5", 136}}, 83, 155, 387, 314},
    {"sculpture/sculpture-A.mesh", 28215, 23936, -1, 0.6885, 0.9614, {{"B1", 576}, {"I3", 16}, {"I5", 48}}, 51, 124, 290, 216},
    {"sculpture/sculpture-B.mesh", 8169, 6384, -1, 0.0554, 0.8918, {{"B1", 434}, {"B3", 18}, {"I3", 12}, {"I5", 36}}, 69, 172, 398, 294},
    {"impeller/impeller.mesh", 15248, 11174, 0, 0.1846, 0.9238, {{"B1", 1124}, {"B3", 774}, {"I3", 8}, {"I5", 58}}, 878, 1580, 4006, 3304},
    {"rockerarm/rockerarm.mesh", 12751, 10600, 0, 0.2086, 0.8662, {{"B1", 28}, {"B3", 16}, {"I3", 651}, {"I5", 211}}, 578, 762, 2083, 1899},
    {"fertility/fertility.mesh", 16531, 13584, -3, 0.3511, 0.9109, {{"B1", 122}, {"I3", 913}, {"I5", 227}}, 1352, 1764, 4866, 4451},
    {"double torus/double torus.mesh", 4664, 3695, -1, 0.7174, 0.8912, {{"I3", 484}, {"I5", 28}}, 71, 88, 250, 232},
    {"ellipsoid/ellipsoid-A.mesh", 2396, 2088, 1, 0.7522, 0.9501, {{"I3", 124}}, 34, 52, 129, 112},
};

// Test names show the file, not the bytes of Expected.
void PrintTo(const Expected& e, std::ostream* os) { *os << e.file; }

class Li2012 : public ::testing::TestWithParam<Expected> {};

std::string round4(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", v);
  return b;
}

TEST_P(Li2012, InfoMatchesPublishedNumbers) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  const Expected& e = GetParam();
  const auto path = li2012_file(root, e.file);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  Hex_mesh mesh = io::read_mesh(path.string());
  const Mesh_info info = analyze_mesh(mesh);
  EXPECT_TRUE(info.valid) << info.validity;
  EXPECT_EQ(info.vertices, e.vertices);
  EXPECT_EQ(info.hexes, e.hexes);
  EXPECT_EQ(info.euler, e.euler);
  EXPECT_EQ(info.valence_histogram, e.histogram);
  EXPECT_EQ(round4(info.quality.min), round4(e.sj_min));
  EXPECT_EQ(round4(info.quality.mean), round4(e.sj_mean));
  // The 8-corner form agrees on these files.
  EXPECT_EQ(round4(info.quality.min_corners), round4(e.sj_min));
  EXPECT_EQ(info.quality.inverted, 0u);
  EXPECT_TRUE(info.warnings.empty());
}

TEST_P(Li2012, BaseComplexMatchesPublishedNumbers) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  const Expected& e = GetParam();
  const auto path = li2012_file(root, e.file);
  Hex_mesh mesh = io::read_mesh(path.string());
  const Base_complex_info b = analyze_base_complex(mesh);
  EXPECT_TRUE(b.valid) << b.validity;
  EXPECT_EQ(b.components, e.components);
  EXPECT_EQ(b.blocks, e.components);  // no cuts needed on these meshes
  EXPECT_EQ(b.nodes, e.nodes);
  EXPECT_EQ(b.edges, e.edges);
  EXPECT_EQ(b.faces, e.faces);
  EXPECT_EQ(b.euler, e.euler);
  EXPECT_EQ(static_cast<std::int64_t>(b.nodes) - static_cast<std::int64_t>(b.edges) +
                static_cast<std::int64_t>(b.faces) - static_cast<std::int64_t>(b.components),
            e.euler);
}

// Sheets and candidates at start, from the independent implementation's
// reference trace in ../shared/data/README.md.
TEST(Li2012Sheets, SheetsAndCandidatesMatchTheReferenceTrace) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  struct Row {
    const char* file;
    std::size_t sheets, candidates, first_width;
  };
  const Row rows[] = {{"fandisk/fandisk.mesh", 15, 2, 1},     {"bone/bone.mesh", 14, 6, 4},
                      {"rod/rod.mesh", 14, 2, 1},             {"hanger/hanger.mesh", 16, 1, 3},
                      {"joint/joint.mesh", 17, 3, 7},         {"sculpture/sculpture-A.mesh", 16, 12, 8}};
  for (const Row& r : rows) {
    const auto path = li2012_file(root, r.file);
    Hex_mesh mesh = io::read_mesh(path.string());
    const Sheets_info s = analyze_sheets(mesh);
    EXPECT_TRUE(s.error.empty()) << r.file << ": " << s.error;
    EXPECT_EQ(s.sheets.size(), r.sheets) << r.file;
    EXPECT_EQ(s.candidates, r.candidates) << r.file;
    ASSERT_FALSE(s.sheets.empty());
    EXPECT_TRUE(s.sheets.front().candidate) << r.file;
    EXPECT_EQ(s.sheets.front().width, r.first_width) << r.file << ": the greedy first removal";
  }
}

// The greedy removal loop by collapse reproduces the reference trace of
// ../shared/data/README.md: removals (widths), components and hexes after.
TEST(Li2012Sheets, GreedyCollapseMatchesTheReferenceTrace) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  struct Row {
    const char* file;
    std::vector<std::size_t> widths;
    std::size_t components, hexes;
  };
  const Row rows[] = {{"fandisk/fandisk.mesh", {1, 2}, 30, 241},
                      {"bone/bone.mesh", {4, 5, 1}, 48, 2200},
                      {"rod/rod.mesh", {1}, 33, 4208},
                      {"hanger/hanger.mesh", {3}, 41, 4128},
                      {"joint/joint.mesh", {7}, 63, 16055},
                      {"sculpture/sculpture-A.mesh", {8, 8, 8, 8, 12, 20}, 18, 7168}};
  for (const Row& r : rows) {
    const auto path = li2012_file(root, r.file);
    Hex_mesh mesh = io::read_mesh(path.string());
    Hex_map h;
    build_hex_map(mesh, h);
    const Removal_trace t = remove_candidates(h, 1000);
    std::vector<std::size_t> widths;
    for (const auto& s : t.steps) widths.push_back(s.width);
    EXPECT_EQ(widths, r.widths) << r.file;
    EXPECT_EQ(t.components_after, r.components) << r.file;
    EXPECT_EQ(h.number_of_hexes(), r.hexes) << r.file;
    EXPECT_TRUE(check_validity(h).ok()) << r.file;
  }
}

// The meshes where the paper's after column is below greedy's (63, 18):
// what --order search must reach.
const std::pair<const char*, std::size_t> paper_search_rows[] = {{"joint/joint.mesh", 59},
                                                                 {"sculpture/sculpture-A.mesh", 16}};

// --order search (beam 1): at most the paper's after column for Joint (59)
// and Sculpture-A (16), and never worse than greedy (63, 18).
TEST(Li2012Sheets, SearchOrderReachesThePapersCounts) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  for (const auto& [file, paper] : paper_search_rows) {
    const auto path = li2012_file(root, file);
    Hex_mesh mesh = io::read_mesh(path.string());
    Hex_map h;
    build_hex_map(mesh, h);
    const Removal_trace t = search_removals(h, Search_options{});
    EXPECT_LE(t.components_after, paper) << file;
    EXPECT_TRUE(check_validity(h).ok()) << file;
  }
}

// `hexcmap align` with the collapse removal (greedy) end to end: components,
// the singularity kept on the output rebuilt from its arrays, and the
// geometry.  The acceptance targets are min >= 0.25, mean >= 0.85, no
// inverted hex, Hausdorff ratio <= 0.01.  Fandisk (with the sheet splits of
// step 2b), Bone, Rod, Hanger, Joint and Sculpture-A meet all of them.
// Sculpture-A stops at 21 components: the geometry step leaves hexes
// inverted after its sixth greedy removal (width 20, which would give 18),
// so that removal is rolled back (README, limits).
TEST(Li2012Align, GreedyCollapseAlignmentKeepsStructureAndGeometry) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  struct Row {
    const char* file;
    std::size_t components;
  };
  const Row rows[] = {{"fandisk/fandisk.mesh", 30}, {"bone/bone.mesh", 48},   {"rod/rod.mesh", 33},
                      {"hanger/hanger.mesh", 41},   {"joint/joint.mesh", 63}, {"sculpture/sculpture-A.mesh", 21}};
  for (const Row& r : rows) {
    const auto path = li2012_file(root, r.file);
    const Hex_mesh mesh = io::read_mesh(path.string());
    Hex_mesh out;
    Align_options o;
    o.removal = Align_removal::collapse;
    const Align_report a = align(mesh, out, o);
    EXPECT_EQ(a.components_after, r.components) << r.file;
    EXPECT_TRUE(a.singularity_preserved) << r.file;
    EXPECT_TRUE(a.components_confirmed) << r.file;
    EXPECT_EQ(a.sj_after.inverted, 0u) << r.file;
    EXPECT_GE(a.sj_after.min, 0.25) << r.file;
    EXPECT_GE(a.sj_after.mean, 0.85) << r.file;
    EXPECT_LE(a.hausdorff_ratio, 0.01) << r.file;
  }
}

// --order search, end to end, meets every geometry target with at most the
// paper's components and no more than greedy's (Joint 63, Sculpture-A 18).
// Sculpture-A: 16, with the sheet splits of step 2b.  Joint: the search's
// second removal (width 36, 51 components) leaves 11 hexes inverted, so
// align backs off to its first (59).
TEST(Li2012Align, SearchAlignmentMeetsTheTargets) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  for (const auto& [file, paper] : paper_search_rows) {
    const auto path = li2012_file(root, file);
    const Hex_mesh mesh = io::read_mesh(path.string());
    Align_options o;
    o.search = true;
    Hex_mesh out;
    const Align_report a = align(mesh, out, o);
    EXPECT_LE(a.components_after, paper) << file;
    EXPECT_TRUE(a.singularity_preserved) << file;
    EXPECT_TRUE(a.components_confirmed) << file;
    EXPECT_EQ(a.sj_after.inverted, 0u) << file;
    EXPECT_GE(a.sj_after.min, 0.25) << file;
    EXPECT_GE(a.sj_after.mean, 0.85) << file;
    EXPECT_LE(a.hausdorff_ratio, 0.01) << file;
  }
}

// `hexcmap align` with the default options end to end on the nine models of
// the paper's Table 1: hexes within 10% of the input's, no inverted hex,
// Hausdorff ratio <= 0.01, the singularity kept, and components and scaled
// Jacobian at least as good as the Table 1 issue's bars (the paper's
// counts and quality) where they are met; where not, the values the README's
// Table 1 gives, as a floor (Sculpture-A's and Fertility's components).
TEST(Li2012Align, DefaultAlignmentMeetsTheReparameterizationBars) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  struct Row {
    const char* file;
    std::size_t components;
    double sj_min, sj_mean;
  };
  const Row rows[] = {{"fandisk/fandisk.mesh", 30, 0.413, 0.93},     {"bone/bone.mesh", 48, 0.577, 0.92},
                      {"rod/rod.mesh", 33, 0.527, 0.93},             {"hanger/hanger.mesh", 41, 0.448, 0.94},
                      {"joint/joint.mesh", 59, 0.724, 0.97},         {"sculpture/sculpture-A.mesh", 21, 0.426, 0.89},
                      {"impeller/impeller.mesh", 326, 0.238, 0.92},  {"rockerarm/rockerarm.mesh", 291, 0.145, 0.86},
                      {"fertility/fertility.mesh", 964, 0.3, 0.88}};
  for (const Row& r : rows) {
    const Hex_mesh mesh = io::read_mesh(li2012_file(root, r.file).string());
    Hex_mesh out;
    const Align_report a = align(mesh, out);
    EXPECT_LE(a.components_after, r.components) << r.file;
    EXPECT_TRUE(a.singularity_preserved) << r.file;
    EXPECT_TRUE(a.components_confirmed) << r.file;
    EXPECT_EQ(a.sj_after.inverted, 0u) << r.file;
    EXPECT_GT(a.sj_after.min, r.sj_min) << r.file;
    EXPECT_GE(a.sj_after.mean, r.sj_mean) << r.file;
    EXPECT_LE(a.hausdorff_ratio, 0.01) << r.file;
    EXPECT_LE(std::abs(static_cast<double>(a.hexes_after) - static_cast<double>(a.hexes_before)),
              0.1 * static_cast<double>(a.hexes_before))
        << r.file;
  }
}

// The user's limit p on Fandisk: p = 0 leaves the mesh as it is, and the
// components never increase with p (49, 40, 30).
TEST(Li2012Align, LimitPOnFandisk) {
  const char* root = std::getenv("HEXCMAP_DATASETS");
  if (!root) GTEST_SKIP() << "HEXCMAP_DATASETS is unset: the published meshes are not here";
  const auto path = li2012_file(root, "fandisk/fandisk.mesh");
  const Hex_mesh mesh = io::read_mesh(path.string());
  const std::size_t expected[] = {49, 40, 30, 30};
  for (std::size_t p = 0; p < 4; ++p) {
    Align_options o;
    o.removal = Align_removal::collapse;  // the reference trace's removals
    o.max_removals = p;
    Hex_mesh out;
    const Align_report a = align(mesh, out, o);
    EXPECT_EQ(a.components_after, expected[p]) << "p = " << p;
    if (p == 0) {
      EXPECT_EQ(out.hexes, mesh.hexes);
      EXPECT_EQ(out.points, mesh.points);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Table1, Li2012, ::testing::ValuesIn(li2012),
                         [](const auto& info) {
                           std::string n = std::filesystem::path(info.param.file).stem().string();
                           for (auto& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace hexcmap
