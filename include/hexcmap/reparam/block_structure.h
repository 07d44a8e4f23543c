// hexcmap/reparam/block_structure.h -- a block structure on a hex mesh as
// plain arrays: what the re-parameterization (reparam/reparameterize.h)
// takes and gives.
//
// A block is a topological cube made of an a x b x c grid of the mesh's
// hexes; it is held as the grid of its (a+1)(b+1)(c+1) vertex ids, x
// fastest.  Lattice point (i, j, k) with 0 <= i <= a, ... is the vertex
// at corner (i - i', j - j', k - k') of hex (i', j', k') of the grid; the
// hexes of a block are oriented as io/hex_mesh.h's unit cube is: corner
// (dx, dy, dz) of a hex is its vertex lattice_corner[dx + 2 dy + 4 dz].
// Blocks meet face to face: two blocks that share a B-face hold the same
// vertex ids on it (in either orientation), and a B-face or a B-edge may be
// held twice by one block (a block glued to itself across a cut).
// The base-complex of a mesh (analyze_base_complex,
// report/base_complex_info.h) gives one block structure on it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace hexcmap {

/// Vertex position 0..7 of io/hex_mesh.h at corner (dx, dy, dz) of a hex:
/// lattice_corner[dx + 2 dy + 4 dz].
inline constexpr std::array<int, 8> lattice_corner = {0, 1, 3, 2, 4, 5, 7, 6};

struct Block_lattice {
  std::array<int, 3> size{};           ///< hexes along x, y, z (each >= 1)
  std::vector<std::uint32_t> vertices; ///< (a+1)(b+1)(c+1) vertex ids, x fastest

  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * (size[1] + 1) + j) * (size[0] + 1) + i;
  }
  std::uint32_t at(int i, int j, int k) const { return vertices[index(i, j, k)]; }
  std::size_t hexes() const { return static_cast<std::size_t>(size[0]) * size[1] * size[2]; }
};

}  // namespace hexcmap
