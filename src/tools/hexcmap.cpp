// hexcmap -- command-line tool.  Subcommands: info, base-complex, sheets,
// align, convert, generate.
// Exit status: 0 success; 1 bad input (unreadable file, not a manifold hex
// mesh, invalid map); 2 usage error.
#include <unistd.h>

#include <chrono>
#include <functional>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "hexcmap/align/align.h"
#include "hexcmap/cmap/build_error.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/mesh_info.h"
#include "hexcmap/report/sheets_info.h"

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

Loaded load(const std::string& path) {
  Loaded l;
  const auto t0 = std::chrono::steady_clock::now();
  l.mesh = io::read_mesh(path, &l.read);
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

/// Hexes with their scaled Jacobian, and singular curves as poly-lines with
/// their valence and kind, for ParaView.
void write_info_vtk(const std::string& out, const Hex_mesh& mesh, const Mesh_info& m) {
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
  io::write_vtk(out, mesh, {sj, valence, boundary}, lines);
}

/// A hex map touches about 1.4 KB per hex of fresh memory; on this kind of
/// machine the page faults cost more than building the darts (4.6 vs 1.2 us
/// per hex for 1M hexes).  glibc backs its heap with transparent huge pages
/// when the tunable glibc.malloc.hugetlb=1 is set, which it reads only at
/// start-up: so the tool re-executes itself once with it set.  Set
/// HEXCMAP_NO_HUGEPAGES=1 to opt out; if the re-exec fails, it runs as is.
void request_transparent_huge_pages(char** argv) {
  if (std::getenv("HEXCMAP_NO_HUGEPAGES") || std::getenv("HEXCMAP_REEXECUTED")) return;
  std::string tunables = std::getenv("GLIBC_TUNABLES") ? std::getenv("GLIBC_TUNABLES") : "";
  if (tunables.find("glibc.malloc.hugetlb") != std::string::npos) return;
  tunables += (tunables.empty() ? "" : ":") + std::string("glibc.malloc.hugetlb=1");
  ::setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  ::setenv("HEXCMAP_REEXECUTED", "1", 1);
  ::execv("/proc/self/exe", argv);
  ::unsetenv("HEXCMAP_REEXECUTED");  // exec failed: carry on without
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
/// `singular` and `valence`: in ParaView the blocks show coloured.
void write_base_complex_vtk(const std::string& out, const Hex_mesh& mesh, const Base_complex_info& b) {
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
  io::write_vtk(out, mesh, {component, block, singular, valence}, lines);
}

Json sheets_json(const std::string& path, const Sheets_info& s) {
  Json j;
  j["file"] = path;
  j["hexes"] = s.hexes;
  j["components"] = s.components;
  j["alpha"] = s.alpha;
  j["candidates"] = s.candidates;
  Json rows = Json::array();
  for (const auto& r : s.sheets)
    rows.push_back({{"candidate", r.candidate}, {"reason", r.reason}, {"blocks", r.blocks},
                    {"b_edges", r.b_edges}, {"A", r.area}, {"T", r.width}, {"N", r.outside},
                    {"W", r.weight}, {"orientable", r.orientable},
                    {"self_intersecting", r.self_intersecting}});
  j["sheets"] = rows;
  if (!s.error.empty()) j["error"] = s.error;
  Json times;
  for (const auto& t : s.times) times[t.stage] = t.seconds;
  j["seconds"] = times;
  return j;
}

void print_sheets(std::ostream& o, const std::string& path, const Sheets_info& s) {
  o << path << ": " << s.sheets.size() << " base-complex sheets, " << s.candidates
    << " candidates (alpha " << s.alpha << ", " << s.components << " components)\n";
  if (!s.error.empty()) o << "  no sheets: " << s.error << "\n";
  o << "  rank  blocks  B-edges      A     T     N         W  status\n";
  for (std::size_t i = 0; i < s.sheets.size(); ++i) {
    const auto& r = s.sheets[i];
    char line[160];
    std::snprintf(line, sizeof line, "  %4zu  %6zu  %7zu  %5zu  %4zu  %4zu  %8.0f  ", i + 1, r.blocks,
                  r.b_edges, r.area, r.width, r.outside, r.weight);
    o << line << (r.candidate ? "candidate" : "not a candidate: " + r.reason) << "\n";
  }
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
  j["rolled_back"] = r.rolled_back;
  j["kept_stretched"] = r.kept_stretched;
  j["polished"] = r.polished;
  j["seconds"] = r.seconds;
  j["stage_seconds"] = {
      {"removals", r.seconds_removals}, {"geometry", r.seconds_geometry}, {"refinement", r.seconds_refinement}};
  return j;
}

void print_align(std::ostream& o, const std::string& in, const std::string& out, const Align_options& opt,
                 const Align_report& r) {
  o << in << " -> " << out << " (" << (opt.search ? "search" : "greedy") << " order)\n";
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
  o << "  boundary features: " << r.feature_corners << " corners, " << r.feature_curve_vertices
    << " feature-curve vertices\n";
  o << "  stopped: " << r.stopped << "\n";
  o << "  time " << fixed(r.seconds, 2) << " s (removals " << fixed(r.seconds_removals, 2) << " s, geometry "
    << fixed(r.seconds_geometry, 2) << " s, refinement " << fixed(r.seconds_refinement, 2) << " s)\n";
}

/// A subcommand reading one mesh, with the options every such command has.
CLI::App* mesh_command(CLI::App& app, const char* name, const char* what, std::string& in,
                       bool& json, bool& progress) {
  auto* c = app.add_subcommand(name, what);
  c->add_option("MESH", in, "input mesh (.mesh or .vtk)")->required();
  c->add_flag("--json", json, "print JSON instead of text");
  c->add_flag("--progress", progress, "print each stage on stderr as it starts");
  return c;
}

/// Prints the JSON or the text of a report; a non-empty `failure` goes to
/// stderr and makes the exit status 1.
int report(bool json, const Json& j, const std::function<void(std::ostream&)>& text,
           const std::string& failure) {
  if (json)
    std::cout << j.dump(2) << "\n";
  else
    text(std::cout);
  if (failure.empty()) return 0;
  std::cerr << "hexcmap: " << failure << "\n";
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  request_transparent_huge_pages(argv);
  CLI::App app{"hexcmap: hex-mesh structure toolkit (Gao, Deng, Chen 2015)"};
  app.require_subcommand(1);
  bool json = false, progress = false;
  std::string in, out;

  auto* info = mesh_command(app, "info", "singularity structure, topology and quality of a hex mesh",
                            in, json, progress);
  info->add_option("-o,--output", out, "also write a VTK file: hexes with scaled_jacobian, "
                                       "singular curves as lines with valence");

  auto* base = mesh_command(app, "base-complex",
                            "the base-complex (§3.2): nodes, edges, faces, components, blocks", in, json,
                            progress);
  base->add_option("-o,--output", out, "also write a VTK file: hexes with component / block, "
                                       "B-edges as lines with singular / valence");

  double alpha = 6.0;
  auto* sheets = mesh_command(app, "sheets",
                              "base-complex sheets, valid-removal candidates and their rank (§4.1-4.3)",
                              in, json, progress);
  sheets->add_option("--alpha", alpha, "weight of the width in W = A + alpha T^2 + N (default 6)");

  Align_options align_options;
  std::string order = "greedy", paraview;
  bool no_optimize = false;
  auto* align_cmd = mesh_command(app, "align",
                                 "remove misaligned singularities (§4) and write the aligned mesh, with the "
                                 "paper's Table 1 row",
                                 in, json, progress);
  align_cmd->add_option("-o,--output", out, "aligned mesh (.mesh or .vtk)")->required();
  align_cmd->add_option("-p", align_options.max_removals, "remove at most N candidates (default: all)");
  align_cmd->add_option("--alpha", align_options.alpha, "weight of the width in W = A + alpha T^2 + N (default 6)");
  align_cmd->add_option("--order", order, "greedy (by W, the paper) or search (beam over removal orders, never worse than greedy; backs off a removal that leaves hexes inverted)")
      ->check(CLI::IsMember({"greedy", "search"}));
  align_cmd->add_option("--beam", align_options.beam_width, "beam width of --order search (default 1)");
  align_cmd->add_option("--budget", align_options.max_collapses, "trial collapses of --order search (default 400)");
  align_cmd->add_option("--feature-angle", align_options.feature_angle,
                        "dihedral angle (degrees) above which a boundary edge is a feature (default 35)");
  align_cmd->add_flag("--no-optimize", no_optimize, "skip the geometry step (positions as the collapse leaves them)");
  bool no_refine = false, no_polish = false;
  align_cmd->add_flag("--no-refine", no_refine, "never split sheets after the removals");
  align_cmd->add_flag("--no-polish", no_polish, "no final max-min polish of the scaled Jacobian");
  bool geometry_once = false;
  align_cmd->add_flag("--geometry-once", geometry_once,
                      "greedy: restore the geometry once after all removals, and keep a removal it leaves hexes "
                      "inverted after (default: after every removal, rolling such a removal back)");
  align_cmd->add_option("--removal-sj-floor", align_options.removal_sj_floor,
                        "greedy: also roll back a removal after which the geometry step leaves the scaled Jacobian "
                        "min below X (default 0: only a removal that leaves hexes inverted)")
      ->check(CLI::Range(0.0, 1.0));
  align_cmd->add_flag("--retry-stretched", align_options.retry_stretched,
                      "greedy: before rolling a removal back, do it again with the stretched placement (the blocks "
                      "beside the sheet fill its layers) and keep it if the geometry step then passes");
  align_cmd->add_option("--geometry-rings", align_options.geometry_rings,
                        "greedy: the geometry step after a removal moves only the vertices within N rings of hexes "
                        "of the hexes it changed (default 12; -1: every vertex)")
      ->check(CLI::Range(-1, 1000000));
  align_cmd->add_option("--target-hexes", align_options.target_hexes,
                        "hex count the refinement aims at when it runs (default: the input's)");
  align_cmd->add_option("--paraview", paraview, "also write a VTK file of the output: hexes with component / block, "
                                                "B-edges as lines with singular / valence");

  auto* convert = app.add_subcommand("convert", "convert between .mesh and .vtk");
  convert->add_option("IN", in, "input mesh")->required();
  convert->add_option("OUT", out, "output mesh (.mesh or .vtk)")->required();

  std::string kind;
  std::vector<int> sizes;
  auto* gen = app.add_subcommand("generate", "write a generated mesh of known structure");
  gen->add_option("KIND", kind,
                  "grid NX NY NZ | column N S LAYERS | torus N S SEGMENTS | pillow-pair W H OFFSET "
                  "(two pillowed boxes OFFSET layers apart: a misaligned pair)")
      ->required()
      ->check(CLI::IsMember({"grid", "column", "torus", "pillow-pair"}));
  gen->add_option("SIZES", sizes, "three sizes")->required()->expected(3);
  gen->add_option("-o,--output", out, "output mesh (.mesh or .vtk)")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*gen) {
      const Hex_mesh m = kind == "grid"     ? generate::grid(sizes[0], sizes[1], sizes[2])
                         : kind == "column" ? generate::singular_column(sizes[0], sizes[1], sizes[2])
                         : kind == "torus"  ? generate::singular_torus(sizes[0], sizes[1], sizes[2])
                                            : generate::offset_pillow_pair(sizes[0], sizes[1], sizes[2]);
      io::write_mesh(out, m);
      std::cout << "wrote " << out << ": " << m.points.size() << " vertices, " << m.hexes.size()
                << " hexes\n";
      return 0;
    }
    Loaded l = load(in);
    if (*convert) {
      // Check first: never write a mesh that hexcmap could not read back.
      for (const auto& w : check_hex_mesh(l.mesh)) std::cerr << "hexcmap: warning: " << w << "\n";
      io::write_mesh(out, l.mesh);
      std::cout << "wrote " << out << ": " << l.mesh.points.size() << " vertices, "
                << l.mesh.hexes.size() << " hexes\n";
      return 0;
    }
    const bool show = progress || l.mesh.hexes.size() > 200000;
    const auto t0 = std::chrono::steady_clock::now();
    if (show) std::cerr << "[hexcmap] read " << in << " in " << fixed(l.seconds, 2) << " s\n";
    const Stage_callback announce = [&](const std::string& stage) {
      if (show) std::cerr << "[hexcmap] " << stage << " ... (" << fixed(seconds_since(t0), 2) << " s)\n";
    };
    if (*align_cmd) {
      for (const auto& [given, flag] : {std::pair{align_options.removal_sj_floor > 0, "--removal-sj-floor"},
                                         std::pair{align_options.retry_stretched, "--retry-stretched"},
                                         std::pair{align_cmd->count("--geometry-rings") > 0, "--geometry-rings"}})
        if (given && (order == "search" || geometry_once || no_optimize)) {
          std::cerr << "hexcmap: " << flag
                    << " applies to the greedy order with the geometry step after each removal; not with "
                    << (order == "search" ? "--order search" : geometry_once ? "--geometry-once" : "--no-optimize")
                    << "\n";
          return 2;
        }
      align_options.search = order == "search";
      align_options.optimize = !no_optimize;
      align_options.refine = !no_refine;
      align_options.polish = !no_polish;
      align_options.check_each_removal = !geometry_once;
      align_options.stage = [&](const std::string& stage) { announce(stage); };
      align_options.progress = [&](const Align_step& s) {
        std::cerr << "[hexcmap] removal " << s.removal << ": width " << s.width << ", W " << fixed(s.weight, 0)
                  << " -> " << s.hexes_after << " hexes, " << s.components_after << " components ("
                  << fixed(seconds_since(t0), 2) << " s)\n";
      };
      Hex_mesh aligned;
      const Align_report r = align(l.mesh, aligned, align_options);
      if (!r.singularity_preserved || !r.components_confirmed)  // never write what the checks refuse
        return report(json, align_json(in, out, align_options, r),
                      [&](std::ostream& o) { print_align(o, in, out, align_options, r); },
                      in + ": the output failed its checks (singularity kept: " +
                          (r.singularity_preserved ? "yes" : "no") + ", components confirmed: " +
                          (r.components_confirmed ? "yes" : "no") + "); nothing written");
      io::write_mesh(out, aligned);
      if (!paraview.empty()) write_base_complex_vtk(paraview, aligned, analyze_base_complex(aligned));
      if (r.sj_after.inverted > 0)
        std::cerr << "hexcmap: warning: " << r.sj_after.inverted << " inverted hexes left in " << out << "\n";
      return report(json, align_json(in, out, align_options, r),
                    [&](std::ostream& o) { print_align(o, in, out, align_options, r); }, "");
    }
    if (*sheets) {
      const Sheets_info si = analyze_sheets(l.mesh, alpha, announce);
      return report(json, sheets_json(in, si), [&](std::ostream& o) { print_sheets(o, in, si); },
                    si.error.empty() ? "" : in + ": no base-complex: " + si.error);
    }
    if (*base) {
      const Base_complex_info b = analyze_base_complex(l.mesh, announce);
      if (!out.empty()) write_base_complex_vtk(out, l.mesh, b);
      return report(json, base_complex_json(in, l, b),
                    [&](std::ostream& o) { print_base_complex(o, in, l, b); },
                    b.valid ? "" : in + ": base-complex invariant failed: " + b.validity);
    }
    const Mesh_info m = analyze_mesh(l.mesh, announce);
    if (!out.empty()) write_info_vtk(out, l.mesh, m);
    return report(json, info_json(in, l, m), [&](std::ostream& o) { print_info(o, in, l, m); },
                  m.valid ? "" : in + ": invalid map: " + m.validity);
  } catch (const io::Input_error& e) {
    std::cerr << "hexcmap: " << e.what() << "\n";
  } catch (const Build_error& e) {
    std::cerr << "hexcmap: " << in << ": " << e.what()
              << " (hex and vertex ids count from 0 in file order)\n";
  } catch (const std::exception& e) {
    std::cerr << "hexcmap: " << e.what() << "\n";
  }
  return 1;
}
