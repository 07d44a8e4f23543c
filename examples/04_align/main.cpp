// Example 04: the alignment job (§4) on a mesh with a known misaligned pair:
// two pillowed 2 x 2 x 5 boxes, the second raised by 2 layers.  The offset
// separation surfaces give 95 base-complex components; removing the two
// 2-layer slabs between them aligns the boxes: 57 components, the same
// singular curves, no inverted hex.  Exits non-zero when a number differs.
#include <cstdio>

#include "hexcmap/align/align.h"
#include "hexcmap/generate/generators.h"

int main() {
  using namespace hexcmap;
  const Hex_mesh mesh = generate::offset_pillow_pair(2, 5, 2);
  Align_options options;
  options.progress = [](const Align_step& s) {
    std::printf("removal %zu: width %zu, W %.0f -> %zu hexes, %zu components\n", s.removal, s.width, s.weight,
                s.hexes_after, s.components_after);
  };
  Hex_mesh aligned;
  const Align_report r = align(mesh, aligned, options);
  std::printf("hexes %zu -> %zu, components %zu -> %zu (AR %.2f)\n", r.hexes_before, r.hexes_after,
              r.components_before, r.components_after, r.ar);
  std::printf("scaled Jacobian min/mean %.3f/%.3f -> %.3f/%.3f, inverted %zu, hausdorff ratio %.4f\n",
              r.sj_before.min, r.sj_before.mean, r.sj_after.min, r.sj_after.mean, r.sj_after.inverted,
              r.hausdorff_ratio);
  std::printf("singularity structure %s, components %s\n", r.singularity_preserved ? "kept" : "CHANGED",
              r.components_confirmed ? "confirmed" : "NOT confirmed");
  const bool ok = r.components_before == 95 && r.components_after == 57 && r.candidates_removed == 2 &&
                  r.steps[0].width == 2 && r.steps[1].width == 2 && r.singularity_preserved &&
                  r.components_confirmed && r.sj_after.inverted == 0 && r.hausdorff_ratio <= 0.01;
  std::printf("%s\n", ok ? "ok" : "FAILED");
  return ok ? 0 : 1;
}
