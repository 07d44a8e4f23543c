// hexcmap/base_complex/base_complex.h -- the base-complex B of a hex mesh
// (§3.2, Algorithm 1), held as a second 3-map linked dart by dart to H.
//
// Separation surfaces start at every irregular edge (interior or boundary):
// each interior quad at the edge, continued straight across every regular
// interior edge (valence 4: the quad opposite across the edge,
// beta<2,3,2>), until an irregular or boundary edge.  Hexes flooded across
// quads that are neither separation nor boundary quads form the
// *components*: the paper's |B_C|.
//
// B as a map: one combinatorial hexahedron per *block*, 3-sewn across
// base-complex faces.  A block is a component whose hexes form an
// a x b x c grid bounded by separation or boundary quads.  Where a
// component is not such a cube (a ring around a closed singular curve with
// no node: a periodic component), cuts are added by this rule, repeated
// until every component is a cube:
//   take the periodic component with the smallest hex id, its periodic
//   direction (first of +x, +y, +z of that hex's frame whose straight walk
//   returns to the hex) and its period L >= 2; add two cut surfaces, at the
//   quads after steps 0 and L/2 of that walk, each traced straight like a
//   separation surface (so it cuts every component it crosses).
// Two is the fewest cuts of a cycle: with one, a block's two ends would be
// the same quads and its 8 corners only 4 vertices.  Where the walk closes
// turned (a tube closed up with a twist: its period spans several turns),
// steps 0 and L/2 can be one cross-section; the second cut is then the
// first, and the block's two ends are that cut seen from both sides.
// `cut_surfaces` counts the distinct cuts.  Both numbers are reported:
// `components` (the partition, before cuts) and `blocks`.
//
// B's gluing is dart to dart (build_dart_glued_hex_map) and its nodes are
// the 0-orbits of that gluing, so a block may be glued to itself and two of
// its corners may be one node; node_vertex maps each node to the mesh vertex
// it lies at (one node per vertex: checked).
//
// Dart links: B dart (block b, slot s) <-> H dart h_dart(): in the corner hex
// of b at the B dart's corner, the H dart of the same slot; it has the same
// corner vertex, runs along the first hex edge of the B-edge, lies in the
// first quad of the B-face and in the block's corner hex.  The chain of hex
// edges of a B-edge, the quads of a B-face and the hexes of a block are walks
// from there (edge_chain, face_quads, block_hexes).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hexcmap/cmap/hex_map.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {

/// The six directions of a hex's frame (core/hex_mesh.h axes).
enum class Direction : int { minus_x, plus_x, minus_y, plus_y, minus_z, plus_z };

/// A dart of the quad on side `dir` of the hex of `frame` (read in that
/// frame): -z frame, -y b2, +x b12, -x b02, +y b112, +z b2112.
Dart side_dart(Lcc& m, Dart frame, Direction dir);

/// The frame of the neighbouring hex across side `dir`, with axes parallel
/// to those of `frame` (corner 0 of the neighbour touches the hex of frame).
/// \pre the quad on that side is not on the boundary (not 3-free)
Dart neighbour_frame(Lcc& m, Dart frame, Direction dir);

/// A block of B: an a x b x c grid of hexes of H.
struct Block {
  std::array<int, 3> size{};            ///< hexes along x, y, z of the block frame
  std::array<Dart, 8> corner_frames{};  ///< H frame of the corner hex at block corner i
  std::uint32_t component = 0;          ///< partition class
};

/// The base-complex B of a mesh H: the partition of H's hexes into
/// components and blocks, and B as a 3-map of blocks (see the header comment).
struct Base_complex {
  ///@{ Per H hex id: its component and its block.
  std::vector<std::uint32_t> hex_component, hex_block;
  ///@}
  /// Per H quad side 6 hex + face (hex_faces_outward order of the hex's
  /// file frame): 1 = on a separation surface, 2 = boundary, 4 = on a cut.
  std::vector<std::uint8_t> quad_flags;
  std::size_t components = 0;  ///< |B_C|: classes of the partition, before cuts
  std::size_t cut_surfaces = 0;  ///< distinct cuts added to periodic components
  std::vector<Block> blocks;   ///< block id = hex id in `map`
  Hex_map map;                 ///< B; vertex attribute points are H's positions
  std::vector<std::uint32_t> node_vertex;  ///< B vertex id -> H vertex id
  ///@{ Cells of B: nodes, B-edges and B-faces (blocks: blocks.size()).
  std::size_t nodes = 0, edges = 0, faces = 0;
  ///@}
  ///@{ B-edges along a singular curve, and the others.
  std::size_t singular_edges = 0, regular_edges = 0;
  ///@}
  std::int64_t euler = 0;  ///< chi(B) = nodes - edges + faces - blocks
  /// Empty when B could be built; else why not (then `map` is empty and only
  /// the partition is meaningful).  H being valid (the precondition), a
  /// failure here is hexcmap's limitation (the cut rule) or bug, never the
  /// input's fault: extract_checked_base_complex throws it as Internal_error.
  std::string error;
  /// H's beta3 in index form at extraction time (dart = 24 hex + slot),
  /// the array the extraction and check_base_complex walk on.
  std::vector<std::uint32_t> h_beta3;
  /// Seconds spent in each stage of the extraction.
  std::vector<std::pair<std::string, double>> times;

  Base_complex() = default;
  Base_complex(const Base_complex&) = delete;  // B's handles live in `map`
  Base_complex& operator=(const Base_complex&) = delete;
  /// Empties every member, as a default-constructed Base_complex.
  void clear();
};

/// Extracts B into `bc` (cleared first).
/// \pre h built by build_hex_map and valid; s = extract_singularity(h).
/// \post bc.error empty and check_base_complex(bc, h, s).ok(), or bc.error
///       says why B could not be built (the partition is still filled).
void extract_base_complex(Hex_map& h, const Singularity_structure& s, Base_complex& bc);

/// extract_base_complex, then check_base_complex: for callers that report
/// to a user.
/// \throws Internal_error (cmap/internal_error.h) when B could not be built
///         (bc.error) or breaks an invariant; what() is "base-complex: "
///         followed by the reason.  The partition in `bc` is kept.
/// \pre as extract_base_complex
void extract_checked_base_complex(Hex_map& h, const Singularity_structure& s, Base_complex& bc,
                                  const Cell_counts* h_counts = nullptr);

/// H dart of B dart `b` (see the header comment).
Dart h_dart(const Base_complex& bc, Hex_map& h, Dart_const b);
/// The hex edges of the B-edge of `b`, each as an H dart running along `b`.
std::vector<Dart> edge_chain(const Base_complex& bc, Hex_map& h, Dart_const b);
/// The quads of the B-face of `b` seen from b's block (H darts, one per quad).
std::vector<Dart> face_quads(const Base_complex& bc, Hex_map& h, Dart_const b);
/// The H hex frames of block `block`, x fastest.
std::vector<Dart> block_hexes(const Base_complex& bc, Hex_map& h, std::uint32_t block);

/// The invariants, checked in this order; the report names the first that fails.
///  B1 the B map is valid (check_validity)
///  B2 chi(B) = chi(H) (= V - E + F - C of H, or chi(boundary of H) / 2)
///  B3 each block's hexes form its a x b x c grid, bounded by separation,
///     cut or boundary quads and with none inside
///  B4 every hex lies in exactly one block
///  B5 the singular B-edges cover exactly the singular curves: the hex edges
///     of each B-edge are all irregular of one type or all regular, and the
///     irregular ones are exactly those of S
///  B6 a B-edge's valence (blocks around it) equals its hex edges' valence
struct Base_complex_report {
  std::string failed;  ///< "" or "B3 block grid: block 4: ..."
  bool ok() const { return failed.empty(); }  ///< whether every invariant holds
};
/// chi(H) from its boundary: chi(boundary) / 2 = (boundary vertices -
/// boundary quads) / 2 (a compact 3-manifold; its boundary a closed quad
/// surface).  \pre bc extracted from h
std::int64_t mesh_euler_from_boundary(const Base_complex& bc, const Hex_map& h);

/// `h_counts`: H's cell counts if known; else B2 uses mesh_euler_from_boundary.
Base_complex_report check_base_complex(const Base_complex& bc, Hex_map& h,
                                       const Singularity_structure& s,
                                       const Cell_counts* h_counts = nullptr);

}  // namespace hexcmap
