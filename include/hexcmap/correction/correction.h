// hexcmap/correction/correction.h -- candidate correction by a zig-zag quad
// surface (the paper's §4.4): a valid-removal candidate of a base-complex is
// removed without moving the mesh, by re-partitioning the hexes of its
// middle part between the blocks on its two sides.  The result is the
// simplified base-complex B' as a partition of the input's hexes, embedded
// in the input mesh; the re-parameterization (reparam/reparameterize.h)
// then gives B' its own mesh.  Plain arrays; no CGAL.
//
// The middle part of a base-complex sheet has the same width T (hex edges)
// along every parallel B-edge, and each of its blocks is its cross-section
// (a P x Q grid of quads of the left surface F_l) times T hexes.  So a quad
// surface through the middle part that every column of T hexes crosses once
// is a height field h: for each column, the number of its hexes (counted
// from F_l) that go to the block on the left; the rest go to the block on
// the right.  The surface F'_m is h's graph: the column tops, and the quads
// between neighbouring columns of different heights.
//
// 1. Configurations (§4.4.1).  Each parallel B-edge e of the candidate gets
//    a patch corner at its left end (h = 0 at e) or its right end (h = T).
//    A block's four corners give its configuration: all four at one end,
//    *original* (its patch is its left or right face); two and two, the two
//    at one end adjacent, *diagonal*; three and one, *trigonal*; two and two
//    with the two at one end opposite is the twisted case §4.4.1 filters
//    out.  Since neighbouring blocks share the corners of their common side,
//    neighbouring patches meet along exactly one curve (Condition 2).
//    Condition 1, the singular structure kept in place: an end of e that
//    lies on a singular curve and whose other end does not is forced; a
//    block whose left (right) face is on the mesh boundary has nowhere to
//    send its left (right) part, and all four of its corners are forced to
//    that end; a singular B-edge of F_l or F_r between two parallel B-edges
//    forces both to its side.  The other corners are chosen to least cost:
//    first the fewest sides too thin for their cut (a diagonal side less
//    than two hexes long or wide, or two opposite sides one hex apart that
//    cut it differently: Fig. 13), then the fewest blocks that are not
//    original; every choice is tried when there are at most 18 free
//    corners (pruned), else one at a time, the corner with the most chosen
//    neighbours first, by the same costs, then by a coin of the seeded
//    generator; never a twist.  No configuration left: refused.  Left is
//    the side of the smaller area, so that ties go the same way in every
//    labelling of a mesh in general position.
// 2. Diagonal B-edges (§4.4.2).  On each side face of a block whose two
//    corners are at different ends, the curve of F'_m is the shortest valid
//    path between them in the face's edge graph (Yen's k shortest loopless
//    paths, graph/yen_ksp.h, tried in order): valid when it never steps back
//    across the sheet's cross-section (so it is a height function along the
//    side) and no three of its edges lie in one quad (the paper's rule: no
//    three edges in one hex).  Edge weights are lengths, plus 1e-3 of the
//    length times the edge's offset from the straight line in the face's
//    lattice: among equally short staircases the one nearest the diagonal.
// 3. Patch interiors.  A column beside a side takes the side's height, so
//    that the blocks on both sides of it cut it along the same curve; a
//    column beside two sides that differ is refused as one hex thick.
//    Inside, the heights are the transfinite (Coons) interpolation of the
//    four sides' heights at the quads' centres, rounded.  The paper grows
//    its patch by weighted hex peeling from the side curves toward the
//    centre; the interpolation gives a surface with the same boundary that
//    is a height field by construction, so it cannot fold or leave a hole.
// 4. B' (§4.4.3).  A block's hexes below the surface join the block across
//    its left face, the others the block across its right face; blocks
//    outside the candidate keep their hexes; block ids are renumbered in
//    order.  Checked: every mesh edge where three or more block faces meet
//    has a block face in every quad around it (no T-junction of blocks), and
//    the mesh edges along each B-edge of B' are of one type (a singular
//    curve does not run on along a regular chain); the
//    re-parameterization checks that each block of B' is a topological cube.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/reparam/block_structure.h"

namespace hexcmap {

/// A block's configuration (step 1 of the header comment): its four corners
/// at one end, two and two (adjacent), or three and one.
enum class Patch_type { original, diagonal, trigonal };

/// The patch of one block of the candidate.
struct Component_patch {
  std::uint32_t block = 0;  ///< in the block structure given
  Patch_type type = Patch_type::original;  ///< its configuration
  /// Corners at the right end, by the block's corners of its cross-section
  /// (0, 0), (1, 0), (1, 1), (0, 1) (cyclic order).
  std::array<bool, 4> right{};
  ///@{
  std::size_t left_hexes = 0, right_hexes = 0;  ///< hexes sent to each side
  ///@}
};

/// How correct_candidate chooses among equally good corners and paths.
struct Correction_options {
  std::uint64_t seed = 0;  ///< of the coins among equally good corners
  std::size_t paths = 32;  ///< Yen paths tried per diagonal B-edge
};

/// What correct_candidate found and did.
struct Correction_report {
  ///@{
  std::size_t middle_blocks = 0, width = 0;       ///< the candidate's blocks, T
  ///@}
  ///@{ The candidate's parallel B-edges, and the corners Condition 1 forces.
  std::size_t parallel_edges = 0, forced_corners = 0;
  ///@}
  ///@{ Middle blocks of each Patch_type.
  std::size_t original = 0, diagonal = 0, trigonal = 0;
  ///@}
  ///@{ Diagonal B-edges found (step 2), and the Yen paths tried for them.
  std::size_t diagonal_edges = 0, paths_tried = 0;
  ///@}
  std::size_t surface_quads = 0;                  ///< |F'_m|
  ///@{ Blocks of B and of B'.
  std::size_t blocks_before = 0, blocks_after = 0;
  ///@}
  std::vector<Component_patch> patches;           ///< by middle block
  std::string problem;                            ///< "" or why it was refused
  /// Refused because a block is one hex thick where its patch must cut it
  /// (Fig. 13): inserting layers may let the correction through.
  bool needs_refining = false;
};

/// What correct_candidate returns.
struct Correction_result {
  std::vector<std::uint32_t> block_of_hex;  ///< B'; empty when refused
  Correction_report report;                 ///< how, or why not
};

/// The irregular edges of a mesh (interior valence != 4, boundary valence
/// != 2) as vertex pairs: its singular curves' edges.
std::vector<std::array<std::uint32_t, 2>> irregular_edges(const Hex_mesh& mesh);

/// Moves every vertex of an irregular edge of `mesh` to the nearest point
/// of the irregular edges of `reference` (the segments of its singular
/// curves): a mesh sampled along chords of an earlier sampling of the
/// reference's curves is put back on them.  Returns the largest move.
double snap_singular_curves(Hex_mesh& mesh, const Hex_mesh& reference);

/// Corrects the candidate whose parallel class holds the mesh edge
/// `candidate_edge` (two vertex ids; report/sheets_info.h's Sheet_row::edge).
/// \pre blocks is the base-complex of mesh as lattices
///      (analyze_base_complex) and the sheet is a candidate (§4.2)
/// \post block_of_hex is B' and report.problem empty, or block_of_hex empty
///       and report.problem says why the candidate cannot be corrected
Correction_result correct_candidate(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                                    std::array<std::uint32_t, 2> candidate_edge,
                                    const Correction_options& options = {});

}  // namespace hexcmap
