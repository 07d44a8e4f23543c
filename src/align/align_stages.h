// Stages of align() in files of their own (internal to src/align).
#pragma once

#include "hexcmap/align/align.h"

namespace hexcmap {

/// Removal by correction (correction/remove.h) from `arrays` (the input as
/// built), then, with o.optimize and at least one removal, remesh against
/// `arrays`; fills the removal and geometry fields of `r`.
void align_by_correction(const Hex_mesh& arrays, const Align_options& o, Align_report& r, Hex_mesh& output);

}  // namespace hexcmap
