#include "hexcmap/reparam/remesh.h"

#include <chrono>

#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/report/base_complex_info.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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

/// Boundary onto the input, untangling where needed, smoothing and polish.
void finish_geometry(const Hex_mesh& input, const Boundary_features& features, std::vector<Vertex_role> role,
                     Hex_mesh& out) {
  const Boundary_surface surface(input);
  const Feature_curves curves(input, features);
  if (curves.empty())
    for (Vertex_role& r : role)
      if (r == Vertex_role::curve) r = Vertex_role::surface;
  for (std::size_t v = 0; v < role.size(); ++v) {
    if (role[v] == Vertex_role::curve) out.points[v] = curves.closest_point(out.points[v]);
    if (role[v] == Vertex_role::surface) out.points[v] = surface.closest_point(out.points[v]);
  }
  if (summarize_quality(out).inverted > 0) {
    Untangle_options sliding;
    sliding.surface = &surface;
    sliding.curves = &curves;
    sliding.role = &role;
    sliding.sliding_weight = 1000;
    std::vector<char> fixed(role.size(), 0);
    for (std::size_t v = 0; v < role.size(); ++v) fixed[v] = role[v] == Vertex_role::corner;
    Hex_mesh untangled = out;
    untangle(untangled, fixed, sliding);
    if (no_worse(summarize_quality(untangled), summarize_quality(out))) out = std::move(untangled);
  }
  smooth(out, surface, curves, role);
  Hex_mesh polished = out;
  polish(polished, surface, curves, role);
  if (no_worse(summarize_quality(polished), summarize_quality(out))) out = std::move(polished);
}

}  // namespace

Remesh_report remesh(Hex_mesh& input, Hex_mesh& output, const Remesh_options& o) {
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
  const Boundary_features features = detect_features(input, o.feature_angle);
  Reparam_options ro;
  ro.target_hexes = o.target_hexes;
  ro.features = &features;
  Reparam_result result = reparameterize(input, before.block_lattices, ro, r.reparam);
  output = std::move(result.mesh);
  r.sj_sampled = summarize_quality(output);

  const auto tg = Clock::now();
  if (o.optimize) {
    stage("geometry");
    finish_geometry(input, features, std::move(result.role), output);
  }
  r.seconds_geometry = seconds_since(tg);
  r.sj_after = summarize_quality(output);
  r.hexes_after = output.hexes.size();
  r.hausdorff_ratio = hausdorff_ratio(output, Boundary_surface(input));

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
