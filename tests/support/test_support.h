// Helpers shared by the test programs.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/vtk.h"
#include "hexcmap/sheets/sheets.h"

#include <random>

namespace hexcmap::test {

/// EXPECT_VALID_HEX_MAP(map): names the failed clause and element.
#define EXPECT_VALID_HEX_MAP(map)                                           \
  do {                                                                      \
    const ::hexcmap::Validity_report r_ = ::hexcmap::check_validity(map);   \
    EXPECT_TRUE(r_.ok()) << r_.to_string();                                 \
  } while (0)

/// Builds `mesh` into `map`; the test fails (with the error) if it throws.
inline ::testing::AssertionResult builds(Hex_mesh& mesh, Hex_map& map) {
  try {
    build_hex_map(mesh, map);
    return ::testing::AssertionSuccess();
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "build_hex_map threw: " << e.what();
  }
}

/// The Build_error message for `mesh`, or "" when it builds.
inline std::string build_error(Hex_mesh mesh) {
  Hex_map map;
  try {
    build_hex_map(mesh, map);
  } catch (const Build_error& e) {
    return e.what();
  }
  return "";
}

/// A random rigid motion, vertex and hex renumbering, and hex frame
/// rotation of `m`, from `seed`.
inline Hex_mesh transformed(Hex_mesh m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  return m;
}

/// H, S and B of a mesh, built once.
struct Complex {
  Hex_mesh mesh;
  Hex_map h;
  Singularity_structure s;
  Base_complex bc;
  explicit Complex(Hex_mesh m) : mesh(std::move(m)) {
    build_hex_map(mesh, h);
    s = extract_singularity(h);
    extract_base_complex(h, s, bc);
  }
};

/// For properties: when `ok` is false, writes `mesh` (the failing case's
/// input; after shrinking, the smallest one) as VTK to the temporary folder
/// under `name`, says where on stderr, and returns false.
inline bool or_write_counterexample(bool ok, const Hex_mesh& mesh, const std::string& name) {
  if (ok) return true;
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  io::write_vtk(path, mesh);
  std::cerr << "counterexample written to " << path << "\n";
  return false;
}

/// The sheet of the hex edge from vertex a to vertex b (the test fails if
/// there is no such edge).
inline Sheet sheet_through(Hex_map& h, std::uint32_t a, std::uint32_t b) {
  for (auto d = h.lcc.darts().begin(); d != h.lcc.darts().end(); ++d)
    if (vertex_id(h.lcc, d) == a && vertex_id(h.lcc, h.lcc.beta(d, 1)) == b) return sheet_of(h, d);
  ADD_FAILURE() << "no edge " << a << "-" << b;
  return {};
}

}  // namespace hexcmap::test
