// parse_medit: accepted layouts, skipped content, and every rejected input.
#include <cmath>
#include <limits>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

Hex_mesh parse(const std::string& text, Read_report* report = nullptr) {
  return parse_medit(text, "t.mesh", report);
}
auto parsing(const std::string& text) {
  return [text] { parse(text); };
}

// ---- accepted -------------------------------------------------------------

TEST(Medit, ReadsCanonicalFile) {
  Read_report r;
  r.warnings.push_back("stale");  // the reader resets the report
  expect_two_hexes(parse(two_hexes_medit, &r));
  EXPECT_EQ(r.format, "medit");
  EXPECT_EQ(r.unused_vertices_dropped, 0u);
  EXPECT_EQ(r.skipped_cells, 0u);
  EXPECT_EQ(r.relabelled_hexes, 0u);
  EXPECT_TRUE(r.skipped_sections.empty());
  EXPECT_TRUE(r.warnings.empty());
}

TEST(Medit, AllTokensOnOneLine) {
  expect_two_hexes(parse(replace_all(two_hexes_medit, "\n", " ")));
}

TEST(Medit, TabsCarriageReturnsAndBlankLines) {
  std::string t = replace_all(two_hexes_medit, " ", "\t \t");
  t = replace_all(t, "\n", "\r\n\r\n");
  expect_two_hexes(parse(t));
}

TEST(Medit, KeywordAndCountOnSeparateLinesWithLeadingSpaces) {
  // The layout of the published files: " Dimension\n 3\n Vertices\n 614\n".
  std::string t = replace_once(two_hexes_medit, "Dimension 3", "  Dimension\n  3");
  t = replace_once(t, "Vertices\n12", "   Vertices\n\n      12");
  t = replace_once(t, "Hexahedra\n2\n", " Hexahedra 2 ");
  expect_two_hexes(parse(t));
}

TEST(Medit, KeywordsAreCaseInsensitive) {
  std::string t = replace_once(two_hexes_medit, "MeshVersionFormatted", "MESHVERSIONFORMATTED");
  t = replace_once(t, "Vertices", "vertices");
  t = replace_once(t, "Hexahedra", "HeXaHeDrA");
  t = replace_once(t, "End", "end");
  expect_two_hexes(parse(t));
}

TEST(Medit, EndIsOptionalAndWhatFollowsItIsIgnored) {
  expect_two_hexes(parse(replace_once(two_hexes_medit, "End\n", "")));
  expect_two_hexes(parse(two_hexes_medit + "anything at all 1 2 3\n"));
}

TEST(Medit, CommentsAreIgnored) {
  std::string t = "# written by hand\n" + two_hexes_medit;
  t = replace_once(t, "Vertices\n", "Vertices # the points\n# a full-line comment\n");
  t = replace_once(t, "2 1 1 1\n", "2 1 1 1 #last vertex\n");
  expect_two_hexes(parse(t));
}

TEST(Medit, SkipsOtherSectionsAndNamesThem) {
  const std::string extra =
      "Edges\n2\n1 2 0\n2 3 0\n"
      "Triangles 1\n1 2 3 0\n"
      "Quadrilaterals\n2\n1 2 5 4 0\n2 3 6 5 0\n"
      "Quads 1 1 2 5 4 0\n"
      "Tetrahedra 1\n1 2 4 7 0\n"
      "Corners 2 1 3\n"
      "Ridges 1 1\n"
      "RequiredVertices 1 1\n"
      "Normals 1 0.0 0.0 1.0\n"
      "NormalAtVertices 1 1 1\n";
  Read_report r;
  expect_two_hexes(parse(replace_once(two_hexes_medit, "End", extra + "End"), &r));
  const std::vector<std::string> want = {"Edges", "Triangles", "Quadrilaterals", "Quads",
                                         "Tetrahedra", "Corners", "Ridges", "RequiredVertices",
                                         "Normals", "NormalAtVertices"};
  EXPECT_EQ(r.skipped_sections, want);
}

TEST(Medit, HexahedraMayComeBeforeVertices) {
  const std::size_t v = two_hexes_medit.find("Vertices");
  const std::size_t h = two_hexes_medit.find("Hexahedra");
  const std::size_t e = two_hexes_medit.find("End");
  const std::string t = two_hexes_medit.substr(0, v) + two_hexes_medit.substr(h, e - h) +
                        two_hexes_medit.substr(v, h - v) + "End\n";
  expect_two_hexes(parse(t));
}

TEST(Medit, DropsUnusedVerticesAndRenumbers) {
  // Two extra vertices in front shift every id by 2; one more at the end.
  std::string t = replace_once(two_hexes_medit, "12\n0 0 0 1\n", "15\n9 9 9 0\n8 8 8 0\n0 0 0 1\n");
  t = replace_once(t, "2 1 1 1\n", "2 1 1 1\n7 7 7 0\n");
  t = replace_once(t, "1 2 5 4 7 8 11 10 1\n2 3 6 5 8 9 12 11 1",
                   "3 4 7 6 9 10 13 12 1\n4 5 8 7 10 11 14 13 1");
  Read_report r;
  expect_two_hexes(parse(t, &r));
  EXPECT_EQ(r.unused_vertices_dropped, 3u);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("dropped 3 of 15 vertices"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("first: vertex 1"), std::string::npos) << r.warnings[0];
}

TEST(Medit, MissingDimensionIsAssumedThreeWithAWarning) {
  Read_report r;
  expect_two_hexes(parse(replace_once(two_hexes_medit, "Dimension 3\n", ""), &r));
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("Dimension"), std::string::npos);
}

TEST(Medit, NumberForms) {
  std::string t = replace_once(two_hexes_medit, "0 0 0 1\n1 0 0 1\n2 0 0 1\n",
                               "+0 -0 0.0e0 +1\n1. 0E5 .0 -1\n2e0 1e-400 0x 1\n");
  EXPECT_TRUE(fails_with(parsing(t), {"t.mesh:7:", "expected a coordinate, found '0x'"}));
  t = replace_once(t, "0x", "0");
  const Hex_mesh m = parse(t);
  EXPECT_EQ(m.points[0][0], 0.0);
  EXPECT_TRUE(std::signbit(m.points[0][1]));  // -0 stays -0
  EXPECT_EQ(m.points[1][0], 1.0);
  EXPECT_EQ(m.points[2][0], 2.0);
  EXPECT_EQ(m.points[2][1], 0.0);  // underflow reads as 0, not as an error
}

// ---- rejected -------------------------------------------------------------

TEST(MeditError, EmptyText) {
  EXPECT_TRUE(fails_with(parsing(""), {"t.mesh: empty file"}));
  EXPECT_TRUE(fails_with(parsing(" \n\t# only a comment\n"), {"t.mesh: empty file"}));
}

TEST(MeditError, AccessorsSplitTheMessage) {
  try {
    parse(replace_once(two_hexes_medit, "2 0 0 1", "2 zero 0 1"));
    FAIL() << "did not throw";
  } catch (const Input_error& e) {
    EXPECT_EQ(e.file(), "t.mesh");
    EXPECT_EQ(e.line(), 7u);
    EXPECT_EQ(e.message(), "Vertices entry 3 of 12: expected a coordinate, found 'zero'");
    EXPECT_EQ(std::string(e.what()), "t.mesh:7: " + e.message());
  }
}

// A truncated file ends inside a section: the message names the section and
// how many of the declared entries were read.  (The numbers are padded so that
// the remaining bytes could hold the declared count; otherwise the earlier
// "count cannot fit" check fires, as tested below.)
TEST(MeditError, TruncatedInVertices) {
  const std::string padded = replace_all(two_hexes_medit, " 0", " 0.000000000000000000000");
  const std::string t = first_lines(padded, 7);
  EXPECT_TRUE(fails_with(parsing(t), {"t.mesh:7:", "unexpected end of file in Vertices",
                                      "after 3 of 12 entries"}));
  // Cut inside an entry: the reference of vertex 4 is missing.
  EXPECT_TRUE(fails_with(parsing(t + "0 1 0"), {"t.mesh:8:", "after 3 of 12 entries",
                                                "expected a reference"}));
}

TEST(MeditError, TruncatedInHexahedra) {
  const std::string padded = replace_once(two_hexes_medit, "11 10 1\n", "11 10 100000000000000000\n");
  const std::string t = first_lines(padded, 19);
  EXPECT_TRUE(fails_with(parsing(t), {"t.mesh:19:", "end of file in Hexahedra",
                                      "after 1 of 2 entries"}));
}

TEST(MeditError, TruncatedInSkippedSection) {
  const std::string t = replace_once(two_hexes_medit, "End\n",
                                     "Quadrilaterals 2\n10000 20000 50000 40000 0\n1 2");
  EXPECT_TRUE(fails_with(parsing(t), {"t.mesh:23:", "end of file in Quadrilaterals",
                                      "after 1 of 2 entries"}));
}

TEST(MeditError, NonNumericTokenIsQuotedWithItsLine) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "1 1 0 1", "1 1 0,5 1")),
                         {"t.mesh:9:", "Vertices entry 5 of 12", "'0,5'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "2 3 6 5", "2 3 six 5")),
                         {"t.mesh:20:", "Hexahedra entry 2 of 2", "expected a vertex id", "'six'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Vertices\n12", "Vertices\ntwelve")),
                         {"t.mesh:4:", "expected a vertex count", "'twelve'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "11 10 1\n", "11 10 1.5\n")),
                         {"t.mesh:19:", "expected a reference, found '1.5'"}));
  // Control bytes are shown escaped.
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "2 1 1 1", std::string("2 1\0 1 1", 8))),
                         {"t.mesh:16:", "'1\\x00'"}));
}

TEST(MeditError, CountLargerThanContentIsRejectedBeforeAllocating) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Vertices\n12", "Vertices\n4000000000")),
                         {"t.mesh:4:", "Vertices: count 4000000000 cannot fit", "truncated"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Hexahedra\n2", "Hexahedra\n999999999999")),
                         {"t.mesh:18:", "Hexahedra: count 999999999999 cannot fit"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "End", "Triangles 18446744073709551615 End")),
                         {"t.mesh:21:", "Triangles: count 18446744073709551615 cannot fit"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Vertices\n12", "Vertices\n99999999999999999999")),
                         {"t.mesh:4:", "vertex count is out of range"}));
}

TEST(MeditError, NegativeCount) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Vertices\n12", "Vertices\n-12")),
                         {"t.mesh:4:", "Vertices: vertex count is negative: '-12'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Hexahedra\n2", "Hexahedra\n-1")),
                         {"t.mesh:18:", "hexahedron count is negative: '-1'"}));
}

TEST(MeditError, VertexIdOutOfRange) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "12 11 1\n", "13 11 1\n")),
                         {"t.mesh:20: hex 2: vertex 13 is out of range (the file has 12 vertices)"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "12 11 1\n", "4294967297 11 1\n")),
                         {"t.mesh:20:", "vertex id 4294967297 is out of range"}));
}

TEST(MeditError, VertexIdZero) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "1 2 5 4 7", "1 2 5 0 7")),
                         {"t.mesh:19:", "hex 1: vertex id 0", "one-based"}));
}

TEST(MeditError, NonFiniteCoordinate) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "0 0 1 1", "0 nan 1 1")),
                         {"t.mesh:11:", "vertex 7 has a non-finite coordinate 'nan'"}));
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "2 1 0 1", "2 1 -inf 1")),
                         {"t.mesh:10:", "vertex 6", "'-inf'"}));
  // Too large for a double: from_chars says "out of range", strtod says inf.
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "2 1 1 1", "2 1 1e999 1")),
                         {"t.mesh:16:", "vertex 12", "'1e999'"}));
}

TEST(MeditError, HexRepeatsAVertex) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "2 3 6 5 8 9 12 11", "2 3 6 5 8 9 12 2")),
                         {"t.mesh:20: hex 2: repeats vertex 2"}));
}

TEST(MeditError, NoHexahedra) {
  EXPECT_TRUE(fails_with(parsing(two_hexes_medit.substr(0, two_hexes_medit.find("Hexahedra"))),
                         {"t.mesh: no hexahedra (no Hexahedra section)"}));
  const std::string empty_section = two_hexes_medit.substr(0, two_hexes_medit.find("Hexahedra")) +
                                    "Hexahedra 0\nEnd\n";
  EXPECT_TRUE(fails_with(parsing(empty_section), {"t.mesh: no hexahedra", "empty"}));
}

TEST(MeditError, NoVertices) {
  EXPECT_TRUE(fails_with(parsing("MeshVersionFormatted 2\nDimension 3\nHexahedra 1\n1 2 3 4 5 6 7 8 0\n"),
                         {"t.mesh: no Vertices section"}));
}

TEST(MeditError, UnknownKeywordIsNamed) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "End", "SolAtVertices 3\nEnd")),
                         {"t.mesh:21: unknown keyword 'SolAtVertices'"}));
}

TEST(MeditError, DimensionOtherThanThree) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Dimension 3", "Dimension 2")),
                         {"t.mesh:2:", "Dimension 2 is not supported"}));
}

TEST(MeditError, MoreEntriesThanTheCountSays) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "Vertices\n12", "Vertices\n11")),
                         {"t.mesh:16:", "expected a keyword, found '2'"}));
}

TEST(MeditError, SecondVerticesSection) {
  EXPECT_TRUE(fails_with(parsing(replace_once(two_hexes_medit, "End", "Vertices 1 0 0 0 0\nEnd")),
                         {"t.mesh:21: second Vertices section"}));
}

TEST(MeditError, BinaryMeditIsNotSupported) {
  EXPECT_TRUE(fails_with(parsing("MeshVersionUnformatted 2\n"), {"t.mesh:1:", "binary MEDIT"}));
}

}  // namespace
}  // namespace hexcmap::io::test
