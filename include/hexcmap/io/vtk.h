// hexcmap/io/vtk.h -- legacy VTK UNSTRUCTURED_GRID files (.vtk), reading and writing.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/read_limits.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::io {

/// Throws the Input_error parse_vtk throws for a first line that is not a
/// legacy VTK header, if the first bytes of a file show it (a prefix holding
/// the first line, or 256 bytes with no newline).
void check_vtk_start(std::string_view start, const std::string& name);

/// Parses the bytes of a legacy VTK file (the contents of a .vtk file).
///
/// Accepted: header "# vtk DataFile Version X.Y" (2.0 and 3.0; 1.x and 4.x
/// have the same layout and are read too), a title line, ASCII or BINARY,
/// DATASET UNSTRUCTURED_GRID, then POINTS n float|double, CELLS n size and
/// CELL_TYPES n in that order (a dataset FIELD block may come first and is
/// skipped).  Reading stops at the first POINT_DATA or CELL_DATA, whose name
/// goes to report->skipped_sections.  ASCII tokens may be laid out with any
/// whitespace.  BINARY data is big-endian (float32 / float64 points, int32
/// cells and types) and starts after the newline ending its keyword line.
///
/// Cells: type 12 with 8 nodes is a hex.  An 8-node voxel (type 11, reordered
/// into hex order) or an 8-node cell of a linear 3D type whose node count is
/// fixed and not 8 (tetra 10, wedge 13, pyramid 14, prisms 15 and 16: a
/// writer's mislabelled hex) is taken as a hex and counted in
/// report->relabelled_hexes.  All other cells, among them 8-node poly-lines
/// (type 4, as write_vtk writes singular curves), polygons and quadratic quads
/// (type 23), are skipped and counted in report->skipped_cells.  Each repair
/// adds a line to report->warnings.
///
/// \param bytes   the whole file.
/// \param name    file name used in error messages.
/// \param report  if not null, reset and then filled (format "vtk-ascii" or
///                "vtk-binary").
/// \param limits  bounds checked while the sections are read (max_tokens).
/// \post the Hex_mesh invariant holds; hexes keep file order; vertices keep
///       file order after unused ones are dropped.
/// \throws Input_error on anything else, among them: the VTK 5 OFFSETS /
///         CONNECTIVITY layout ("unsupported VTK 5 layout"), other dataset
///         types, cell records that do not add up to the CELLS size, type 12
///         with a node count other than 8, an unknown cell type, truncated
///         sections, non-numeric tokens, negative or oversized counts,
///         out-of-range ids, non-finite coordinates or beyond +-1e30, a hex
///         repeating a vertex, more declared numbers than limits.max_tokens,
///         no hexes; a BINARY node count that reads plausibly in the other
///         byte order says the file is probably little-endian.  Nothing else is thrown except std::bad_alloc; memory use
///         is bounded by a small multiple of bytes.size().
Hex_mesh parse_vtk(std::string_view bytes, const std::string& name,
                   Read_report* report = nullptr, const Read_limits& limits = {});

/// One CELL_DATA scalar array for write_vtk: a value per hex, then optionally
/// a value per polyline.
struct Cell_array {
  std::string name;                ///< non-empty, no whitespace (legacy VTK names are one token)
  std::vector<double> hex_values;  ///< one per hex
  std::vector<double> line_values;  ///< one per polyline, or empty (then written as 0)
};

/// Writes legacy VTK 3.0 ASCII UNSTRUCTURED_GRID: the points, each hex as a
/// VTK_HEXAHEDRON (type 12), then each polyline as one VTK_POLY_LINE (type 4),
/// then, if `cell_data` is not empty, CELL_DATA with one
/// "SCALARS name double 1 / LOOKUP_TABLE default" block per array covering the
/// hexes and then the lines.  Numbers are written in shortest round-trip form.
///
/// \pre every hex and polyline id < mesh.points.size(); every polyline is
///      non-empty; for each array, hex_values.size() == mesh.hexes.size(),
///      line_values is empty or line_values.size() == lines.size(), and the
///      name is non-empty without whitespace.  Checked: std::invalid_argument.
/// \post `path` holds the complete file, or, if an exception is thrown, `path`
///       is untouched (see Atomic_file).
/// \throws Output_error (atomic_file.h) naming `path` if the file cannot be written.
void write_vtk(const std::string& path, const Hex_mesh& mesh,
               const std::vector<Cell_array>& cell_data = {},
               const std::vector<Polyline>& lines = {});

}  // namespace hexcmap::io
