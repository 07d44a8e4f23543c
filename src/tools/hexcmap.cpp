// hexcmap -- command-line tool.  Subcommands: info, base-complex, sheets,
// align, remesh, convert, generate, view, table (table.cpp).  The exit
// statuses are those of cli.h (Exit); the reports' text and JSON are in
// reports.cpp.  Each subcommand adds its options (add_*), checks what the
// parser cannot (settle_*, before any work) and runs (run_*).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "cli.h"
#include "hexcmap/align/align.h"
#include "hexcmap/cmap/build_error.h"
#include "hexcmap/cmap/internal_error.h"
#include "hexcmap/cmap/split_nonmanifold.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/view/page.h"
#include "reports.h"
#include "table.h"

namespace hexcmap::tools {
namespace {

const std::vector<std::string> subcommands = {"info",    "base-complex", "sheets", "align", "remesh",
                                              "convert", "generate",     "view",   "table"};

/// The output every writing command has, and --force.
struct Writing {
  std::string out;
  bool force = false;
  void add_force(CLI::App* c) {
    c->add_flag("--force", force, "write an output even over an input or another output")->group("Output");
  }
};

/// `align`'s options as the command line gives them.
struct Align_command {
  CLI::App* cmd = nullptr;
  Align_options options;
  std::string order = "greedy", removal = "auto", paraview;
  bool no_optimize = false;
  std::int64_t max_removals = -1, target_hexes = 0, seed = 0;
};

void add_align(CLI::App& app, Reading& rd, Writing& w, Align_command& a) {
  a.cmd = mesh_command(app, "align",
                       "remove misaligned singularities (§4), re-parameterize (§5) and write the aligned mesh, with "
                       "the paper's Table 1 row",
                       rd);
  CLI::App* c = a.cmd;
  c->add_option("-p", a.max_removals, "remove at most N candidates (default: all)")
      ->check(whole_in(0, std::numeric_limits<std::int64_t>::max()))
      ->group("Removal");
  c->add_option("--alpha", a.options.alpha, "weight of the width in W = A + alpha T^2 + N (default 6)")
      ->check(finite_in(0, HUGE_VAL))
      ->group("Removal");
  c->add_option("--removal", a.removal,
                "correction (§4.4: each candidate onto a zig-zag quad surface through its singularities; the "
                "singular curves do not move), collapse (each sheet collapsed onto its middle, the geometry "
                "restored) or auto (default: correction; collapse with --order search, or when the correction "
                "removes no candidate)")
      ->check(CLI::IsMember({"auto", "collapse", "correction"}))
      ->group("Removal");
  c->add_option("--order", a.order,
                "greedy (by W, the paper) or search (collapse: a beam over removal orders, never worse than "
                "greedy; backs off a removal that leaves hexes inverted)")
      ->check(CLI::IsMember({"greedy", "search"}))
      ->group("Removal");
  c->add_option("--seed", a.seed, "correction: seed of the coins among equally good patch corners (default 0)")
      ->check(whole_in(0, std::numeric_limits<std::int64_t>::max()))
      ->group("Removal");
  c->add_option("--target-hexes", a.target_hexes, "hex count the re-parameterization aims at (default: the input's)")
      ->check(whole_in(1, static_cast<std::int64_t>(max_target_hexes)))
      ->group("Geometry");
  add_feature_angle(c, a.options.feature_angle)->group("Geometry");
  c->add_flag("--no-optimize", a.no_optimize,
              "no geometry stage: write the positions the removal leaves (no re-parameterization)")
      ->group("Geometry");
  c->add_option("-o,--output", w.out, "aligned mesh (.mesh or .vtk)")->required()->group("Output");
  add_report_flags(c, rd);
  c->add_option("--paraview", a.paraview,
                "also write the output with its base-complex (.vtk: component / block arrays, B-edges as lines; "
                ".mesh: ref = component)")
      ->group("Output");
  w.add_force(c);
}

/// The options the library takes, from the command line's; prints the
/// library's refusal and returns `usage`, or returns `ok`.
int settle_align(Align_command& a) {
  Align_options& o = a.options;
  o.removal = a.removal == "correction" ? Align_removal::correction
              : a.removal == "collapse" ? Align_removal::collapse
                                        : Align_removal::automatic;
  o.seed = static_cast<std::uint64_t>(a.seed);
  if (a.max_removals >= 0) o.max_removals = static_cast<std::size_t>(a.max_removals);
  o.target_hexes = static_cast<std::size_t>(a.target_hexes);
  o.search = a.order == "search";
  o.optimize = !a.no_optimize;
  if (const std::string problem = align_options_problem(o); !problem.empty()) {
    std::cerr << "hexcmap: align: " << problem << "\n";
    return usage;
  }
  return ok;
}

int run_align(Align_command& a, const Loaded& l, const std::string& in, const std::string& out, bool json,
              const Stage_callback& announce, std::chrono::steady_clock::time_point t0) {
  Align_options& o = a.options;
  o.stage = [&](const std::string& stage) { announce(stage); };
  o.progress = [&](const Align_step& s) {
    std::cerr << "[hexcmap] removal " << s.removal << ": width " << s.width << ", W " << fixed(s.weight, 0) << " -> "
              << s.hexes_after << " hexes, " << s.components_after << " components (" << fixed(seconds_since(t0), 2)
              << " s)\n";
  };
  Hex_mesh aligned;
  const Align_report r = align(l.mesh, aligned, o);
  const auto text = [&](std::ostream& s) { print_align(s, in, out, o, r); };
  if (!r.singularity_preserved || !r.components_confirmed)  // never write what the checks refuse
    return report(json, align_json(in, out, o, r), text,
                  in + ": the output failed its checks (singularity kept: " + (r.singularity_preserved ? "yes" : "no") +
                      ", components confirmed: " + (r.components_confirmed ? "yes" : "no") + "); nothing written");
  io::write_mesh(out, aligned);
  if (!a.paraview.empty()) write_base_complex_output(a.paraview, aligned, analyze_base_complex(aligned));
  if (r.sj_after.inverted > 0)
    std::cerr << "hexcmap: warning: " << r.sj_after.inverted << " inverted hexes left in " << out << "\n";
  return report(json, align_json(in, out, o, r), text, "");
}

/// `remesh`'s options as the command line gives them.
struct Remesh_command {
  CLI::App* cmd = nullptr;
  Remesh_options options;
  std::int64_t target = 0;
  bool no_optimize = false;
};

void add_remesh(CLI::App& app, Reading& rd, Writing& w, Remesh_command& m) {
  m.cmd = mesh_command(app, "remesh",
                       "re-mesh a hex mesh from its own base-complex (§5.1-5.2): same structure, a chosen hex count",
                       rd);
  m.cmd->add_option("-o,--output", w.out, "re-meshed mesh (.mesh or .vtk)")->required()->group("Output");
  m.cmd->add_option("--target-hexes", m.target, "hex count to aim at (default: the input's)")
      ->check(whole_in(1, static_cast<std::int64_t>(max_target_hexes)));
  add_feature_angle(m.cmd, m.options.feature_angle);
  m.cmd->add_flag("--no-optimize", m.no_optimize,
                  "write the sampled positions as they are (no projection, untangling or smoothing)");
  add_report_flags(m.cmd, rd);
  w.add_force(m.cmd);
}

int run_remesh(Remesh_command& m, Hex_mesh& mesh, const std::string& in, const std::string& out, bool json,
               const Stage_callback& announce) {
  m.options.target_hexes = static_cast<std::size_t>(m.target);
  m.options.optimize = !m.no_optimize;
  m.options.stage = announce;
  Hex_mesh remeshed;
  const Remesh_report r = remesh(mesh, remeshed, m.options);
  const auto text = [&](std::ostream& o) { print_remesh(o, in, out, r); };
  if (!r.problem.empty())
    return report(json, remesh_json(in, out, r), text,
                  in + ": the re-meshed output failed its checks: " + r.problem + "; nothing written", bad_input);
  io::write_mesh(out, remeshed);
  if (r.sj_after.inverted > 0)
    std::cerr << "hexcmap: warning: " << r.sj_after.inverted << " inverted hexes left in " << out << "\n";
  return report(json, remesh_json(in, out, r), text, "");
}

/// `generate`'s arguments.
struct Generate_command {
  CLI::App* cmd = nullptr;
  std::string kind;
  std::vector<int> sizes;
};

/// The most hexes `generate` writes: its arrays and file stay within a few GB.
constexpr double max_generated_hexes = 1e8;

void add_generate(CLI::App& app, Writing& w, Generate_command& g) {
  g.cmd = app.add_subcommand("generate", "write a generated mesh of known structure");
  g.cmd->add_option("KIND", g.kind,
                    "grid NX NY NZ | column N S LAYERS | torus N S SEGMENTS | pillow-pair W H OFFSET "
                    "(two pillowed boxes OFFSET layers apart: a misaligned pair) | slab NX LAYERS OFFSET (two edge "
                    "rotations OFFSET layers apart: offset 3-5 pairs the correction removes)")
      ->required()
      ->check(CLI::IsMember({"grid", "column", "torus", "pillow-pair", "slab"}));
  g.cmd->add_option("SIZES", g.sizes, "three sizes")->required()->expected(3);
  g.cmd->add_option("-o,--output", w.out, "output mesh (.mesh or .vtk)")->required();
  w.add_force(g.cmd);
}

/// Hexes a generator would make (an upper bound), in double so that nothing wraps.
double generated_hexes(const std::string& kind, const std::vector<int>& n) {
  const double a = n[0], b = n[1], c = n[2];
  if (kind == "pillow-pair") return 2 * (2 * a + 3) * (a + 2) * (b + c + 2);
  if (kind == "slab") return a * b * (c + 3);
  return a * b * c;
}

int run_generate(const Generate_command& g, const std::string& out) {
  const std::vector<int>& n = g.sizes;
  const double hexes = generated_hexes(g.kind, n);
  if (hexes > max_generated_hexes) {
    std::cerr << "hexcmap: generate " << g.kind << " " << n[0] << " " << n[1] << " " << n[2] << ": about "
              << fixed(hexes, 0) << " hexes, more than the " << fixed(max_generated_hexes, 0) << " generate writes\n";
    return usage;
  }
  try {
    const Hex_mesh m = g.kind == "grid"     ? generate::grid(n[0], n[1], n[2])
                       : g.kind == "column" ? generate::singular_column(n[0], n[1], n[2])
                       : g.kind == "torus"  ? generate::singular_torus(n[0], n[1], n[2])
                       : g.kind == "slab"   ? generate::rotated_edge_slab(n[0], n[2] + 3, n[1], n[2])
                                            : generate::offset_pillow_pair(n[0], n[1], n[2]);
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

/// `view`'s arguments.
struct View_command {
  CLI::App* cmd = nullptr;
  std::string aligned_in, title;
};

void add_view(CLI::App& app, Reading& rd, Writing& w, View_command& v) {
  v.cmd = mesh_command(app, "view",
                       "write one self-contained HTML page of a mesh's structure (with ALIGNED: the pair side by "
                       "side and its Table 1 row)",
                       rd);
  v.cmd->add_option("ALIGNED", v.aligned_in, "aligned mesh (.mesh or .vtk) to show beside MESH");
  v.cmd->add_option("-o,--output", w.out, "the page (.html)")->required();
  v.cmd->add_option("--title", v.title, "the page's title (default: the file names)");
  add_report_flags(v.cmd, rd);
  w.add_force(v.cmd);
}

/// The mesh at `path` split where non-manifold when asked (the warning to
/// stderr, prefixed by `name` when given, and into the read report).
void split_if_asked(const Reading& rd, Loaded& l, const std::string& name, bool to_stderr) {
  if (!rd.split_nonmanifold) return;
  if (const Split_report split = split_nonmanifold(l.mesh); split.changed()) {
    l.read.warnings.push_back(split.summary());
    if (to_stderr) std::cerr << "hexcmap: warning: " << (name.empty() ? "" : name + ": ") << split.summary() << "\n";
  }
}

/// The analyses of both meshes, then the page, all or nothing.
int run_view(const View_command& v, const Reading& rd, Loaded& l, const std::string& out) {
  const auto name = [](const std::string& path) { return std::filesystem::path(path).filename().string(); };
  const Stage_callback stages = [&](const std::string& stage) {
    if (rd.progress) std::cerr << "[hexcmap] " << stage << " ...\n";
  };
  std::vector<view::Page_mesh> meshes;
  meshes.push_back(view::prepare_page_mesh(std::move(l.mesh), name(rd.in), stages));
  if (!v.aligned_in.empty()) {
    Loaded a = load(v.aligned_in, rd.limits);
    split_if_asked(rd, a, v.aligned_in, true);
    try {
      meshes.push_back(view::prepare_page_mesh(std::move(a.mesh), name(v.aligned_in), stages));
    } catch (const Build_error& e) {
      std::cerr << "hexcmap: " << v.aligned_in << ": " << e.what() << " (hex and vertex ids count from 0 in file order)\n";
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
  const view::Page_report r = view::write_page(out, shown, {v.title});
  std::cout << (rd.json ? view::report_json(r, out) : view::report_text(r, out));
  return ok;
}

/// The commands that analyse one mesh and may write it annotated.
struct Analysis_commands {
  CLI::App *info = nullptr, *base = nullptr, *sheets = nullptr, *convert = nullptr;
  double alpha = 6.0;  ///< of sheets
};

/// A command that analyses MESH and may also write it annotated (-o).
CLI::App* analysis_command(CLI::App& app, Reading& rd, Writing& w, const char* name, const char* what,
                           const char* output) {
  CLI::App* c = mesh_command(app, name, what, rd);
  c->add_option("-o,--output", w.out, output);
  add_report_flags(c, rd);
  w.add_force(c);
  return c;
}

void add_analyses(CLI::App& app, Reading& rd, Writing& w, Analysis_commands& a) {
  a.info = analysis_command(app, rd, w, "info", "singularity structure, topology and quality of a hex mesh",
                            "also write the mesh with its singular curves: .vtk with a scaled_jacobian array and the "
                            "curves as lines with valence; .mesh with the curves as Edges (ref = valence)");
  a.base = analysis_command(app, rd, w, "base-complex", "the base-complex (§3.2): nodes, edges, faces, components, blocks",
                            "also write the mesh with its base-complex: .vtk with component / block arrays and B-edges "
                            "as lines with singular / valence; .mesh with ref = component and B-edges as Edges (ref = "
                            "valence)");
  a.sheets = mesh_command(app, "sheets", "base-complex sheets, valid-removal candidates and their rank (§4.1-4.3)", rd);
  a.sheets->add_option("--alpha", a.alpha, "weight of the width in W = A + alpha T^2 + N (default 6)")
      ->check(finite_in(0, HUGE_VAL));
  add_report_flags(a.sheets, rd);
  a.convert = app.add_subcommand("convert", "convert between .mesh and .vtk");
  a.convert->add_option("IN", rd.in, "input mesh")->required();
  a.convert->add_option("OUT", w.out, "output mesh (.mesh or .vtk)")->required();
  w.add_force(a.convert);
}

int run_analysis(const Analysis_commands& a, Loaded& l, const std::string& in, const std::string& out, bool json,
                 const Stage_callback& announce) {
  if (*a.convert) {
    // Check first: never write a mesh that hexcmap could not read back.
    for (const auto& w : check_hex_mesh(l.mesh)) std::cerr << "hexcmap: warning: " << w << "\n";
    io::write_mesh(out, l.mesh);
    std::cout << "wrote " << out << ": " << l.mesh.points.size() << " vertices, " << l.mesh.hexes.size() << " hexes\n";
    return ok;
  }
  if (*a.sheets) {
    const Sheets_info si = analyze_sheets(l.mesh, a.alpha, announce);
    announce("correction of each candidate");
    const std::vector<Correction_report> corrections = corrections_of(l.mesh, si);
    return report(json, sheets_json(in, si, corrections), [&](std::ostream& o) { print_sheets(o, in, si, corrections); },
                  si.error.empty() ? "" : in + ": no base-complex: " + si.error);
  }
  const std::string nothing = out.empty() ? "" : "; nothing written";
  if (*a.base) {
    const Base_complex_info b = analyze_base_complex(l.mesh, announce);
    const auto text = [&](std::ostream& o) { print_base_complex(o, in, l, b); };
    if (!b.valid)  // say so, and write nothing
      return report(json, base_complex_json(in, l, b), text, in + ": base-complex invariant failed: " + b.validity + nothing);
    if (!out.empty()) write_base_complex_output(out, l.mesh, b);
    return report(json, base_complex_json(in, l, b), text, "");
  }
  const Mesh_info m = analyze_mesh(l.mesh, announce);
  const auto text = [&](std::ostream& o) { print_info(o, in, l, m); };
  if (!m.valid) return report(json, info_json(in, l, m), text, in + ": invalid map: " + m.validity + nothing);
  if (!out.empty()) write_info_output(out, l.mesh, m);
  return report(json, info_json(in, l, m), text, "");
}

/// Every command that reads a mesh: read it, run the command, and map the
/// errors to exit statuses.
int run_on_mesh(const Reading& rd, const std::string& out, Analysis_commands& an, Align_command& al,
                Remesh_command& re, const View_command& vw) {
  const std::string& in = rd.in;
  try {
    Loaded l = load(in, rd.limits);
    split_if_asked(rd, l, "", al.cmd->parsed() || an.convert->parsed());
    if (*vw.cmd) return run_view(vw, rd, l, out);
    const bool show = rd.progress || l.mesh.hexes.size() > 200000;
    const auto t0 = std::chrono::steady_clock::now();
    if (show && !*an.convert) std::cerr << "[hexcmap] read " << in << " in " << fixed(l.seconds, 2) << " s\n";
    const Stage_callback announce = [&](const std::string& stage) {
      if (show) std::cerr << "[hexcmap] " << stage << " ... (" << fixed(seconds_since(t0), 2) << " s)\n";
    };
    if (*al.cmd) return run_align(al, l, in, out, rd.json, announce, t0);
    if (*re.cmd) return run_remesh(re, l.mesh, in, out, rd.json, announce);
    return run_analysis(an, l, in, out, rd.json, announce);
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

}  // namespace
}  // namespace hexcmap::tools

int main(int argc, char** argv) {
  using namespace hexcmap::tools;
  hexcmap::io::remove_temporaries_on_signals();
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
  app.fallthrough();  // the reading options, after the subcommand too
  Reading rd;
  add_reading_options(app, rd);
  unsigned threads = 0;
  app.add_option("--threads", threads,
                 "threads of the parallel parts (untangling, smoothing, structure domains, Hausdorff ratio; default: all cores)")
      ->check(CLI::Range(1u, 256u))
      ->group("Parallelism");
  Writing w;
  Analysis_commands an;
  add_analyses(app, rd, w, an);
  Align_command al;
  add_align(app, rd, w, al);
  Remesh_command re;
  add_remesh(app, rd, w, re);
  Generate_command gen;
  add_generate(app, w, gen);
  View_command vw;
  add_view(app, rd, w, vw);
  Table_command table(app, *al.cmd);  // after align's options: table copies them

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? ok : usage;
  }
  std::optional<tbb::global_control> thread_limit;
  if (threads > 0) thread_limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
  if (table.chosen()) return table.run();
  rd.limits.max_bytes = rd.max_input_mib << 20;

  // Every output is checked before any work.
  std::vector<std::pair<std::string, const char*>> outputs;
  if (!w.out.empty()) outputs.emplace_back(w.out, "the output");
  if (!al.paraview.empty()) outputs.emplace_back(al.paraview, "the --paraview output");
  std::vector<std::string> inputs = *gen.cmd ? std::vector<std::string>{} : std::vector<std::string>{rd.in};
  if (!vw.aligned_in.empty()) inputs.push_back(vw.aligned_in);
  if (const int code = check_outputs(inputs, outputs, w.force,
                                     *vw.cmd ? hexcmap::view::page_output_problem : hexcmap::io::output_problem);
      code != ok)
    return code;
  if (*vw.cmd)
    if (const std::string why = hexcmap::view::page_unavailable(); !why.empty()) {
      std::cerr << "hexcmap: view: " << why << "\n";
      return refused;
    }
  if (*al.cmd)
    if (const int code = settle_align(al); code != ok) return code;
  if (*gen.cmd) return run_generate(gen, w.out);
  return run_on_mesh(rd, w.out, an, al, re, vw);
}
