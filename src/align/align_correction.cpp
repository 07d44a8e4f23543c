// align's removal by correction (Align_removal::correction): the paper's
// loop with §4.4's correction as its removal, then the geometry.
#include "align_stages.h"

#include <chrono>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/reparam/remesh.h"

namespace hexcmap {

void align_by_correction(const Hex_mesh& arrays, const Align_options& o, Align_report& r, Hex_mesh& output) {
  const auto t0 = std::chrono::steady_clock::now();
  if (o.stage) o.stage("removals (correction)");
  Correction_removal_options co;
  co.max_removals = o.max_removals;
  co.alpha = o.alpha;
  co.feature_angle = o.feature_angle;
  co.target_hexes = o.target_hexes;
  co.correction.seed = o.seed;
  if (o.progress)
    co.progress = [&](const Correction_step& s) {
      o.progress({s.removal, s.correction.width, s.hexes_after, s.components_after, s.weight});
    };
  co.keep_meshes = o.optimize;
  Hex_mesh mesh = arrays;
  r.correction = remove_by_correction(mesh, co);
  Correction_removal_report& c = r.correction;
  r.candidates_at_start = c.candidates_at_start;
  r.components_before = c.components_before;
  r.seconds_removals = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // The removals kept and their mesh; the quality is the caller's (the
  // remesh measured it already, the mesh as sampled is measured here).
  const auto take = [&](std::size_t removals, Hex_mesh m) {
    r.candidates_removed = removals;
    r.components_after = removals ? c.steps[removals - 1].components_after : c.components_before;
    r.steps.clear();
    for (std::size_t i = 0; i < removals; ++i) {
      const Correction_step& s = c.steps[i];
      r.steps.push_back({s.removal, s.correction.width, s.hexes_after, s.components_after, s.weight});
    }
    r.hexes_after_removals = m.hexes.size();
    output = std::move(m);
  };
  const auto measure = [&] {
    r.sj_after = summarize_quality(output);
    r.hausdorff_ratio = r.candidates_removed ? hausdorff_ratio(output, arrays) : 0.0;
  };
  r.stopped = c.stopped;
  if (!o.optimize || c.steps.empty()) {
    take(c.steps.size(), std::move(mesh));
    measure();
    return;
  }
  // The geometry: the mesh after the last removal remeshed against the
  // input, with its roles carried from the input's features (angle
  // detection misreads its staircase boundary); where that leaves hexes
  // inverted or misses the Hausdorff target, the mesh after one removal
  // fewer, and so on (the input itself last).
  const auto t1 = std::chrono::steady_clock::now();
  Remesh_options ro;
  ro.target_hexes = o.target_hexes ? o.target_hexes : arrays.hexes.size();
  ro.feature_angle = o.feature_angle;
  ro.reference = &arrays;
  ro.hausdorff_target = o.hausdorff_target;
  std::string backed_off;
  std::size_t removals = c.steps.size();
  for (; removals >= 1; --removals) {
    if (o.stage) o.stage("geometry after " + std::to_string(removals) + " removals (remesh against the input)");
    Hex_mesh sampled = std::move(c.meshes[removals - 1]), remeshed;
    ro.features = &c.features[removals - 1];
    const Remesh_report rr = remesh(sampled, remeshed, ro);
    std::string why = rr.problem;
    if (why.empty() && rr.sj_after.inverted > 0) why = std::to_string(rr.sj_after.inverted) + " hexes left inverted";
    if (why.empty() && rr.hausdorff_ratio > o.hausdorff_target)
      why = "Hausdorff ratio " + std::to_string(rr.hausdorff_ratio) + " above the target";
    if (why.empty()) {
      take(removals, std::move(remeshed));
      r.reparameterized = true;
      r.reparameterization = rr.reparam;
      r.structure_optimization = rr.domains;
      r.shape_optimization = rr.shape;
      r.shape_kept = rr.shape_kept;
      r.sj_after = rr.sj_after;
      r.hausdorff_ratio = rr.hausdorff_ratio;
      break;
    }
    if (backed_off.empty()) backed_off = why;
  }
  if (removals == 0) take(0, arrays), measure();
  if (removals < c.steps.size())
    r.stopped += "; backed off from " + std::to_string(c.steps.size()) + " to " + std::to_string(removals) +
                 " removals (after " + std::to_string(c.steps.size()) + ": " + backed_off + ")";
  c.meshes.clear();
  c.features.clear();
  r.seconds_geometry = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
}

}  // namespace hexcmap
