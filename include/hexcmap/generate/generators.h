// hexcmap/generate/generators.h -- hex meshes the project makes itself, with
// known structure, for examples, property tests and benchmarks.  Plain
// arrays; no CGAL.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::generate {

/// nx x ny x nz unit cubes filling [0,nx] x [0,ny] x [0,nz].
/// Known structure: 12 boundary B1 curves (4 (nx+ny+nz) edges), 8 nodes, chi = 1.
/// \pre nx, ny, nz >= 1
Hex_mesh grid(int nx, int ny, int nz);

/// An nx x ny x layers grid with two edge rotations: in every layer, the
/// quad face between the hexes at (i, j) and (i + 1, j) is turned to the
/// other diagonal of their 2 x 1 hexagon, at (i, j) = (1, 1) and at
/// (nx - 3, 1 + offset); the two middle vertices of each hexagon are pulled
/// apart by 0.35 so that the new hexes are convex.
/// Known structure: per rotation two vertical I3 curves (the middle
/// vertices) and two I5 curves (the hexagon's corners that gained the
/// face), each of `layers` edges, ending on the top and bottom boundary.
/// The two rotations' separation surfaces (along x) are `offset` layers
/// apart: for offset >= 2 the sheets between them are candidates whose
/// left and right surfaces carry the two rotations' singular curves (the
/// misalignment the correction of §4.4 removes by diagonal patches).
/// \pre nx >= 7, ny >= offset + 3, layers >= 1, offset >= 0
Hex_mesh rotated_edge_slab(int nx, int ny, int layers, int offset);

/// A column of `layers` layers around one vertical interior edge chain of
/// valence n: n quad sectors around the axis (each split s x s), extruded.
/// Known structure (n != 4): the axis is one open I<n> curve of `layers`
/// edges; each of the n sector corners on the rim carries a vertical B1 curve;
/// each rim (top, bottom) is n B1 curves of 2 s edges; 2 n + 2 nodes; chi = 1.
/// \pre n >= 3, s >= 1, layers >= 1
Hex_mesh singular_column(int n, int s, int layers);

/// singular_column bent around a circle and closed up: a solid torus whose
/// axis is a closed I<n> ring of `segments` edges with no singular node.
/// Known structure (n != 4): 1 closed I<n> curve, n closed B1 curves (the
/// sector corners swept around), no nodes, chi = 0.
/// \pre n >= 3, s >= 1, segments >= 3
Hex_mesh singular_torus(int n, int s, int segments);

/// An O-grid swept around a circle and closed up with a twist: the cross
/// section is an n x n square of quads surrounded by `rings` rings of 4 n
/// quads (its four corners interior valence-3 vertices, its boundary without
/// corner); it is swept over `segments` layers, and the last layer is glued
/// to the first turned by `quarter_turns` quarters of a turn.
/// Known structure: no singular node, chi = 0; the four square corners
/// swept are closed I3 curves: 4 curves of `segments` edges (quarter_turns
/// 0), 2 of 2 segments (2), or one of 4 segments (1, 3).  Base-complex
/// components: the square's tube plus the outer sectors, which the turn
/// joins: 5, 3, 2, 2.  With a turn the tube closes on itself rotated, so
/// a block's two ends are one cut seen from both sides (hexcmap's
/// KPDloekr-hex of the 2016 Closed-Form Polycube archive is of this kind).
/// \pre n >= 1, rings >= 1, segments >= 3, 0 <= quarter_turns <= 3
Hex_mesh twisted_ogrid_ring(int n, int rings, int segments, int quarter_turns);

/// Inserts a sheet (pillowing) around the hexes whose centroid lies in the
/// box [lo, hi]: every interior quad between the region and the rest is
/// replaced by a new hex, region-side vertices are duplicated and pulled
/// toward the region by `shrink` of their distance to the region centroid.
/// Returns false (mesh unchanged) when the region is empty, everything, or
/// its interface is not a manifold surface (pillowing would then leave a
/// non-manifold mesh).
bool pillow_box(Hex_mesh& mesh, const Point3& lo, const Point3& hi, double shrink = 0.25);

/// Two pillowed boxes side by side, one raised by `offset` layers: a
/// (2 w + 3) x (w + 2) x (h + offset + 2) grid, margin 1, in which the
/// w x w x h boxes A = [1, w+1] x [1, w+1] x [1, h+1] and
/// B = [w+2, 2w+2] x [1, w+1] x [1+offset, h+1+offset] (a gap of one layer
/// along x, no shared vertex) are each pillowed (pillow_box, shrink 0.25).
/// Hexes (2w+3)(w+2)(h+offset+2) + 2 (2w^2 + 4wh); points
/// (2w+4)(w+3)(h+offset+3) + 2 ((w+1)^2 (h+1) - (w-1)^2 (h-1)).
/// Known structure: 12 B1 curves; per box 12 I5 curves (its edges, outer side),
/// 12 I3 (the same edges, region side) and 8 I3 (each corner's edge to its
/// twin); 8 nodes of degree 3 (grid corners), 16 of degree 4 per box; chi = 1.
/// Base-complex: the separation surfaces are the planes of the boxes'
/// faces, extended to the boundary, and the diagonal quads at the pillow
/// edges; so |B_C| = (grid cells between the planes) + (pillow pieces):
///   offset 0 (aligned):  5 x 3 x 3 + 2 x 6  = 57;
///   0 < offset < h:      5 x 3 x 5 + 2 x 10 = 95 (B's bottom plane cuts A
///                        and its 4 side pillows, A's top plane cuts B's);
///   offset = h:          5 x 3 x 4 + 2 x 6  = 72 (B's bottom on A's top);
///   offset > h:          5 x 3 x 5 + 2 x 6  = 87.
/// For 0 < offset < h the misalignment is removable: the slabs of `offset`
/// layers between the two bottoms and between the two tops are candidate
/// base-complex sheets, and collapsing both (A loses `offset` layers, B
/// too) leaves the aligned mesh of height h - offset: 57 components.  57 is
/// the aligned minimum in the sense of §4: in the aligned mesh every
/// candidate lies between a box and the boundary or between the boxes, and
/// its collapse would change S, so remove_candidates stops there (tested
/// for offset 0).  The greedy order (by W) reaches 57 when h > 2 offset:
/// the slabs (width offset) rank before the overlap slab (width
/// h - offset), as 6 (2 offset + 1) exceeds the difference in A + N
/// (checked for w, offset <= 3).  At h = 2 offset the widths tie (for w = 1
/// the whole W ties, and the candidates' order decides); when
/// offset < h < 2 offset the overlap slab ranks first and its collapse puts
/// B's bottom on A's top: 72, a local minimum.
/// \see the paper's §4.1-4.3 (sheet removal, candidates, ranking)
/// \pre w >= 1, h >= 1, offset >= 0
Hex_mesh offset_pillow_pair(int w, int h, int offset);

/// x -> R x + t with R a rotation (det +1).
void rigid_transform(Hex_mesh& mesh, const std::array<std::array<double, 3>, 3>& rotation,
                     const Point3& translation);
/// A uniformly random rotation and a translation in [-10, 10]^3.
void random_rigid_transform(Hex_mesh& mesh, std::mt19937_64& rng);

/// Renumbers vertices by a random permutation and shuffles the hex order.
void random_relabeling(Hex_mesh& mesh, std::mt19937_64& rng);

/// Rewrites every hex's vertex list as one of the 24 orderings of the same
/// oriented hex (which corner is 0, which face is the bottom), at random.
void random_hex_frames(Hex_mesh& mesh, std::mt19937_64& rng);

/// \pre moves.size() == mesh.points.size()
/// Each vertex v with moves[v], in id order, moved in each coordinate by a
/// uniform random amount in [-amount, amount] times its shortest edge; a
/// move that would leave one of its hexes with a scaled Jacobian <= 0 is
/// not made.  Returns the vertices moved.
std::size_t shake_vertices(Hex_mesh& mesh, const std::vector<char>& moves, double amount, std::mt19937_64& rng);

}  // namespace hexcmap::generate
