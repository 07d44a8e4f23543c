#include "hexcmap/reparam/remesh.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/core/stopwatch.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/shape.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/optimize/domains.h"
#include "hexcmap/report/base_complex_info.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;

Structure_counts counts_of(const Base_complex_info& b) {
  return {b.nodes, b.edges, b.faces, b.components, b.blocks, b.singularity_signature};
}

std::string describe(const Structure_counts& c) {
  return std::to_string(c.nodes) + " nodes, " + std::to_string(c.edges) + " B-edges, " + std::to_string(c.faces) +
         " B-faces, " + std::to_string(c.components) + " components, " + std::to_string(c.blocks) + " blocks";
}

/// Fewer inverted hexes, then a higher minimum: whether `a` is no worse than `b`.
bool no_worse(const Quality_summary& a, const Quality_summary& b) {
  return a.inverted < b.inverted || (a.inverted == b.inverted && a.min >= b.min);
}

/// A finished geometry, compared by fewer inverted hexes, then meeting the
/// Hausdorff target, then (both meeting it) the higher scaled Jacobian
/// minimum or (both missing it) the smaller Hausdorff ratio.
struct Trial {
  Hex_mesh mesh;
  Quality_summary quality;
  double hausdorff = 0;
  bool better_than(const Trial& o, double target) const {
    if (quality.inverted != o.quality.inverted) return quality.inverted < o.quality.inverted;
    if ((hausdorff <= target) != (o.hausdorff <= target)) return hausdorff <= target;
    return hausdorff <= target ? quality.min > o.quality.min : hausdorff < o.hausdorff;
  }
};

/// Two trials from the sampled mesh `out`, the better kept: (a) as sampled;
/// (b) its boundary projected onto the reference (feature-curve points onto
/// its feature edges, surface points onto its boundary; corners stay) and,
/// where that inverts hexes, untangled with the boundary sliding.  Each is
/// smoothed (guarded) and polished, a stage kept only when it leaves the
/// mesh no worse (no_worse).  The sampled boundary lies on the boundary
/// quads of the mesh sampled from: (a) suffices when that is the reference.
/// Then the shape optimization (geometry/shape.h) of the better, when it
/// has no inverted hex, kept when its Hausdorff ratio stays within the
/// target or the ratio before, whichever is larger (it never lowers the
/// minimum).  Where the result misses the Hausdorff target, coverage repair
/// (cover_reference) on a copy, kept when it lowers the ratio and inverts
/// nothing.
void finish_geometry(const Boundary_surface& surface, const Feature_curves& curves, std::vector<Vertex_role> role,
                     double hausdorff_target, Hex_mesh& out, Remesh_report& report) {
  if (curves.empty())
    for (Vertex_role& r : role)
      if (r == Vertex_role::curve) r = Vertex_role::surface;
  const auto improve = [&](Hex_mesh& m) {
    const auto keep_if_no_worse = [&](Hex_mesh& trial) {
      if (no_worse(summarize_quality(trial), summarize_quality(m))) m = std::move(trial);
    };
    Hex_mesh smoothed = m;
    smooth(smoothed, surface, curves, role);
    keep_if_no_worse(smoothed);
    if (summarize_quality(m).inverted > 0) {
      Untangle_options sliding;
      sliding.sliding_weight = 1000;
      Hex_mesh untangled = m;
      untangle_sliding(untangled, surface, curves, role, sliding);
      smooth(untangled, surface, curves, role);
      keep_if_no_worse(untangled);
    }
    Hex_mesh polished = m;
    polish(polished, surface, curves, role);
    keep_if_no_worse(polished);
  };
  const auto finish = [&](Hex_mesh m) {
    improve(m);
    Trial t{std::move(m), {}, 0};
    t.quality = summarize_quality(t.mesh);
    t.hausdorff = hausdorff_ratio(t.mesh, surface);
    return t;
  };
  Trial best = finish(out);
  if (best.hausdorff > 1e-9) {
    Hex_mesh projected = out;
    for (std::size_t v = 0; v < role.size(); ++v) {
      if (role[v] == Vertex_role::curve) projected.points[v] = curves.closest_point(projected.points[v]);
      if (role[v] == Vertex_role::surface) projected.points[v] = surface.closest_point(projected.points[v]);
    }
    Trial t = finish(std::move(projected));
    if (t.better_than(best, hausdorff_target)) best = std::move(t);
  }
  if (best.quality.inverted == 0) {
    Trial t{best.mesh, {}, 0};
    report.shape = optimize_shape(t.mesh, surface, curves, role);
    t.quality = report.shape.after;
    t.hausdorff = hausdorff_ratio(t.mesh, surface);
    report.shape_kept = t.hausdorff <= std::max(hausdorff_target, best.hausdorff);
    if (report.shape_kept) best = std::move(t);
  }
  if (best.hausdorff > hausdorff_target) {  // the coverage repair of geometry/smooth.h
    Trial t{best.mesh, {}, 0};
    if (cover_reference(t.mesh, surface, role, hausdorff_target * surface.diagonal(), 0.25) > 0) {
      t.quality = summarize_quality(t.mesh);
      t.hausdorff = hausdorff_ratio(t.mesh, surface);
      if (t.quality.inverted <= best.quality.inverted && t.hausdorff < best.hausdorff) best = std::move(t);
    }
  }
  out = std::move(best.mesh);
}

}  // namespace

std::string remesh_options_problem(const Remesh_options& o) {
  if (o.target_hexes > max_target_hexes)
    return "target_hexes must be at most " + std::to_string(max_target_hexes);
  if (!(o.feature_angle >= 0 && o.feature_angle <= 180)) return "feature_angle must be in [0, 180] degrees";
  if (!(std::isfinite(o.hausdorff_target) && o.hausdorff_target >= 0))
    return "hausdorff_target must be a finite number >= 0";
  return {};
}

Remesh_report remesh(Hex_mesh& input, Hex_mesh& output, const Remesh_options& o) {
  if (const std::string problem = remesh_options_problem(o); !problem.empty())
    throw std::invalid_argument("remesh: " + problem);
  const auto t0 = Clock::now();
  const auto stage = [&](const std::string& s) {
    if (o.stage) o.stage(s);
  };
  Remesh_report r;
  stage("base-complex");
  const Base_complex_info before = analyze_base_complex(input);
  if (!before.valid) throw Internal_error("base-complex of the input: " + before.validity);
  r.warnings = before.warnings;
  r.structure_before = counts_of(before);
  r.hexes_before = input.hexes.size();
  r.sj_before = summarize_quality(input);

  stage("re-parameterization");
  const Boundary_features detected = o.features ? Boundary_features{} : detect_features(input, o.feature_angle);
  const Boundary_features& features = o.features ? *o.features : detected;
  Reparam_options ro;
  ro.target_hexes = o.target_hexes;
  ro.features = &features;
  Reparam_result result = reparameterize(input, before.block_lattices, ro, r.reparam);
  output = std::move(result.mesh);
  r.sj_sampled = summarize_quality(output);

  const auto tg = Clock::now();
  const Hex_mesh& reference = o.reference ? *o.reference : input;
  const Boundary_surface surface(reference);
  if (o.optimize) {
    stage("geometry");
    const Feature_curves curves(reference, o.reference ? detect_features(reference, o.feature_angle) : features);
    finish_geometry(surface, curves, std::move(result.features.role), o.hausdorff_target, output, r);
    stage("structure optimization");
    r.domains = optimize_domains(output, result.blocks);
  }
  r.seconds_geometry = seconds_since(tg);
  r.sj_after = summarize_quality(output);
  r.hexes_after = output.hexes.size();
  r.hausdorff_ratio = hausdorff_ratio(output, surface);

  stage("checks");
  const auto tc = Clock::now();
  try {
    Hex_mesh copy = output;
    const Base_complex_info after = analyze_base_complex(copy);
    r.structure_after = counts_of(after);
    if (!after.valid)
      r.problem = "the output's base-complex fails " + after.validity;
    else if (r.structure_after.signature != r.structure_before.signature)
      r.problem = "the output's singularity signature differs from the input's";
    else if (!(r.structure_after == r.structure_before))
      r.problem = "the output's base-complex has " + describe(r.structure_after) + ", the input's " +
                  describe(r.structure_before);
  } catch (const Build_error& e) {
    r.problem = std::string("the output does not build: ") + e.what();
  }
  r.seconds_checks = seconds_since(tc);
  r.seconds = seconds_since(t0);
  return r;
}

}  // namespace hexcmap
