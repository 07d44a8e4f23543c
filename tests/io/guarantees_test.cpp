// The io module's guarantees: output paths checked before any work, replaced
// files keep their mode, links are written through, readers stop at their
// limits, binary data is named for what it is.
#include <sys/stat.h>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

TEST(AtomicFile, AReplacedFileKeepsItsMode) {
  Temp_dir dir;
  const std::string path = dir.file("f.txt");
  write_bytes(path, "old");
  ::chmod(path.c_str(), 0604);
  Atomic_file f(path);
  f.write("new");
  f.commit();
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0604u);
  EXPECT_EQ(read_bytes(path), "new");
}

TEST(AtomicFile, ASymbolicLinkIsWrittenThrough) {
  Temp_dir dir;
  std::filesystem::create_directory(dir.file("sub"));
  write_bytes(dir.file("sub/real.txt"), "old");
  std::filesystem::create_symlink("sub/real.txt", dir.file("link.txt"));  // relative to the link's folder
  std::filesystem::create_symlink("link.txt", dir.file("chain.txt"));
  Atomic_file f(dir.file("chain.txt"));
  EXPECT_EQ(std::filesystem::path(f.temp_path()).parent_path(), std::filesystem::path(dir.file("sub")));
  f.write("new");
  f.commit();
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("chain.txt")));
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("link.txt")));
  EXPECT_EQ(read_bytes(dir.file("sub/real.txt")), "new");
}

TEST(OutputPath, TheFormatFollowsTheExtension) {
  EXPECT_EQ(format_from_extension("a/b.MESH"), Mesh_format::medit);
  EXPECT_EQ(format_from_extension("b.vtk"), Mesh_format::vtk);
  EXPECT_EQ(format_from_extension("b.txt"), std::nullopt);
  EXPECT_EQ(format_from_extension("mesh"), std::nullopt);
  EXPECT_EQ(format_from_extension("b.meshb"), std::nullopt);
}

TEST(OutputPath, ProblemsAreFoundWithoutWriting) {
  Temp_dir dir;
  EXPECT_EQ(output_problem(dir.file("ok.mesh")), "");
  EXPECT_NE(output_problem(dir.file("x.txt")).find(".mesh or .vtk"), std::string::npos);
  EXPECT_NE(output_problem(dir.file("none/x.mesh")).find("no such directory"), std::string::npos);
  write_bytes(dir.file("plain"), "x");
  EXPECT_NE(output_problem(dir.file("plain/x.mesh")).find("not a directory"), std::string::npos);
  std::filesystem::create_directory(dir.file("d.vtk"));
  EXPECT_EQ(output_problem(dir.file("d.vtk")), "is a directory");
  EXPECT_NE(output_problem("/proc/x.mesh").find("cannot create a file"), std::string::npos);
  // The probe leaves nothing behind.
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"d.vtk", "plain"}));
  // A dangling link is checked where the write would land, as Atomic_file writes.
  std::filesystem::create_symlink("gone/x.mesh", dir.file("link.mesh"));
  EXPECT_EQ(written_path(dir.file("link.mesh")), dir.file("gone/x.mesh"));
  EXPECT_NE(output_problem(dir.file("link.mesh")).find("no such directory"), std::string::npos);
}

TEST(OutputPath, SameFileSeesThroughLinksAndDots) {
  Temp_dir dir;
  write_bytes(dir.file("a.mesh"), "x");
  std::filesystem::create_symlink(dir.file("a.mesh"), dir.file("l.mesh"));
  EXPECT_TRUE(same_file(dir.file("a.mesh"), dir.file("l.mesh")));
  EXPECT_TRUE(same_file(dir.file("a.mesh"), (dir.path() / "." / "a.mesh").string()));
  EXPECT_TRUE(same_file(dir.file("new.mesh"), (dir.path() / "." / "new.mesh").string()));  // neither exists
  EXPECT_FALSE(same_file(dir.file("a.mesh"), dir.file("b.mesh")));
}

TEST(ReadLimits, ALargerFileIsRefusedBeforeItIsRead) {
  Temp_dir dir;
  write_bytes(dir.file("t.mesh"), two_hexes_medit);
  Read_limits limits;
  limits.max_bytes = 100;
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("t.mesh"), nullptr, limits); },
                         {"t.mesh", "more than the reader's limit of 100 bytes"}));
  limits.max_bytes = two_hexes_medit.size();
  expect_two_hexes(read_mesh(dir.file("t.mesh"), nullptr, limits));
}

TEST(ReadLimits, DeclaredNumbersPastTheTokenLimitAreRefused) {
  Read_limits limits;
  limits.max_tokens = 12 * 4 + 2 * 9 - 1;  // the two-hex files declare 66 numbers
  EXPECT_TRUE(fails_with([&] { parse_medit(two_hexes_medit, "t.mesh", nullptr, limits); },
                         {"t.mesh", "Hexahedra", "--max-input-tokens"}));
  limits.max_tokens = 12 * 3 + 18 + 2 - 1;  // VTK: 3 per point, the CELLS size, one per type
  EXPECT_TRUE(fails_with([&] { parse_vtk(two_hexes_vtk, "t.vtk", nullptr, limits); }, {"t.vtk", "CELL_TYPES"}));
  limits.max_tokens = 12 * 3 + 18 + 2;
  expect_two_hexes(parse_vtk(two_hexes_vtk, "t.vtk", nullptr, limits));
}

TEST(ReadLimits, AStreamOfZerosStopsAtItsFirstChunk) {
  // /dev/zero never ends: the start check fails on the first 64 KiB.
  Temp_dir dir;
  std::filesystem::create_symlink("/dev/zero", dir.file("z.mesh"));
  std::filesystem::create_symlink("/dev/zero", dir.file("z.vtk"));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("z.mesh")); }, {"z.mesh", "binary data"}));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("z.vtk")); }, {"z.vtk:1: not a legacy VTK file"}));
}

TEST(Medit, BinaryDataIsNamedAndAMeshbFileRecognised) {
  std::string meshb("\1\0\0\0\3\0\0\0", 8);
  EXPECT_TRUE(fails_with([&] { parse_medit(meshb, "t.mesh"); }, {"t.mesh", "binary MEDIT file (.meshb"}));
  EXPECT_TRUE(fails_with([&] { parse_medit(std::string("\n  Mesh\x89Version", 15), "t.mesh"); },
                         {"t.mesh: binary data (byte 137 at offset 7)", "not an ASCII MEDIT file"}));
  // Further on, a stray byte is the parser's: its line is named.
  EXPECT_TRUE(fails_with([&] { parse_medit(std::string("MeshVersionFormatted 2\n\0x", 25), "t.mesh"); },
                         {"t.mesh:2:"}));
  EXPECT_NO_THROW(check_medit_start("MeshVersionFormatted 2\n", "t.mesh"));
}

TEST(Write, MeditExtrasAreReferencesAndEdgesTheReaderSkips) {
  Temp_dir dir;
  const Hex_mesh m = two_hexes();
  Medit_extras extras;
  extras.hex_refs = {7, -2};
  extras.lines = {Polyline{{0, 1, 2}}, Polyline{{3}}};
  extras.line_refs = {5, 6};
  write_medit(dir.file("x.mesh"), m, extras);
  const std::string text = read_bytes(dir.file("x.mesh"));
  EXPECT_NE(text.find(" 7\n"), std::string::npos);
  EXPECT_NE(text.find(" -2\n"), std::string::npos);
  EXPECT_NE(text.find("Edges\n2\n1 2 5\n2 3 5\n"), std::string::npos) << text;
  Read_report r;
  const Hex_mesh back = read_mesh(dir.file("x.mesh"), &r);
  EXPECT_EQ(back.points, m.points);
  EXPECT_EQ(back.hexes, m.hexes);
  EXPECT_EQ(r.skipped_sections, std::vector<std::string>{"Edges"});
  extras.hex_refs = {1};
  EXPECT_THROW(write_medit(dir.file("y.mesh"), m, extras), std::invalid_argument);
}

TEST(Readers, ACoordinatePastTheGeometryRangeIsRefused) {
  const std::string text = replace_once(two_hexes_medit, "\n0 0 0 1\n", "\n1e308 0 0 1\n");
  EXPECT_TRUE(fails_with([&] { parse_medit(text, "t.mesh"); }, {"t.mesh", "vertex 1", "1e+308", "+-1e+30"}));
  const std::string vtk = replace_once(two_hexes_vtk, "\n2 1 1\n", "\n2 1 -3e30\n");
  EXPECT_TRUE(fails_with([&] { parse_vtk(vtk, "t.vtk"); }, {"t.vtk", "vertex 11", "-3e+30"}));
}

}  // namespace
}  // namespace hexcmap::io::test
