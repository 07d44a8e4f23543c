// hexcmap -- command-line tool.  Subcommands: info, base-complex, sheets,
// align, remesh, convert, generate, view, table (table.cpp).
// Exit status: 0 success; 1 bad input (unreadable file, not a manifold hex
// mesh); 2 usage error (bad arguments, an output path that cannot be written
// or would overwrite an input), found before any work; 3 internal error (a
// check of hexcmap's own failed on an input it accepted); 4 the system
// refused (an output could not be written after all, memory ran out).
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hexcmap/align/align.h"
#include "hexcmap/correction/correction.h"
#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/cmap/split_nonmanifold.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/mesh_info.h"
#include "hexcmap/report/sheets_info.h"
#include "hexcmap/view/page.h"
#include "table.h"

namespace {

using namespace hexcmap;
using Json = nlohmann::ordered_json;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string fixed(double v, int digits = 4) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

struct Loaded {
  Hex_mesh mesh;
  io::Read_report read;
  double seconds = 0;
};

Loaded load(const std::string& path, const io::Read_limits& limits) {
  Loaded l;
  const auto t0 = std::chrono::steady_clock::now();
  l.mesh = io::read_mesh(path, &l.read, limits);
  l.seconds = seconds_since(t0);
  return l;
}

/// The reader's and the analysis's warnings, and the time of each stage.
void add_warnings_and_times(Json& j, const Loaded& l, const std::vector<std::string>& warnings,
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
void write_annotated(const std::string& out, const Hex_mesh& mesh, const std::vector<io::Cell_array>& arrays,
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
  Json j;
  j["file"] = path;
  j["hexes"] = b.hexes;
  j["nodes"] = b.nodes;
  j["edges"] = b.edges;
  j["faces"] = b.faces;
  j["components"] = b.components;
  j["blocks"] = b.blocks;
  j["cut_surfaces"] = b.cut_surfaces;
  j["singular_edges"] = b.singular_edges;
  j["regular_edges"] = b.regular_edges;
  j["euler"] = b.euler;
  j["euler_mesh"] = b.euler_mesh;
  j["valid"] = b.valid;
  j["validity"] = b.validity;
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

Json reparameterization_json(const Reparam_report& r) {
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

Json domains_json(const Domain_report& r) {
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
  Json j;
  j["file"] = in;
  j["output"] = out;
  j["order"] = o.search ? "search" : "greedy";
  if (o.max_removals != std::numeric_limits<std::size_t>::max()) j["p"] = o.max_removals;
  j["alpha"] = o.alpha;
  j["hexes_before"] = r.hexes_before;
  j["hexes_after"] = r.hexes_after;
  j["hexes_after_removals"] = r.hexes_after_removals;
  j["sheets_split"] = r.sheets_split;
  j["candidates_at_start"] = r.candidates_at_start;
  j["candidates_removed"] = r.candidates_removed;
  j["components_before"] = r.components_before;
  j["components_after"] = r.components_after;
  j["ar"] = r.ar;
  j["sj_before"] = {{"min", r.sj_before.min}, {"mean", r.sj_before.mean}};
  j["sj_after"] = {{"min", r.sj_after.min}, {"mean", r.sj_after.mean}};
  j["inverted_before"] = r.sj_before.inverted;
  j["inverted_after"] = r.sj_after.inverted;
  j["singularity_preserved"] = r.singularity_preserved;
  j["components_confirmed"] = r.components_confirmed;
  j["hausdorff_ratio"] = r.hausdorff_ratio;
  j["feature_corners"] = r.feature_corners;
  j["feature_curve_vertices"] = r.feature_curve_vertices;
  Json steps = Json::array();
  for (const auto& s : r.steps)
    steps.push_back({{"width", s.width}, {"weight", s.weight}, {"hexes_after", s.hexes_after},
                     {"components_after", s.components_after}});
  j["steps"] = steps;
  j["stopped"] = r.stopped;
  j["warnings"] = r.warnings;
  j["rolled_back"] = r.rolled_back;
  j["kept_stretched"] = r.kept_stretched;
  j["polished"] = r.polished;
  j["geometry"] = r.reparameterized ? "reparameterization" : "collapse";
  j["collapse_geometry"] = {{"hexes", r.hexes_collapse},
                            {"sj", {{"min", r.sj_collapse.min}, {"mean", r.sj_collapse.mean}}},
                            {"inverted", r.sj_collapse.inverted},
                            {"hausdorff_ratio", r.hausdorff_collapse}};
  if (o.optimize && o.geometry == Align_geometry::reparameterization) {
    j["reparameterization"] = reparameterization_json(r.reparameterization);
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
                           {"refined_first", s.refined}, {"inverted", s.inverted}, {"sj_min", s.sj_min}, {"middle_blocks", x.middle_blocks}, {"width", x.width},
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

/// The exit codes (see the top of this file).
enum Exit : int { ok = 0, bad_input = 1, usage = 2, internal = 3, refused = 4 };

const char* const report_hint =
    "; this is a fault of hexcmap, not of the input: please report it with the input file and the command line";

Json structure_json(const Structure_counts& c) {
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

/// The options every command that reads a mesh has.
struct Reading {
  std::string in;
  bool json = false, progress = false, split_nonmanifold = false;
  io::Read_limits limits;
  std::uint64_t max_input_mib = io::Read_limits{}.max_bytes >> 20;
};

/// The reader's limits as options of a command that reads a mesh.
void add_read_limits(CLI::App* c, Reading& r) {
  c->add_option("--max-input-mib", r.max_input_mib, "refuse an input file larger than this many MiB (default 4096)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 40));
  c->add_option("--max-input-tokens", r.limits.max_tokens,
                "refuse an input whose sections declare more numbers than this (default 2^30)")
      ->check(CLI::Range(std::uint64_t{1}, std::numeric_limits<std::uint64_t>::max()));
}

/// A subcommand reading one mesh, with the options every such command has.
CLI::App* mesh_command(CLI::App& app, const char* name, const char* what, Reading& r) {
  auto* c = app.add_subcommand(name, what);
  c->add_option("MESH", r.in, "input mesh (.mesh or .vtk)")->required();
  c->add_flag("--json", r.json, "print JSON instead of text");
  c->add_flag("--progress", r.progress, "print each stage on stderr as it starts");
  add_read_limits(c, r);
  c->add_flag("--split-nonmanifold", r.split_nonmanifold,
              "read a non-manifold mesh as the 3-map does: a pinched vertex or edge becomes one copy per fan of "
              "hexes (with a warning listing them), instead of an error");
  return c;
}

/// Prints the JSON or the text of a report; a non-empty `failure` goes to
/// stderr and gives the exit status `code`.
int report(bool json, const Json& j, const std::function<void(std::ostream&)>& text,
           const std::string& failure, Exit code = internal) {
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    text(std::cout);
  if (failure.empty()) return ok;
  std::cerr << "hexcmap: " << failure << (code == internal ? report_hint : "") << "\n";
  return code;
}

/// A finite number in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        double v = 0;
        try {
          std::size_t used = 0;
          v = std::stod(text, &used);
          if (used != text.size()) return "not a number: " + text;
        } catch (const std::exception&) {
          return "not a number: " + text;
        }
        if (!std::isfinite(v) || v < lo || v > hi)
          return "must be a finite number in [" + fixed(lo, 2) + ", " + (std::isinf(hi) ? "inf" : fixed(hi, 2)) +
                 "], not " + text;
        return {};
      },
      "FINITE in [" + fixed(lo, 0) + ", " + (std::isinf(hi) ? std::string("inf") : fixed(hi, 0)) + "]");
}

/// --feature-angle of the commands that detect boundary features.
void add_feature_angle(CLI::App* c, double& degrees) {
  c->add_option("--feature-angle", degrees,
                "dihedral angle (degrees) above which a boundary edge is a feature (default 35)")
      ->check(finite_in(0, 180));
}

/// A whole number in [lo, hi], written in digits (CLI11 would let a number
/// beyond the type's range through).
CLI::Validator whole_in(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        std::int64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec == std::errc::result_out_of_range) return "out of range: " + text;
        if (ec != std::errc{} || end != text.data() + text.size()) return "not a whole number: " + text;
        if (v < lo || v > hi) return "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], not " + text;
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// The output rules, for every command, before any work: the format follows
/// the extension (.mesh or .vtk); the directory must take a new file; an
/// output must not be an input or another output unless --force.
int check_outputs(const std::vector<std::string>& inputs, const std::vector<std::pair<std::string, const char*>>& outputs,
                  bool force, std::string (*output_problem)(const std::string&) = io::output_problem) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [path, what] = outputs[i];
    if (const std::string problem = output_problem(path); !problem.empty()) {
      std::cerr << "hexcmap: cannot write " << what << " '" << path << "': " << problem << "\n";
      return usage;
    }
    if (force) continue;
    for (const auto& in : inputs)
      if (io::same_file(path, in)) {
        std::cerr << "hexcmap: " << what << " '" << path << "' is the input '" << in
                  << "'; give another name, or --force to replace it\n";
        return usage;
      }
    for (std::size_t k = 0; k < i; ++k)
      if (io::same_file(path, outputs[k].first)) {
        std::cerr << "hexcmap: " << what << " '" << path << "' is also " << outputs[k].second
                  << "; give another name, or --force to write the second over the first\n";
        return usage;
      }
  }
  return ok;
}

const std::vector<std::string> subcommands = {"info", "base-complex", "sheets", "align", "remesh", "convert", "generate", "view", "table"};

/// The most hexes `generate` writes: its arrays and file stay within a few GB.
constexpr double max_generated_hexes = 1e8;

/// Hexes a generator would make (an upper bound), in double so that nothing wraps.
double generated_hexes(const std::string& kind, const std::vector<int>& n) {
  const double a = n[0], b = n[1], c = n[2];
  if (kind == "pillow-pair") return 2 * (2 * a + 3) * (a + 2) * (b + c + 2);
  if (kind == "slab") return a * b * (c + 3);
  return a * b * c;
}

}  // namespace

int main(int argc, char** argv) {
  io::remove_temporaries_on_signals();
  // CLI11 says "A subcommand is required" for an unknown one: name it.
  if (argc > 1 && argv[1][0] != '-' &&
      std::find(subcommands.begin(), subcommands.end(), argv[1]) == subcommands.end()) {
    std::cerr << "hexcmap: unknown subcommand '" << argv[1] << "' (one of:";
    for (const auto& c : subcommands) std::cerr << " " << c;
    std::cerr << "; hexcmap --help lists them)\n";
    return usage;
  }
  CLI::App app{"hexcmap: hex-mesh structure toolkit (Gao, Deng, Chen 2015)"};
  app.require_subcommand(1);
  Reading rd;
  std::string out;
  bool force = false;
  const auto add_force = [&force](CLI::App* c) {
    c->add_flag("--force", force, "write an output even over an input or another output");
  };

  auto* info = mesh_command(app, "info", "singularity structure, topology and quality of a hex mesh", rd);
  info->add_option("-o,--output", out, "also write the mesh with its singular curves: .vtk with a scaled_jacobian "
                                       "array and the curves as lines with valence; .mesh with the curves as Edges "
                                       "(ref = valence)");
  add_force(info);

  auto* base = mesh_command(app, "base-complex",
                            "the base-complex (§3.2): nodes, edges, faces, components, blocks", rd);
  base->add_option("-o,--output", out, "also write the mesh with its base-complex: .vtk with component / block "
                                       "arrays and B-edges as lines with singular / valence; .mesh with ref = "
                                       "component and B-edges as Edges (ref = valence)");
  add_force(base);

  double alpha = 6.0;
  auto* sheets = mesh_command(app, "sheets",
                              "base-complex sheets, valid-removal candidates and their rank (§4.1-4.3)", rd);
  sheets->add_option("--alpha", alpha, "weight of the width in W = A + alpha T^2 + N (default 6)")
      ->check(finite_in(0, HUGE_VAL));

  Align_options align_options;
  std::string order = "greedy", paraview;
  bool no_optimize = false;
  std::int64_t max_removals = -1, beam = 1, budget = 400, target_hexes = 0;
  auto* align_cmd = mesh_command(app, "align",
                                 "remove misaligned singularities (§4) and write the aligned mesh, with the "
                                 "paper's Table 1 row",
                                 rd);
  align_cmd->add_option("-o,--output", out, "aligned mesh (.mesh or .vtk)")->required();
  align_cmd->add_option("-p", max_removals, "remove at most N candidates (default: all)")
      ->check(whole_in(0, std::numeric_limits<std::int64_t>::max()));
  align_cmd->add_option("--alpha", align_options.alpha, "weight of the width in W = A + alpha T^2 + N (default 6)")
      ->check(finite_in(0, HUGE_VAL));
  align_cmd->add_option("--order", order, "greedy (by W, the paper) or search (beam over removal orders, never worse than greedy; backs off a removal that leaves hexes inverted)")
      ->check(CLI::IsMember({"greedy", "search"}));
  align_cmd->add_option("--beam", beam, "beam width of --order search (default 1)")->check(whole_in(1, 1000000));
  align_cmd->add_option("--budget", budget, "trial collapses of --order search (default 400)")
      ->check(whole_in(1, 100000000));
  add_feature_angle(align_cmd, align_options.feature_angle);
  align_cmd->add_flag("--no-optimize", no_optimize, "skip the geometry step (positions as the collapse leaves them)");
  bool no_refine = false, no_polish = false;
  std::string geometry = "reparameterization";
  align_cmd->add_option("--geometry", geometry,
                        "reparameterization (default: re-mesh the aligned base-complex, §5.1-5.2, with the input's "
                        "hex count) or collapse (the collapse's mesh, restored: the Fig. 8a baseline)")
      ->check(CLI::IsMember({"reparameterization", "collapse"}));
  std::string removal = "auto";
  align_cmd->add_option("--removal", removal,
                        "correction (§4.4: each candidate onto a zig-zag quad surface through its singularities, "
                        "the mesh re-parameterized from the simplified base-complex; the singular curves do not "
                        "move), collapse (each sheet collapsed onto its middle, the geometry restored: the Fig. 8a "
                        "baseline) or auto (default: correction; collapse with --order search or --geometry "
                        "collapse, or when the correction removes no candidate)")
      ->check(CLI::IsMember({"auto", "collapse", "correction"}));
  std::int64_t seed = 0;
  align_cmd->add_option("--seed", seed, "--removal correction: seed of the coins among equally good patch corners "
                                        "(default 0)")
      ->check(whole_in(0, std::numeric_limits<std::int64_t>::max()));
  align_cmd->add_flag("--no-refine", no_refine, "never split sheets after the removals");
  align_cmd->add_flag("--no-polish", no_polish, "no final max-min polish of the scaled Jacobian");
  bool geometry_once = false;
  align_cmd->add_flag("--geometry-once", geometry_once,
                      "greedy: restore the geometry once after all removals, and keep a removal it leaves hexes "
                      "inverted after (default: after every removal, rolling such a removal back)");
  align_cmd->add_option("--removal-sj-floor", align_options.removal_sj_floor,
                        "greedy: also roll back a removal after which the geometry step leaves the scaled Jacobian "
                        "min below X (default 0: only a removal that leaves hexes inverted)")
      ->check(finite_in(0, 1));
  align_cmd->add_flag("--retry-stretched", align_options.retry_stretched,
                      "greedy: before rolling a removal back, do it again with the stretched placement (the blocks "
                      "beside the sheet fill its layers) and keep it if the geometry step then passes");
  align_cmd->add_option("--geometry-rings", align_options.geometry_rings,
                        "greedy: the geometry step after a removal moves only the vertices within N rings of hexes "
                        "of the hexes it changed (default 12; -1: every vertex)")
      ->check(CLI::Range(-1, 1000000));
  align_cmd->add_option("--target-hexes", target_hexes,
                        "hex count the re-parameterization (or, with --geometry collapse, the refinement) aims at "
                        "(default: the input's)")
      ->check(whole_in(1, 1000000000));
  align_cmd->add_option("--paraview", paraview, "also write the output with its base-complex (.vtk: component / "
                                                "block arrays, B-edges as lines; .mesh: ref = component)");
  add_force(align_cmd);

  Remesh_options remesh_options;
  std::int64_t remesh_target = 0;
  bool remesh_no_optimize = false;
  auto* remesh_cmd = mesh_command(app, "remesh",
                                  "re-mesh a hex mesh from its own base-complex (§5.1-5.2): same structure, a "
                                  "chosen hex count",
                                  rd);
  remesh_cmd->add_option("-o,--output", out, "re-meshed mesh (.mesh or .vtk)")->required();
  remesh_cmd->add_option("--target-hexes", remesh_target, "hex count to aim at (default: the input's)")
      ->check(whole_in(1, 100000000));
  add_feature_angle(remesh_cmd, remesh_options.feature_angle);
  remesh_cmd->add_flag("--no-optimize", remesh_no_optimize,
                       "write the sampled positions as they are (no projection, untangling or smoothing)");
  add_force(remesh_cmd);

  auto* convert = app.add_subcommand("convert", "convert between .mesh and .vtk");
  convert->add_option("IN", rd.in, "input mesh")->required();
  convert->add_option("OUT", out, "output mesh (.mesh or .vtk)")->required();
  add_read_limits(convert, rd);
  add_force(convert);

  std::string kind;
  std::vector<int> sizes;
  auto* gen = app.add_subcommand("generate", "write a generated mesh of known structure");
  gen->add_option("KIND", kind,
                  "grid NX NY NZ | column N S LAYERS | torus N S SEGMENTS | pillow-pair W H OFFSET "
                  "(two pillowed boxes OFFSET layers apart: a misaligned pair) | slab NX LAYERS OFFSET (two edge "
                  "rotations OFFSET layers apart: offset 3-5 pairs the correction removes)")
      ->required()
      ->check(CLI::IsMember({"grid", "column", "torus", "pillow-pair", "slab"}));
  gen->add_option("SIZES", sizes, "three sizes")->required()->expected(3);
  gen->add_option("-o,--output", out, "output mesh (.mesh or .vtk)")->required();
  add_force(gen);

  std::string aligned_in, title;
  auto* view_cmd = mesh_command(app, "view",
                                "write one self-contained HTML page of a mesh's structure (with ALIGNED: the pair "
                                "side by side and its Table 1 row)",
                                rd);
  view_cmd->add_option("ALIGNED", aligned_in, "aligned mesh (.mesh or .vtk) to show beside MESH");
  view_cmd->add_option("-o,--output", out, "the page (.html)")->required();
  view_cmd->add_option("--title", title, "the page's title (default: the file names)");
  add_force(view_cmd);

  tools::Table_command table(app, *align_cmd);  // after align's options: table copies them

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : usage;
  }
  if (table.chosen()) return table.run();
  rd.limits.max_bytes = rd.max_input_mib << 20;

  // Every output is checked before any work.
  std::vector<std::pair<std::string, const char*>> outputs;
  if (!out.empty()) outputs.emplace_back(out, "the output");
  if (!paraview.empty()) outputs.emplace_back(paraview, "the --paraview output");
  std::vector<std::string> inputs = *gen ? std::vector<std::string>{} : std::vector<std::string>{rd.in};
  if (!aligned_in.empty()) inputs.push_back(aligned_in);
  if (const int code = check_outputs(inputs, outputs, force, *view_cmd ? view::page_output_problem : io::output_problem);
      code != ok)
    return code;
  if (*view_cmd)
    if (const std::string why = view::page_unavailable(); !why.empty()) {
      std::cerr << "hexcmap: view: " << why << "\n";
      return refused;
    }

  if (*align_cmd) {
    for (const auto& [given, flag] : {std::pair{align_options.removal_sj_floor > 0, "--removal-sj-floor"},
                                       std::pair{align_options.retry_stretched, "--retry-stretched"},
                                       std::pair{align_cmd->count("--geometry-rings") > 0, "--geometry-rings"}})
      if (given && (order == "search" || geometry_once || no_optimize)) {
        std::cerr << "hexcmap: " << flag
                  << " applies to the greedy order with the geometry step after each removal; not with "
                  << (order == "search" ? "--order search" : geometry_once ? "--geometry-once" : "--no-optimize")
                  << "\n";
        return usage;
      }
    for (const char* flag : {"--beam", "--budget"})
      if (align_cmd->count(flag) > 0 && order != "search") {
        std::cerr << "hexcmap: " << flag << " applies to --order search only\n";
        return usage;
      }
    if (align_cmd->count("--geometry") > 0 && geometry == "reparameterization" && no_optimize) {
      std::cerr << "hexcmap: --geometry reparameterization needs the geometry step; not with --no-optimize\n";
      return usage;
    }
    if (align_cmd->count("--target-hexes") > 0 && no_refine) {
      std::cerr << "hexcmap: --target-hexes is the refinement's target; not with --no-refine\n";
      return usage;
    }
    align_options.removal = removal == "correction" ? Align_removal::correction
                            : removal == "collapse" ? Align_removal::collapse
                                                    : Align_removal::automatic;
    align_options.seed = static_cast<std::uint64_t>(seed);
    const bool collapse_geometry =
        geometry == "collapse" || (no_optimize && align_options.removal == Align_removal::collapse);
    align_options.geometry = collapse_geometry ? Align_geometry::collapse : Align_geometry::reparameterization;
    if (max_removals >= 0) align_options.max_removals = static_cast<std::size_t>(max_removals);
    align_options.beam_width = static_cast<std::size_t>(beam);
    align_options.max_collapses = static_cast<std::size_t>(budget);
    align_options.target_hexes = static_cast<std::size_t>(target_hexes);
    align_options.search = order == "search";
    align_options.optimize = !no_optimize;
    align_options.refine = !no_refine;
    align_options.polish = !no_polish;
    align_options.check_each_removal = !geometry_once;
    if (const std::string problem = align_options_problem(align_options); !problem.empty()) {
      std::cerr << "hexcmap: align: " << problem << "\n";
      return usage;
    }
  }

  if (*gen) {
    const double hexes = generated_hexes(kind, sizes);
    if (hexes > max_generated_hexes) {
      std::cerr << "hexcmap: generate " << kind << " " << sizes[0] << " " << sizes[1] << " " << sizes[2] << ": about "
                << fixed(hexes, 0) << " hexes, more than the " << fixed(max_generated_hexes, 0)
                << " generate writes\n";
      return usage;
    }
    try {
      const Hex_mesh m = kind == "grid"     ? generate::grid(sizes[0], sizes[1], sizes[2])
                         : kind == "column" ? generate::singular_column(sizes[0], sizes[1], sizes[2])
                         : kind == "torus"  ? generate::singular_torus(sizes[0], sizes[1], sizes[2])
                         : kind == "slab"   ? generate::rotated_edge_slab(sizes[0], sizes[2] + 3, sizes[1], sizes[2])
                                            : generate::offset_pillow_pair(sizes[0], sizes[1], sizes[2]);
      io::write_mesh(out, m);
      std::cout << "wrote " << out << ": " << m.points.size() << " vertices, " << m.hexes.size() << " hexes\n";
      return ok;
    } catch (const std::invalid_argument& e) {  // a size out of the generator's range
      std::cerr << "hexcmap: generate: " << e.what() << "\n";
      return usage;
    } catch (const io::Output_error& e) {
      std::cerr << "hexcmap: " << e.what() << "\n";
      return refused;
    }
  }

  const std::string& in = rd.in;
  const bool json = rd.json;
  try {
    Loaded l = load(in, rd.limits);
    if (rd.split_nonmanifold)
      if (const Split_report split = split_nonmanifold(l.mesh); split.changed()) {
        l.read.warnings.push_back(split.summary());
        if (*align_cmd) std::cerr << "hexcmap: warning: " << split.summary() << "\n";
      }
    if (*view_cmd) {  // the analyses of both meshes, then the page, all or nothing
      const auto name = [](const std::string& path) { return std::filesystem::path(path).filename().string(); };
      const Stage_callback stages = [&](const std::string& stage) {
        if (rd.progress) std::cerr << "[hexcmap] " << stage << " ...\n";
      };
      std::vector<view::Page_mesh> meshes;
      meshes.push_back(view::prepare_page_mesh(std::move(l.mesh), name(in), stages));
      if (!aligned_in.empty()) {
        Loaded a = load(aligned_in, rd.limits);
        if (rd.split_nonmanifold)
          if (const Split_report split = split_nonmanifold(a.mesh); split.changed())
            std::cerr << "hexcmap: warning: " << aligned_in << ": " << split.summary() << "\n";
        try {
          meshes.push_back(view::prepare_page_mesh(std::move(a.mesh), name(aligned_in), stages));
        } catch (const Build_error& e) {
          std::cerr << "hexcmap: " << aligned_in << ": " << e.what() << " (hex and vertex ids count from 0 in file order)\n";
          return bad_input;
        }
      }
      std::vector<const view::Page_mesh*> shown;
      for (const auto& m : meshes) {
        if (!m.problem.empty()) {
          std::cerr << "hexcmap: " << m.name << ": " << m.problem << "; nothing written" << report_hint << "\n";
          return internal;
        }
        shown.push_back(&m);
      }
      const view::Page_report r = view::write_page(out, shown, {title});
      std::cout << (json ? view::report_json(r, out) : view::report_text(r, out));
      return ok;
    }
    if (*convert) {
      // Check first: never write a mesh that hexcmap could not read back.
      for (const auto& w : check_hex_mesh(l.mesh)) std::cerr << "hexcmap: warning: " << w << "\n";
      io::write_mesh(out, l.mesh);
      std::cout << "wrote " << out << ": " << l.mesh.points.size() << " vertices, "
                << l.mesh.hexes.size() << " hexes\n";
      return ok;
    }
    const bool show = rd.progress || l.mesh.hexes.size() > 200000;
    const auto t0 = std::chrono::steady_clock::now();
    if (show) std::cerr << "[hexcmap] read " << in << " in " << fixed(l.seconds, 2) << " s\n";
    const Stage_callback announce = [&](const std::string& stage) {
      if (show) std::cerr << "[hexcmap] " << stage << " ... (" << fixed(seconds_since(t0), 2) << " s)\n";
    };
    if (*align_cmd) {
      align_options.stage = [&](const std::string& stage) { announce(stage); };
      align_options.progress = [&](const Align_step& s) {
        std::cerr << "[hexcmap] removal " << s.removal << ": width " << s.width << ", W " << fixed(s.weight, 0)
                  << " -> " << s.hexes_after << " hexes, " << s.components_after << " components ("
                  << fixed(seconds_since(t0), 2) << " s)\n";
      };
      Hex_mesh aligned;
      const Align_report r = align(l.mesh, aligned, align_options);
      const auto text = [&](std::ostream& o) { print_align(o, in, out, align_options, r); };
      if (!r.singularity_preserved || !r.components_confirmed)  // never write what the checks refuse
        return report(json, align_json(in, out, align_options, r), text,
                      in + ": the output failed its checks (singularity kept: " +
                          (r.singularity_preserved ? "yes" : "no") + ", components confirmed: " +
                          (r.components_confirmed ? "yes" : "no") + "); nothing written");
      io::write_mesh(out, aligned);
      if (!paraview.empty()) write_base_complex_output(paraview, aligned, analyze_base_complex(aligned));
      if (r.sj_after.inverted > 0)
        std::cerr << "hexcmap: warning: " << r.sj_after.inverted << " inverted hexes left in " << out << "\n";
      return report(json, align_json(in, out, align_options, r), text, "");
    }
    if (*remesh_cmd) {
      remesh_options.target_hexes = static_cast<std::size_t>(remesh_target);
      remesh_options.optimize = !remesh_no_optimize;
      remesh_options.stage = announce;
      Hex_mesh remeshed;
      const Remesh_report r = remesh(l.mesh, remeshed, remesh_options);
      const auto text = [&](std::ostream& o) { print_remesh(o, in, out, r); };
      if (!r.problem.empty())
        return report(json, remesh_json(in, out, r), text, in + ": the re-meshed output failed its checks: " +
                                                                r.problem + "; nothing written", bad_input);
      io::write_mesh(out, remeshed);
      if (r.sj_after.inverted > 0)
        std::cerr << "hexcmap: warning: " << r.sj_after.inverted << " inverted hexes left in " << out << "\n";
      return report(json, remesh_json(in, out, r), text, "");
    }
    if (*sheets) {
      const Sheets_info si = analyze_sheets(l.mesh, alpha, announce);
      announce("correction of each candidate");
      const std::vector<Correction_report> corrections = corrections_of(l.mesh, si);
      return report(json, sheets_json(in, si, corrections), [&](std::ostream& o) { print_sheets(o, in, si, corrections); },
                    si.error.empty() ? "" : in + ": no base-complex: " + si.error);
    }
    if (*base) {
      const Base_complex_info b = analyze_base_complex(l.mesh, announce);
      if (!b.valid) {  // say so, and write nothing
        return report(json, base_complex_json(in, l, b), [&](std::ostream& o) { print_base_complex(o, in, l, b); },
                      in + ": base-complex invariant failed: " + b.validity + (out.empty() ? "" : "; nothing written"));
      }
      if (!out.empty()) write_base_complex_output(out, l.mesh, b);
      return report(json, base_complex_json(in, l, b), [&](std::ostream& o) { print_base_complex(o, in, l, b); }, "");
    }
    const Mesh_info m = analyze_mesh(l.mesh, announce);
    if (!m.valid)
      return report(json, info_json(in, l, m), [&](std::ostream& o) { print_info(o, in, l, m); },
                    in + ": invalid map: " + m.validity + (out.empty() ? "" : "; nothing written"));
    if (!out.empty()) write_info_output(out, l.mesh, m);
    return report(json, info_json(in, l, m), [&](std::ostream& o) { print_info(o, in, l, m); }, "");
  } catch (const io::Input_error& e) {
    std::cerr << "hexcmap: " << e.what() << "\n";
    return bad_input;
  } catch (const Build_error& e) {
    std::cerr << "hexcmap: " << in << ": " << e.what() << " (hex and vertex ids count from 0 in file order)\n";
    return bad_input;
  } catch (const Internal_error& e) {
    std::cerr << "hexcmap: " << in << ": internal error: " << e.what() << report_hint << "\n";
    return internal;
  } catch (const std::bad_alloc&) {
    std::cerr << "hexcmap: " << in << ": out of memory\n";
    return refused;
  } catch (const io::Output_error& e) {  // "cannot write 'X': ..."
    std::cerr << "hexcmap: " << e.what() << "\n";
    return refused;
  } catch (const std::exception& e) {
    std::cerr << "hexcmap: " << in << ": internal error: " << e.what() << report_hint << "\n";
    return internal;
  }
}
