// write_medit / write_vtk / write_mesh: exact round trips and preconditions.
#include <bit>
#include <cmath>
#include <limits>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

// Doubles whose shortest decimal form is long, tiny, huge (the largest the
// readers accept), negative zero.
Hex_mesh awkward_mesh() {
  Hex_mesh m = two_hexes();
  m.points[0] = {0.1, 1.0 / 3.0, -0.0};
  m.points[1] = {std::numeric_limits<double>::denorm_min(), std::nextafter(1e30, 0.0),
                 -std::numeric_limits<double>::min()};
  m.points[2] = {3.141592653589793, -2.718281828459045e-300, -1e30};
  m.points[5] = {std::nextafter(1.0, 2.0), 123456789.123456789, -7.0e-5};
  return m;
}

void expect_bitwise_equal(const Hex_mesh& a, const Hex_mesh& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t v = 0; v < a.points.size(); ++v)
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.points[v][c]),
                std::bit_cast<std::uint64_t>(b.points[v][c]))
          << "vertex " << v << " coordinate " << c;
  EXPECT_EQ(a.hexes, b.hexes);
}

TEST(Write, MeditRoundTripIsBitwiseExact) {
  Temp_dir dir;
  const Hex_mesh m = awkward_mesh();
  write_medit(dir.file("m.mesh"), m);
  Read_report r;
  expect_bitwise_equal(read_mesh(dir.file("m.mesh"), &r), m);
  EXPECT_TRUE(r.warnings.empty());
  const std::string text = read_bytes(dir.file("m.mesh"));
  EXPECT_EQ(text.rfind("MeshVersionFormatted 2\nDimension 3\nVertices\n12\n", 0), 0u);
  EXPECT_NE(text.find("Hexahedra\n2\n1 2 5 4 7 8 11 10 0\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 4), "End\n");
}

TEST(Write, VtkRoundTripIsBitwiseExact) {
  Temp_dir dir;
  const Hex_mesh m = awkward_mesh();
  write_vtk(dir.file("m.vtk"), m);
  Read_report r;
  expect_bitwise_equal(read_mesh(dir.file("m.vtk"), &r), m);
  EXPECT_EQ(r.format, "vtk-ascii");
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(read_bytes(dir.file("m.vtk")).rfind("# vtk DataFile Version 3.0\n", 0), 0u);
}

TEST(Write, VtkWithPolylinesAndCellData) {
  Temp_dir dir;
  const Hex_mesh m = two_hexes();
  const std::vector<Polyline> lines = {{{1, 7}}, {{0, 1, 2}}};
  const std::vector<Cell_array> data = {{"quality", {0.5, 1.0 / 3.0}, {}},
                                        {"curve_id", {-1, -1}, {0, 1}}};
  write_vtk(dir.file("s.vtk"), m, data, lines);
  const std::string text = read_bytes(dir.file("s.vtk"));
  EXPECT_NE(text.find("CELLS 4 25\n8 0 1 4 3 6 7 10 9\n8 1 2 5 4 7 8 11 10\n2 1 7\n3 0 1 2\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("CELL_TYPES 4\n12\n12\n4\n4\n"), std::string::npos);
  EXPECT_NE(text.find("CELL_DATA 4\nSCALARS quality double 1\nLOOKUP_TABLE default\n"
                      "0.5\n0.3333333333333333\n0\n0\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("SCALARS curve_id double 1\nLOOKUP_TABLE default\n-1\n-1\n0\n1\n"),
            std::string::npos);

  Read_report r;
  expect_bitwise_equal(read_mesh(dir.file("s.vtk"), &r), m);
  EXPECT_EQ(r.skipped_cells, 2u);
  EXPECT_EQ(r.skipped_sections, std::vector<std::string>{"CELL_DATA"});
}

TEST(Write, PreconditionsAreChecked) {
  Temp_dir dir;
  const std::string path = dir.file("bad.vtk");
  Hex_mesh m = two_hexes();
  EXPECT_THROW(write_vtk(path, m, {{"q", {1.0}, {}}}), std::invalid_argument);  // 1 value, 2 hexes
  EXPECT_THROW(write_vtk(path, m, {{"q", {1, 2}, {3}}}, {}), std::invalid_argument);
  EXPECT_THROW(write_vtk(path, m, {{"has space", {1, 2}, {}}}), std::invalid_argument);
  EXPECT_THROW(write_vtk(path, m, {{"", {1, 2}, {}}}), std::invalid_argument);
  EXPECT_THROW(write_vtk(path, m, {}, {{{0, 12}}}), std::invalid_argument);
  EXPECT_THROW(write_vtk(path, m, {}, {{}}), std::invalid_argument);
  m.hexes[1][3] = 12;
  EXPECT_THROW(write_medit(dir.file("bad.mesh"), m), std::invalid_argument);
  m = two_hexes();
  m.points[3][1] = std::nan("");
  EXPECT_THROW(write_medit(dir.file("bad.mesh"), m), std::invalid_argument);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Write, WriteMeshDispatchesOnExtension) {
  Temp_dir dir;
  const Hex_mesh m = two_hexes();
  write_mesh(dir.file("a.MESH"), m);
  write_mesh(dir.file("b.Vtk"), m);
  EXPECT_EQ(read_bytes(dir.file("a.MESH")).rfind("MeshVersionFormatted", 0), 0u);
  EXPECT_EQ(read_bytes(dir.file("b.Vtk")).rfind("# vtk", 0), 0u);
  try {
    write_mesh(dir.file("c.obj"), m);
    FAIL() << "did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("c.obj"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("unknown format"), std::string::npos);
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.MESH", "b.Vtk"}));
}

TEST(Write, IntoAMissingDirectoryThrowsAndLeavesNothing) {
  Temp_dir dir;
  const std::string path = dir.file("no/such/dir/m.mesh");
  try {
    write_medit(path, two_hexes());
    FAIL() << "did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_vtk(dir.file("missing/m.vtk"), two_hexes()), std::runtime_error);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Write, OverAnExistingFileReplacesItWhole) {
  Temp_dir dir;
  const std::string path = dir.file("m.mesh");
  write_bytes(path, std::string(100000, '@'));  // longer than the new file
  write_medit(path, two_hexes());
  const std::string text = read_bytes(path);
  EXPECT_EQ(text.find('@'), std::string::npos);
  expect_two_hexes(read_mesh(path));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"m.mesh"});  // no temporary left
}

TEST(Write, OntoADirectoryFailsAndKeepsIt) {
  Temp_dir dir;
  std::filesystem::create_directory(dir.file("d.vtk"));
  std::filesystem::create_directory(dir.file("d.vtk/keep"));
  EXPECT_THROW(write_vtk(dir.file("d.vtk"), two_hexes()), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_directory(dir.file("d.vtk/keep")));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"d.vtk"});
}

}  // namespace
}  // namespace hexcmap::io::test
