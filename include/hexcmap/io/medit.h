// hexcmap/io/medit.h -- the MEDIT ASCII format (.mesh), reading and writing.
#pragma once

#include <string>
#include <string_view>
#include <vector>
#include <cstdint>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/read_limits.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::io {

/// Parses the text of a MEDIT ASCII mesh (the contents of a .mesh file).
///
/// Accepted: keywords in any case, with any whitespace around them and around
/// numbers (a keyword and its count may sit on different lines; entries need
/// not be one per line); '#' at the start of a token begins a comment that runs
/// to the end of the line.  `MeshVersionFormatted v` (v in 1..4), `Dimension 3`,
/// `Vertices n` (x y z ref), `Hexahedra n` (8 one-based vertex ids, ref), an
/// optional `End` (anything after it is ignored).  Other known blocks (Edges,
/// Triangles, Quadrilaterals, Tetrahedra, Prisms, Pyramids, Corners, Ridges,
/// Required*, Normals, Tangents, NormalAt*, TangentAt*, their P2/Q2 variants)
/// are skipped and named in report->skipped_sections.  References are ignored.
///
/// \param text    the whole file.
/// \param name    file name used in error messages.
/// \param report  if not null, reset and then filled (format "medit").
/// \param limits  bounds checked while the sections are read (max_tokens).
/// \post the Hex_mesh invariant holds (ids in range, points finite and all used);
///       hexes keep file order; vertices keep file order after unused ones are
///       dropped.
/// \throws Input_error for anything else: unknown keyword, Dimension other than
///         3, non-numeric token, count larger than the text left, truncated
///         section, vertex id 0 or out of range, non-finite coordinate, a hex
///         repeating a vertex, a coordinate beyond +-1e30, binary data (a NUL
///         byte in the first 4096 bytes: a .meshb file is named as such), more
///         declared numbers than limits.max_tokens, no Vertices or no
///         hexahedra.  Nothing else is
///         thrown except std::bad_alloc; memory use is bounded by a small
///         multiple of text.size().
Hex_mesh parse_medit(std::string_view text, const std::string& name,
                     Read_report* report = nullptr, const Read_limits& limits = {});

/// Throws the Input_error parse_medit throws for binary data if the first
/// bytes of a file (any prefix of it) show it; read_mesh checks a stream's
/// first chunk with it before reading on.
void check_medit_start(std::string_view start, const std::string& name);

/// What a MEDIT file can carry beside the hexes: a reference per hex (e.g. its
/// base-complex component) and polylines written as Edges with a reference
/// per polyline (e.g. a singular curve's valence).
struct Medit_extras {
  std::vector<std::int64_t> hex_refs;   ///< empty (all 0) or one per hex
  std::vector<Polyline> lines;          ///< each written as its consecutive edges
  std::vector<std::int64_t> line_refs;  ///< empty (all 0) or one per polyline
};

/// Writes `mesh` as MEDIT ASCII: MeshVersionFormatted 2, Dimension 3,
/// Vertices (ref 0), Hexahedra (one-based ids, ref 0 or extras.hex_refs),
/// Edges when extras.lines has an edge (ref 0 or extras.line_refs), End.  Coordinates are
/// written in shortest round-trip form, so reading the file back gives
/// bitwise-identical doubles.
///
/// \pre every hex and polyline id < mesh.points.size(), polylines non-empty,
///      refs empty or of the right size (checked: std::invalid_argument).
/// \post `path` holds the complete file, or, if an exception is thrown, `path`
///       is untouched (written to a temporary file, then renamed; see
///       Atomic_file).
/// \throws Output_error (atomic_file.h) naming `path` if the file cannot be written.
void write_medit(const std::string& path, const Hex_mesh& mesh, const Medit_extras& extras = {});

}  // namespace hexcmap::io
