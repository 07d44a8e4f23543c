// hexcmap/reparam/reparameterize.h -- component-wise re-parameterization
// and discretization of a hex mesh from a block structure on it (the
// paper's §5.1-5.2); plain arrays, Eigen inside.
//
// 1. Entities.  The block structure is a partition of the hexes
//    (Block_partition; the rules that make blocks, B-faces, B-edges and
//    nodes of it are block_structure.h's).  Each block's boundary is cut at
//    B-edges into its 6 faces and given a cube frame: corner 0 at its
//    corner of the smallest mesh vertex, +x toward the neighbour corner
//    whose first mesh vertex along the side is the smallest, y and z so
//    that the frame is right-handed.  A B-edge (a chain of mesh edges,
//    known by its first one) or a B-face (a disc of quads, known by its
//    quads) several blocks hold is parameterized and sampled once, in the
//    frame of the first block that holds it; each other block reads it
//    through the symmetry that maps its view onto it.  The lattice overload
//    converts with block_partition_of and takes the same path, with each
//    lattice's frame as its block's cube frame (so its output is numbered
//    as the lattices are).
// 2. Parameterization (§5.1).  Each B-edge by arc length onto [0, 1]; each
//    B-face's interior vertices by Floater's mean value weights over their
//    ordered 1-ring in the face (reparam/mean_value.h; for a vertex with k
//    quads around it the 2k-gon of its edge neighbours and the quads'
//    opposite corners: on a grid its 8 lattice neighbours), its boundary
//    fixed by its B-edges, onto [0, 1]^2 (one sparse solve per face); each
//    block's interior vertices by Ju-Schaefer-Warren 3D mean value weights
//    over the link of their hexes (each hex's 3 quads away from the vertex,
//    each cut into 4 triangles at its centroid, whose weight goes to the
//    quad's corners), its boundary fixed by its B-faces, onto [0, 1]^3.
//    Systems over 2000 unknowns by Jacobi-preconditioned BiCGSTAB from the
//    centre of the domain, sparse LU if that does not converge; smaller
//    ones by sparse LU.
// 3. Folds.  Each hex of a block is cut into 24 tets, one per edge of each
//    of its quads, with the quad's centroid and the hex's (the split of the
//    authors' code); each B-face quad into 4 triangles at its centroid.  A
//    centroid's parameter and position are the means of its corners'.  The
//    split is the same from each of the 48 frames of a hex, so the
//    piecewise linear map does not depend on which corner a block's frame
//    starts at (a split along one diagonal, as Kuhn's 6 tets or the paper's
//    5, would: the result would change under a relabelling of the mesh).  A
//    tet (triangle) whose parameter-space volume (area) has not the sign of
//    its image in the hex's own unit cube is folded.  A B-face or block with
//    a folded cell is solved again with uniform weights over its edge
//    neighbours (a Tutte map); folds left after that are counted in the
//    report.
// 4. Sizing (§5.2).  B-edges are grouped by parallelism within blocks
//    (opposite sides of a block's faces: the base-complex sheets,
//    union-find).  delta_g = mean over the group's B-edges of length / mean
//    hex edge length (each block's mesh edges) (eq. 2); each B-edge of the
//    group gets n_g = max(1, round(w delta_g)) hex edges.  The paper's
//    w = cbrt(N / sum over blocks of delta_x delta_y delta_z) (eq. 3) is the
//    start; since rounding makes sum n_x n_y n_z drift from N (ceil, the
//    paper's, overshoots on meshes of many thin sheets), w is then bisected
//    to the value whose hex count is the closest to N (ties: the smaller
//    w).  Groups whose delta_g agree to 1e-9 (relative) are given one
//    delta_g, and then move together: a class of such groups moves by one
//    hex edge each, the move that brings the count closest to N first
//    (ties: the least relative change from w delta_g, then the move that
//    adds), as long as a move brings it closer.  So the sizes depend on the
//    geometry only, not on the labelling or frame (a sum in another order
//    differs in its last bits), and a symmetric mesh gets symmetric sizes;
//    the price is a coarser step where groups are congruent (a 10^3 grid
//    asked for 1500 hexes gives 11^3 = 1331, not 11 x 11 x 12).
// 5. Sampling.  The lattice (i/n_x, j/n_y, k/n_z) of each block is mapped
//    back to space: nodes keep their points, B-edge points are placed by arc
//    length, B-face and block points are located in the parameter-space
//    triangles / tets (a uniform grid of buckets over the unit square /
//    cube, not a scan) and interpolated barycentrically.  A point no cell
//    holds (a gap or fold of the map) goes to the cell it is least outside
//    of, its barycentric coordinates clamped, and is counted.  The output is
//    structured by construction: each block an n_x x n_y x n_z lattice in
//    its cube frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "hexcmap/geometry/features.h"
#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/reparam/block_structure.h"

namespace hexcmap {

/// What reparameterize makes: the hex count and the output's roles.
struct Reparam_options {
  std::size_t target_hexes = 0;  ///< N; 0: the input mesh's hex count
  /// When set (by vertex of the input), the output's roles are derived:
  /// a node keeps its vertex's role; the points of a B-face on the boundary
  /// (held by one block) are surface points; those of a B-edge on such a
  /// B-face are curve points if every mesh edge of it is a feature edge,
  /// surface points otherwise; all other points are interior.
  const Boundary_features* features = nullptr;
  /// The fewest hex edges a B-edge gets (>= 1).  2 inserts layers where a
  /// block is one hex thick (the correction's Fig. 13).
  int min_group_edges = 1;
};

/// What reparameterize found and did, step by step (header comment).
struct Reparam_report {
  ///@{ The entities of step 1, and the groups of parallel B-edges of step 4.
  std::size_t blocks = 0, nodes = 0, b_edges = 0, b_faces = 0, sheet_groups = 0;
  ///@}
  double w = 0;                 ///< eq. 3's weight after the bisection
  double w_eq3 = 0;             ///< eq. 3's weight before it
  ///@{ N; the hex count the sizes of step 4 give; the output's hex count.
  std::size_t target_hexes = 0, estimated_hexes = 0, hexes = 0;
  ///@}
  ///@{
  /// Cells whose map is folded: with mean value weights, and left after the
  /// uniform-weight fallback.
  std::size_t folded_tets_mean_value = 0, folded_tets = 0;
  std::size_t folded_triangles_mean_value = 0, folded_triangles = 0;
  ///@}
  ///@{ Blocks and B-faces solved again with uniform weights (step 3).
  std::size_t fallback_blocks = 0, fallback_faces = 0;
  ///@}
  std::size_t clamped_points = 0;  ///< lattice points no cell held
  ///@{ Wall time of steps 1-3, and of steps 4-5.
  double seconds_parameterization = 0, seconds_sampling = 0;
  ///@}
};

/// The re-parameterized mesh and its block structure.
struct Reparam_result {
  Hex_mesh mesh;  ///< the output
  std::vector<Block_lattice> blocks;  ///< the output's block structure (same block order)
  /// The output's roles (by output vertex, as Reparam_options::features
  /// derives them) and feature edges (the hex edges of its curve B-edges),
  /// so that a mesh sampled again from the output keeps the input's
  /// features; empty without options.features.
  Boundary_features features;
};

/// Re-parameterizes and re-discretizes `mesh` block by block (header comment).
/// \pre mesh is a valid hex mesh (its hexes positively oriented) and
///      blocks a partition of its hexes (block_structure.h)
/// \throws Block_structure_error when a block is no topological cube under
///         block_structure.h's rules (what() names the block and the fault:
///         "block 3: 7 faces", "block 3: face 2 has 5 corners", ...), or
///         two blocks hold a B-edge or B-face differently
/// \post the result's hexes are those of its blocks' lattices (block order
///       kept); two blocks that share a B-face share its output points; the
///       output's points depend on the mesh's geometry and the partition,
///       not on its vertex, hex or block numbering (up to rounding)
Reparam_result reparameterize(const Hex_mesh& mesh, const Block_partition& blocks, const Reparam_options& options,
                              Reparam_report& report);

/// Step 1 of reparameterize alone: "" when `blocks` is a block structure on
/// `mesh` (every block a topological cube under block_structure.h's rules,
/// its B-edges and B-faces held alike by the blocks that share them), else
/// the what() that reparameterize would throw.
/// \pre as reparameterize's
std::string block_structure_problem(const Hex_mesh& mesh, const Block_partition& blocks);

/// reparameterize(mesh, block_partition_of(mesh, blocks), options, report),
/// each block's cube frame the lattice's (the same points, numbered in the
/// lattices' frames).
/// \throws Block_structure_error also when a lattice has a wrong size or
///         vertex id (block_partition_of)
Reparam_result reparameterize(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                              const Reparam_options& options, Reparam_report& report);

}  // namespace hexcmap
