// Atomic_file: the target changes only at commit(), all at once.
#include <sys/stat.h>

#include "io_test_util.h"

namespace hexcmap::io::test {
namespace {

TEST(AtomicFile, CommitReplacesTheTarget) {
  Temp_dir dir;
  const std::string path = dir.file("f.txt");
  write_bytes(path, "old contents");
  {
    Atomic_file f(path);
    EXPECT_EQ(std::filesystem::path(f.temp_path()).parent_path(), dir.path());
    f.write("new ");
    EXPECT_EQ(read_bytes(path), "old contents");  // untouched until commit
    f.write(std::string(3 << 20, 'n'));            // larger than the buffer
    f.commit();
  }
  EXPECT_EQ(read_bytes(path), "new " + std::string(3 << 20, 'n'));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.txt"});
}

TEST(AtomicFile, WithoutCommitTheTargetIsUntouchedAndTheTemporaryRemoved) {
  Temp_dir dir;
  const std::string path = dir.file("f.txt");
  write_bytes(path, "old");
  try {
    Atomic_file f(path);
    f.write(std::string(2 << 20, 'n'));  // some of it reaches the temporary
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
    throw std::runtime_error("writer failed half way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(read_bytes(path), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.txt"});

  { Atomic_file f(dir.file("never.txt")); }
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.txt"});
}

TEST(AtomicFile, MissingDirectoryFailsAtConstruction) {
  Temp_dir dir;
  const std::string path = dir.file("nope/f.txt");
  try {
    Atomic_file f(path);
    FAIL() << "did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(AtomicFile, NewFilesGetTheUsualPermissions) {
  Temp_dir dir;
  const std::string path = dir.file("f.txt");
  const mode_t old = ::umask(022);
  {
    Atomic_file f(path);
    f.write("x");
    f.commit();
  }
  ::umask(old);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(AtomicFile, MisuseIsALogicError) {
  Temp_dir dir;
  Atomic_file f(dir.file("f.txt"));
  f.commit();
  EXPECT_THROW(f.write("x"), std::logic_error);
  EXPECT_THROW(f.commit(), std::logic_error);
}

}  // namespace
}  // namespace hexcmap::io::test
