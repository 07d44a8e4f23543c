// Benchmark of the foundation: parse + build + singularity structure.
//
//   bench_foundation [--grid N] [MESH ...]
//
// Inputs: a generated N^3 grid (default 100) written as .mesh to a temporary
// file, then each MESH given (e.g. sculpture-A.mesh).  For each: file size,
// parse time and MB/s, the builder's phases, us per hex, singularity time,
// resident memory added per hex by the map and peak RSS per hex.  Each
// timing is the best of 3 runs.  Run it from a Release build.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>

#include "../src/cmap/face_matching.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "bench_support.h"
#include "hexcmap/singularity/singularity.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {


std::size_t resident_bytes() {
  std::ifstream f("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  f >> pages >> resident;
  return resident * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

std::size_t peak_bytes() {
  rusage u{};
  ::getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}

void run(const std::string& path) {
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  Hex_mesh mesh;
  const double parse = best_of(3, [&] { mesh = io::read_mesh(path); });
  const double nh = static_cast<double>(mesh.hexes.size());
  std::printf("%s\n  %zu vertices, %zu hexes, %.1f MB\n", path.c_str(), mesh.points.size(),
              mesh.hexes.size(), mb);
  std::printf("  parse            %8.3f s   %7.1f MB/s\n", parse, mb / parse);
  detail::Face_matching m;
  std::vector<std::string> warnings;
  const double match = best_of(3, [&] { m = detail::match_faces(mesh); });
  const double orient = best_of(3, [&] { detail::orient_consistently(mesh, m, warnings); });
  const double manifold = best_of(3, [&] { detail::check_manifold(mesh, m); });
  std::printf("  match faces      %8.3f s   %7.3f us/hex\n", match, match / nh * 1e6);
  std::printf("  orientation      %8.3f s   %7.3f us/hex\n", orient, orient / nh * 1e6);
  std::printf("  manifold check   %8.3f s   %7.3f us/hex\n", manifold, manifold / nh * 1e6);
  m = {};
  double build = 1e300, singularity = 1e300;
  std::size_t added = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t before = resident_bytes();
    Hex_map map;
    build = std::min(build, best_of(1, [&] { build_hex_map(mesh, map); }));
    added = resident_bytes() - before;
    singularity = std::min(singularity, best_of(1, [&] { extract_singularity(map); }));
  }
  std::printf("  build (all)      %8.3f s   %7.3f us/hex\n", build, build / nh * 1e6);
  std::printf("  singularity      %8.3f s   %7.3f us/hex\n", singularity, singularity / nh * 1e6);
  std::printf("  parse+build+sing %8.3f s\n", parse + build + singularity);
  std::printf("  map resident     %8.0f B/hex (%.1f MB)\n", added / nh, added / 1e6);
  std::printf("  peak RSS so far  %8.0f B/hex (%.1f MB)\n", peak_bytes() / nh, peak_bytes() / 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 100;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--grid") == 0 && i + 1 < argc) n = std::atoi(argv[++i]);
    else files.push_back(argv[i]);
  }
  try {
    if (n > 0) {
      const auto tmp = std::filesystem::temp_directory_path() /
                       ("hexcmap-bench-grid" + std::to_string(n) + ".mesh");
      io::write_medit(tmp.string(), generate::grid(n, n, n));
      run(tmp.string());
      std::filesystem::remove(tmp);
    }
    for (const auto& f : files) run(f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_foundation: %s\n", e.what());
    return 1;
  }
  return 0;
}
