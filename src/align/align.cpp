#include "hexcmap/align/align.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <cmath>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/collapse/refine.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Vertices added by sheet splits after the removals: the ends of the edge
/// each one split, by vertex id from `first`.
struct Split_vertices {
  std::size_t first = 0;
  std::vector<std::array<std::uint32_t, 2>> parents;
};

/// Roles of the output's vertices: that of the input vertex each descends
/// from, corrected by the output's own boundary (a role never puts an
/// interior vertex on the surface or the reverse).  A split vertex on the
/// boundary is on a feature curve when both its parents are and it lies
/// near the curves (within a fifth of its edge), else on the surface.
std::vector<Vertex_role> output_roles(const Hex_mesh& out, const std::vector<std::uint32_t>& origin,
                                      const Boundary_features& features, const Split_vertices& split,
                                      const Feature_curves& curves) {
  std::vector<char> on_boundary(out.points.size(), 0);
  for (const auto& q : boundary_quads(out))
    for (const auto v : q) on_boundary[v] = 1;
  std::vector<Vertex_role> role(out.points.size());
  const auto on_curve = [&](std::uint32_t v) { return role[v] == Vertex_role::curve || role[v] == Vertex_role::corner; };
  for (std::size_t v = 0; v < role.size(); ++v) {
    if (v < split.first) {
      role[v] = features.role[origin[v]];
    } else {
      const auto [a, b] = split.parents[v - split.first];
      const Point3 &p = out.points[v], &pa = out.points[a], &pb = out.points[b];
      role[v] = Vertex_role::surface;
      if (on_curve(a) && on_curve(b) && !curves.empty()) {
        const Point3 c = curves.closest_point(p);
        const auto d2 = [](const Point3& x, const Point3& y) {
          return (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) + (x[2] - y[2]) * (x[2] - y[2]);
        };
        if (d2(c, p) <= 0.04 * d2(pa, pb)) role[v] = Vertex_role::curve;
      }
    }
    if (!on_boundary[v]) role[v] = Vertex_role::interior;
    else if (role[v] == Vertex_role::interior) role[v] = Vertex_role::surface;
  }
  return role;
}

/// Per input vertex, the mean length of its edges.
std::vector<double> input_edge_lengths(const Hex_mesh& input) {
  std::vector<double> length(input.points.size(), 0.0), count(input.points.size(), 0.0);
  for (const auto& hv : input.hexes)
    for (const auto& e : hex_edges) {
      const Point3 &a = input.points[hv[e[0]]], &b = input.points[hv[e[1]]];
      const double l = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
      for (const auto v : {hv[e[0]], hv[e[1]]}) length[v] += l, count[v] += 1;
    }
  for (std::size_t v = 0; v < length.size(); ++v)
    if (count[v] > 0) length[v] /= count[v];
  return length;
}

/// The length each output hex is measured by while untangling: the mean
/// input edge length at the input vertices its corners descend from, so
/// that hexes a collapse stretched are pulled back to the input's sizes.
std::vector<double> reference_scales(const std::vector<double>& input_lengths, const Hex_mesh& out,
                                     const std::vector<std::uint32_t>& origin) {
  std::vector<double> scale;
  scale.reserve(out.hexes.size());
  for (const auto& hv : out.hexes) {
    double s = 0;
    for (const auto v : hv) s += input_lengths[origin[v]] / 8;
    scale.push_back(s);
  }
  return scale;
}

/// Step 2b of align(): while the map has fewer hexes than `target`, split
/// the hex sheet whose parallel edges are the most stretched against the
/// input's edge lengths there (mean ratio, at least `min_stretch`), without
/// going past 1.15 target.  Returns the split vertices.
Split_vertices refine_to_target(Hex_map& h, const std::vector<double>& input_lengths, std::size_t target,
                                double min_stretch, std::size_t& splits) {
  Split_vertices split;
  split.first = h.number_of_vertices();
  std::set<std::pair<std::uint32_t, std::uint32_t>> failed;  // a sheet by an edge's ends
  const Refine_invariants invariants = refine_invariants(h);
  while (h.number_of_hexes() < target) {
    const Vertex_tags tags = vertex_tags(h);
    const Hex_mesh arrays = export_hex_mesh(h);
    std::vector<Sheet> sheets = extract_sheets(h);
    const Sheet* best = nullptr;
    double best_stretch = min_stretch;
    std::pair<std::uint32_t, std::uint32_t> best_key;
    for (const Sheet& sheet : sheets) {
      if (!refine_refusal(sheet).empty() || h.number_of_hexes() + sheet.hexes.size() > target + target * 15 / 100) continue;
      const std::uint32_t a0 = vertex_id(h.lcc, sheet.edges.front()), b0 = vertex_id(h.lcc, h.lcc.beta(sheet.edges.front(), 1));
      const auto key = std::minmax(a0, b0);
      if (failed.count(key)) continue;
      double stretch = 0;
      for (const Dart e : sheet.edges) {
        const std::uint32_t a = vertex_id(h.lcc, e), b = vertex_id(h.lcc, h.lcc.beta(e, 1));
        const Point3 &pa = arrays.points[a], &pb = arrays.points[b];
        const double l = std::sqrt((pa[0] - pb[0]) * (pa[0] - pb[0]) + (pa[1] - pb[1]) * (pa[1] - pb[1]) +
                                   (pa[2] - pb[2]) * (pa[2] - pb[2]));
        stretch += l / (0.5 * (input_lengths[tags.origin[a]] + input_lengths[tags.origin[b]]));
      }
      stretch /= static_cast<double>(sheet.edges.size());
      if (stretch > best_stretch) best = &sheet, best_stretch = stretch, best_key = key;
    }
    if (!best) break;
    const Refine_report r = refine_sheet(h, *best, &invariants);
    if (!r.done) {
      failed.insert(best_key);
      continue;
    }
    ++splits;
    split.parents.insert(split.parents.end(), r.midpoints.begin(), r.midpoints.end());
  }
  return split;
}

/// How a geometry result compares with the targets: fewer inverted hexes
/// first, then fewer targets missed, then the smaller Hausdorff ratio.
struct Geometry_score {
  std::size_t inverted = 0;
  int misses = 0;
  double hausdorff = 0;
  bool better_than(const Geometry_score& o) const {
    if (inverted != o.inverted) return inverted < o.inverted;
    if (misses != o.misses) return misses < o.misses;
    return hausdorff < o.hausdorff;
  }
};

Geometry_score score(const Hex_mesh& out, const Hex_mesh& input, const Align_options& o) {
  const Quality_summary q = summarize_quality(out);
  Geometry_score g{q.inverted, 0, hausdorff_ratio(out, input)};
  g.misses = (g.hausdorff > o.hausdorff_target) + (q.min < o.sj_min_target) + (q.mean < o.sj_mean_target);
  return g;
}

/// Step 3 of align(): boundary and features back on the input; untangle
/// with the boundary sliding on it, without the coverage term and, if that
/// leaves inverted hexes or misses `hausdorff_target`, with it too (keeping
/// the better result by Geometry_score); guarded smoothing; while hexes are still inverted,
/// untangle again with the boundary held, then sliding, smoothing after each.
void restore_geometry(const Hex_mesh& input, const Boundary_features& features, const std::vector<std::uint32_t>& origin,
                      const Split_vertices& split, const std::vector<double>& input_lengths, const Align_options& o,
                      Hex_mesh& out, Align_report& report) {
  const Boundary_surface surface(input);
  const Feature_curves curves(input, features);
  std::vector<Vertex_role> role = output_roles(out, origin, features, split, curves);
  for (std::size_t v = 0; v < role.size(); ++v) {
    if (role[v] == Vertex_role::curve && curves.empty()) role[v] = Vertex_role::surface;
    if (role[v] == Vertex_role::corner) out.points[v] = input.points[origin[v]];
    if (role[v] == Vertex_role::curve) out.points[v] = curves.closest_point(out.points[v]);
    if (role[v] == Vertex_role::surface) out.points[v] = surface.closest_point(out.points[v]);
  }
  Untangle_options sliding;
  sliding.surface = &surface;
  sliding.curves = &curves;
  sliding.role = &role;
  sliding.sliding_weight = 1000;
  sliding.hex_scale = reference_scales(input_lengths, out, origin);
  const std::vector<char> none(role.size(), 0);
  std::vector<char> boundary(role.size(), 0);
  for (std::size_t v = 0; v < role.size(); ++v) boundary[v] = role[v] != Vertex_role::interior;

  struct Trial {
    Hex_mesh mesh;
    Geometry_score score;
    std::size_t untangled = 0;
  };
  std::vector<Trial> trials;
  for (const double coverage : {0.0, 3.0}) {
    if (!trials.empty() && trials[0].score.inverted == 0 && trials[0].score.hausdorff <= o.hausdorff_target) break;
    Trial t{out, {}, 0};
    sliding.coverage_weight = coverage;
    const Untangle_report u = untangle(t.mesh, none, sliding);
    t.untangled = u.inverted_corners_before - std::min(u.inverted_corners_before, u.inverted_corners_after);
    std::size_t inverted = smooth(t.mesh, surface, curves, role).after.inverted;
    sliding.coverage_weight = 0;
    for (int round = 0; round < 2 && inverted > 0; ++round) {
      untangle(t.mesh, round == 0 ? boundary : none, sliding);
      inverted = smooth(t.mesh, surface, curves, role).after.inverted;
    }
    t.score = score(t.mesh, input, o);
    trials.push_back(std::move(t));
  }
  const Trial& best = trials.size() > 1 && trials[1].score.better_than(trials[0].score) ? trials[1] : trials[0];
  out = best.mesh;
  report.inverted_corners_untangled = best.untangled;
}

}  // namespace

Align_report align(const Hex_mesh& input, Hex_mesh& output, const Align_options& o) {
  const auto t0 = Clock::now();
  const auto stage = [&](const char* s) {
    if (o.stage) o.stage(s);
  };
  Align_report r;
  r.hexes_before = input.hexes.size();
  r.sj_before = summarize_quality(input);

  stage("features");
  const Boundary_features features = detect_features(input, o.feature_angle);
  r.feature_corners = features.corners;
  r.feature_curve_vertices = features.curve_vertices;
  Hex_map h;
  Hex_mesh arrays = input;  // the builder may re-orient a wholly mirrored mesh
  build_hex_map(arrays, h);
  const std::string input_signature = signature(extract_singularity(h), false);
  for (std::uint32_t v = 0; v < h.vertices.size(); ++v) {
    std::uint32_t& flags = h.lcc.info_of_attribute<0>(h.vertices[v]).flags;
    if (features.role[v] == Vertex_role::corner) flags |= feature_corner;
    if (features.role[v] == Vertex_role::curve) flags |= on_feature_curve;
  }

  stage("removals");
  const auto t1 = Clock::now();
  const Removal_progress progress = [&](const Removal_step& s, std::size_t n) {
    if (o.progress) o.progress({n, s.width, s.hexes_after, s.components_after, s.weight});
  };
  Removal_trace trace;
  if (o.search) {
    Search_options so;
    so.max_removals = o.max_removals;
    so.alpha = o.alpha;
    so.beam_width = o.beam_width;
    so.max_collapses = o.max_collapses;
    so.progress = progress;
    trace = search_removals(h, so);
  } else {
    trace = remove_candidates(h, o.max_removals, o.alpha, progress);
  }
  r.seconds_removals = since(t1);
  r.candidates_at_start = trace.candidates_at_start;
  r.candidates_removed = trace.steps.size();
  r.components_before = trace.components_before;
  r.components_after = trace.components_after;
  r.stopped = trace.stopped;
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    const Removal_step& s = trace.steps[i];
    r.steps.push_back({i + 1, s.width, s.hexes_after, s.components_after, s.weight});
  }

  r.hexes_after_removals = h.number_of_hexes();
  output = export_hex_mesh(h);
  if (o.optimize && !trace.steps.empty()) {
    stage("geometry");
    const auto t2 = Clock::now();
    const std::vector<double> input_lengths = input_edge_lengths(input);
    restore_geometry(input, features, vertex_tags(h).origin, Split_vertices{h.number_of_vertices(), {}},
                     input_lengths, o, output, r);
    r.seconds_geometry = since(t2);
    // Step 2b only where the result is untangled but misses a target: the
    // removals left the surface too coarse.  Sheets are split in the
    // restored geometry, which step 3 then restores again; the better
    // result is kept.  (Where hexes stay inverted, splitting did not help
    // in any measured case and costs minutes.)
    const Geometry_score plain = score(output, input, o);
    if (o.refine && plain.inverted == 0 && plain.misses > 0) {
      stage("refinement");
      const auto t3 = Clock::now();
      for (std::size_t v = 0; v < h.vertices.size(); ++v) {
        const Point3& p = output.points[v];
        h.lcc.point_of_vertex_attribute(h.vertices[v]) = Map_point(p[0], p[1], p[2]);
      }
      std::size_t splits = 0;
      const std::size_t target = o.target_hexes ? o.target_hexes : input.hexes.size();
      const Split_vertices split = refine_to_target(h, input_lengths, target, o.min_stretch, splits);
      if (splits > 0) {
        Hex_mesh refined = export_hex_mesh(h);
        Align_report rr = r;
        restore_geometry(input, features, vertex_tags(h).origin, split, input_lengths, o, refined, rr);
        if (score(refined, input, o).better_than(plain)) {
          output = std::move(refined);
          r.inverted_corners_untangled = rr.inverted_corners_untangled;
          r.sheets_split = splits;
        }
      }
      r.seconds_refinement = since(t3);
    }
  }

  stage("checks");
  Hex_map check;
  build_hex_map(output, check);  // throws if the arrays are no hex mesh
  const Singularity_structure s = extract_singularity(check);
  r.singularity_preserved = signature(s, false) == input_signature;
  Base_complex bc;
  extract_base_complex(check, s, bc);
  r.components_confirmed = bc.error.empty() && bc.components == r.components_after;
  r.hexes_after = output.hexes.size();
  r.sj_after = summarize_quality(output);
  r.hausdorff_ratio = hausdorff_ratio(output, input);
  r.ar = r.components_before ? static_cast<double>(r.components_before - r.components_after) /
                                   static_cast<double>(r.components_before)
                             : 0.0;
  r.seconds = since(t0);
  return r;
}

}  // namespace hexcmap
