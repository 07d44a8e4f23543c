// hexcmap/io/read_mesh.h -- read or write a mesh file, choosing the format by extension.
#pragma once

#include <string>

#include "hexcmap/io/hex_mesh.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::io {

/// Reads a .mesh (MEDIT) or .vtk (legacy VTK) file; the extension is matched
/// case-insensitively.  The whole file is mapped into memory (or, for pipes,
/// read) and handed to parse_medit or parse_vtk (see there for what is
/// accepted).  The file must not be truncated by another process while it is
/// read (a mapped file that shrinks raises SIGBUS); hexcmap's own writers
/// replace files by rename, which is safe.
///
/// \post as parse_medit / parse_vtk; error messages name `path`.
/// \throws Input_error "unknown format" for other extensions, "cannot open"
///         for a missing or unreadable file, "empty file", and whatever the
///         parser throws.
Hex_mesh read_mesh(const std::string& path, Read_report* report = nullptr);

/// Writes `mesh` as write_medit (.mesh) or write_vtk (.vtk, no cell data).
/// \throws std::runtime_error naming `path` for other extensions or when the
///         file cannot be written; `path` is then untouched.
void write_mesh(const std::string& path, const Hex_mesh& mesh);

}  // namespace hexcmap::io
