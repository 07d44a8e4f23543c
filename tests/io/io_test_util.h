// Helpers shared by the io tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "hexcmap/io/io.h"

namespace hexcmap::io::test {

/// Passes if f throws Input_error whose what() contains every piece.
inline ::testing::AssertionResult fails_with(const std::function<void()>& f,
                                             std::initializer_list<std::string_view> pieces) {
  try {
    f();
  } catch (const Input_error& e) {
    const std::string what = e.what();
    for (std::string_view p : pieces)
      if (what.find(p) == std::string::npos)
        return ::testing::AssertionFailure() << "message \"" << what << "\" lacks \"" << p << "\"";
    return ::testing::AssertionSuccess() << what;
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a non-Input_error: " << e.what();
  }
  return ::testing::AssertionFailure() << "did not throw";
}

/// Replaces the only occurrence of `from` (the test fails if it is not unique).
inline std::string replace_once(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not in the text";
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' not unique";
  return text.replace(at, from.size(), to);
}

inline std::string replace_all(const std::string& text, std::string_view from, std::string_view to) {
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on string::replace here.
  std::string out;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(from, start)) != std::string::npos; start = at + from.size()) {
    out.append(text, start, at - start);
    out.append(to);
  }
  out.append(text, start, std::string::npos);
  return out;
}

/// The first n lines of text, line breaks included.
inline std::string first_lines(const std::string& text, int n) {
  std::size_t at = 0;
  for (int i = 0; i < n && at < text.size(); ++i) at = text.find('\n', at) + 1;
  return text.substr(0, at);
}

/// Two unit cubes side by side along x: vertex (x, y, z) has id x + 3y + 6z.
inline Hex_mesh two_hexes() {
  Hex_mesh m;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) m.points.push_back({double(x), double(y), double(z)});
  m.hexes = {{0, 1, 4, 3, 6, 7, 10, 9}, {1, 2, 5, 4, 7, 8, 11, 10}};
  return m;
}

inline void expect_two_hexes(const Hex_mesh& m) {
  const Hex_mesh want = two_hexes();
  EXPECT_EQ(m.points, want.points);
  EXPECT_EQ(m.hexes, want.hexes);
}

/// The two hexes as MEDIT: line 4+k holds vertex k (one-based), hexes on lines 19, 20.
inline const std::string two_hexes_medit = R"(MeshVersionFormatted 2
Dimension 3
Vertices
12
0 0 0 1
1 0 0 1
2 0 0 1
0 1 0 1
1 1 0 1
2 1 0 1
0 0 1 1
1 0 1 1
2 0 1 1
0 1 1 1
1 1 1 1
2 1 1 1
Hexahedra
2
1 2 5 4 7 8 11 10 1
2 3 6 5 8 9 12 11 1
End
)";

/// The two hexes as ASCII VTK 3.0: line 6+i holds vertex i (zero-based),
/// cells on lines 19, 20, types on 22, 23.
inline const std::string two_hexes_vtk = R"(# vtk DataFile Version 3.0
two hexes
ASCII
DATASET UNSTRUCTURED_GRID
POINTS 12 double
0 0 0
1 0 0
2 0 0
0 1 0
1 1 0
2 1 0
0 0 1
1 0 1
2 0 1
0 1 1
1 1 1
2 1 1
CELLS 2 18
8 0 1 4 3 6 7 10 9
8 1 2 5 4 7 8 11 10
CELL_TYPES 2
12
12
)";

/// A fresh directory under the system temp dir, removed with its contents.
class Temp_dir {
 public:
  Temp_dir() {
    static std::atomic<int> counter{0};
    const auto base = std::filesystem::temp_directory_path();
    const std::string stem = "hexcmap_io_test_" + std::to_string(::testing::UnitTest::GetInstance()
                                                                       ->random_seed()) +
                             "_" + std::to_string(counter++) + "_";
    for (int i = 0;; ++i) {
      path_ = base / (stem + std::to_string(i));
      if (std::filesystem::create_directory(path_)) break;
    }
  }
  ~Temp_dir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  Temp_dir(const Temp_dir&) = delete;
  Temp_dir& operator=(const Temp_dir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Names of the entries in the directory, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

inline void write_bytes(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace hexcmap::io::test
