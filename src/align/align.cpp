// align(): the paper's pipeline composed from its stages (align.h): the
// features, the removal by correction (align_correction.cpp) or by collapse
// (align_collapse.cpp) with the geometry after it, and the checks.
#include "hexcmap/align/align.h"

#include "align_stages.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {

Align_report align(const Hex_mesh& input, Hex_mesh& output, const Align_options& o) {
  if (const std::string problem = align_options_problem(o); !problem.empty())
    throw std::invalid_argument("align: " + problem);
  const auto t0 = std::chrono::steady_clock::now();
  const auto stage = [&o](const char* s) {
    if (o.stage) o.stage(s);
  };
  Align_report r;
  r.hexes_before = input.hexes.size();
  Hex_map h;
  Hex_mesh arrays = input;  // the builder may re-orient a wholly mirrored mesh
  r.warnings = build_hex_map(arrays, h).warnings;
  r.sj_before = summarize_quality(arrays);

  stage("features");
  const Boundary_features features = detect_features(arrays, o.feature_angle);
  r.feature_corners = features.corners;
  r.feature_curve_vertices = features.curve_vertices;
  const std::string input_signature = signature(extract_singularity(h), false);
  for (std::uint32_t v = 0; v < h.vertices.size(); ++v) {
    std::uint32_t& flags = h.lcc.info_of_attribute<0>(h.vertices[v]).flags;
    if (features.role[v] == Vertex_role::corner) flags |= feature_corner;
    if (features.role[v] == Vertex_role::curve) flags |= on_feature_curve;
  }
  r.removal = o.removal != Align_removal::automatic ? o.removal
              : uses_collapse_steps(o)               ? Align_removal::collapse
                                                     : Align_removal::correction;
  if (r.removal == Align_removal::correction) {
    align_by_correction(arrays, o, r, output);
    if (o.removal == Align_removal::automatic && r.candidates_removed == 0 && r.candidates_at_start > 0) {
      Align_report fallback;  // what the removals have not touched yet, and what the correction tried
      fallback.hexes_before = r.hexes_before;
      fallback.warnings = std::move(r.warnings);
      fallback.sj_before = r.sj_before;
      fallback.feature_corners = r.feature_corners;
      fallback.feature_curve_vertices = r.feature_curve_vertices;
      fallback.warnings.push_back("the correction removed no candidate (" + r.stopped + "): the collapse removal ran");
      fallback.correction = std::move(r.correction);
      r = std::move(fallback);
      r.removal = Align_removal::collapse;
    }
  }
  if (r.removal == Align_removal::collapse) align_by_collapse(h, input, arrays, features, o, r, output);

  stage("checks");
  Hex_map check;
  try {
    build_hex_map(output, check);
  } catch (const Build_error& e) {  // the input built: arrays that do not are ours
    throw Internal_error(std::string("align: the output does not build: ") + e.what());
  }
  const Singularity_structure s = extract_singularity(check);
  r.singularity_preserved = signature(s, false) == input_signature;
  Base_complex bc;
  extract_base_complex(check, s, bc);
  r.components_confirmed = bc.error.empty() && bc.components == r.components_after;
  r.hexes_after = output.hexes.size();
  r.ar = r.components_before ? static_cast<double>(r.components_before - r.components_after) /
                                   static_cast<double>(r.components_before)
                             : 0.0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

bool uses_collapse_steps(const Align_options& o) {
  return o.search || o.geometry == Align_geometry::collapse || !o.refine || !o.polish;
}

std::string align_options_problem(const Align_options& o) {
  const auto finite_at_least = [](double v, double low) { return std::isfinite(v) && v >= low; };
  if (!finite_at_least(o.alpha, 0)) return "alpha must be a finite number >= 0";
  if (!(o.feature_angle >= 0 && o.feature_angle <= 180)) return "feature_angle must be in [0, 180] degrees";
  if (o.beam_width < 1) return "beam_width must be at least 1";
  if (o.max_collapses < 1) return "max_collapses must be at least 1";
  if (!finite_at_least(o.hausdorff_target, 0) || !finite_at_least(o.sj_min_target, -1) || !(o.sj_min_target <= 1) ||
      !finite_at_least(o.sj_mean_target, -1) || !(o.sj_mean_target <= 1))
    return "the geometry targets must be finite (hausdorff >= 0, scaled Jacobians in [-1, 1])";
  if (!o.search && (o.beam_width != 1 || o.max_collapses != Align_options{}.max_collapses))
    return "beam_width and max_collapses apply to the search order only";
  if (o.target_hexes > max_target_hexes) return "target_hexes must be at most " + std::to_string(max_target_hexes);
  if (o.target_hexes != 0 && !o.optimize) return "target_hexes applies only with optimize (the geometry stages)";
  if (o.target_hexes != 0 && !o.refine && o.geometry == Align_geometry::collapse)
    return "target_hexes applies only with refine or the re-parameterization";
  if (o.removal == Align_removal::correction) {
    if (o.search) return "the search order applies to the collapse removal only";
    if (o.geometry == Align_geometry::collapse) return "the collapse geometry applies to the collapse removal only";
  } else if (o.removal == Align_removal::collapse && o.seed != 0) {
    return "seed applies to the correction removal only";
  }
  return {};
}

}  // namespace hexcmap
