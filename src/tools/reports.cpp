// The subcommands' reports as text and JSON (reports.h).
#include "reports.h"

#include <cstdint>
#include <limits>
#include <ostream>

#include "hexcmap/io/io.h"

namespace hexcmap::tools {

/// The reader's and the analysis's warnings, and the time of each stage.
static void add_warnings_and_times(Json& j, const Loaded& l, const std::vector<std::string>& warnings,
                            const std::vector<Stage_time>& times) {
  Json w = Json::array();
  for (const auto& x : l.read.warnings) w.push_back(x);
  for (const auto& x : warnings) w.push_back(x);
  j["warnings"] = w;
  Json t;
  t["read"] = l.seconds;
  for (const auto& x : times) t[x.stage] = x.seconds;
  j["seconds"] = t;
}

Json info_json(const std::string& path, const Loaded& l, const Mesh_info& m) {
  Json j;
  j["file"] = path;
  j["format"] = l.read.format;
  j["vertices"] = m.vertices;
  j["hexes"] = m.hexes;
  j["edges"] = m.edges;
  j["faces"] = m.faces;
  j["boundary_faces"] = m.boundary_faces;
  j["euler"] = m.euler;
  j["valid"] = m.valid;
  j["validity"] = m.validity;
  j["valence_histogram"] = m.valence_histogram;
  j["irregular_edges"] = m.irregular_edges;
  j["singular_curves"] = m.open_curves + m.closed_curves;
  j["open_curves"] = m.open_curves;
  j["closed_curves"] = m.closed_curves;
  j["singular_curves_by_type"] = m.curves_by_type;
  j["singular_nodes"] = m.singular_nodes;
  j["scaled_jacobian"] = {{"min", m.quality.min}, {"mean", m.quality.mean}};
  j["scaled_jacobian_corners"] = {{"min", m.quality.min_corners}, {"mean", m.quality.mean_corners}};
  j["inverted"] = m.quality.inverted;
  j["degenerate"] = m.quality.degenerate;
  j["unused_vertices_dropped"] = l.read.unused_vertices_dropped;
  j["skipped_cells"] = l.read.skipped_cells;
  j["relabelled_hexes"] = l.read.relabelled_hexes;
  add_warnings_and_times(j, l, m.warnings, m.times);
  return j;
}

void print_info(std::ostream& o, const std::string& path, const Loaded& l, const Mesh_info& m) {
  o << path << " (" << l.read.format << ")\n";
  for (const auto& w : l.read.warnings) o << "  warning: " << w << "\n";
  for (const auto& w : m.warnings) o << "  warning: " << w << "\n";
  o << "  vertices " << m.vertices << ", hexes " << m.hexes << ", edges " << m.edges << ", faces "
    << m.faces << " (" << m.boundary_faces << " on the boundary)\n";
  o << "  Euler characteristic " << m.euler << "\n";
  o << "  map: " << m.validity << "\n";
  o << "  irregular edges " << m.irregular_edges << ":";
  for (const auto& [k, n] : m.valence_histogram) o << " " << k << " " << n;
  o << "\n  singular curves " << m.open_curves + m.closed_curves << " (" << m.open_curves
    << " open, " << m.closed_curves << " closed):";
  for (const auto& [k, n] : m.curves_by_type) o << " " << k << " " << n << ";";
  o << "\n  singular nodes " << m.singular_nodes << "\n";
  o << "  scaled Jacobian min " << fixed(m.quality.min) << " mean " << fixed(m.quality.mean)
    << " (8 corners: min " << fixed(m.quality.min_corners) << " mean "
    << fixed(m.quality.mean_corners) << ")\n";
  o << "  inverted hexes " << m.quality.inverted << " (degenerate " << m.quality.degenerate << ")\n";
  o << "  time: read " << fixed(l.seconds, 3) << " s";
  for (const auto& t : m.times) o << ", " << t.stage << " " << fixed(t.seconds, 3) << " s";
  o << "\n";
}

/// Writes the hexes with per-cell arrays and polylines in the format of the
/// name's extension: VTK with the arrays as CELL_DATA (for ParaView), or
/// MEDIT with array `hex_ref` as the hexes' references and array `line_ref`
/// as the polylines' (written as Edges).  Refs index into `arrays`; -1: none.
static void write_annotated(const std::string& out, const Hex_mesh& mesh, const std::vector<io::Cell_array>& arrays,
                     const std::vector<Polyline>& lines, int hex_ref, int line_ref) {
  if (io::format_from_extension(out) == io::Mesh_format::vtk) return io::write_vtk(out, mesh, arrays, lines);
  const auto as_refs = [](const std::vector<double>& v) { return std::vector<std::int64_t>(v.begin(), v.end()); };
  io::Medit_extras extras;
  if (hex_ref >= 0) extras.hex_refs = as_refs(arrays[hex_ref].hex_values);
  extras.lines = lines;
  if (line_ref >= 0) extras.line_refs = as_refs(arrays[line_ref].line_values);
  io::write_medit(out, mesh, extras);
}

/// Hexes with their scaled Jacobian, and singular curves as poly-lines with
/// their valence and kind (MEDIT: curves as Edges, ref = valence).
void write_info_output(const std::string& out, const Hex_mesh& mesh, const Mesh_info& m) {
  std::vector<Polyline> lines;
  io::Cell_array sj{"scaled_jacobian", m.scaled_jacobian, {}};
  io::Cell_array valence{"valence", std::vector<double>(mesh.hexes.size(), 0), {}};
  io::Cell_array boundary{"boundary_curve", std::vector<double>(mesh.hexes.size(), 0), {}};
  for (const auto& c : m.curves) {
    lines.push_back(c.line);
    sj.line_values.push_back(0);
    valence.line_values.push_back(c.valence);
    boundary.line_values.push_back(c.boundary ? 1 : 0);
  }
  write_annotated(out, mesh, {sj, valence, boundary}, lines, -1, 1);
}

Json base_complex_json(const std::string& path, const Loaded& l, const Base_complex_info& b) {
  Json j = {{"file", path}, {"hexes", b.hexes}, {"nodes", b.nodes}, {"edges", b.edges}, {"faces", b.faces},
            {"components", b.components}, {"blocks", b.blocks}, {"cut_surfaces", b.cut_surfaces},
            {"singular_edges", b.singular_edges}, {"regular_edges", b.regular_edges}, {"euler", b.euler},
            {"euler_mesh", b.euler_mesh}, {"valid", b.valid}, {"validity", b.validity}};
  add_warnings_and_times(j, l, b.warnings, b.times);
  return j;
}

void print_base_complex(std::ostream& o, const std::string& path, const Loaded& l,
                        const Base_complex_info& b) {
  o << path << " (" << l.read.format << ")\n";
  for (const auto& w : l.read.warnings) o << "  warning: " << w << "\n";
  for (const auto& w : b.warnings) o << "  warning: " << w << "\n";
  o << "  hexes " << b.hexes << "\n";
  o << "  base-complex: " << b.nodes << " nodes, " << b.edges << " edges (" << b.singular_edges
    << " singular, " << b.regular_edges << " regular), " << b.faces << " faces, " << b.components
    << " components, " << b.blocks << " blocks";
  if (b.cut_surfaces) o << " (" << b.cut_surfaces << " cut surfaces added)";
  o << "\n  Euler characteristic: B " << b.euler << ", mesh " << b.euler_mesh << "\n";
  o << "  invariants: " << b.validity << "\n";
  o << "  time: read " << fixed(l.seconds, 3) << " s";
  for (const auto& t : b.times) o << ", " << t.stage << " " << fixed(t.seconds, 3) << " s";
  o << "\n";
}

/// Hexes with `component` and `block` arrays, B-edges as lines with
/// `singular` and `valence`: in ParaView the blocks show coloured (MEDIT:
/// hex ref = component, B-edges as Edges with ref = valence).
void write_base_complex_output(const std::string& out, const Hex_mesh& mesh, const Base_complex_info& b) {
  auto as_double = [](const std::vector<std::uint32_t>& v) { return std::vector<double>(v.begin(), v.end()); };
  io::Cell_array component{"component", as_double(b.hex_component), {}};
  io::Cell_array block{"block", as_double(b.hex_block), {}};
  io::Cell_array singular{"singular", std::vector<double>(mesh.hexes.size(), 0), {}};
  io::Cell_array valence{"valence", std::vector<double>(mesh.hexes.size(), 0), {}};
  std::vector<Polyline> lines;
  for (const auto& e : b.b_edges) {
    lines.push_back(e.line);
    component.line_values.push_back(-1);
    block.line_values.push_back(-1);
    singular.line_values.push_back(e.singular ? 1 : 0);
    valence.line_values.push_back(e.valence);
  }
  write_annotated(out, mesh, {component, block, singular, valence}, lines, 0, 3);
}

/// What the correction (§4.4) makes of each candidate, by sheet row.
std::vector<Correction_report> corrections_of(Hex_mesh& mesh, const Sheets_info& s) {
  std::vector<Correction_report> out(s.sheets.size());
  if (!s.error.empty() || s.candidates == 0) return out;
  const Base_complex_info b = analyze_base_complex(mesh);
  for (std::size_t i = 0; i < s.sheets.size(); ++i)
    if (s.sheets[i].candidate) out[i] = correct_candidate(mesh, b.block_lattices, s.sheets[i].edge).report;
  return out;
}

Json sheets_json(const std::string& path, const Sheets_info& s, const std::vector<Correction_report>& c) {
  Json j;
  j["file"] = path;
  j["hexes"] = s.hexes;
  j["components"] = s.components;
  j["alpha"] = s.alpha;
  j["candidates"] = s.candidates;
  Json rows = Json::array();
  for (std::size_t i = 0; i < s.sheets.size(); ++i) {
    const Sheet_row& r = s.sheets[i];
    rows.push_back({{"candidate", r.candidate}, {"reason", r.reason}, {"blocks", r.blocks},
                    {"b_edges", r.b_edges}, {"A", r.area}, {"T", r.width}, {"N", r.outside},
                    {"W", r.weight}, {"orientable", r.orientable},
                    {"self_intersecting", r.self_intersecting}});
    if (!r.candidate) continue;
    const Correction_report& x = c[i];
    rows.back()["correction"] = {
        {"problem", x.problem},
        {"configurations", {{"original", x.original}, {"diagonal", x.diagonal}, {"trigonal", x.trigonal}}},
        {"forced_corners", x.forced_corners}, {"diagonal_edges", x.diagonal_edges},
        {"surface_quads", x.surface_quads}, {"blocks_after", x.blocks_after}};
  }
  j["sheets"] = rows;
  if (!s.error.empty()) j["error"] = s.error;
  Json times;
  for (const auto& t : s.times) times[t.stage] = t.seconds;
  j["seconds"] = times;
  return j;
}

void print_sheets(std::ostream& o, const std::string& path, const Sheets_info& s,
                  const std::vector<Correction_report>& c) {
  o << path << ": " << s.sheets.size() << " base-complex sheets, " << s.candidates
    << " candidates (alpha " << s.alpha << ", " << s.components << " components)\n";
  if (!s.error.empty()) o << "  no sheets: " << s.error << "\n";
  o << "  rank  blocks  B-edges      A     T     N         W  status\n";
  for (std::size_t i = 0; i < s.sheets.size(); ++i) {
    const auto& r = s.sheets[i];
    char line[160];
    std::snprintf(line, sizeof line, "  %4zu  %6zu  %7zu  %5zu  %4zu  %4zu  %8.0f  ", i + 1, r.blocks,
                  r.b_edges, r.area, r.width, r.outside, r.weight);
    o << line << (r.candidate ? "candidate" : "not a candidate: " + r.reason);
    if (r.candidate)
      o << (c[i].problem.empty() ? "; correction: " + std::to_string(c[i].original) + " original, " +
                                       std::to_string(c[i].diagonal) + " diagonal, " + std::to_string(c[i].trigonal) +
                                       " trigonal patches, F' " + std::to_string(c[i].surface_quads) + " quads"
                                 : "; correction refused: " + c[i].problem);
    o << "\n";
  }
}

static Json reparameterization_json(const Reparam_report& r) {
  return {{"blocks", r.blocks},
          {"nodes", r.nodes},
          {"b_edges", r.b_edges},
          {"b_faces", r.b_faces},
          {"sheet_groups", r.sheet_groups},
          {"w", r.w},
          {"w_eq3", r.w_eq3},
          {"target_hexes", r.target_hexes},
          {"estimated_hexes", r.estimated_hexes},
          {"hexes", r.hexes},
          {"folded_tets_mean_value", r.folded_tets_mean_value},
          {"folded_tets", r.folded_tets},
          {"folded_triangles_mean_value", r.folded_triangles_mean_value},
          {"folded_triangles", r.folded_triangles},
          {"fallback_blocks", r.fallback_blocks},
          {"fallback_faces", r.fallback_faces},
          {"clamped_points", r.clamped_points},
          {"seconds", {{"parameterization", r.seconds_parameterization}, {"sampling", r.seconds_sampling}}}};
}

static Json shape_json(const Shape_report& r, bool kept) {
  return {{"ran", r.ran},
          {"kept", kept},
          {"reverted_vertices", r.reverted},
          {"sj_before", {{"min", r.before.min}, {"mean", r.before.mean}}},
          {"sj_after", {{"min", r.after.min}, {"mean", r.after.mean}}},
          {"seconds", {{"energy", r.seconds_energy}, {"guard", r.seconds_guard}, {"mean", r.seconds_mean}}}};
}

static Json domains_json(const Domain_report& r) {
  return {{"edge_domains", r.edge_domains},
          {"face_domains", r.face_domains},
          {"passes", r.passes},
          {"taken", r.taken},
          {"refused", {{"folded", r.folded}, {"clamped", r.clamped}, {"no_better", r.no_better}}},
          {"sj_before", {{"min", r.before.min}, {"mean", r.before.mean}}},
          {"sj_after", {{"min", r.after.min}, {"mean", r.after.mean}}},
          {"seconds", r.seconds}};
}

Json align_json(const std::string& in, const std::string& out, const Align_options& o, const Align_report& r) {
  Json j = {{"file", in}, {"output", out}, {"order", o.search ? "search" : "greedy"}};
  if (o.max_removals != std::numeric_limits<std::size_t>::max()) j["p"] = o.max_removals;
  j["alpha"] = o.alpha;
  // The Table 1 row and the checks, in this order.
  j.update(Json{{"hexes_before", r.hexes_before}, {"hexes_after", r.hexes_after},
                 {"hexes_after_removals", r.hexes_after_removals}, {"sheets_split", r.sheets_split},
                 {"candidates_at_start", r.candidates_at_start}, {"candidates_removed", r.candidates_removed},
                 {"components_before", r.components_before}, {"components_after", r.components_after},
                 {"ar", r.ar}, {"sj_before", {{"min", r.sj_before.min}, {"mean", r.sj_before.mean}}},
                 {"sj_after", {{"min", r.sj_after.min}, {"mean", r.sj_after.mean}}},
                 {"inverted_before", r.sj_before.inverted}, {"inverted_after", r.sj_after.inverted},
                 {"singularity_preserved", r.singularity_preserved},
                 {"components_confirmed", r.components_confirmed}, {"hausdorff_ratio", r.hausdorff_ratio},
                 {"feature_corners", r.feature_corners}, {"feature_curve_vertices", r.feature_curve_vertices}});
  Json steps = Json::array();
  for (const auto& s : r.steps)
    steps.push_back({{"width", s.width}, {"weight", s.weight}, {"hexes_after", s.hexes_after},
                     {"components_after", s.components_after}});
  j["steps"] = steps;
  j["stopped"] = r.stopped;
  j["warnings"] = r.warnings;
  j["rolled_back"] = r.rolled_back;
  j["polished"] = r.polished;
  j["geometry"] = r.reparameterized ? "reparameterization" : "collapse";
  j["collapse_geometry"] = {{"hexes", r.hexes_collapse},
                            {"sj", {{"min", r.sj_collapse.min}, {"mean", r.sj_collapse.mean}}},
                            {"inverted", r.sj_collapse.inverted},
                            {"hausdorff_ratio", r.hausdorff_collapse}};
  if (o.optimize && o.geometry == Align_geometry::reparameterization) {
    j["reparameterization"] = reparameterization_json(r.reparameterization);
    j["shape_optimization"] = shape_json(r.shape_optimization, r.shape_kept);
    j["structure_optimization"] = domains_json(r.structure_optimization);
  }
  j["removal"] = r.removal == Align_removal::correction ? "correction" : "collapse";
  j["removal_asked"] = o.removal == Align_removal::automatic    ? "auto"
                       : o.removal == Align_removal::correction ? "correction"
                                                                : "collapse";
  if (r.removal == Align_removal::correction || !r.correction.stopped.empty()) {
    const Correction_removal_report& c = r.correction;
    Json corrected = Json::array(), skipped = Json::array();
    for (const Correction_step& s : c.steps) {
      const Correction_report& x = s.correction;
      corrected.push_back({{"removal", s.removal}, {"weight", s.weight}, {"components_after", s.components_after},
                           {"refined_first", s.refined}, {"sj_min", s.sj_min}, {"middle_blocks", x.middle_blocks}, {"width", x.width},
                           {"parallel_edges", x.parallel_edges}, {"forced_corners", x.forced_corners},
                           {"configurations", {{"original", x.original}, {"diagonal", x.diagonal}, {"trigonal", x.trigonal}}},
                           {"diagonal_edges", x.diagonal_edges}, {"paths_tried", x.paths_tried},
                           {"surface_quads", x.surface_quads}, {"blocks", {x.blocks_before, x.blocks_after}}});
    }
    for (const Correction_skip& s : c.skipped)
      skipped.push_back({{"removal", s.removal}, {"weight", s.weight}, {"reason", s.reason}});
    j["correction"] = {{"steps", corrected}, {"skipped", skipped}, {"refinements", c.refinements},
                       {"seconds", c.seconds}};
  }
  j["seconds"] = r.seconds;
  j["stage_seconds"] = {
      {"removals", r.seconds_removals},
      {"geometry", r.seconds_geometry},
      {"refinement", r.seconds_refinement},
      {"reparameterization", r.seconds_reparameterization}};
  return j;
}

void print_align(std::ostream& o, const std::string& in, const std::string& out, const Align_options& opt,
                 const Align_report& r) {
  o << in << " -> " << out << " (" << (opt.search ? "search" : "greedy") << " order)\n";
  for (const auto& w : r.warnings) o << "  warning: " << w << "\n";
  o << "  hexes " << r.hexes_before << " -> " << r.hexes_after;
  if (r.sheets_split) o << " (" << r.hexes_after_removals << " after the removals, " << r.sheets_split << " sheets split)";
  o << "; candidates " << r.candidates_at_start
    << " at start, " << r.candidates_removed << " removed";
  if (!r.steps.empty()) {
    o << " (widths";
    for (const auto& s : r.steps) o << " " << s.width;
    o << ")";
  }
  o << "\n  components " << r.components_before << " -> " << r.components_after << " (AR " << fixed(100 * r.ar, 0)
    << "%)\n";
  o << "  scaled Jacobian mean/min " << fixed(r.sj_before.mean, 3) << "/" << fixed(r.sj_before.min, 3) << " -> "
    << fixed(r.sj_after.mean, 3) << "/" << fixed(r.sj_after.min, 3) << ", inverted hexes " << r.sj_after.inverted
    << "\n";
  o << "  singularity structure " << (r.singularity_preserved ? "kept" : "CHANGED") << ", components "
    << (r.components_confirmed ? "confirmed" : "NOT confirmed") << " on the output; hausdorff ratio "
    << fixed(r.hausdorff_ratio) << "\n";
  if (r.removal == Align_removal::correction) {
    const Correction_removal_report& c = r.correction;
    std::size_t original = 0, diagonal = 0, trigonal = 0;
    for (const Correction_step& s : c.steps)
      original += s.correction.original, diagonal += s.correction.diagonal, trigonal += s.correction.trigonal;
    o << "  removal: correction (§4.4); patches " << original << " original, " << diagonal << " diagonal, " << trigonal
      << " trigonal; " << c.refinements << " refinements; " << c.skipped.size() << " candidates skipped";
    if (!c.skipped.empty()) o << " (first: " << c.skipped.front().reason << ")";
    o << "\n  geometry: " << (r.reparameterized ? "remeshed against the input" : "as sampled from B'") << "\n";
  } else {
    o << "  geometry: " << (r.reparameterized ? "re-parameterization" : "collapse") << "; collapse geometry "
      << r.hexes_collapse << " hexes, scaled Jacobian mean/min " << fixed(r.sj_collapse.mean, 3) << "/"
      << fixed(r.sj_collapse.min, 3) << ", inverted " << r.sj_collapse.inverted << ", hausdorff ratio "
      << fixed(r.hausdorff_collapse) << "\n";
  }
  o << "  boundary features: " << r.feature_corners << " corners, " << r.feature_curve_vertices
    << " feature-curve vertices\n";
  o << "  stopped: " << r.stopped << "\n";
  o << "  time " << fixed(r.seconds, 2) << " s (removals " << fixed(r.seconds_removals, 2) << " s, geometry "
    << fixed(r.seconds_geometry, 2) << " s, refinement " << fixed(r.seconds_refinement, 2)
    << " s, re-parameterization " << fixed(r.seconds_reparameterization, 2) << " s)\n";
}

static Json structure_json(const Structure_counts& c) {
  return {{"nodes", c.nodes}, {"edges", c.edges},   {"faces", c.faces},
          {"components", c.components}, {"blocks", c.blocks}, {"signature", c.signature}};
}

Json remesh_json(const std::string& in, const std::string& out, const Remesh_report& r) {
  Json j;
  j["file"] = in;
  j["output"] = out;
  j["hexes_before"] = r.hexes_before;
  j["hexes_after"] = r.hexes_after;
  j["sj_before"] = {{"min", r.sj_before.min}, {"mean", r.sj_before.mean}};
  j["sj_sampled"] = {{"min", r.sj_sampled.min}, {"mean", r.sj_sampled.mean}};
  j["sj_after"] = {{"min", r.sj_after.min}, {"mean", r.sj_after.mean}};
  j["inverted_sampled"] = r.sj_sampled.inverted;
  j["inverted_after"] = r.sj_after.inverted;
  j["hausdorff_ratio"] = r.hausdorff_ratio;
  j["structure_before"] = structure_json(r.structure_before);
  j["structure_after"] = structure_json(r.structure_after);
  j["structure_kept"] = r.problem.empty();
  j["problem"] = r.problem;
  j["reparameterization"] = reparameterization_json(r.reparam);
  j["shape_optimization"] = shape_json(r.shape, r.shape_kept);
  j["structure_optimization"] = domains_json(r.domains);
  j["warnings"] = r.warnings;
  j["seconds"] = r.seconds;
  j["stage_seconds"] = {{"geometry", r.seconds_geometry}, {"checks", r.seconds_checks}};
  return j;
}

void print_remesh(std::ostream& o, const std::string& in, const std::string& out, const Remesh_report& r) {
  const Reparam_report& p = r.reparam;
  o << in << " -> " << out << "\n"
    << "  hexes:              " << r.hexes_before << " -> " << r.hexes_after << " (target " << p.target_hexes
    << ")\n"
    << "  base-complex:       " << r.structure_before.nodes << " nodes, " << r.structure_before.edges
    << " B-edges, " << r.structure_before.faces << " B-faces, " << r.structure_before.components
    << " components, " << p.blocks << " blocks, " << p.sheet_groups << " sheet groups\n"
    << "  structure kept:     " << (r.problem.empty() ? "yes" : "no: " + r.problem) << "\n"
    << "  sizing:             w " << fixed(p.w, 4) << " (eq. 3: " << fixed(p.w_eq3, 4) << ")\n"
    << "  folds:              " << p.folded_tets_mean_value << " tets, " << p.folded_triangles_mean_value
    << " triangles with mean value weights; " << p.fallback_blocks << " blocks, " << p.fallback_faces
    << " faces re-solved with uniform weights; " << p.folded_tets << " tets, " << p.folded_triangles
    << " triangles left; " << p.clamped_points << " points clamped\n"
    << "  scaled Jacobian:    min " << fixed(r.sj_before.min, 3) << " -> sampled " << fixed(r.sj_sampled.min, 3)
    << " -> " << fixed(r.sj_after.min, 3) << ", mean " << fixed(r.sj_before.mean, 3) << " -> "
    << fixed(r.sj_sampled.mean, 3) << " -> " << fixed(r.sj_after.mean, 3) << ", inverted " << r.sj_after.inverted
    << "\n"
    << "  shape optimization: "
    << (!r.shape.ran ? std::string("not run (inverted hexes)")
                     : std::string(r.shape_kept ? "kept" : "not kept (Hausdorff ratio)") + "; SJ min " +
                           fixed(r.shape.before.min, 3) + " -> " + fixed(r.shape.after.min, 3) + ", mean " +
                           fixed(r.shape.before.mean, 3) + " -> " + fixed(r.shape.after.mean, 3) + ", " +
                           std::to_string(r.shape.reverted) + " vertices put back")
    << "\n"
    << "  structure domains:  " << r.domains.edge_domains << " edge, " << r.domains.face_domains << " face; "
    << r.domains.passes << " passes, " << r.domains.taken << " re-placements taken, "
    << r.domains.folded + r.domains.clamped + r.domains.no_better << " refused (" << r.domains.folded << " folded, "
    << r.domains.clamped << " outside the map, " << r.domains.no_better << " no better); SJ min "
    << fixed(r.domains.before.min, 3) << " -> " << fixed(r.domains.after.min, 3) << ", mean "
    << fixed(r.domains.before.mean, 3) << " -> " << fixed(r.domains.after.mean, 3) << "\n"
    << "  Hausdorff ratio:    " << fixed(r.hausdorff_ratio, 5) << "\n"
    << "  seconds:            " << fixed(r.seconds, 2) << " (parameterization " << fixed(p.seconds_parameterization, 2)
    << ", sampling " << fixed(p.seconds_sampling, 2) << ", structure domains " << fixed(r.domains.seconds, 2)
    << ", geometry " << fixed(r.seconds_geometry, 2)
    << ", checks " << fixed(r.seconds_checks, 2) << ")\n";
}

}  // namespace hexcmap::tools
