// read_mesh: file handling and format dispatch.
#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

TEST(ReadMesh, DispatchesOnExtensionCaseInsensitively) {
  Temp_dir dir;
  write_bytes(dir.file("a.MeSh"), two_hexes_medit);
  write_bytes(dir.file("b.VTK"), two_hexes_vtk);
  Read_report r;
  expect_two_hexes(read_mesh(dir.file("a.MeSh"), &r));
  EXPECT_EQ(r.format, "medit");
  expect_two_hexes(read_mesh(dir.file("b.VTK"), &r));
  EXPECT_EQ(r.format, "vtk-ascii");
}

TEST(ReadMesh, ErrorsNameThePath) {
  Temp_dir dir;
  write_bytes(dir.file("bad.mesh"), replace_once(two_hexes_medit, "2 0 0 1", "2 0 x 1"));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("bad.mesh")); },
                         {dir.file("bad.mesh") + ":7:", "'x'"}));
}

TEST(ReadMeshError, MissingFile) {
  Temp_dir dir;
  const std::string path = dir.file("absent.mesh");
  EXPECT_TRUE(fails_with([&] { read_mesh(path); }, {path + ": cannot open", "No such file"}));
}

TEST(ReadMeshError, EmptyFile) {
  Temp_dir dir;
  write_bytes(dir.file("e.vtk"), "");
  write_bytes(dir.file("e.mesh"), "");
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("e.vtk")); }, {dir.file("e.vtk") + ": empty file"}));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("e.mesh")); }, {dir.file("e.mesh") + ": empty file"}));
}

TEST(ReadMeshError, UnknownExtension) {
  Temp_dir dir;
  write_bytes(dir.file("m.msh"), two_hexes_medit);
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("m.msh")); }, {"m.msh: unknown format"}));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("mesh")); }, {"unknown format"}));
}

TEST(ReadMeshError, Directory) {
  Temp_dir dir;
  std::filesystem::create_directory(dir.file("d.mesh"));
  EXPECT_TRUE(fails_with([&] { read_mesh(dir.file("d.mesh")); }, {"d.mesh: cannot open"}));
}

}  // namespace
}  // namespace hexcmap::io::test
