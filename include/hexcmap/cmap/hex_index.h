// hexcmap/cmap/hex_index.h -- H in index form, for algorithms that walk
// millions of darts.
//
// Dart (hex h, slot s) is the integer 24 h + s (Dart_data of a built map);
// beta0, beta1 and beta2 are the slot tables of one hexahedron
// (cmap/local_hex.h) and beta3 is an array.  The array is 96 bytes per hex
// and fits in cache where the darts (1.3 KB per hex) do not: walks on it are
// several times faster.  It is a snapshot: valid while the map is unchanged.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <vector>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/cmap/local_hex.h"

namespace hexcmap {

namespace Hex_index {
using Idx = std::uint32_t;
inline constexpr Idx no_dart = 0xffffffffu;
}  // namespace Hex_index

/// beta3 of `h` in index form (no_dart where 3-free).  \pre h built by build_hex_map
std::vector<Hex_index::Idx> index_beta3(const Hex_map& h);

///@{
/// The index of a dart, and the dart of an index.
inline Hex_index::Idx index_of(const Lcc& m, Dart_const d) { return 24 * m.info(d).hex + m.info(d).slot; }
inline Dart dart_of(Hex_map& h, Hex_index::Idx x) { return dart_at_slot(h.lcc, h.hex_darts[x / 24], x % 24); }
///@}

/// Walks on an index_beta3 array.
class Hex_index_view {
 public:
  using Idx = Hex_index::Idx;  ///< dart index 24 hex + slot
  /// \pre `beta3` outlives the view (it is not copied).
  explicit Hex_index_view(const std::vector<Idx>& beta3) : twin_(beta3) {}

  static Idx b1(Idx x) { return x - x % 24 + local_hex::next(x % 24); }  ///< beta1, inside the hex
  static Idx b0(Idx x) { return x - x % 24 + 4 * (x % 24 / 4) + (x % 4 + 3) % 4; }  ///< beta0 = beta1^-1
  static Idx b2(Idx x) { return x - x % 24 + local_hex::beta2[x % 24]; }  ///< beta2, inside the hex
  Idx b3(Idx x) const { return twin_[x]; }  ///< beta3: Hex_index::no_dart where x is 3-free
  bool free3(Idx x) const { return twin_[x] == Hex_index::no_dart; }  ///< whether x is 3-free
  /// Whether x is i-free, as CGAL's is_free (only beta3 can be free), so
  /// that the walks of cmap/edge_ring.h run on the view too.
  bool is_free(Idx x, int i) const { return i == 3 && free3(x); }
  std::size_t size() const { return twin_.size(); }  ///< the number of darts (24 per hex)
  /// Quad side index 6 hex + face of dart x.
  static std::size_t side(Idx x) { return 6 * (x / 24) + x % 24 / 4; }
  static std::uint32_t hex(Idx x) { return x / 24; }  ///< the hex of dart x

  /// beta(x, i, j, ...) applied left to right, as CGAL's beta(d, i, j, ...).
  template <class... I>
  Idx beta(Idx x, I... is) const {
    for (const int i : {static_cast<int>(is)...}) x = i == 0 ? b0(x) : i == 1 ? b1(x) : i == 2 ? b2(x) : b3(x);
    return x;
  }
  /// Hexes around the edge of d (valence 4 and interior?).
  bool regular_interior(Idx d) const {
    int n = 1;
    for (Idx x = d;;) {
      const Idx y = b2(x);
      if (free3(y)) return false;
      x = b3(y);
      if (x == d) return n == 4;
      if (++n > 4) return false;
    }
  }

 private:
  const std::vector<Idx>& twin_;
};

}  // namespace hexcmap
