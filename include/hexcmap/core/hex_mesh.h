// hexcmap/core/hex_mesh.h -- the plain array form of a hex mesh, as files hold it.
//
// A Hex_mesh is what the readers produce and the writers consume: points and
// hexes as index arrays in VTK / MEDIT vertex order (below).  It carries no
// topology; hexcmap::build_hex_map (cmap/build.h) turns it into a Hex_map.
//
// Vertex order of a hex (VTK type 12 = MEDIT Hexahedra = Gmsh type 5):
//
//          7 ________ 6          bottom face 0-1-2-3 is counter-clockwise
//           /|      /|           seen from +z; vertex 4+i lies above vertex i.
//          / |     / |           unit cube: p0=(0,0,0) p1=(1,0,0) p2=(1,1,0)
//       4 /__|____/5 |                      p3=(0,1,0) p4=(0,0,1) p5=(1,0,1)
//         |  |____|__|                      p6=(1,1,1) p7=(0,1,1)
//         | / 3   | / 2
//         |/______|/
//         0        1
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hexcmap {

using Point3 = std::array<double, 3>;  ///< x, y, z
using Hex_vertices = std::array<std::uint32_t, 8>;  ///< zero-based vertex ids

/// The six faces of a hex as vertex positions 0..7, each listed so that its
/// normal (right-hand rule) points out of a positively oriented hex.
inline constexpr std::array<std::array<int, 4>, 6> hex_faces_outward = {{
    {0, 3, 2, 1},  // bottom  (z = 0)
    {4, 5, 6, 7},  // top     (z = 1)
    {0, 1, 5, 4},  // front   (y = 0)
    {2, 3, 7, 6},  // back    (y = 1)
    {0, 4, 7, 3},  // left    (x = 0)
    {1, 2, 6, 5},  // right   (x = 1)
}};

/// The twelve edges of a hex as pairs of vertex positions.
inline constexpr std::array<std::array<int, 2>, 12> hex_edges = {{
    {0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
    {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7},
}};

/// An undirected edge (a, b) as one key: the smaller id in the high half.
inline std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return a < b ? (std::uint64_t{a} << 32 | b) : (std::uint64_t{b} << 32 | a);
}

/// The same hex with the opposite orientation:
/// (0 1 2 3 4 5 6 7) -> (0 3 2 1 4 7 6 5).
inline Hex_vertices mirrored(const Hex_vertices& h) {
  return {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
}

/// A polyline to write beside the hexes (e.g. a singular curve): vertex ids
/// into Hex_mesh::points.
struct Polyline {
  std::vector<std::uint32_t> vertices;  ///< in order along the line
};

/// Hex mesh as arrays.  Invariant after a successful read: every hex id is
/// < points.size(), every point is finite, every point is used by some hex.
struct Hex_mesh {
  std::vector<Point3> points;       ///< by vertex id
  std::vector<Hex_vertices> hexes;  ///< by hex id: 8 vertex ids in the order drawn above
};

/// By vertex id, the ids of the hexes that hold the vertex, in increasing order.
inline std::vector<std::vector<std::uint32_t>> hexes_at_vertices(const Hex_mesh& mesh) {
  std::vector<std::vector<std::uint32_t>> at(mesh.points.size());
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h)
    for (const auto v : mesh.hexes[h]) at[v].push_back(h);
  return at;
}

}  // namespace hexcmap
