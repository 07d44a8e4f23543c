// tools/reports.h -- the reports of the hexcmap tool's subcommands as text
// and JSON, and the annotated outputs (ParaView-ready VTK, MEDIT with refs).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "cli.h"
#include "hexcmap/align/align.h"
#include "hexcmap/correction/correction.h"
#include "hexcmap/reparam/remesh.h"
#include "hexcmap/report/base_complex_info.h"
#include "hexcmap/report/mesh_info.h"
#include "hexcmap/report/sheets_info.h"

namespace hexcmap::tools {

///@{ The report of `info` on `path` as JSON and as text.
Json info_json(const std::string& path, const Loaded& l, const Mesh_info& m);
void print_info(std::ostream& o, const std::string& path, const Loaded& l, const Mesh_info& m);
///@}

/// Hexes with their scaled Jacobian, and singular curves as poly-lines with
/// their valence and kind (MEDIT: curves as Edges, ref = valence).
void write_info_output(const std::string& out, const Hex_mesh& mesh, const Mesh_info& m);

///@{ The report of `base-complex` on `path`.
Json base_complex_json(const std::string& path, const Loaded& l, const Base_complex_info& b);
void print_base_complex(std::ostream& o, const std::string& path, const Loaded& l,
                        const Base_complex_info& b);
///@}

/// Hexes with `component` and `block` arrays, B-edges as lines with
/// `singular` and `valence`: in ParaView the blocks show coloured (MEDIT:
/// hex ref = component, B-edges as Edges with ref = valence).
void write_base_complex_output(const std::string& out, const Hex_mesh& mesh, const Base_complex_info& b);

/// What the correction (§4.4) makes of each candidate, by sheet row.
std::vector<Correction_report> corrections_of(Hex_mesh& mesh, const Sheets_info& s);

///@{ The report of `sheets` on `path`, with the correction of each candidate.
Json sheets_json(const std::string& path, const Sheets_info& s, const std::vector<Correction_report>& c);
void print_sheets(std::ostream& o, const std::string& path, const Sheets_info& s,
                  const std::vector<Correction_report>& c);
///@}

///@{ The report of `align` from `in` to `out` (the Table 1 row and each stage's outcome).
Json align_json(const std::string& in, const std::string& out, const Align_options& o, const Align_report& r);
void print_align(std::ostream& o, const std::string& in, const std::string& out, const Align_options& opt,
                 const Align_report& r);
///@}

///@{ The report of `remesh` from `in` to `out`.
Json remesh_json(const std::string& in, const std::string& out, const Remesh_report& r);
void print_remesh(std::ostream& o, const std::string& in, const std::string& out, const Remesh_report& r);
///@}

}  // namespace hexcmap::tools
