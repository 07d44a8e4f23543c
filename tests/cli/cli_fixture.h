// The fixture of the command-line end-to-end tests: runs the real binary
// (HEXCMAP_EXE) in a fresh folder per test.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"

namespace hexcmap::cli_test {

struct Cli_run {
  int status = -1;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("hexcmap-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  /// The meshes in files `a` and `b` (names in the test's folder) have the
  /// same arrays: points and hexes, in order.
  void expect_same_arrays(const std::string& a, const std::string& b) const {
    const hexcmap::Hex_mesh x = hexcmap::io::read_mesh(path(a)), y = hexcmap::io::read_mesh(path(b));
    EXPECT_EQ(x.points, y.points) << a << " vs " << b;
    EXPECT_EQ(x.hexes, y.hexes) << a << " vs " << b;
  }

  Cli_run run(const std::string& args) const {
    const std::string err = path("stderr.txt");
    const std::string cmd = std::string(HEXCMAP_EXE) + " " + args + " 2>" + err;
    Cli_run r;
    FILE* p = ::popen(cmd.c_str(), "r");
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    const int st = ::pclose(p);
    r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    std::ifstream e(err);
    std::stringstream ss;
    ss << e.rdbuf();
    r.err = ss.str();
    return r;
  }

  std::filesystem::path dir_;
};

/// The bytes of a file ("" when it cannot be read).
inline std::string file_contents(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace hexcmap::cli_test
