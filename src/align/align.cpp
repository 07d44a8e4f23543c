#include "hexcmap/align/align.h"

#include "align_stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/collapse/refine.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/hex_rings.h"
#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// x with 3 significant digits, for messages.
std::string short_number(double x) {
  std::ostringstream s;
  s << std::setprecision(3) << x;
  return s.str();
}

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
        if (squared_distance(curves.closest_point(p), p) <= 0.04 * squared_distance(pa, pb)) role[v] = Vertex_role::curve;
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
      const double l = distance(input.points[hv[e[0]]], input.points[hv[e[1]]]);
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
        const double reference = 0.5 * (input_lengths[tags.origin[a]] + input_lengths[tags.origin[b]]);
        stretch += distance(arrays.points[a], arrays.points[b]) / reference;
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

/// What the geometry step measures against, built once from the input.
struct Reference {
  const Hex_mesh& mesh;
  const Boundary_features& features;
  Boundary_surface surface;
  Feature_curves curves;
  std::vector<double> edge_lengths;  ///< per input vertex (input_edge_lengths)
  Reference(const Hex_mesh& m, const Boundary_features& f)
      : mesh(m), features(f), surface(m), curves(m, f), edge_lengths(input_edge_lengths(m)) {}
};

/// A geometry result against the targets; compared by fewer inverted hexes
/// first, then fewer targets missed, then the smaller Hausdorff ratio.
struct Geometry_score {
  Quality_summary quality;
  int misses = 0;
  double hausdorff = 0;
  bool better_than(const Geometry_score& o) const {
    if (quality.inverted != o.quality.inverted) return quality.inverted < o.quality.inverted;
    if (misses != o.misses) return misses < o.misses;
    return hausdorff < o.hausdorff;
  }
};

Geometry_score score(const Hex_mesh& out, const Reference& ref, const Align_options& o) {
  Geometry_score g{summarize_quality(out), 0, hausdorff_ratio(out, ref.surface)};
  g.misses = (g.hausdorff > o.hausdorff_target) + (g.quality.min < o.sj_min_target) + (g.quality.mean < o.sj_mean_target);
  return g;
}

/// The role each vertex of `out` moves by in step 3 (output_roles; curve
/// vertices slide on the surface when the input has no feature curve).
std::vector<Vertex_role> geometry_roles(const Reference& ref, const Hex_mesh& out,
                                        const std::vector<std::uint32_t>& origin, const Split_vertices& split) {
  std::vector<Vertex_role> role = output_roles(out, origin, ref.features, split, ref.curves);
  if (ref.curves.empty())
    for (Vertex_role& r : role)
      if (r == Vertex_role::curve) r = Vertex_role::surface;
  return role;
}

/// Step 3 of align(): boundary and features back on the input; untangle
/// with the boundary sliding on it, without the coverage term and, if that
/// leaves inverted hexes or misses `hausdorff_target`, with it too (keeping
/// the better result by Geometry_score); guarded smoothing; while hexes are
/// still inverted, untangle again with the boundary held, then sliding,
/// smoothing after each; where the result is untangled but still misses
/// `hausdorff_target`, coverage repair (cover_reference) on a copy, kept if
/// it scores better.  With `movable`, only its vertices move (the others
/// are held by every stage).  Returns the score of the result left in `out`.
Geometry_score restore_geometry(const Reference& ref, const std::vector<std::uint32_t>& origin,
                                const Split_vertices& split, const Align_options& o, Hex_mesh& out,
                                const std::vector<char>* movable = nullptr) {
  const Boundary_surface& surface = ref.surface;
  const Feature_curves& curves = ref.curves;
  const std::vector<Vertex_role> role = geometry_roles(ref, out, origin, split);
  // Outside `movable`, vertices stay: held by the untangler, corners to
  // smoothing and coverage repair.
  std::vector<char> outside(role.size(), 0);
  std::vector<Vertex_role> moving_role = role;
  if (movable)
    for (std::size_t v = 0; v < role.size(); ++v)
      if (!(*movable)[v]) outside[v] = 1, moving_role[v] = Vertex_role::corner;
  for (std::size_t v = 0; v < role.size(); ++v) {
    if (outside[v]) continue;
    if (role[v] == Vertex_role::corner) out.points[v] = ref.mesh.points[origin[v]];
    if (role[v] == Vertex_role::curve) out.points[v] = curves.closest_point(out.points[v]);
    if (role[v] == Vertex_role::surface) out.points[v] = surface.closest_point(out.points[v]);
  }
  Untangle_options sliding;
  sliding.surface = &surface;
  sliding.curves = &curves;
  sliding.role = &role;
  sliding.sliding_weight = 1000;
  sliding.hex_scale = reference_scales(ref.edge_lengths, out, origin);
  std::vector<char> boundary(role.size(), 0);
  for (std::size_t v = 0; v < role.size(); ++v) boundary[v] = role[v] != Vertex_role::interior || outside[v];

  struct Trial {
    Hex_mesh mesh;
    Geometry_score score;
  };
  std::vector<Trial> trials;
  for (const double coverage : {0.0, 3.0}) {
    if (!trials.empty() && trials[0].score.quality.inverted == 0 && trials[0].score.hausdorff <= o.hausdorff_target)
      break;
    Trial t{out, {}};
    sliding.coverage_weight = coverage;
    untangle(t.mesh, outside, sliding);
    std::size_t inverted = smooth(t.mesh, surface, curves, moving_role).after.inverted;
    sliding.coverage_weight = 0;
    for (int round = 0; round < 2 && inverted > 0; ++round) {
      untangle(t.mesh, round == 0 ? boundary : outside, sliding);
      inverted = smooth(t.mesh, surface, curves, moving_role).after.inverted;
    }
    t.score = score(t.mesh, ref, o);
    trials.push_back(std::move(t));
  }
  Trial& best = trials.size() > 1 && trials[1].score.better_than(trials[0].score) ? trials[1] : trials[0];
  if (best.score.quality.inverted == 0 && best.score.hausdorff > o.hausdorff_target) {
    Trial repaired{best.mesh, {}};
    if (cover_reference(repaired.mesh, surface, moving_role, o.hausdorff_target * surface.diagonal(), o.sj_min_target) > 0) {
      repaired.score = score(repaired.mesh, ref, o);
      if (repaired.score.better_than(best.score)) best = std::move(repaired);
    }
  }
  out = std::move(best.mesh);
  return best.score;
}

/// Whether step 3d runs.
bool reparameterize_after(const Align_options& o) {
  return o.optimize && o.geometry == Align_geometry::reparameterization;
}

/// Tells Align_options::stage, when set, that stage `s` starts.
void stage(const Align_options& o, const std::string& s) {
  if (o.stage) o.stage(s);
}

/// Step 3c: the polish (geometry/smooth.h) of `out`, the result of step 3
/// scored `score`, on a copy; kept (and `score` updated) when it leaves no
/// hex inverted, misses no target `out` met, and leaves the Hausdorff ratio
/// within the larger of `out`'s and hausdorff_target.
bool polish_result(const Reference& ref, const std::vector<std::uint32_t>& origin, const Split_vertices& split,
                   const Align_options& o, Hex_mesh& out, Geometry_score& score) {
  Hex_mesh polished = out;
  if (polish(polished, ref.surface, ref.curves, geometry_roles(ref, out, origin, split)).moves == 0) return false;
  const Geometry_score g = ::hexcmap::score(polished, ref, o);
  const bool kept = g.quality.inverted == 0 && g.misses <= score.misses && g.quality.min > score.quality.min &&
                    g.hausdorff <= std::max(score.hausdorff, o.hausdorff_target);
  stage(o, "polish: scaled Jacobian min " + short_number(score.quality.min) + " -> " + short_number(g.quality.min) +
               ", Hausdorff " + short_number(score.hausdorff) + " -> " + short_number(g.hausdorff) +
               (kept ? ": kept" : ": not kept"));
  if (!kept) return false;
  out = std::move(polished);
  score = g;
  return true;
}

/// Moves the map's vertices to `mesh.points` (same vertex ids).
void set_points(Hex_map& h, const Hex_mesh& mesh) {
  for (std::size_t v = 0; v < h.vertices.size(); ++v) {
    const Point3& p = mesh.points[v];
    h.lcc.point_of_vertex_attribute(h.vertices[v]) = Map_point(p[0], p[1], p[2]);
  }
}

/// The vertices of `now` within `rings` rings of hexes of a hex that is not
/// a hex of `before` (its 8 points, as a set, are not those of one): the
/// region a removal changed, and around it.  Hexes are compared by a hash
/// of their sorted points; a collision could only leave a changed hex out.
std::vector<char> changed_region(const Hex_mesh& before, const Hex_mesh& now, int rings) {
  const auto key = [](const Hex_mesh& m, const Hex_vertices& hv) {
    std::array<Point3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = m.points[hv[i]];
    std::sort(p.begin(), p.end());
    std::size_t k = 0;
    for (const Point3& x : p)
      for (const double c : x) k = k * 1000003u ^ std::hash<double>{}(c);
    return k;
  };
  std::unordered_set<std::size_t> old_hexes;
  for (const auto& hv : before.hexes) old_hexes.insert(key(before, hv));
  std::vector<char> in(now.points.size(), 0);
  for (const auto& hv : now.hexes)
    if (!old_hexes.count(key(now, hv)))
      for (const auto v : hv) in[v] = 1;
  grow_by_hex_rings(now, in, rings);
  return in;
}

/// Step 2 in the greedy order with the geometry step after each removal
/// (align.h, step 2'): a removal is kept when step 3 leaves no hex inverted
/// and the scaled Jacobian minimum at or above removal_sj_floor (its
/// positions are then the next removal's start); otherwise the map is
/// rolled back and the candidate skipped (`rolled_back` counts them).
/// Returns the trace; `output` and `result` are the geometry of the last
/// removal kept.
Removal_trace remove_with_geometry(Hex_map& h, const Reference& ref, const Align_options& o, std::size_t max_removals,
                                   const Removal_progress& progress, Hex_mesh& output,
                                   std::optional<Geometry_score>& result, double& geometry_seconds,
                                   std::size_t& rolled_back, std::size_t& kept_stretched) {
  if (max_removals == 0) return remove_candidates(h, 0, o.alpha);  // counts only
  Removal_trace trace;
  std::set<Candidate_key> rejected;  // rolled back, keyed in the map as it is (moved at each removal kept)
  rolled_back = kept_stretched = 0;
  const auto failure = [&](const Geometry_score& score) -> std::string {
    if (score.quality.inverted > 0) return std::to_string(score.quality.inverted) + " hexes left inverted";
    if (score.quality.min < o.removal_sj_floor)
      return "scaled Jacobian min " + short_number(score.quality.min) + " below the floor " +
             short_number(o.removal_sj_floor);
    return "";
  };
  // Step 3 on the map as it is, into `out`, timed; with `before` (the mesh
  // before the removal), on the region the removal changed.
  const auto geometry = [&](Hex_mesh& out, const Hex_mesh* before) {
    out = export_hex_mesh(h);
    const auto t = Clock::now();
    const bool regional = before && o.geometry_rings >= 0;
    const std::vector<char> region = regional ? changed_region(*before, out, o.geometry_rings) : std::vector<char>{};
    const Geometry_score g = restore_geometry(ref, vertex_tags(h).origin, Split_vertices{h.number_of_vertices(), {}},
                                              o, out, regional ? &region : nullptr);
    geometry_seconds += since(t);
    return g;
  };
  for (bool first = true; trace.steps.size() < max_removals; first = false) {
    Hex_mesh before = export_hex_mesh(h);
    const Vertex_tags before_tags = vertex_tags(h);
    const auto restore_map = [&] {
      build_hex_map(before, h);
      set_vertex_tags(h, before_tags);
    };
    Removal_trace one = remove_candidates(h, 1, o.alpha, {}, rejected);
    if (first) {
      trace.components_before = trace.components_after = one.components_before;
      trace.candidates_at_start = one.candidates_at_start;
    }
    trace.stopped = one.stopped;
    if (one.steps.empty()) break;
    const std::string name = "removal " + std::to_string(trace.steps.size() + 1);
    stage(o, "geometry after " + name);
    Hex_mesh out;
    Geometry_score g = geometry(out, &before);
    std::string why = failure(g);
    if (!why.empty() && o.retry_stretched) {
      // The same candidate again, from the map as it was, with the
      // stretched placement (collapse.h): kept if step 3 then passes.
      stage(o, name + ": " + why + "; again with the stretched placement");
      restore_map();
      Removal_trace again = remove_candidates(h, 1, o.alpha, {}, rejected, Merge_placement::stretched);
      if (!again.steps.empty() && again.steps.back().candidate == one.steps.back().candidate) {
        Hex_mesh stretched;
        // The whole mesh: the stretched placement moves the blocks beside
        // the sheet, and on greedy Sculpture-A the regional step left SJ
        // min 0.097 and Hausdorff 0.0097 where the whole mesh gives 0.124
        // and 0.0025.
        const Geometry_score g2 = geometry(stretched, nullptr);
        const std::string why2 = failure(g2);
        if (why2.empty()) {
          one = std::move(again);
          out = std::move(stretched);
          g = g2;
          ++kept_stretched;
        }
        why = why2.empty() ? "" : why + "; stretched: " + why2;
      } else {
        why += again.steps.empty() ? "; its stretched collapse failed" : "; the stretched retry removed another candidate";
      }
    }
    if (!why.empty()) {
      stage(o, name + " rolled back (" + why + "); next candidate");
      restore_map();
      rejected.insert(std::move(one.steps.back().candidate));
      ++rolled_back;
      continue;
    }
    set_points(h, out);
    output = std::move(out);
    result = g;
    // The removal renumbered the hexes: the rejected keys move to the new
    // ids (else an old key can name another candidate, which would then be
    // skipped untried, while the rejected one is tried again).
    const Candidate_key& removed = one.steps.back().candidate;
    if (before.hexes.size() == h.number_of_hexes() + removed.size())
      rejected = keys_after_removal(rejected, removed);
    else
      rejected.clear();  // not the removal of exactly its key's hexes: the keys cannot be moved
    trace.steps.push_back(std::move(one.steps.back()));
    trace.components_after = one.components_after;
    if (progress) progress(trace.steps.back(), trace.steps.size());
  }
  if (trace.steps.size() >= max_removals) trace.stopped = "reached the limit of " + std::to_string(max_removals) + " removals";
  const auto removals = [](std::size_t n) { return std::to_string(n) + " removal" + (n > 1 ? "s" : ""); };
  if (rolled_back > 0)
    trace.stopped += "; " + removals(rolled_back) + " rolled back (the geometry step left hexes inverted" +
                     (o.removal_sj_floor > 0 ? " or the scaled Jacobian min below " + short_number(o.removal_sj_floor) : "") +
                     ")";
  if (kept_stretched > 0)
    trace.stopped += "; " + removals(kept_stretched) + " kept with the stretched placement";
  return trace;
}

/// Steps 2-3 (and 2b) once, from the flagged input map `start`, with at
/// most `max_removals` removals in the order `search` says.
struct Alignment_run {
  Removal_trace trace;
  Hex_mesh output;
  std::optional<Geometry_score> result;  ///< of the geometry step, when it ran
  std::size_t hexes_after_removals = 0, sheets_split = 0, rolled_back = 0, kept_stretched = 0;
  bool polished = false;
  double seconds_removals = 0, seconds_geometry = 0, seconds_refinement = 0;
};

Alignment_run run_alignment(const Hex_mesh& start, const Vertex_tags& start_tags, const Reference* ref,
                            const Align_options& o, bool search, std::size_t max_removals) {
  Alignment_run run;
  Hex_map h;
  Hex_mesh arrays = start;
  build_hex_map(arrays, h);
  set_vertex_tags(h, start_tags);

  stage(o, "removals");
  const auto t1 = Clock::now();
  const Removal_progress progress = [&](const Removal_step& s, std::size_t n) {
    if (o.progress) o.progress({n, s.width, s.hexes_after, s.components_after, s.weight});
  };
  if (!search && ref && o.check_each_removal) {
    run.trace = remove_with_geometry(h, *ref, o, max_removals, progress, run.output, run.result, run.seconds_geometry,
                                     run.rolled_back, run.kept_stretched);
    run.seconds_removals = since(t1) - run.seconds_geometry;
    run.hexes_after_removals = h.number_of_hexes();
    if (!run.result) {
      run.output = export_hex_mesh(h);
      return run;
    }
  } else if (search) {
    Search_options so;
    so.max_removals = max_removals;
    so.alpha = o.alpha;
    so.beam_width = o.beam_width;
    so.max_collapses = o.max_collapses;
    so.progress = progress;
    run.trace = search_removals(h, so);
  } else {
    run.trace = remove_candidates(h, max_removals, o.alpha, progress);
  }
  if (!run.result) {
    run.seconds_removals = since(t1);
    run.hexes_after_removals = h.number_of_hexes();
    run.output = export_hex_mesh(h);
    if (!ref || run.trace.steps.empty()) return run;
    stage(o, "geometry");
    const auto t2 = Clock::now();
    run.result = restore_geometry(*ref, vertex_tags(h).origin, Split_vertices{h.number_of_vertices(), {}}, o, run.output);
    run.seconds_geometry = since(t2);
  }
  // Step 2b only where the result is untangled but misses a target: the
  // removals left the surface too coarse.  Sheets are split in the
  // restored geometry, which step 3 then restores again; the better
  // result is kept.  (Where hexes stay inverted, splitting did not help
  // in any measured case and costs minutes.)
  std::vector<std::uint32_t> origin = vertex_tags(h).origin;  // of run.output's vertices
  Split_vertices split_kept{h.number_of_vertices(), {}};
  if (o.refine && run.result->quality.inverted == 0 && run.result->misses > 0) {
    stage(o, "refinement");
    const auto t3 = Clock::now();
    set_points(h, run.output);
    std::size_t splits = 0;
    const std::size_t target = o.target_hexes ? o.target_hexes : ref->mesh.hexes.size();
    const Split_vertices split = refine_to_target(h, ref->edge_lengths, target, o.min_stretch, splits);
    if (splits > 0) {
      Hex_mesh refined = export_hex_mesh(h);
      std::vector<std::uint32_t> refined_origin = vertex_tags(h).origin;
      const Geometry_score g = restore_geometry(*ref, refined_origin, split, o, refined);
      const bool kept = g.better_than(*run.result);
      stage(o, "refinement: " + std::to_string(splits) + " sheets split, " + std::to_string(refined.hexes.size()) +
                   " hexes, scaled Jacobian " + short_number(g.quality.min) + " / " + short_number(g.quality.mean) + ", " +
                   std::to_string(g.quality.inverted) + " inverted, Hausdorff " + short_number(g.hausdorff) +
                   (kept ? ": kept" : ": not kept"));
      if (kept) {
        run.output = std::move(refined);
        run.result = g;
        run.sheets_split = splits;
        origin = std::move(refined_origin);
        split_kept = split;
      }
    }
    run.seconds_refinement = since(t3);
  }
  if (o.polish && run.result->quality.inverted == 0) {
    stage(o, "polish");
    const auto t4 = Clock::now();
    run.polished = polish_result(*ref, origin, split_kept, o, run.output, *run.result);
    run.seconds_geometry += since(t4);
  }
  return run;
}

}  // namespace

/// Steps 2-3d: removals by collapse and the geometry after them.
void align_by_collapse(Hex_map& h, const Hex_mesh& input, const Hex_mesh& arrays, const Boundary_features& features,
                       const Align_options& o, Align_report& r, Hex_mesh& output) {
  const Hex_mesh start = export_hex_mesh(h);
  const Vertex_tags start_tags = vertex_tags(h);
  std::optional<Reference> reference;
  if (o.optimize) reference.emplace(arrays, features);
  const Reference* ref = o.optimize ? &*reference : nullptr;

  Alignment_run run = run_alignment(start, start_tags, ref, o, o.search, o.max_removals);
  // The search's back-off: where the geometry step leaves hexes inverted,
  // the search runs again with one removal fewer, as long as it stays no
  // worse than the greedy order, and the first untangled result is kept.
  const auto tangled = [](const Alignment_run& a) { return a.result && a.result->quality.inverted > 0; };
  if (o.search && tangled(run) && run.trace.steps.size() > 1) {
    const std::size_t greedy_components = run.trace.greedy_components_after;
    const std::size_t removals = run.trace.steps.size();
    // Every run tried counts in the stage times, kept or not.
    double removal_time = run.seconds_removals, geometry_time = run.seconds_geometry,
           refinement_time = run.seconds_refinement;
    for (std::size_t k = removals - 1; k >= 1; --k) {
      stage(o, "back-off to " + std::to_string(k) + " removals");
      Alignment_run fewer = run_alignment(start, start_tags, ref, o, true, k);
      removal_time += fewer.seconds_removals;
      geometry_time += fewer.seconds_geometry;
      refinement_time += fewer.seconds_refinement;
      if (fewer.trace.components_after > greedy_components) break;
      if (!tangled(fewer)) {
        fewer.trace.stopped += "; backed off from " + std::to_string(removals) + " removals (" +
                               std::to_string(run.result->quality.inverted) + " hexes left inverted)";
        run = std::move(fewer);
        break;
      }
    }
    run.seconds_removals = removal_time;
    run.seconds_geometry = geometry_time;
    run.seconds_refinement = refinement_time;
  }

  const Removal_trace& trace = run.trace;
  r.seconds_removals = run.seconds_removals;
  r.seconds_geometry = run.seconds_geometry;
  r.seconds_refinement = run.seconds_refinement;
  r.candidates_at_start = trace.candidates_at_start;
  r.candidates_removed = trace.steps.size();
  r.components_before = trace.components_before;
  r.components_after = trace.components_after;
  r.stopped = trace.stopped;
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    const Removal_step& s = trace.steps[i];
    r.steps.push_back({i + 1, s.width, s.hexes_after, s.components_after, s.weight});
  }
  r.hexes_after_removals = run.hexes_after_removals;
  r.sheets_split = run.sheets_split;
  r.rolled_back = run.rolled_back;
  r.kept_stretched = run.kept_stretched;
  r.polished = run.polished;
  output = std::move(run.output);
  r.hexes_collapse = output.hexes.size();
  r.sj_collapse = run.result ? run.result->quality : summarize_quality(output);
  const bool unchanged = output.points == arrays.points && output.hexes == arrays.hexes;
  r.hausdorff_collapse = run.result ? run.result->hausdorff : unchanged ? 0.0 : hausdorff_ratio(output, arrays);
  r.sj_after = r.sj_collapse;
  r.hausdorff_ratio = r.hausdorff_collapse;
  if (reparameterize_after(o) && !trace.steps.empty()) {  // no removal: the input stays as it is
    stage(o, "re-parameterization");
    const auto tr = Clock::now();
    Remesh_options ro;
    ro.target_hexes = o.target_hexes ? o.target_hexes : input.hexes.size();
    ro.feature_angle = o.feature_angle;
    ro.reference = &arrays;
    ro.hausdorff_target = o.hausdorff_target;
    Hex_mesh aligned = output, remeshed;
    const Remesh_report rr = remesh(aligned, remeshed, ro);
    r.reparameterization = rr.reparam;
    r.structure_optimization = rr.domains;
    std::string refused;
    if (!rr.problem.empty())
      refused = rr.problem;
    else if (rr.sj_after.inverted > r.sj_collapse.inverted)
      refused = std::to_string(rr.sj_after.inverted) + " hexes inverted against the collapse geometry's " +
                std::to_string(r.sj_collapse.inverted);
    else if (rr.hausdorff_ratio > std::max(r.hausdorff_collapse, o.hausdorff_target))
      refused = "Hausdorff ratio " + short_number(rr.hausdorff_ratio) + " against the collapse geometry's " +
                short_number(r.hausdorff_collapse);
    else if (rr.sj_after.min < std::min(r.sj_collapse.min, o.sj_min_target))
      refused = "scaled Jacobian min " + short_number(rr.sj_after.min) + " against the collapse geometry's " +
                short_number(r.sj_collapse.min);
    else if (rr.sj_after.mean < std::min(r.sj_collapse.mean, o.sj_mean_target))
      refused = "scaled Jacobian mean " + short_number(rr.sj_after.mean) + " against the collapse geometry's " +
                short_number(r.sj_collapse.mean);
    if (refused.empty()) {
      output = std::move(remeshed);
      r.reparameterized = true;
      r.sj_after = rr.sj_after;
      r.hausdorff_ratio = rr.hausdorff_ratio;
    } else {
      r.warnings.push_back("re-parameterization not kept (" + refused + "): the output has the collapse geometry");
    }
    r.seconds_reparameterization = since(tr);
  }

}

Align_report align(const Hex_mesh& input, Hex_mesh& output, const Align_options& o) {
  if (const std::string problem = align_options_problem(o); !problem.empty())
    throw std::invalid_argument("align: " + problem);
  const auto t0 = Clock::now();
  Align_report r;
  r.hexes_before = input.hexes.size();
  Hex_map h;
  Hex_mesh arrays = input;  // the builder may re-orient a wholly mirrored mesh
  r.warnings = build_hex_map(arrays, h).warnings;
  r.sj_before = summarize_quality(arrays);

  stage(o, "features");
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

  stage(o, "checks");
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
  r.seconds = since(t0);
  return r;
}

bool uses_collapse_steps(const Align_options& o) {
  const Align_options d;
  return o.search || o.geometry == Align_geometry::collapse || o.check_each_removal != d.check_each_removal ||
         o.removal_sj_floor != d.removal_sj_floor || o.geometry_rings != d.geometry_rings ||
         o.retry_stretched != d.retry_stretched || o.refine != d.refine || o.polish != d.polish ||
         o.min_stretch != d.min_stretch;
}

std::string align_options_problem(const Align_options& o) {
  const auto finite_at_least = [](double v, double low) { return std::isfinite(v) && v >= low; };
  if (!finite_at_least(o.alpha, 0)) return "alpha must be a finite number >= 0";
  if (!(o.feature_angle >= 0 && o.feature_angle <= 180)) return "feature_angle must be in [0, 180] degrees";
  if (!(o.removal_sj_floor >= 0 && o.removal_sj_floor <= 1)) return "removal_sj_floor must be in [0, 1]";
  if (o.beam_width < 1) return "beam_width must be at least 1";
  if (o.max_collapses < 1) return "max_collapses must be at least 1";
  if (!finite_at_least(o.hausdorff_target, 0) || !finite_at_least(o.sj_min_target, -1) || !(o.sj_min_target <= 1) ||
      !finite_at_least(o.sj_mean_target, -1) || !(o.sj_mean_target <= 1))
    return "the geometry targets must be finite (hausdorff >= 0, scaled Jacobians in [-1, 1])";
  if (!finite_at_least(o.min_stretch, 1)) return "min_stretch must be a finite number >= 1";
  if (!o.search && (o.beam_width != 1 || o.max_collapses != Align_options{}.max_collapses))
    return "beam_width and max_collapses apply to the search order only";
  if (!o.refine && o.target_hexes != 0 && !(o.optimize && o.geometry == Align_geometry::reparameterization))
    return "target_hexes applies only with refine or the re-parameterization";
  if (o.removal == Align_removal::correction) {
    if (o.search) return "the search order applies to the collapse removal only";
    if (o.geometry == Align_geometry::collapse) return "the collapse geometry applies to the collapse removal only";
  } else if (o.removal == Align_removal::collapse && o.seed != 0) {
    return "seed applies to the correction removal only";
  }
  const bool each_removal = !o.search && o.optimize && o.check_each_removal;
  if (!each_removal) {
    const char* mode = o.search ? "the search order" : !o.optimize ? "optimize off" : "check_each_removal off";
    if (o.removal_sj_floor > 0) return std::string("removal_sj_floor does not apply with ") + mode;
    if (o.retry_stretched) return std::string("retry_stretched does not apply with ") + mode;
    if (o.geometry_rings != Align_options{}.geometry_rings)
      return std::string("geometry_rings does not apply with ") + mode;
  }
  return {};
}

}  // namespace hexcmap
