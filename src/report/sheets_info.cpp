#include "hexcmap/report/sheets_info.h"

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/sheets/sheets.h"
#include "stage_clock.h"

namespace hexcmap {

Sheets_info analyze_sheets(Hex_mesh& mesh, double alpha, const Stage_callback& on_stage) {
  Sheets_info info;
  info.alpha = alpha;
  Stage_clock clock(info.times, on_stage);
  Hex_map h;
  clock.run("build", [&] { return build_hex_map(mesh, h); });
  const Singularity_structure s = clock.run("singularity", [&] { return extract_singularity(h); });
  Base_complex bc;
  clock.run("base-complex", [&] { extract_base_complex(h, s, bc); return 0; });
  info.hexes = h.number_of_hexes();
  info.components = bc.components;
  if (!bc.error.empty()) {
    info.error = bc.error;
    return info;
  }
  const auto sheets = clock.run("sheets", [&] { return base_complex_sheets(bc, h, s, alpha); });
  for (const auto& b : sheets) {
    info.sheets.push_back({b.blocks, b.sheet.edges.size(), b.area, b.width, b.outside, b.weight,
                           b.candidate, b.sheet.orientable, b.sheet.self_intersecting, b.reason, {}});
    const Dart first = edge_chain(bc, h, b.sheet.edges.front()).front();
    info.sheets.back().edge = {vertex_id(h.lcc, first), vertex_id(h.lcc, h.lcc.beta(first, 1))};
    info.candidates += b.candidate;
  }
  return info;
}

}  // namespace hexcmap
