// Benchmark of the untangler (geometry/untangle.h) on its own.
//
//   bench_untangle [--grid N] [MESH ...]
//
// For a generated N^3 grid (default 16) whose inner vertices are shaken by up
// to 0.9 of an edge, boundary held, and for each MESH given with its inner
// vertices shaken by up to 0.4 of their shortest edge, boundary sliding on
// the input's own surface and feature curves (as align calls it): inverted
// corners before and after, outer iterations, SJ min and mean after, and the
// best of 3 wall times.  Run it from a Release build.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hexcmap/generate/generators.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/io/io.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "bench_support.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {

void run(const std::string& name, const Hex_mesh& shaken, const std::vector<char>& fixed, const Untangle_options& o) {
  Hex_mesh out;
  Untangle_report r;
  const double t = best_of(3, [&] { out = shaken, r = untangle(out, fixed, o); });
  const Quality_summary q = summarize_quality(out);
  std::printf("%s: %zu hexes, inverted corners %zu -> %zu, %d outer iterations, SJ min %.4f mean %.4f, %.3f s\n",
              name.c_str(), out.hexes.size(), r.inverted_corners_before, r.inverted_corners_after, r.outer_iterations,
              q.min, q.mean, t);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 16;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--grid") == 0 && i + 1 < argc) {
      n = std::stoi(argv[++i]);
    } else {
      files.emplace_back(argv[i]);
    }
  }
  try {
    std::mt19937_64 rng(9);
    {
      Hex_mesh m = generate::grid(n, n, n);
      std::vector<char> fixed(m.points.size(), 0);
      std::uniform_real_distribution<double> shake(-0.9, 0.9);
      for (std::size_t v = 0; v < m.points.size(); ++v) {
        const auto& p = m.points[v];
        fixed[v] = std::any_of(p.begin(), p.end(), [&](double x) { return x == 0 || x == n; });
        if (!fixed[v])
          for (auto& x : m.points[v]) x += shake(rng);
      }
      run("grid " + std::to_string(n) + "^3", m, fixed, {});
    }
    for (const std::string& file : files) {
      const Hex_mesh input = io::read_mesh(file);
      const Boundary_features f = detect_features(input);
      const Boundary_surface surface(input);
      const Feature_curves curves(input, f);
      std::vector<double> shortest(input.points.size(), std::numeric_limits<double>::max());
      for (const auto& hv : input.hexes)
        for (const auto& e : hex_edges) {
          const auto& a = input.points[hv[e[0]]];
          const auto& b = input.points[hv[e[1]]];
          double d2 = 0;
          for (int k = 0; k < 3; ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
          for (const int c : e) shortest[hv[c]] = std::min(shortest[hv[c]], std::sqrt(d2));
        }
      Hex_mesh m = input;
      std::uniform_real_distribution<double> shake(-0.4, 0.4);
      for (std::size_t v = 0; v < m.points.size(); ++v)
        if (f.role[v] == Vertex_role::interior)
          for (auto& x : m.points[v]) x += shake(rng) * shortest[v];
      Untangle_options o;
      o.surface = &surface;
      o.curves = &curves;
      o.role = &f.role;
      run(file, m, std::vector<char>(m.points.size(), 0), o);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_untangle: %s\n", e.what());
    return 1;
  }
  return 0;
}
