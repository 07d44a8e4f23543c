// hexcmap/view/page.h -- `hexcmap view`: one self-contained HTML page that
// shows a hex mesh's structure (and, given an aligned mesh, the pair side by
// side with the paper's Table 1 row), for any browser, offline.
//
// The page holds three.js (Debian's libjs-three, inlined when hexcmap was
// built), the viewer's own script and style (src/view/page/, embedded at
// build time) and the meshes as base64 binary buffers: points quantized to
// 16 bits per coordinate in a frame shared by the meshes, hexes, faces with
// the hexes on both sides, per-hex component, block and scaled Jacobian,
// blocks' a x b x c sizes, singular curves and B-edges as vertex chains.
// Plain arrays in: the analyses come from report/ (analyze_mesh,
// analyze_base_complex), the Hausdorff ratio from geometry/.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/mesh_info.h"

namespace hexcmap::view {

/// One mesh analysed for the page.
struct Page_mesh {
  std::string name;      ///< shown in the page (e.g. the file name)
  Hex_mesh mesh;         ///< as analysed (a wholly mirrored mesh re-oriented)
  Mesh_info info;        ///< singular curves, per-hex scaled Jacobian
  Base_complex_info base;  ///< per-hex component and block, B-edges, block sizes
  /// "" or why the page cannot show it: the map is invalid or the
  /// base-complex fails an invariant (a fault of hexcmap, not of the input).
  std::string problem;
};

/// Runs analyze_mesh and analyze_base_complex on `mesh` (`on_stage` at the
/// start of each of their stages).
/// \throws Build_error when the mesh is not a manifold hex mesh.
Page_mesh prepare_page_mesh(Hex_mesh mesh, std::string name, const Stage_callback& on_stage = {});

/// The paper's Table 1 row of an input and its aligned mesh, measured as
/// `hexcmap align --json` reports it: components of each base-complex,
/// AR = (before - after) / before, scaled Jacobian min / mean (9-value
/// form), hexes, and hausdorff_ratio(aligned, input).
struct Table1_row {
  ///@{ Hexes of the input and of the aligned mesh.
  std::size_t hexes_before = 0, hexes_after = 0;
  ///@}
  ///@{ Base-complex components of the input and of the aligned mesh.
  std::size_t components_before = 0, components_after = 0;
  ///@}
  double ar = 0;  ///< (components_before - components_after) / components_before
  ///@{ Scaled Jacobian of the input and of the aligned mesh.
  Quality_summary sj_before, sj_after;
  ///@}
  double hausdorff_ratio = 0;  ///< hausdorff_ratio(aligned, input)
};
/// \pre both have no problem
Table1_row table1_row(const Page_mesh& input, const Page_mesh& aligned);

/// How page_html writes the page.
struct Page_options {
  std::string title;  ///< "" : the meshes' names
};

/// What a written page holds.
struct Page_report {
  std::size_t bytes = 0;  ///< of the HTML
  /// The counts of one mesh on the page.
  struct Mesh_summary {
    std::string name;  ///< as given to prepare_page_mesh
    ///@{ Hexes, base-complex components and blocks, singular curves, B-edges.
    std::size_t hexes = 0, components = 0, blocks = 0, singular_curves = 0, b_edges = 0;
    ///@}
    std::size_t visible_components = 0;  ///< components with a boundary quad
    ///@{ Quads of the mesh (each once), and those on one hex only.
    std::size_t faces = 0, boundary_quads = 0;
    ///@}
  };
  std::vector<Mesh_summary> meshes;  ///< in the order given: input, then aligned
  std::optional<Table1_row> table1;  ///< for a pair of meshes only
  std::string three_revision;  ///< of the three.js inlined, e.g. "111"
};

/// Whether the page can be written: hexcmap was built with three.js.
/// "" when it can, else why not.
std::string page_unavailable();

/// Why a page cannot be written at `path`, or "" when it can: a name not
/// ending in .html or .htm (case-insensitive), an existing directory there,
/// a parent directory missing, not a directory or not writable (checked as
/// io::output_problem checks a mesh output).
std::string page_output_problem(const std::string& path);

/// The page's HTML: one mesh, or an input and its aligned mesh (then with
/// the Table 1 row).  \pre 1 or 2 meshes, none with a problem;
/// page_unavailable() == ""
std::string page_html(const std::vector<const Page_mesh*>& meshes, const Page_options& options,
                      Page_report* report = nullptr);

/// Writes page_html to `path` through io::Atomic_file (all of it or, on any
/// error, nothing).  \throws io::Output_error naming `path`.
Page_report write_page(const std::string& path, const std::vector<const Page_mesh*>& meshes,
                       const Page_options& options);

/// What `hexcmap view` prints: text lines, or JSON (keys "output", "bytes",
/// "three_revision", "meshes" and, for a pair, "table1" with the keys of
/// `hexcmap align --json`: hexes_before, hexes_after, components_before,
/// components_after, ar, sj_before / sj_after {min, mean}, hausdorff_ratio).
std::string report_text(const Page_report& report, const std::string& output);
/// \copydoc report_text
std::string report_json(const Page_report& report, const std::string& output);

}  // namespace hexcmap::view
