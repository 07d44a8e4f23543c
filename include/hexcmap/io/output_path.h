// hexcmap/io/output_path.h -- the rules an output path obeys, checked before any work.
#pragma once

#include <optional>
#include <string>

namespace hexcmap::io {

/// The two formats, named by the file extension (case-insensitive).
enum class Mesh_format { medit, vtk };

/// `.mesh` -> medit, `.vtk` -> vtk, anything else -> nullopt.
std::optional<Mesh_format> format_from_extension(const std::string& path);

/// The file a write to `path` lands in: `path` with its symbolic links
/// followed (relative ones from their own folder), dangling ones included,
/// so that a link keeps naming the written file.  Atomic_file writes there.
std::string written_path(const std::string& path);

/// Why a mesh file cannot be written at `path`, or "" when it can: an
/// extension other than .mesh / .vtk, an existing directory at `path`, a
/// parent directory that is missing, not a directory or not writable.  The
/// directory is tested by creating and removing a temporary file in it (what
/// Atomic_file does), so a read-only file system, /proc or a full quota are
/// found too.  Symbolic links at `path` are followed (written_path), as
/// Atomic_file does.
std::string output_problem(const std::string& path);

/// Whether `a` and `b` name the same file: the same inode when both exist
/// (links followed), otherwise the same absolute path once normalised (links
/// in existing parents followed).
bool same_file(const std::string& a, const std::string& b);

}  // namespace hexcmap::io
