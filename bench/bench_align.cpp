// The whole alignment job (hexcmap align) on given meshes, one Table 1 row
// each, with the time of each part.  Release build; compare the figures with
// the acceptance of the alignment issue and the reference in
// ../shared/data/README.md.
//
//   bench_align [--search [BEAM]] [-p N] [--feature-angle DEG] [--target-hexes N] [--no-refine] MESH ...
#include <cctype>
#include <cstdio>
#include <string>

#include "hexcmap/align/align.h"
#include "hexcmap/io/io.h"

int main(int argc, char** argv) {
  using namespace hexcmap;
  Align_options options;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--search") {
      options.search = true;
      if (i + 1 < argc && std::isdigit(static_cast<unsigned char>(argv[i + 1][0]))) options.beam_width = std::stoul(argv[++i]);
      continue;
    }
    if (arg == "--feature-angle" && i + 1 < argc) {
      options.feature_angle = std::stod(argv[++i]);
      continue;
    }
    if (arg == "--target-hexes" && i + 1 < argc) {
      options.target_hexes = std::stoul(argv[++i]);
      continue;
    }
    if (arg == "--no-refine") {
      options.refine = false;
      continue;
    }
    if (arg == "-p" && i + 1 < argc) {
      options.max_removals = std::stoul(argv[++i]);
      continue;
    }
    try {
      const Hex_mesh mesh = io::read_mesh(arg);
      Hex_mesh out;
      const Align_report r = align(mesh, out, options);
      std::printf("%s\n  hexes %zu -> %zu (%zu after removals, %zu sheets split), removed %zu of %zu candidates, components %zu -> %zu (AR %.3f)\n", arg.c_str(),
                  r.hexes_before, r.hexes_after, r.hexes_after_removals, r.sheets_split, r.candidates_removed, r.candidates_at_start, r.components_before,
                  r.components_after, r.ar);
      std::printf("  SJ min/mean %.4f/%.4f -> %.4f/%.4f, inverted %zu, hausdorff ratio %.4f, features %zu corners %zu curve\n",
                  r.sj_before.min, r.sj_before.mean, r.sj_after.min, r.sj_after.mean, r.sj_after.inverted,
                  r.hausdorff_ratio, r.feature_corners, r.feature_curve_vertices);
      std::printf("  singularity preserved %s, components confirmed %s; %.2f s (removals %.2f, geometry %.2f)\n",
                  r.singularity_preserved ? "yes" : "NO", r.components_confirmed ? "yes" : "NO", r.seconds,
                  r.seconds_removals, r.seconds_geometry);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_align: %s: %s\n", arg.c_str(), e.what());
      return 1;
    }
  }
  return 0;
}
