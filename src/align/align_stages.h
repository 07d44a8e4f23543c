// Stages of align() in files of their own (internal to src/align).
#pragma once

#include "hexcmap/align/align.h"

namespace hexcmap {

struct Hex_map;
struct Boundary_features;

/// Stages 2-4 with the correction removal (correction/remove.h) from
/// `arrays` (the input as built): the removals, then, with o.optimize and
/// at least one removal, remesh against `arrays`; fills the removal and
/// geometry fields of `r`.
void align_by_correction(const Hex_mesh& arrays, const Align_options& o, Align_report& r, Hex_mesh& output);

/// Stages 2-4 with the collapse removal from `h`, the map of `arrays` (the
/// input as built from `input`) with its vertices flagged by `features`:
/// the removals with the collapse geometry, then the re-parameterization;
/// fills the removal and geometry fields of `r`.
void align_by_collapse(Hex_map& h, const Hex_mesh& input, const Hex_mesh& arrays, const Boundary_features& features,
                       const Align_options& o, Align_report& r, Hex_mesh& output);

}  // namespace hexcmap
