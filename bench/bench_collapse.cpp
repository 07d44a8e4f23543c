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
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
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
      // Geometry as the collapse leaves it (placement rule only, no smoothing).
      const Hex_mesh after = export_hex_mesh(h);
      const Quality_summary q0 = summarize_quality(mesh), q1 = summarize_quality(after);
      std::printf("  scaled Jacobian min/mean %.4f/%.4f -> %.4f/%.4f, inverted %zu -> %zu, hausdorff ratio %.4f\n",
                  q0.min, q0.mean, q1.min, q1.mean, q0.inverted, q1.inverted, hausdorff_ratio(after, mesh));
      // Guarded smoothing: boundary vertices on the input's boundary, those
      // on boundary singular curves (the feature curves here) fixed.
      Hex_mesh smoothed = after;
      std::vector<char> fixed(smoothed.points.size(), 0), on_boundary(smoothed.points.size(), 0);
      for (const auto& q : boundary_quads(smoothed))
        for (const auto v : q) on_boundary[v] = 1;
      const Singularity_structure s = extract_singularity(h);
      for (auto [e, end] = boost::edges(s.graph); e != end; ++e)
        if (s.graph[*e].type.boundary)
          for (const auto v : s.graph[*e].vertices) fixed[v] = 1;
      const Boundary_surface surface(mesh);
      const auto t1 = std::chrono::steady_clock::now();
      std::vector<char> keep = fixed;  // untangle the interior, boundary held
      for (std::size_t v = 0; v < keep.size(); ++v) keep[v] |= on_boundary[v];
      const Untangle_report un = untangle(smoothed, keep);
      std::printf("  untangled: inverted corners %zu -> %zu (%d outer iterations)\n", un.inverted_corners_before,
                  un.inverted_corners_after, un.outer_iterations);
      const Smoothing_report sm = smooth(smoothed, surface, fixed, on_boundary);
      const double sec1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      std::printf("  smoothed (%d passes, %.2f s): min/mean %.4f/%.4f, inverted %zu, hausdorff ratio %.4f\n", sm.passes,
                  sec1, sm.after.min, sm.after.mean, sm.after.inverted, hausdorff_ratio(smoothed, mesh));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_collapse: %s: %s\n", argv[i], e.what());
      return 1;
    }
  }
  return 0;
}
