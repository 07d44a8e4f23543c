// hexcmap/cmap/hex_map.h -- the hex mesh as a CGAL 3D combinatorial map.
//
// Hex_map is a CGAL::Linear_cell_complex_for_combinatorial_map<3,3> with a
// point on every vertex, plus the two tables that tie it to the file's ids:
// one vertex attribute per input vertex, one "frame dart" per input hex.
//
// Dart conventions (checked by check_validity, cmap/validity.h):
//  * 24 darts per hex, 4 per quad; beta1 turns around a quad, beta2 joins
//    the two quads of one hex at an edge, beta3 joins the quads of two
//    neighbouring hexes; beta2 and beta3 reverse the edge direction.
//  * A dart's vertex is its origin; the dart runs from vertex(d) to
//    vertex(beta1(d)).
//  * Quads point into their hex (CGAL's make_hexahedron convention): the
//    right-hand normal of a quad's beta1 cycle points into the hex.
//  * Dart_info holds the id of the dart's hex (its index in the input) and
//    the dart's slot 0..23 in that hex at build time.
//
// This header includes CGAL's map: include it only from translation units
// that walk darts.  Plain-array interfaces live in io/ and report/.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <CGAL/Linear_cell_complex_for_combinatorial_map.h>
#include <CGAL/Simple_cartesian.h>

#include "hexcmap/cmap/huge_page_allocator.h"

namespace hexcmap {

/// Information stored in each dart (8 bytes, free: it fills the padding).
struct Dart_data {
  std::uint32_t hex = 0;   ///< id of the hex (volume) this dart belongs to
  std::uint32_t slot = 0;  ///< 0..23: 4 * (face of hex_faces_outward) + position
  /// Member-wise equality.
  friend bool operator==(const Dart_data&, const Dart_data&) = default;
};

/// Information stored on each vertex attribute.
struct Vertex_data {
  std::uint32_t id = 0;     ///< index into Hex_mesh::points
  std::uint32_t flags = 0;  ///< Vertex_flag bits, set by analyses that need them
  /// The vertex of the mesh the map was first built from that this one
  /// descends from: its id at build time; a collapse gives a merged vertex
  /// the origin of the end whose position it keeps.
  std::uint32_t origin = 0;
  /// Member-wise equality.
  friend bool operator==(const Vertex_data&, const Vertex_data&) = default;
};

/// The bits of Vertex_data::flags.
enum Vertex_flag : std::uint32_t {
  on_boundary = 1u << 0,        ///< on a boundary quad (set by the collapse module)
  on_singular_curve = 1u << 1,  ///< on a singular curve (set by the collapse module)
  singular_node = 1u << 2,      ///< a node of the singularity structure (no analysis sets it)
  /// Set by the caller from the input's geometry (geometry/features.h) and
  /// kept through collapses: the end that holds a feature keeps its place.
  on_feature_curve = 1u << 3,
  feature_corner = 1u << 4,  ///< \see on_feature_curve
};

/// The items of the map (CGAL's LinearCellComplexItems concept): Dart_data on
/// every dart, a point and Vertex_data on every vertex, no other attribute.
struct Hex_map_items {
  /// CGAL's dart wrapper of the items.
  template <class LCC>
  struct Dart_wrapper {
    using Dart_info = Dart_data;  ///< the information on each dart
    /// The vertex attribute: a point and a Vertex_data.
    using Vertex_attribute = CGAL::Cell_attribute_with_point<LCC, Vertex_data>;
    using Attributes = std::tuple<Vertex_attribute>;  ///< vertex attributes only
  };
};

using Kernel = CGAL::Simple_cartesian<double>;  ///< the points' kernel
/// The map's darts and attributes live mostly on transparent huge pages
/// (huge_page_allocator.h), asked for by madvise.
using Lcc = CGAL::Linear_cell_complex_for_combinatorial_map<
    3, 3, CGAL::Linear_cell_complex_traits<3, Kernel>, Hex_map_items, Huge_page_allocator<int>>;
using Dart = Lcc::Dart_handle;                 ///< a dart (CGAL 5.6+: Dart_descriptor)
using Dart_const = Lcc::Dart_const_handle;     ///< a dart, read only
using Vertex_handle = Lcc::Vertex_attribute_handle;               ///< a vertex attribute
using Vertex_const_handle = Lcc::Vertex_attribute_const_handle;  ///< a vertex attribute, read only
using Map_point = Lcc::Point;                  ///< the point type of the map

/// The hex mesh as a 3-map.  Tables are indexed by the Hex_mesh ids the map
/// was built from; they stay valid while the map is not changed by surgery.
struct Hex_map {
  Lcc lcc;  ///< the 3-map: darts, betas, vertex attributes
  std::vector<Vertex_handle> vertices;  ///< vertex id -> attribute
  std::vector<Dart> hex_darts;          ///< hex id -> frame dart (see hex_corners)

  std::size_t number_of_vertices() const { return vertices.size(); }  ///< vertices.size()
  std::size_t number_of_hexes() const { return hex_darts.size(); }     ///< hex_darts.size()

  Hex_map() = default;
  Hex_map(const Hex_map&) = delete;             // handles would dangle
  Hex_map& operator=(const Hex_map&) = delete;

  /// Empties the map and both tables.
  void clear() {
    lcc.clear();
    vertices.clear();
    hex_darts.clear();
  }
};

// ---- small walks, named as in CGAL (bXY = beta X then beta Y) ---------------

/// The id of d's vertex (its origin): Vertex_data::id.
inline std::uint32_t vertex_id(const Lcc& m, Dart_const d) {
  return m.info<0>(d).id;
}
/// The id of d's hex: Dart_data::hex.
inline std::uint32_t hex_id(const Lcc& m, Dart_const d) { return m.info(d).hex; }

/// Local frame of a hex.  For a dart d, the hex of d is read as the unit cube
/// of core/hex_mesh.h with d the dart of the bottom quad 0-1-2-3 that runs from
/// corner 0 to corner 1:
///
///          7 ________ 6      c0 = v(d)            c1 = v(b1 d)
///           /|      /|       c2 = v(b11 d)        c3 = v(b0 d)
///          / |     / |       c4 = v(b211 d)       c5 = v(b20 d)
///       4 /__|____/5 |       c7 = v(b211 2 11 d)  c6 = v(b211 2 0 d)
///         |  |____|__|       (v = vertex, i.e. origin of the dart; betas
///         | / 3   | / 2       apply left to right as in CGAL's beta(d,2,1,1):
///         |/______|/          b211 d = beta1(beta1(beta2(d))))
///         0   d->  1
///
/// \pre d is a dart of a combinatorial hexahedron.
/// \post for the frame dart of hex h (Hex_map::hex_darts[h]) the corner ids
///       equal the input's 8 vertex ids in file order; tested face by face.
std::array<Dart, 8> hex_corner_darts(Lcc& m, Dart d);

/// The dart of slot s (0..23) of the hex of `frame`, read in that frame:
/// it lies in quad s / 4 of hex_faces_outward and runs between the corners
/// of core/hex_mesh.h given by the slot (see include/hexcmap/cmap/local_hex.h); slot 0 is
/// `frame` itself.  Built maps label their darts with these slots relative
/// to the frame dart (Dart_data::slot).
Dart dart_at_slot(Lcc& m, Dart frame, int s);
/// \copydoc dart_at_slot(Lcc&, Dart, int)
Dart_const dart_at_slot(const Lcc& m, Dart_const frame, int s);

/// Vertex ids of the 8 corners in the frame of d (see hex_corner_darts).
std::array<std::uint32_t, 8> hex_corners(const Lcc& m, Dart_const d);

/// What a map's vertex attributes carry beyond the point, by vertex id: the
/// Vertex_data flags and origins.  A map rebuilt from its arrays
/// (build_hex_map) starts afresh; set_vertex_tags puts these back.
struct Vertex_tags {
  ///@{ Vertex_data::flags and Vertex_data::origin, by vertex id.
  std::vector<std::uint32_t> flags, origin;
  ///@}
};
/// The tags of every vertex of `map`, by vertex id.
Vertex_tags vertex_tags(const Hex_map& map);
/// \pre tags.flags.size() == tags.origin.size() == map.number_of_vertices()
void set_vertex_tags(Hex_map& map, const Vertex_tags& tags);

}  // namespace hexcmap
