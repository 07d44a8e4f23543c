// Benchmark of the structure optimization (§5.3, optimize/domains.h): the
// edge and face domains of a re-parameterized mesh, on one thread and on
// all cores, with the speed-up and the outcome of the domains.
//
//   bench_domains [--column N] [MESH ...]
//
// For a generated singular column (singular_column(5, N/2, N), the default
// N = 24: 17k hexes) and each MESH given: the mesh re-parameterized from its
// own base-complex with its own hex count (as remesh does; the column's
// inner vertices then jittered by a tenth of the shortest edge), then
// optimize_domains() from that same mesh once with threads = 1 and once with
// the default (all cores), best of 2 each.  Run it from a Release build.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <thread>

#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/optimize/domains.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "bench_support.h"

using namespace hexcmap;
using hexcmap::bench::best_of;

namespace {

void jitter_inside(Hex_mesh& m);

void run(const std::string& name, Hex_mesh mesh, bool jitter) {
  const Base_complex_info b = analyze_base_complex(mesh);
  Reparam_report rr;
  Reparam_result r = reparameterize(mesh, b.block_lattices, {}, rr);
  if (jitter) jitter_inside(r.mesh);
  Domain_options serial, parallel;
  serial.threads = 1;
  Domain_report one, all;
  Hex_mesh out;
  const double t1 = best_of(2, [&] { out = r.mesh, one = optimize_domains(out, r.blocks, serial); });
  const Hex_mesh serial_out = out;
  const double tn = best_of(2, [&] { out = r.mesh, all = optimize_domains(out, r.blocks, parallel); });
  std::printf("%s: %zu hexes, %zu edge + %zu face domains, %zu passes, %zu taken, %zu folded, %zu clamped, "
              "%zu no better; SJ min %.3f -> %.3f, mean %.4f -> %.4f; 1 thread %.2f s, %u threads %.2f s, "
              "speed-up %.2fx, same mesh %s\n",
              name.c_str(), r.mesh.hexes.size(), one.edge_domains, one.face_domains, one.passes, one.taken, one.folded,
              one.clamped, one.no_better, one.before.min, one.after.min, one.before.mean, one.after.mean, t1,
              std::thread::hardware_concurrency(), tn, t1 / tn, serial_out.points == out.points ? "yes" : "NO");
}

/// Moves the vertices inside the mesh (in 8 hexes, or on the valence-5
/// axis of the column: in 10) at random by a tenth of the shortest edge.
void jitter_inside(Hex_mesh& m) {
  double shortest = 1e300;
  for (const auto& h : m.hexes)
    for (const auto& e : hex_edges) {
      const Point3 &a = m.points[h[e[0]]], &c = m.points[h[e[1]]];
      shortest = std::min(shortest, std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]));
    }
  std::vector<int> hexes_at(m.points.size(), 0);
  for (const auto& h : m.hexes)
    for (const std::uint32_t v : h) ++hexes_at[v];
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> jitter(-0.1 * shortest, 0.1 * shortest);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (hexes_at[v] == 8 || hexes_at[v] == 10)
      for (double& x : m.points[v]) x += jitter(rng);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 24;
  int first = 1;
  if (argc > 2 && std::strcmp(argv[1], "--column") == 0) n = std::stoi(argv[2]), first = 3;
  try {
    run("column " + std::to_string(n) + ", jittered", generate::singular_column(5, n / 2, n), true);
    for (int i = first; i < argc; ++i) run(argv[i], io::read_mesh(argv[i]), false);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_domains: %s\n", e.what());
    return 1;
  }
  return 0;
}
