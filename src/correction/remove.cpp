#include "hexcmap/correction/remove.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/hex_rings.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap {
namespace {

/// The re-parameterized mesh of `blocks` on `mesh` and its features
/// (derived from `features`, those of `mesh`), or the reason it fails.
template <class Blocks>
std::string resample(const Hex_mesh& mesh, const Boundary_features& features, const Blocks& blocks,
                     std::size_t target, int min_edges, Reparam_result& out) {
  Reparam_options o;
  o.target_hexes = target;
  o.min_group_edges = min_edges;
  o.features = &features;
  Reparam_report r;
  try {
    out = reparameterize(mesh, blocks, o, r);
  } catch (const Block_structure_error& e) {
    return e.what();
  }
  if (r.folded_tets > 0) return std::to_string(r.folded_tets) + " parameter-space tets folded";
  return {};
}

/// Guarded smoothing (geometry/smooth.h) of the vertices inside the volume
/// and off the singular curves; the boundary and the curves stay.
void relax(Hex_mesh& mesh) {
  Boundary_features fixed;
  fixed.role.assign(mesh.points.size(), Vertex_role::interior);
  for (const auto& e : irregular_edges(mesh)) fixed.role[e[0]] = fixed.role[e[1]] = Vertex_role::corner;
  for (const auto& q : boundary_quads(mesh))
    for (const std::uint32_t v : q) fixed.role[v] = Vertex_role::corner;
  const Boundary_surface surface(mesh);
  const Feature_curves curves(mesh, fixed);
  smooth(mesh, surface, curves, fixed.role);
}

/// The input's boundary and feature curves, which the loop's meshes slide on.
struct Reference {
  Boundary_surface surface;
  Feature_curves curves;
  /// \pre `features` detected on `input`
  Reference(const Hex_mesh& input, const Boundary_features& features) : surface(input), curves(input, features) {}
};

/// The vertex rings around inverted hexes that untangle_inverted frees:
/// fewer leave the boundary too little room on curved parts of the surface;
/// more spread the untangling's distortion into the hexes around.
constexpr int untangle_rings = 3;

/// Untangles the hexes left inverted, within untangle_rings vertex rings of them:
/// inner vertices move, boundary vertices slide on the input's surface (its
/// feature curves' vertices along them, corners and singular-curve
/// vertices stay), as the remesh geometry untangles; kept only when it
/// leaves fewer hexes inverted.  The roles are `features`' (the mesh's,
/// carried from the input), not detected on the staircase boundary, whose
/// kinks would read as corners and hold hexes folded.
void untangle_inverted(Hex_mesh& mesh, const Boundary_features& features, const Reference& reference) {
  const std::vector<double> sj = scaled_jacobians(mesh);
  std::vector<char> free(mesh.points.size(), 0);
  std::size_t inverted = 0;
  for (std::size_t h = 0; h < sj.size(); ++h)
    if (sj[h] <= 0) {
      ++inverted;
      for (const std::uint32_t v : mesh.hexes[h]) free[v] = 1;
    }
  if (inverted == 0) return;
  grow_by_hex_rings(mesh, free, untangle_rings);
  std::vector<Vertex_role> role = features.role;
  for (const auto& e : irregular_edges(mesh)) role[e[0]] = role[e[1]] = Vertex_role::corner;
  std::vector<char> fixed(mesh.points.size(), 0);
  for (std::size_t v = 0; v < fixed.size(); ++v) fixed[v] = !free[v] || role[v] == Vertex_role::corner;
  Untangle_options o;
  o.surface = &reference.surface;
  o.curves = &reference.curves;
  o.role = &role;
  o.sliding_weight = 1000;  // as remesh's untangling: the boundary held close to the input
  Hex_mesh untangled = mesh;
  untangle(untangled, fixed, o);
  if (summarize_quality(untangled).inverted < inverted) mesh = std::move(untangled);
}

}  // namespace

std::string correction_removal_options_problem(const Correction_removal_options& o) {
  if (!(std::isfinite(o.alpha) && o.alpha >= 0)) return "alpha must be a finite number >= 0";
  if (!(o.feature_angle >= 0 && o.feature_angle <= 180)) return "feature_angle must be in [0, 180] degrees";
  if (o.target_hexes > max_target_hexes) return "target_hexes must be at most " + std::to_string(max_target_hexes);
  if (o.correction.paths == 0) return "correction.paths must be at least 1";
  return {};
}

Correction_removal_report remove_by_correction(Hex_mesh& mesh, const Correction_removal_options& options) {
  if (const std::string problem = correction_removal_options_problem(options); !problem.empty())
    throw std::invalid_argument("remove_by_correction: " + problem);
  const auto start = std::chrono::steady_clock::now();
  Correction_removal_report report;
  const std::size_t target = options.target_hexes ? options.target_hexes : mesh.hexes.size();
  const Hex_mesh input = mesh;  // whose singular curves every mesh of the loop is put back on
  Boundary_features features = detect_features(input, options.feature_angle);  // the mesh's, carried through the loop
  const Reference reference(input, features);
  Base_complex_info info = analyze_base_complex(mesh);
  const std::string signature = info.singularity_signature;
  report.components_before = report.components_after = info.components;
  bool first = true;
  std::size_t refined_for = 0;  // the removal for which the mesh was refined
  std::optional<Hex_mesh> unrefined;  // the mesh before a refinement no removal has followed yet
  while (report.steps.size() < options.max_removals) {
    const Sheets_info sheets = analyze_sheets(mesh, options.alpha);
    if (first) report.candidates_at_start = sheets.candidates, first = false;
    const std::size_t removal = report.steps.size() + 1;
    bool kept = false, refine = false;
    for (const Sheet_row& row : sheets.sheets) {
      if (!row.candidate) continue;
      Correction_result c = correct_candidate(mesh, info.block_lattices, row.edge, options.correction);
      if (!c.report.problem.empty()) {
        refine = refine || c.report.needs_refining;
        report.skipped.push_back({removal, row.weight, c.report.problem});
        continue;
      }
      Reparam_result sampled;
      std::string problem = resample(mesh, features, Block_partition{c.block_of_hex, {}}, target, 1, sampled);
      Hex_mesh& next = sampled.mesh;
      Base_complex_info next_info;
      if (problem.empty()) {
        snap_singular_curves(next, input);
        relax(next);
        untangle_inverted(next, sampled.features, reference);
        next_info = analyze_base_complex(next);
        if (!next_info.valid) problem = "the re-parameterized mesh's base-complex is not valid: " + next_info.validity;
        else if (next_info.singularity_signature != signature) problem = "the re-parameterized mesh's singularity signature differs";
        else if (next_info.blocks != c.report.blocks_after)
          problem = "the re-parameterized mesh has " + std::to_string(next_info.blocks) + " blocks, B' " +
                    std::to_string(c.report.blocks_after);
        else if (next_info.components >= info.components) problem = "the components did not decrease";
      }
      const Quality_summary q = problem.empty() ? summarize_quality(next) : Quality_summary{};
      if (problem.empty() && q.inverted > 0)
        problem = "the re-parameterized mesh has " + std::to_string(q.inverted) + " hexes inverted after the local untangling";
      if (!problem.empty()) {
        report.skipped.push_back({removal, row.weight, problem});
        continue;
      }
      mesh = std::move(next);
      features = std::move(sampled.features);
      info = std::move(next_info);
      report.steps.push_back({removal, info.components, mesh.hexes.size(), row.weight, refined_for == removal,
                              q.min, std::move(c.report)});
      if (options.keep_meshes) report.meshes.push_back(mesh), report.features.push_back(features);
      report.components_after = info.components;
      unrefined.reset();
      if (options.progress) options.progress(report.steps.back());
      kept = true;
      break;
    }
    if (kept) continue;
    if (refine && refined_for != removal) {
      // Fig. 13: two hex edges at least on every B-edge, then try again.
      refined_for = removal;
      Reparam_result refined;
      if (resample(mesh, features, info.block_lattices, target, 2, refined).empty()) {
        snap_singular_curves(refined.mesh, input);
        if (!unrefined) unrefined = mesh;
        Base_complex_info refined_info = analyze_base_complex(refined.mesh);
        if (refined_info.valid && refined_info.singularity_signature == signature &&
            refined_info.components == info.components) {
          mesh = std::move(refined.mesh);
          features = std::move(refined.features);
          info = std::move(refined_info);
          ++report.refinements;
          continue;
        }
      }
    }
    report.stopped = sheets.candidates ? "no candidate could be corrected" : "no candidate left";
    break;
  }
  if (report.stopped.empty()) report.stopped = "the limit of removals was reached";
  if (unrefined) mesh = std::move(*unrefined);  // a refinement serves a removal only
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace hexcmap
