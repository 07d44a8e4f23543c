// hexcmap/optimize/domains.h -- the structure-aware optimization of the
// paper's §5.3: singular curves and the B-faces between blocks moved to
// better places by re-parameterizing the blocks around them as one domain.
// Plain arrays; the maps of reparam/volume_map.h; oneTBB for the parallel
// passes.
//
// Domains.  The mesh comes with a block structure of lattices
// (reparam/block_structure.h), as reparameterize() outputs it.
//   - Edge domain: the n blocks around an interior B-edge (each block once,
//     fanning around it and closing).  Each block is viewed in the lattice
//     frame that puts the B-edge on its z axis at x = y = 0 and keeps the
//     hexes' orientation; its lattice point (i, j, k) of an A x B x C block
//     has (x, y) = (i / A, j / B) in the unit square, in polar form (r, phi),
//     mapped by the exponential map of the paper with t = 4 / n:
//     (rho, theta) = (r^t, t phi + 2 pi s / n) for the s-th block of the fan,
//     and z = k / C.  The n quarter planes so become a regular planar fan
//     (a valence-3 or -5 edge's neighbourhood as a valence-4 one's).
//   - Face domain: the two blocks beside an interior B-face, stitched into
//     one cuboid: the first's lattice with the face at z = 1, the second's
//     above it at z in [1, 2].
// A domain's vertices on its boundary (the outer faces of its blocks and
// its two caps) keep their places; its inner vertices -- the B-edge's
// inner points, the inner points of the B-faces inside it, the blocks'
// inner points -- are re-placed: the domain is mapped to parameter space
// by the mean value solve (solve_region) with the boundary fixed to the
// coordinates above, and each inner vertex goes where its own lattice
// coordinates map back to (Region_sampler): a re-sampling of the domain
// from its regular parameterization.
// Guard.  A domain's new places are taken only when its map has no folded
// tet, no inner vertex fell outside every tet, and the scaled Jacobian of
// the domain's hexes is no worse: the minimum not lower and the mean
// higher.  So a pass never inverts a hex, never lowers the mesh's minimum,
// and moves no vertex outside the domain it lies in (each new place is a
// barycentric combination of one tet of the domain): interior stays
// interior, the boundary is not touched, the block structure is kept.
// Passes.  One pass takes the edge domains, then the face domains; each
// kind is coloured greedily (domains that share a vertex get different
// colours) and the domains of one colour run in parallel.  A domain reads
// only its own vertices, so the result does not depend on the number of
// threads.  Passes repeat while one raises the mesh's scaled Jacobian
// minimum or mean by more than 1e-4, at most max_passes times.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/quality/scaled_jacobian.h"
#include "hexcmap/reparam/block_structure.h"

namespace hexcmap {

/// Which domains optimize_domains re-places, and how often.
struct Domain_options {
  int max_passes = 4;          ///< >= 0
  bool regular_edges = true;   ///< also the domains of interior B-edges of valence 4
  bool face_domains = true;    ///< also the face domains (off: edge domains only)
  unsigned threads = 0;        ///< 0: all cores (oneTBB's default); 1: serial
};

/// What optimize_domains did.
struct Domain_report {
  ///@{
  std::size_t edge_domains = 0, face_domains = 0;  ///< domains the structure has
  ///@}
  std::size_t passes = 0;  ///< passes run
  ///@{
  /// Over all passes, by outcome: taken; refused for a fold, a point outside
  /// the map, or a scaled Jacobian no better.
  std::size_t taken = 0, folded = 0, clamped = 0, no_better = 0;
  ///@}
  ///@{ The mesh's scaled Jacobian before and after.
  Quality_summary before, after;
  ///@}
  double seconds = 0;  ///< wall time
};

/// The exponential map of an edge domain: lattice point (i, j) (in hex
/// edges, i, j >= 0) of the block at place `sector` of the `valence` blocks
/// fanning around a B-edge, to its (x, y) in the domain's parameter plane:
/// (rho, theta) = (r^t, t phi + 2 pi sector / valence), t = 4 / valence.
/// \pre valence >= 3, 0 <= sector < valence
std::array<double, 2> fan_parameter(double i, double j, int sector, int valence);

/// Runs the passes of the header comment on `mesh`, with the block
/// structure `blocks`.
/// \pre every lattice's vertex ids index mesh.points and its cells are
///      hexes of `mesh` (block_partition_of accepts them); options.max_passes >= 0
/// \throws std::invalid_argument when options.max_passes < 0
/// \post the mesh's hexes and connectivity are unchanged; only inner
///       vertices of domains moved; after.min >= before.min
Domain_report optimize_domains(Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                               const Domain_options& options = {});

}  // namespace hexcmap
