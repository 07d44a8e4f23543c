// Benchmark of the shape optimization (geometry/shape.h) on its own.
//
//   bench_shape [--grid N] [MESH ...]
//
// For a generated N^3 grid (default 20) and for each MESH, the inner
// vertices shaken by up to 0.3 of their shortest edge with a fixed seed
// (a shake that would invert a hex is not made), then optimize_shape()
// with the boundary on the mesh's own surface and feature curves: SJ min
// and mean before and after, vertices put back, and the wall time of each
// stage.  Run it from a Release build.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/io/io.h"
#include "hexcmap/quality/scaled_jacobian.h"

using namespace hexcmap;

namespace {

void run(const std::string& name, const Hex_mesh& input) {
  const Boundary_features f = detect_features(input);
  const Boundary_surface surface(input);
  const Feature_curves curves(input, f);
  const std::vector<Vertex_role>& role = f.role;
  Hex_mesh m = input;
  std::vector<char> inner(m.points.size(), 0);
  for (std::size_t v = 0; v < inner.size(); ++v) inner[v] = role[v] == Vertex_role::interior;
  std::mt19937_64 rng(5);
  generate::shake_vertices(m, inner, 0.3, rng);
  const Shape_report r = optimize_shape(m, surface, curves, role);
  std::printf("%s: %zu hexes, SJ min %.4f -> %.4f, mean %.4f -> %.4f, %zu vertices put back; "
              "energy %.2f s, guard %.2f s, mean %.2f s\n",
              name.c_str(), m.hexes.size(), r.before.min, r.after.min, r.before.mean, r.after.mean, r.reverted,
              r.seconds_energy, r.seconds_guard, r.seconds_mean);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 20;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--grid") == 0 && i + 1 < argc)
      n = std::stoi(argv[++i]);
    else
      files.emplace_back(argv[i]);
  }
  try {
    run("grid " + std::to_string(n) + "^3", generate::grid(n, n, n));
    for (const std::string& file : files) run(file, io::read_mesh(file));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_shape: %s\n", e.what());
    return 1;
  }
  return 0;
}
