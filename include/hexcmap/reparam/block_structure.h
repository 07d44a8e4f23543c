// hexcmap/reparam/block_structure.h -- a block structure on a hex mesh as
// plain arrays: what the re-parameterization (reparam/reparameterize.h)
// takes and gives.
//
// General form: Block_partition, a partition of the mesh's hexes into
// blocks, each a topological cube (its faces need not be grids of quads,
// they may be zig-zag patches).  The structure it defines:
//   - face quads: the mesh's boundary quads, the quads between hexes of
//     different blocks, and the cut quads;
//   - a mesh edge is on a B-edge iff it is irregular (an interior edge of
//     valence != 4, a boundary edge in != 2 hexes) or 3 or more face quads
//     hold it;
//   - nodes: the vertices with 3 or more B-edge mesh edges (a vertex with
//     exactly 1 is an error); a B-edge is a chain of B-edge mesh edges
//     from node to node;
//   - each block's boundary (its face quads, a cut quad twice) splits at
//     B-edge mesh edges into connected patches, its B-faces: there must be
//     exactly 6, each a disc with 4 nodes on its boundary loop (its
//     corners), glued as a cube's faces are: 8 corners each in 3 faces,
//     12 sides each a B-edge.  A block's vertices are the mesh vertices of
//     its hexes with those on a cut taken once per side.
// Lattice form: Block_lattice, a block as an a x b x c grid of the mesh's
// hexes (what the base-complex gives and what the re-parameterization
// outputs).  It is held as the grid of its (a+1)(b+1)(c+1) vertex ids, x
// fastest.  Lattice point (i, j, k) with 0 <= i <= a, ... is the vertex
// at corner (i - i', j - j', k - k') of hex (i', j', k') of the grid; the
// hexes of a block are oriented as core/hex_mesh.h's unit cube is: corner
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
#include <stdexcept>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// Vertex position 0..7 of core/hex_mesh.h at corner (dx, dy, dz) of a hex:
/// lattice_corner[dx + 2 dy + 4 dz].  (It is its own inverse.)
inline constexpr std::array<int, 8> lattice_corner = {0, 1, 3, 2, 4, 5, 7, 6};

/// A block as a lattice of the mesh's vertex ids: an a x b x c grid of hexes.
struct Block_lattice {
  std::array<int, 3> size{};           ///< hexes along x, y, z (each >= 1)
  std::vector<std::uint32_t> vertices; ///< (a+1)(b+1)(c+1) vertex ids, x fastest

  /// The position of lattice point (i, j, k) in `vertices`.
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * (size[1] + 1) + j) * (size[0] + 1) + i;
  }
  /// The vertex id at lattice point (i, j, k).  \pre 0 <= i <= a, 0 <= j <= b, 0 <= k <= c
  std::uint32_t at(int i, int j, int k) const { return vertices[index(i, j, k)]; }
  /// a b c.
  std::size_t hexes() const { return static_cast<std::size_t>(size[0]) * size[1] * size[2]; }
};

/// A block structure as a partition of the mesh's hexes: the general form
/// (its rules above).
struct Block_partition {
  std::vector<std::uint32_t> block_of_hex;  ///< by hex of the mesh; blocks 0..B-1, each non-empty
  /// Quads given as hex * 6 + side (core/hex_mesh.h's face order) that are block faces although the same
  /// block lies on both sides (a block glued to itself across a cut); usually empty.
  std::vector<std::uint32_t> cut_quads;
};

/// Thrown when a block structure is not one on the mesh (what() names the
/// block and what is wrong, e.g. "block 3: 7 faces").
struct Block_structure_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// By quad hex * 6 + side (hex_faces_outward's order), the same quad seen
/// from the hex on its other side (hex' * 6 + side'), or ~0u on the mesh's
/// boundary.
/// \pre every quad is held by at most two hexes (a manifold hex mesh)
std::vector<std::uint32_t> quad_partners(const Hex_mesh& mesh);

/// The partition of a lattice block structure (same block numbering): each
/// lattice cell's hex, and as cut quads the quads on a lattice's boundary
/// with that block on both sides.
/// \throws Block_structure_error when a lattice has a wrong size or vertex
///         id, a cell that is no hex of the mesh, or a hex is in no block
///         or in two
Block_partition block_partition_of(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks);

}  // namespace hexcmap
