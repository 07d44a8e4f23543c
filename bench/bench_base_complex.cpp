// Benchmark of base-complex extraction (§3.2).
//
//   bench_base_complex [--pillowed-grid N] [MESH ...]
//
// For a generated N^3 grid with a pillowed box inside (default N = 100: 1M
// hexes, I3 / I5 singular curves) and each MESH given: the time of
// extract_base_complex alone (best of 5), of check_base_complex, and the
// counts.  Run it from a Release build.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "bench_support.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {


void run(const std::string& name, Hex_mesh mesh, int runs) {
  Hex_map h;
  build_hex_map(mesh, h);
  const Singularity_structure s = extract_singularity(h);
  Base_complex bc;
  const double extract = best_of(runs, [&] { extract_base_complex(h, s, bc); });
  Base_complex_report r;
  const double check = best_of(1, [&] { r = check_base_complex(bc, h, s); });
  std::printf("%s\n  %zu hexes: %zu components, %zu blocks, %zu nodes, %zu edges, %zu faces; %s\n",
              name.c_str(), h.number_of_hexes(), bc.components, bc.blocks.size(), bc.nodes, bc.edges,
              bc.faces, r.ok() ? "invariants hold" : r.failed.c_str());
  std::printf("  extract_base_complex %8.2f ms (best of %d)   check %8.2f ms\n   last run:", extract * 1e3, runs,
              check * 1e3);
  for (const auto& [stage, t] : bc.times) std::printf(" %s %.2f ms;", stage.c_str(), t * 1e3);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  int n = 100;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--pillowed-grid") == 0 && i + 1 < argc) n = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  try {
    for (const auto& f : files) run(f, io::read_mesh(f), 5);
    if (n > 0) {
      Hex_mesh m = generate::grid(n, n, n);
      const double lo = 0.2 * n, hi = 0.8 * n;
      generate::pillow_box(m, {lo, lo, lo}, {hi, hi, hi});
      run("pillowed grid " + std::to_string(n) + "^3", std::move(m), 3);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_base_complex: %s\n", e.what());
    return 1;
  }
  return 0;
}
