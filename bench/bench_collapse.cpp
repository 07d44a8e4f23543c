// The combinatorial alignment loop (greedy order) on given meshes: the
// candidates removed, their widths, components and hexes after each, and
// the time.  Compare with the reference trace of ../shared/data/README.md.
//
//   bench_collapse [--search [BEAM]] MESH ...
#include <chrono>
#include <cctype>
#include <cstdio>
#include <string>

#include "hexcmap/cmap/build.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/io/io.h"
#include "hexcmap/quality/scaled_jacobian.h"

int main(int argc, char** argv) {
  using namespace hexcmap;
  bool search = false;
  Search_options options;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--search") {
      search = true;
      if (i + 1 < argc && std::isdigit(static_cast<unsigned char>(argv[i + 1][0]))) options.beam_width = std::stoul(argv[++i]);
      continue;
    }
    try {
      Hex_mesh mesh = io::read_mesh(argv[i]);
      Hex_map h;
      build_hex_map(mesh, h);
      const auto t0 = std::chrono::steady_clock::now();
      const Removal_trace t = search ? search_removals(h, options) : remove_candidates(h, 1000);
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("%s\n  candidates at start %zu; %zu removals (T:", argv[i], t.candidates_at_start, t.steps.size());
      for (const auto& s : t.steps) std::printf(" %zu", s.width);
      std::printf(") -> components %zu -> %zu, hexes %zu -> %zu; %.2f s; stopped: %s\n", t.components_before,
                  t.components_after, mesh.hexes.size(), h.number_of_hexes(), sec, t.stopped.c_str());
      // Geometry as the collapse leaves it (placement rule only; bench_align
      // runs the whole job with the geometry step).
      const Hex_mesh after = export_hex_mesh(h);
      const Quality_summary q0 = summarize_quality(mesh), q1 = summarize_quality(after);
      std::printf("  scaled Jacobian min/mean %.4f/%.4f -> %.4f/%.4f, inverted %zu -> %zu, hausdorff ratio %.4f\n",
                  q0.min, q0.mean, q1.min, q1.mean, q0.inverted, q1.inverted, hausdorff_ratio(after, mesh));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_collapse: %s: %s\n", argv[i], e.what());
      return 1;
    }
  }
  return 0;
}
