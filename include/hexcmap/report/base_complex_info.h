// hexcmap/report/base_complex_info.h -- the `hexcmap base-complex` analysis
// behind a plain interface (no CGAL in this header).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/cmap/build_error.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/reparam/block_structure.h"
#include "hexcmap/report/mesh_info.h"

namespace hexcmap {

/// One B-edge, as plain arrays.
struct B_edge_line {
  Polyline line;        ///< H vertex ids along the B-edge
  bool singular = false;  ///< its hex edges are irregular (on a singular curve)
  int valence = 0;        ///< hexes around its hex edges (= blocks around it, B6)
  bool boundary = false;  ///< its hex edges are on the boundary
};

/// What `hexcmap base-complex` reports on a mesh: the counts of B (as in
/// Base_complex), the partition, the B-edges and the blocks.
struct Base_complex_info {
  std::size_t hexes = 0;  ///< of H
  ///@{ As in Base_complex (blocks: Base_complex::blocks.size()).
  std::size_t nodes = 0, edges = 0, faces = 0, components = 0, blocks = 0, cut_surfaces = 0;
  std::size_t singular_edges = 0, regular_edges = 0;
  ///@}
  ///@{ chi(B), and chi(H) from its boundary (0 when B could not be built).
  std::int64_t euler = 0, euler_mesh = 0;
  ///@}
  bool valid = false;  ///< check_base_complex holds
  std::string validity;                    ///< "valid" or the failed invariant
  ///@{ Per H hex id: its component and its block.
  std::vector<std::uint32_t> hex_component, hex_block;
  ///@}
  std::vector<B_edge_line> b_edges;  ///< every B-edge
  /// The blocks as lattices of H's vertex ids (block id order); empty when
  /// B could not be built.
  std::vector<Block_lattice> block_lattices;
  /// signature(S, false) (singularity/singularity.h): the singular curves'
  /// types and how they meet, without their lengths.
  std::string singularity_signature;
  std::vector<std::string> warnings;  ///< the builder's (Build_report::warnings)
  std::vector<Stage_time> times;      ///< in the order the stages ran
};

/// Builds H, extracts S and B, checks B's invariants.
/// \throws Build_error when the mesh is not a manifold hex mesh.
Base_complex_info analyze_base_complex(Hex_mesh& mesh, const Stage_callback& on_stage = {});

}  // namespace hexcmap
