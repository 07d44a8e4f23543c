// hexcmap/io/read_mesh.h -- read or write a mesh file, choosing the format by extension.
#pragma once

#include <string>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/read_limits.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::io {

/// Reads a .mesh (MEDIT) or .vtk (legacy VTK) file; the extension is matched
/// case-insensitively.  The whole file is mapped into memory (or, for pipes,
/// read) and handed to parse_medit or parse_vtk (see there for what is
/// accepted).  The file must not be truncated by another process while it is
/// read (a mapped file that shrinks raises SIGBUS); hexcmap's own writers
/// replace files by rename, which is safe.
///
/// A stream (a pipe, a device) is read in chunks: its first 64 KiB are checked
/// against the format's start (check_medit_start / check_vtk_start) before it
/// is read on, and it is never buffered beyond limits.max_bytes.
///
/// \post as parse_medit / parse_vtk; error messages name `path`.
/// \throws Input_error "unknown format" for other extensions, "cannot open"
///         for a missing or unreadable file, "empty file", a file or stream
///         larger than limits.max_bytes, "out of memory while reading" (for a
///         std::bad_alloc), and whatever the parser throws.
Hex_mesh read_mesh(const std::string& path, Read_report* report = nullptr, const Read_limits& limits = {});

/// Writes `mesh` as write_medit (.mesh) or write_vtk (.vtk, no cell data).
/// \throws Output_error (atomic_file.h) naming `path` for other extensions or when the
///         file cannot be written; `path` is then untouched.
void write_mesh(const std::string& path, const Hex_mesh& mesh);

}  // namespace hexcmap::io
