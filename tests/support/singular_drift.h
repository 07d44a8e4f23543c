// Test support: how far a mesh's singular curves lie from another's.
#pragma once

#include "hexcmap/correction/correction.h"
#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// The largest distance from a vertex of an irregular edge of `out` to the
/// irregular edges of `in` (what snap_singular_curves would move it by).
inline double singular_curve_drift(const Hex_mesh& in, Hex_mesh out) { return snap_singular_curves(out, in); }

}  // namespace hexcmap
