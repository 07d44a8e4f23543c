// parse_vtk: ASCII and BINARY legacy files, cell filtering, and every rejected input.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

Hex_mesh parse(const std::string& bytes, Read_report* report = nullptr) {
  return parse_vtk(bytes, "t.vtk", report);
}
auto parsing(const std::string& bytes) {
  return [bytes] { parse(bytes); };
}

// ---- BINARY files, built byte by byte (big-endian) -------------------------

namespace vtk::test {
std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}
}  // namespace vtk::test
using vtk::test::be32;
std::string be64(std::uint64_t v) { return be32(static_cast<std::uint32_t>(v >> 32)) + be32(static_cast<std::uint32_t>(v)); }

struct Binary_parts {
  std::vector<Point3> points;
  bool float32 = false;
  std::vector<std::vector<std::int32_t>> cells;  // node ids per cell
  std::vector<std::int32_t> types;
  std::string newline = "\n";
  std::string before_points;  // e.g. a FIELD block
  bool little_endian = false;  // the fault of some writers
};

std::string binary_vtk(const Binary_parts& b) {
  const auto be32 = [&b](std::uint32_t v) {
    std::string w = vtk::test::be32(v);
    if (b.little_endian) std::reverse(w.begin(), w.end());
    return w;
  };
  const auto be64 = [&b, &be32](std::uint64_t v) {
    return b.little_endian ? be32(static_cast<std::uint32_t>(v)) + be32(static_cast<std::uint32_t>(v >> 32))
                           : be32(static_cast<std::uint32_t>(v >> 32)) + be32(static_cast<std::uint32_t>(v));
  };
  std::string s = "# vtk DataFile Version 3.0\nbinary test\nBINARY\nDATASET UNSTRUCTURED_GRID\n";
  s += b.before_points;
  s += "POINTS " + std::to_string(b.points.size()) + (b.float32 ? " float" : " double") + b.newline;
  for (const Point3& p : b.points)
    for (double c : p)
      s += b.float32 ? be32(std::bit_cast<std::uint32_t>(static_cast<float>(c)))
                     : be64(std::bit_cast<std::uint64_t>(c));
  std::size_t size = 0;
  for (const auto& c : b.cells) size += 1 + c.size();
  s += "\nCELLS " + std::to_string(b.cells.size()) + " " + std::to_string(size) + b.newline;
  for (const auto& c : b.cells) {
    s += be32(static_cast<std::uint32_t>(c.size()));
    for (std::int32_t v : c) s += be32(static_cast<std::uint32_t>(v));
  }
  s += "\nCELL_TYPES " + std::to_string(b.types.size()) + b.newline;
  for (std::int32_t t : b.types) s += be32(static_cast<std::uint32_t>(t));
  s += "\n";
  return s;
}

Binary_parts binary_two_hexes() {
  Binary_parts b;
  const Hex_mesh m = two_hexes();
  b.points = m.points;
  for (const Hex_vertices& h : m.hexes) b.cells.emplace_back(h.begin(), h.end());
  b.types = {12, 12};
  return b;
}

// ---- accepted: ASCII -----------------------------------------------------------

TEST(Vtk, ReadsAscii30) {
  Read_report r;
  expect_two_hexes(parse(two_hexes_vtk, &r));
  EXPECT_EQ(r.format, "vtk-ascii");
  EXPECT_EQ(r.skipped_cells, 0u);
  EXPECT_EQ(r.relabelled_hexes, 0u);
  EXPECT_EQ(r.unused_vertices_dropped, 0u);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_TRUE(r.skipped_sections.empty());
}

TEST(Vtk, ReadsOtherLegacyVersions) {
  for (const char* v : {"2.0", "1.0", "4.2", "5.1"})
    expect_two_hexes(parse(replace_once(two_hexes_vtk, "Version 3.0", std::string("Version ") + v)));
}

TEST(Vtk, AnyWhitespaceLayoutAfterTheHeader) {
  const std::size_t body = two_hexes_vtk.find("DATASET");
  const std::string head = two_hexes_vtk.substr(0, body);
  const std::string rest = two_hexes_vtk.substr(body);
  expect_two_hexes(parse(head + replace_all(rest, "\n", " ")));
  expect_two_hexes(parse(head + replace_all(replace_all(rest, "\n", "\n\n\t"), " ", " \t ")));
  expect_two_hexes(parse(replace_all(two_hexes_vtk, "\n", "\r\n")));
}

TEST(Vtk, KeywordsAreCaseInsensitive) {
  std::string t = replace_once(two_hexes_vtk, "ASCII", "ascii");
  t = replace_once(t, "POINTS 12 double", "points 12 DOUBLE");
  t = replace_once(t, "CELLS", "Cells");
  t = replace_once(t, "CELL_TYPES", "cell_types");
  expect_two_hexes(parse(t));
}

TEST(Vtk, MislabelledEightNodeCellsAreHexesWithAWarning) {
  Read_report r;
  expect_two_hexes(parse(replace_once(two_hexes_vtk, "12\n12\n", "10\n12\n"), &r));
  EXPECT_EQ(r.relabelled_hexes, 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("tetra (type 10)"), std::string::npos) << r.warnings[0];
}

TEST(Vtk, EightNodeLinesPolygonsAndQuadraticQuadsAreNotHexes) {
  // write_vtk writes singular curves as poly-lines (type 4); one of 8 points,
  // an 8-gon (type 7) or a quadratic quad (type 23) must not become a hex.
  for (const char* type : {"4", "7", "23", "2"}) {
    std::string t = replace_once(two_hexes_vtk, "CELLS 2 18\n", "CELLS 3 27\n");
    t = replace_once(t, "CELL_TYPES 2\n", "8 0 1 2 5 8 11 10 9\nCELL_TYPES 3\n");
    t = replace_once(t, "12\n12\n", std::string("12\n12\n") + type + "\n");
    Read_report r;
    expect_two_hexes(parse(t, &r));
    EXPECT_EQ(r.relabelled_hexes, 0u) << type;
    EXPECT_EQ(r.skipped_cells, 1u) << type;
  }
}

TEST(Vtk, VoxelsAreReorderedIntoHexOrder) {
  // Voxel order: x fastest, then y, then z (hex order swaps 2<->3 and 6<->7).
  std::string t = replace_once(two_hexes_vtk, "8 1 2 5 4 7 8 11 10", "8 1 2 4 5 7 8 10 11");
  t = replace_once(t, "12\n12\n", "12\n11\n");
  Read_report r;
  expect_two_hexes(parse(t, &r));
  EXPECT_EQ(r.relabelled_hexes, 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("voxel"), std::string::npos);
}

TEST(Vtk, NonHexCellsAreSkippedAndCounted) {
  std::string t = replace_once(two_hexes_vtk, "CELLS 2 18\n8 0 1 4 3 6 7 10 9\n",
                               "CELLS 6 32\n1 5\n8 0 1 4 3 6 7 10 9\n4 0 1 4 3\n2 0 1\n3 2 5 11\n");
  t = replace_once(t, "CELL_TYPES 2\n12\n12\n", "CELL_TYPES 6\n1\n12\n9\n3\n4\n12\n");
  Read_report r;
  expect_two_hexes(parse(t, &r));
  EXPECT_EQ(r.skipped_cells, 4u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("skipped 4 non-hex cells"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("quad (type 9)"), std::string::npos) << r.warnings[0];
}

TEST(Vtk, AttributeSectionsAfterTheCellsAreSkippedAndNamed) {
  std::string data = "POINT_DATA 12\nSCALARS fixed int 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < 12; ++i) data += "0\n";
  data += "CELL_DATA 2\nSCALARS q double\nLOOKUP_TABLE default\n1 2\n";
  Read_report r;
  expect_two_hexes(parse(two_hexes_vtk + data, &r));
  EXPECT_EQ(r.skipped_sections, (std::vector<std::string>{"POINT_DATA", "CELL_DATA"}));
}

TEST(Vtk, DatasetFieldBlockIsSkipped) {
  const std::string field = "FIELD FieldData 3\nTIME 1 1 double\n0.5\nNULL_ARRAY\nCYCLE 1 2 int\n3 4\n";
  Read_report r;
  expect_two_hexes(parse(replace_once(two_hexes_vtk, "POINTS", field + "POINTS"), &r));
  EXPECT_EQ(r.skipped_sections, std::vector<std::string>{"FIELD"});
}

TEST(Vtk, DropsUnusedVertices) {
  std::string t = replace_once(two_hexes_vtk, "POINTS 12 double\n", "POINTS 13 double\n");
  t = replace_once(t, "CELLS", "5 5 5\nCELLS");
  Read_report r;
  expect_two_hexes(parse(t, &r));
  EXPECT_EQ(r.unused_vertices_dropped, 1u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("first: vertex 12"), std::string::npos) << r.warnings[0];
}

// ---- accepted: BINARY -----------------------------------------------------

TEST(Vtk, ReadsBigEndianBinaryDouble) {
  Binary_parts b = binary_two_hexes();
  b.points[4] = {0.1, 1.0 / 3.0, -0.0};  // exact bits survive
  b.cells[0][2] = 4;
  Read_report r;
  const Hex_mesh m = parse(binary_vtk(b), &r);
  EXPECT_EQ(r.format, "vtk-binary");
  EXPECT_EQ(m.hexes, two_hexes().hexes);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(m.points[4][1]), std::bit_cast<std::uint64_t>(1.0 / 3.0));
  EXPECT_TRUE(std::signbit(m.points[4][2]));
}

TEST(Vtk, ReadsBigEndianBinaryFloat) {
  Binary_parts b = binary_two_hexes();
  b.float32 = true;
  b.points[4] = {0.1, 1.0, 0.0};
  b.cells.push_back({0, 1});  // a line, skipped
  b.types.push_back(3);
  Read_report r;
  const Hex_mesh m = parse(binary_vtk(b), &r);
  EXPECT_EQ(m.hexes, two_hexes().hexes);
  EXPECT_EQ(m.points[4][0], static_cast<double>(0.1f));
  EXPECT_EQ(r.skipped_cells, 1u);
}

TEST(Vtk, BinaryKeywordLinesMayEndWithCrLf) {
  Binary_parts b = binary_two_hexes();
  b.newline = "\r\n";
  expect_two_hexes(parse(binary_vtk(b)));
}

TEST(Vtk, LittleEndianBinaryIsNamedAsSuch) {
  Binary_parts b = binary_two_hexes();
  b.little_endian = true;
  EXPECT_TRUE(fails_with(parsing(binary_vtk(b)), {"t.vtk: CELLS", "134217728", "read little-endian it is 8"}));
}

TEST(Vtk, BinaryMislabelledAndFieldBlock) {
  Binary_parts b = binary_two_hexes();
  b.types = {10, 12};
  b.before_points = "FIELD FieldData 1\nTIME 1 1 double\n" + be64(std::bit_cast<std::uint64_t>(2.5)) + "\n";
  Read_report r;
  expect_two_hexes(parse(binary_vtk(b), &r));
  EXPECT_EQ(r.relabelled_hexes, 1u);
  EXPECT_EQ(r.skipped_sections, std::vector<std::string>{"FIELD"});
}

// ---- rejected -------------------------------------------------------------

TEST(VtkError, EmptyFile) { EXPECT_TRUE(fails_with(parsing(""), {"t.vtk: empty file"})); }

TEST(VtkError, NotALegacyVtkHeader) {
  EXPECT_TRUE(fails_with(parsing("hello\nworld\n"), {"t.vtk:1: not a legacy VTK file", "'hello'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "3.0", "three")),
                         {"t.vtk:1: not a legacy VTK file"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "3.0", "9.0")),
                         {"t.vtk:1: unsupported VTK file version 9.0"}));
  EXPECT_TRUE(fails_with(parsing("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\">\n"),
                         {"t.vtk:1: not a legacy VTK file"}));
}

TEST(VtkError, TruncatedHeader) {
  EXPECT_TRUE(fails_with(parsing("# vtk DataFile Version 3.0\n"), {"t.vtk:1: truncated header"}));
  EXPECT_TRUE(fails_with(parsing("# vtk DataFile Version 3.0\ntitle\n"), {"t.vtk:2: truncated header"}));
  EXPECT_TRUE(fails_with(parsing("# vtk DataFile Version 3.0\ntitle\nASCII\n"), {"t.vtk: no DATASET"}));
}

TEST(VtkError, FormatLineIsNotAsciiOrBinary) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "ASCII", "UTF8")),
                         {"t.vtk:3: expected ASCII or BINARY, found 'UTF8'"}));
}

TEST(VtkError, OtherDatasetTypes) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "UNSTRUCTURED_GRID", "POLYDATA")),
                         {"t.vtk:4: unsupported dataset type 'POLYDATA'"}));
}

TEST(VtkError, Vtk5OffsetsConnectivityLayout) {
  const std::string t = replace_once(
      replace_once(two_hexes_vtk, "CELLS 2 18\n8 0 1 4 3 6 7 10 9\n8 1 2 5 4 7 8 11 10\n",
                   "CELLS 3 16\nOFFSETS vtktypeint64\n0 8 16\nCONNECTIVITY vtktypeint64\n"
                   "0 1 4 3 6 7 10 9\n1 2 5 4 7 8 11 10\n"),
      "Version 3.0", "Version 5.1");
  EXPECT_TRUE(fails_with(parsing(t), {"t.vtk:19:", "unsupported VTK 5 layout"}));
}

TEST(VtkError, TruncatedAsciiSections) {
  // Padded so that the bytes left could hold the counts (see the MEDIT tests).
  const std::string padded = replace_all(two_hexes_vtk, " 0", " 0.000000000000000000000");
  EXPECT_TRUE(fails_with(parsing(first_lines(padded, 12)),
                         {"t.vtk:12:", "end of file in POINTS after 7 of 12 entries"}));
  const std::string long_ids = replace_once(two_hexes_vtk, "8 0 1 4 3 6 7 10 9",
                                            "8 00000000000000000000000000000000 1 4 3 6 7 10 9");
  EXPECT_TRUE(fails_with(parsing(first_lines(long_ids, 19)),
                         {"t.vtk:19:", "end of file in CELLS after 1 of 2 entries"}));
  EXPECT_TRUE(fails_with(parsing(first_lines(two_hexes_vtk, 22)),
                         {"t.vtk:22:", "end of file in CELL_TYPES after 1 of 2 entries"}));
}

TEST(VtkError, TruncatedBinarySections) {
  const std::string full = binary_vtk(binary_two_hexes());
  const std::size_t points = full.find("double\n") + 7;
  EXPECT_TRUE(fails_with(parsing(full.substr(0, points + 5 * 24 + 3)),
                         {"t.vtk: POINTS: binary data ends after 5 of 12 entries"}));
  const std::size_t cells = full.find("CELLS 2 18\n") + 11;
  EXPECT_TRUE(fails_with(parsing(full.substr(0, cells + 40)),
                         {"t.vtk: CELLS: binary data ends after 10 of 18 entries"}));
  EXPECT_TRUE(fails_with(parsing(full.substr(0, full.size() - 3)),
                         {"t.vtk: CELL_TYPES: binary data ends after 1 of 2 entries"}));
}

TEST(VtkError, NonNumericTokenIsQuotedWithItsLine) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "1 1 0\n", "1 one 0\n")),
                         {"t.vtk:10: POINTS entry 5 of 12: expected a coordinate, found 'one'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5", "8 1 2 5.0")),
                         {"t.vtk:20: CELLS entry 2 of 2: expected a vertex id, found '5.0'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "12\n12\n", "12\nhex\n")),
                         {"t.vtk:23:", "expected a cell type, found 'hex'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "POINTS 12 double", "POINTS 12 int")),
                         {"t.vtk:5:", "unsupported data type 'int'"}));
}

TEST(VtkError, CountLargerThanContentIsRejectedBeforeAllocating) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "POINTS 12", "POINTS 1000000000")),
                         {"t.vtk:5: POINTS: count 1000000000 cannot fit"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS 2 4000000000")),
                         {"t.vtk:18: CELLS: count 4000000000 cannot fit"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS 100 18")),
                         {"t.vtk:18:", "cell count 100 exceeds the size 18"}));
  Binary_parts b = binary_two_hexes();
  std::string big = binary_vtk(b);
  big = replace_once(big, "POINTS 12 double", "POINTS 4000000000 double");
  EXPECT_TRUE(fails_with(parsing(big), {"t.vtk: POINTS: binary data ends after", "of 4000000000 entries"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "POINTS 12", "POINTS 99999999999")),
                         {"t.vtk:5:", "point count 99999999999 exceeds 2^32 - 1"}));
}

TEST(VtkError, NegativeCountsAndIds) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "POINTS 12", "POINTS -12")),
                         {"t.vtk:5: POINTS: point count is negative: '-12'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS -2 18")),
                         {"t.vtk:18: CELLS: cell count is negative: '-2'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5", "-8 1 2 5")),
                         {"t.vtk:20: CELLS entry 2 of 2: node count -8 is negative"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5", "8 1 -2 5")),
                         {"t.vtk:20: CELLS entry 2 of 2: vertex id -2 is negative"}));
  Binary_parts b = binary_two_hexes();
  b.cells[1][3] = -7;
  EXPECT_TRUE(fails_with(parsing(binary_vtk(b)),
                         {"t.vtk: CELLS entry 2 of 2: vertex id -7 is negative (binary data, byte offset"}));
}

TEST(VtkError, VertexIdOutOfRange) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5 4 7 8 11 10", "8 1 2 5 4 7 8 11 12")),
                         {"t.vtk:20: hex 1: vertex 12 is out of range (the file has 12 vertices)"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5", "8 1 2 4294967296")),
                         {"t.vtk:20:", "vertex id 4294967296 is out of range"}));
  Binary_parts b = binary_two_hexes();
  b.cells[0][7] = 99;
  EXPECT_TRUE(fails_with(parsing(binary_vtk(b)), {"t.vtk: hex 0: vertex 99 is out of range"}));
}

TEST(VtkError, NonFiniteCoordinate) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "2 1 0\n", "2 nan 0\n")),
                         {"t.vtk:11: POINTS entry 6 of 12: vertex 5 has a non-finite coordinate nan"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "2 1 0\n", "2 1 1e400\n")),
                         {"t.vtk:11:", "vertex 5 has a non-finite coordinate inf"}));
  Binary_parts b = binary_two_hexes();
  b.points[3][2] = -std::numeric_limits<double>::infinity();
  EXPECT_TRUE(fails_with(parsing(binary_vtk(b)),
                         {"t.vtk: POINTS entry 4 of 12: vertex 3 has a non-finite coordinate -inf",
                          "byte offset"}));
}

TEST(VtkError, HexRepeatsAVertex) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "8 1 2 5 4 7 8 11 10", "8 1 2 5 4 7 8 11 1")),
                         {"t.vtk:20: hex 1: repeats vertex 1"}));
  Binary_parts b = binary_two_hexes();
  b.cells.insert(b.cells.begin(), std::vector<std::int32_t>{0, 1, 2});
  b.types.insert(b.types.begin(), 5);
  b.cells[2][5] = b.cells[2][4];
  EXPECT_TRUE(fails_with(parsing(binary_vtk(b)), {"t.vtk: hex 2: repeats vertex 7"}));
}

TEST(VtkError, NoHexahedra) {
  std::string t = replace_once(two_hexes_vtk, "CELLS 2 18\n8 0 1 4 3 6 7 10 9\n8 1 2 5 4 7 8 11 10\n",
                               "CELLS 1 5\n4 0 1 4 3\n");
  t = replace_once(t, "CELL_TYPES 2\n12\n12\n", "CELL_TYPES 1\n9\n");
  EXPECT_TRUE(fails_with(parsing(t), {"t.vtk: no hexahedra: none of the 1 cells has 8 nodes and a volume type"}));
}

TEST(VtkError, UnknownCellType) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "12\n12\n", "12\n99\n")),
                         {"t.vtk:23: CELL_TYPES entry 2 of 2: cell 1 has unknown cell type 99"}));
}

TEST(VtkError, HexahedronTypeWithWrongNodeCount) {
  std::string t = replace_once(two_hexes_vtk, "CELLS 2 18\n", "CELLS 3 23\n");
  t = replace_once(t, "CELL_TYPES 2\n", "4 0 1 2 3\nCELL_TYPES 3\n");
  t = replace_once(t, "12\n12\n", "12\n12\n12\n");
  EXPECT_TRUE(fails_with(parsing(t), {"t.vtk:25:", "cell 2 has type 12 (hexahedron) but 4 nodes"}));
}

TEST(VtkError, CellRecordsDisagreeWithTheSize) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS 2 17")),
                         {"t.vtk:20: CELLS entry 2 of 2: cell 1 lists 8 nodes but only 7 of the 17"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS 2 19")),
                         {"t.vtk:20: CELLS: the 2 cell records hold 18 values but the CELLS header declares 19"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS 2 18", "CELLS 2 9")),
                         {"CELLS entry 2 of 2: the first 1 cells already use all 9 values"}));
}

TEST(VtkError, BinaryCellRecordsDisagreeWithTheSize) {
  // No record read yet when the mismatch shows: the message still has an offset.
  const std::string t = replace_once(binary_vtk(binary_two_hexes()), "CELLS 2 18", "CELLS 0 5");
  EXPECT_TRUE(fails_with(parsing(t), {"t.vtk: CELLS: the 0 cell records hold 0 values but the CELLS "
                                      "header declares 5 (binary data, byte offset"}));
}

TEST(VtkError, CellTypesCountDiffers) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELL_TYPES 2", "CELL_TYPES 3")),
                         {"t.vtk:21: CELL_TYPES: count 3 differs from the 2 cells of CELLS"}));
}

TEST(VtkError, MissingSections) {
  EXPECT_TRUE(fails_with(parsing(first_lines(two_hexes_vtk, 20)), {"t.vtk: no CELL_TYPES section"}));
  EXPECT_TRUE(fails_with(parsing(first_lines(two_hexes_vtk, 17)), {"t.vtk: no CELLS section"}));
  EXPECT_TRUE(fails_with(parsing(first_lines(two_hexes_vtk, 4)), {"t.vtk: no POINTS section"}));
  const std::size_t cells = two_hexes_vtk.find("CELLS");
  EXPECT_TRUE(fails_with(parsing(first_lines(two_hexes_vtk, 4) + two_hexes_vtk.substr(cells)),
                         {"t.vtk: no POINTS section"}));
}

TEST(VtkError, UnknownKeywordAndExtraEntries) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS", "SPLINES 3\nCELLS")),
                         {"t.vtk:18: unknown keyword 'SPLINES'"}));
  EXPECT_TRUE(fails_with(parsing(two_hexes_vtk + "12\n"), {"t.vtk:24: expected a keyword, found '12'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "CELLS", "CELL_DATA 2\nCELLS")),
                         {"t.vtk:18: CELL_DATA before CELLS"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_vtk, "POINTS 12 double", "POINTS 12 double\n0 0 0")),
                         {"t.vtk:18: expected a keyword, found '2'"}));
}

}  // namespace
}  // namespace hexcmap::io::test
