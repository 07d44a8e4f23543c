// align's removal by collapse (Align_removal::collapse): stages 2-4 of
// align.h with the sheet collapsed onto its middle -- the greedy loop with
// the collapse geometry after each removal, or the search with its
// back-off; the collapse geometry (restore, refine, polish); the
// re-parameterization after it.
#include "align_stages.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <set>
#include <sstream>
#include <unordered_set>

#include "hexcmap/cmap/build.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
#include "hexcmap/collapse/refine.h"
#include "hexcmap/geometry/boundary_surface.h"
#include "hexcmap/geometry/features.h"
#include "hexcmap/geometry/hex_rings.h"
#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"
#include "hexcmap/reparam/remesh.h"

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

/// The least mean stretch (edge length over the input's there) of a hex
/// sheet the refinement splits: a sheet stretched less than a quarter is
/// within the spread of the input's own edge lengths.
constexpr double min_split_stretch = 1.25;

/// Stage 3's refinement: while the map has fewer hexes than `target`, split
/// the hex sheet whose parallel edges are the most stretched against the
/// input's edge lengths there (mean ratio, at least min_split_stretch),
/// without going past 1.15 target.  Returns the split vertices.
Split_vertices refine_to_target(Hex_map& h, const std::vector<double>& input_lengths, std::size_t target,
                                std::size_t& splits) {
  Split_vertices split;
  split.first = h.number_of_vertices();
  std::set<std::pair<std::uint32_t, std::uint32_t>> failed;  // a sheet by an edge's ends
  const Refine_invariants invariants = refine_invariants(h);
  while (h.number_of_hexes() < target) {
    const Vertex_tags tags = vertex_tags(h);
    const Hex_mesh arrays = export_hex_mesh(h);
    std::vector<Sheet> sheets = extract_sheets(h);
    const Sheet* best = nullptr;
    double best_stretch = min_split_stretch;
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

/// The weight of the boundary's tangent-plane penalty while stage 3
/// untangles: ten times untangle.h's default, since a collapse leaves
/// boundary vertices far off the input's surface and the untangling is to
/// bring them back onto it, not only to unfold the hexes.
constexpr double collapse_sliding_weight = 1000;

/// The weights of the coverage term in stage 3's two untanglings: none
/// first; 3 in the second, run when the first leaves hexes inverted or
/// misses the Hausdorff target (each input boundary sample then pulls the
/// output's boundary).
constexpr double untangle_coverage_weights[] = {0.0, 3.0};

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

/// The role each vertex of `out` moves by in stage 3 (output_roles; curve
/// vertices slide on the surface when the input has no feature curve).
std::vector<Vertex_role> geometry_roles(const Reference& ref, const Hex_mesh& out,
                                        const std::vector<std::uint32_t>& origin, const Split_vertices& split) {
  std::vector<Vertex_role> role = output_roles(out, origin, ref.features, split, ref.curves);
  if (ref.curves.empty())
    for (Vertex_role& r : role)
      if (r == Vertex_role::curve) r = Vertex_role::surface;
  return role;
}

/// Stage 3's geometry: boundary and features back on the input; untangle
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
  sliding.sliding_weight = collapse_sliding_weight;
  sliding.hex_scale = reference_scales(ref.edge_lengths, out, origin);
  std::vector<char> boundary(role.size(), 0);
  for (std::size_t v = 0; v < role.size(); ++v) boundary[v] = role[v] != Vertex_role::interior || outside[v];

  struct Trial {
    Hex_mesh mesh;
    Geometry_score score;
  };
  std::vector<Trial> trials;
  for (const double coverage : untangle_coverage_weights) {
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

/// Whether stage 4 runs after the collapse removal.
bool reparameterize_after(const Align_options& o) {
  return o.optimize && o.geometry == Align_geometry::reparameterization;
}

/// Tells Align_options::stage, when set, that stage `s` starts.
void stage(const Align_options& o, const std::string& s) {
  if (o.stage) o.stage(s);
}

/// Stage 3's polish (geometry/smooth.h) of `out`, the result of the geometry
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

/// Stage 2 in the greedy order with the collapse geometry after each
/// removal: a removal is kept when stage 3 leaves no hex inverted (its
/// positions are then the next removal's start); otherwise the map is
/// rolled back and the candidate skipped (`rolled_back` counts them).
/// Returns the trace; `output` and `result` are the geometry of the last
/// removal kept.
Removal_trace remove_with_geometry(Hex_map& h, const Reference& ref, const Align_options& o, std::size_t max_removals,
                                   const Removal_progress& progress, Hex_mesh& output,
                                   std::optional<Geometry_score>& result, double& geometry_seconds,
                                   std::size_t& rolled_back) {
  if (max_removals == 0) return remove_candidates(h, 0, o.alpha);  // counts only
  Removal_trace trace;
  std::set<Candidate_key> rejected;  // rolled back, keyed in the map as it is (moved at each removal kept)
  rolled_back = 0;
  for (bool first = true; trace.steps.size() < max_removals; first = false) {
    Hex_mesh before = export_hex_mesh(h);
    const Vertex_tags before_tags = vertex_tags(h);
    Removal_trace one = remove_candidates(h, 1, o.alpha, {}, rejected);
    if (first) {
      trace.components_before = trace.components_after = one.components_before;
      trace.candidates_at_start = one.candidates_at_start;
    }
    trace.stopped = one.stopped;
    if (one.steps.empty()) break;
    const std::string name = "removal " + std::to_string(trace.steps.size() + 1);
    stage(o, "geometry after " + name);
    Hex_mesh out = export_hex_mesh(h);
    const auto t = Clock::now();
    const std::vector<char> region = changed_region(before, out, collapse_geometry_rings);
    const Geometry_score g = restore_geometry(ref, vertex_tags(h).origin, Split_vertices{h.number_of_vertices(), {}},
                                              o, out, &region);
    geometry_seconds += since(t);
    if (g.quality.inverted > 0) {
      stage(o, name + " rolled back (" + std::to_string(g.quality.inverted) + " hexes left inverted); next candidate");
      rebuild_hex_map(h, before, before_tags);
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
  if (rolled_back > 0)
    trace.stopped += "; " + std::to_string(rolled_back) + " removal" + (rolled_back > 1 ? "s" : "") +
                     " rolled back (the geometry step left hexes inverted)";
  return trace;
}

/// Stages 2-3 once, from the flagged input map `start`, with at
/// most `max_removals` removals in the order `search` says.
struct Alignment_run {
  Removal_trace trace;
  Hex_mesh output;
  std::optional<Geometry_score> result;  ///< of the geometry step, when it ran
  std::size_t hexes_after_removals = 0, sheets_split = 0, rolled_back = 0;
  bool polished = false;
  double seconds_removals = 0, seconds_geometry = 0, seconds_refinement = 0;
};

Alignment_run run_alignment(const Hex_mesh& start, const Vertex_tags& start_tags, const Reference* ref,
                            const Align_options& o, bool search, std::size_t max_removals) {
  Alignment_run run;
  Hex_map h;
  Hex_mesh arrays = start;
  rebuild_hex_map(h, arrays, start_tags);

  stage(o, "removals");
  const auto t1 = Clock::now();
  const Removal_progress progress = [&](const Removal_step& s, std::size_t n) {
    if (o.progress) o.progress({n, s.width, s.hexes_after, s.components_after, s.weight});
  };
  if (!search && ref) {
    run.trace = remove_with_geometry(h, *ref, o, max_removals, progress, run.output, run.result, run.seconds_geometry,
                                     run.rolled_back);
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
  // The refinement only where the result is untangled but misses a target: the
  // removals left the surface too coarse.  Sheets are split in the
  // restored geometry, which is then restored again; the better
  // result is kept.  Where hexes stay inverted it is not tried: splitting
  // does not unfold them, and on the large meshes it costs minutes.
  std::vector<std::uint32_t> origin = vertex_tags(h).origin;  // of run.output's vertices
  Split_vertices split_kept{h.number_of_vertices(), {}};
  if (o.refine && run.result->quality.inverted == 0 && run.result->misses > 0) {
    stage(o, "refinement");
    const auto t3 = Clock::now();
    set_points(h, run.output);
    std::size_t splits = 0;
    const std::size_t target = o.target_hexes ? o.target_hexes : ref->mesh.hexes.size();
    const Split_vertices split = refine_to_target(h, ref->edge_lengths, target, splits);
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

/// Stages 2-4 with the collapse removal: removals by collapse and the geometry after them.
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

  r.seconds_removals = run.seconds_removals;
  r.seconds_geometry = run.seconds_geometry;
  r.seconds_refinement = run.seconds_refinement;
  const Removal_trace& trace = run.trace;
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
    r.shape_optimization = rr.shape;
    r.shape_kept = rr.shape_kept;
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

}  // namespace hexcmap
