// hexcmap/report/sheets_info.h -- the `hexcmap sheets` analysis behind a
// plain interface (no CGAL in this header).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/report/base_complex_info.h"

namespace hexcmap {

/// One base-complex sheet (Base_complex_sheet), as plain values.
struct Sheet_row {
  ///@{ Blocks in the sheet's middle part, and B-edges of its class.
  std::size_t blocks = 0, b_edges = 0;
  ///@}
  ///@{
  std::size_t area = 0, width = 0, outside = 0;  ///< A_m, T_m, N_B'
  ///@}
  double weight = 0;                             ///< W_m
  ///@{ As in Base_complex_sheet and Sheet.
  bool candidate = false, orientable = true, self_intersecting = false;
  ///@}
  std::string reason;  ///< why not a candidate ("" when it is one)
  /// A mesh edge (vertex ids) on one B-edge of the sheet's parallel class:
  /// names the sheet to plain-array code (correction/correction.h).
  std::array<std::uint32_t, 2> edge{};
};

/// What `hexcmap sheets` reports on a mesh.
struct Sheets_info {
  ///@{ Hexes of H, and components of B.
  std::size_t hexes = 0, components = 0;
  ///@}
  double alpha = 6;  ///< the alpha of the weights W
  std::vector<Sheet_row> sheets;  ///< ranked: candidates by W, then the others
  std::size_t candidates = 0;     ///< sheets that are candidates
  std::string error;              ///< "" or why the base-complex is not usable
  std::vector<Stage_time> times;  ///< in the order the stages ran
};

/// Builds H, S and B and lists B's sheets with their candidate status.
/// \throws Build_error when the mesh is not a manifold hex mesh.
Sheets_info analyze_sheets(Hex_mesh& mesh, double alpha = 6.0, const Stage_callback& on_stage = {});

}  // namespace hexcmap
