// hexcmap/sheets/sheets.h -- hex sheets and base-complex sheets (§4.1),
// valid-removal candidates (§4.2) and their ranking (§4.3).
//
// One sheet definition serves both maps: a sheet is the class of parallel
// edges reached from one edge by the opposite edge in a quad (beta1 beta1)
// and by turning around an edge (beta2, beta3); its hexes (blocks, in B)
// form the layer.  Each of the three generators reverses a dart's direction
// along its edge, so giving every dart of the class a sign that flips at
// each step orients the sheet; a class where the signs conflict is
// non-orientable (a Moebius layer) and has no left and right.  A sheet is
// self-intersecting (entangled) when some hex holds edges of its class in
// two directions.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/hex_map.h"

namespace hexcmap {

/// A sheet: a class of parallel edges and the layer of hexes (blocks, in
/// B) that holds them.
struct Sheet {
  std::vector<Dart> edges;          ///< one dart per edge of the class, all positively signed when orientable
  std::vector<std::uint32_t> hexes; ///< hex ids of the layer, each once, increasing
  bool orientable = true;           ///< no dart of the class is met with both signs
  bool self_intersecting = false;   ///< some hex holds edges of the class in two directions
};

/// The sheet of the edge of `d`.  \pre map valid.
Sheet sheet_of(Hex_map& map, Dart d);
/// Every sheet of the map, each once (in order of the first dart met).
std::vector<Sheet> extract_sheets(Hex_map& map);

/// A base-complex sheet with its parts, candidate status and rank.
/// W = A + alpha T^2 + N:
///  A  quads (of H) in the left surface F_l: the block faces, perpendicular
///     to the class, at the origins of its positively signed darts.  The
///     paper allows "either the left or the right surface"; hexcmap takes
///     the left one as defined here (the two are equal when the layer has
///     the same cross-section on both sides, as in every collapse of T hex
///     sheets).
///  T  the width: hex edges along any B-edge of the class (all equal).
///  N  components of B outside the sheet (|B_C| minus the sheet's).
struct Base_complex_sheet {
  Sheet sheet;                       ///< in B
  ///@{
  std::vector<Dart> left, right;     ///< B darts, one per block face of F_l, F_r
  ///@}
  std::size_t blocks = 0;            ///< blocks in the middle part
  ///@{
  std::size_t area = 0, width = 0, outside = 0;  ///< A, T, N
  ///@}
  double weight = 0;                 ///< W
  bool candidate = false;            ///< a valid-removal candidate (§4.2)
  std::string reason;                ///< why not a candidate ("" when it is one)
};

/// Every base-complex sheet of `bc`, with candidate status (§4.2: every
/// B-edge of the middle part is either regular with at most one end node on
/// a singular curve, or singular and a proper part of its singular curve;
/// and the sheet is orientable and not self-intersecting) and weight.
/// Sorted by rank: candidates first, by increasing W, then the others.
/// \pre bc extracted from h with s, and valid
std::vector<Base_complex_sheet> base_complex_sheets(Base_complex& bc, Hex_map& h,
                                                    const Singularity_structure& s,
                                                    double alpha = 6.0);

}  // namespace hexcmap
