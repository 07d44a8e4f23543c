// Benchmark of the re-parameterization and sampling (§5.1-5.2,
// reparam/reparameterize.h) and of the whole `remesh`.
//
//   bench_reparam [--column N] [MESH ...]
//
// For a generated singular column (singular_column(5, N/2, N): five
// sectors of (N/2)^2 quads around a valence-5 axis, N layers; 5 N^3 / 4 hexes,
// the default N = 40: 80k) and each MESH given: the base-complex
// analysis, reparameterize() with the input's hex count (best of 3), and
// remesh() once, with the hex counts and folds.  Run it from a Release build.
#include <cstdio>
#include <cstring>
#include <string>

#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "bench_support.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {

void run(const std::string& name, Hex_mesh mesh) {
  Base_complex_info b;
  const double t_bc = best_of(1, [&] { b = analyze_base_complex(mesh); });
  Reparam_report r;
  std::size_t hexes = 0;
  const double t_rp = best_of(3, [&] { hexes = reparameterize(mesh, b.block_lattices, {}, r).mesh.hexes.size(); });
  Hex_mesh out;
  Remesh_report rr;
  const double t_all = best_of(1, [&] { rr = remesh(mesh, out, {}); });
  std::printf("%s: %zu hexes, %zu blocks, %zu sheet groups; base-complex %.2f s; reparameterize %.3f s "
              "(parameterization %.3f, sampling %.3f) -> %zu hexes, %zu folded tets, %zu clamped; "
              "remesh %.2f s (geometry %.2f, checks %.2f), SJ min %.3f, inverted %zu, structure %s\n",
              name.c_str(), mesh.hexes.size(), r.blocks, r.sheet_groups, t_bc, t_rp, r.seconds_parameterization,
              r.seconds_sampling, hexes, r.folded_tets, r.clamped_points, t_all, rr.seconds_geometry,
              rr.seconds_checks, rr.sj_after.min, rr.sj_after.inverted, rr.problem.empty() ? "kept" : rr.problem.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int n = 40;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "--column") == 0) n = std::stoi(argv[2]), first = 3;
  try {
    run("column " + std::to_string(n), generate::singular_column(5, n / 2, n));
    for (int i = first; i < argc; ++i) run(argv[i], io::read_mesh(argv[i]));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_reparam: %s\n", e.what());
    return 1;
  }
  return 0;
}
