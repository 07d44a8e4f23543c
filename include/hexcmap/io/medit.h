// hexcmap/io/medit.h -- the MEDIT ASCII format (.mesh), reading and writing.
#pragma once

#include <string>
#include <string_view>

#include "hexcmap/io/hex_mesh.h"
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
/// \param name    file name used in error messages.
/// \param report  if not null, reset and then filled (format "medit").
/// \post the Hex_mesh invariant holds (ids in range, points finite and all used);
///       hexes keep file order; vertices keep file order after unused ones are
///       dropped.
/// \throws Input_error for anything else: unknown keyword, Dimension other than
///         3, non-numeric token, count larger than the text left, truncated
///         section, vertex id 0 or out of range, non-finite coordinate, a hex
///         repeating a vertex, no Vertices or no hexahedra.  Nothing else is
///         thrown except std::bad_alloc; memory use is bounded by a small
///         multiple of text.size().
Hex_mesh parse_medit(std::string_view text, const std::string& name,
                     Read_report* report = nullptr);

/// Writes `mesh` as MEDIT ASCII: MeshVersionFormatted 2, Dimension 3,
/// Vertices (ref 0), Hexahedra (one-based ids, ref 0), End.  Coordinates are
/// written in shortest round-trip form, so reading the file back gives
/// bitwise-identical doubles.
///
/// \pre every hex id < mesh.points.size() (checked: std::invalid_argument).
/// \post `path` holds the complete file, or, if an exception is thrown, `path`
///       is untouched (written to a temporary file, then renamed; see
///       Atomic_file).
/// \throws std::runtime_error naming `path` if the file cannot be written.
void write_medit(const std::string& path, const Hex_mesh& mesh);

}  // namespace hexcmap::io
