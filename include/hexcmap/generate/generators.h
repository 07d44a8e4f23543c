// hexcmap/generate/generators.h -- hex meshes the project makes itself, with
// known structure, for examples, property tests and benchmarks.  Plain
// arrays; no CGAL.
#pragma once

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "hexcmap/io/hex_mesh.h"

namespace hexcmap::generate {

/// nx x ny x nz unit cubes filling [0,nx] x [0,ny] x [0,nz].
/// Known structure: 12 boundary B1 curves (4 (nx+ny+nz) edges), 8 nodes, chi = 1.
/// \pre nx, ny, nz >= 1
Hex_mesh grid(int nx, int ny, int nz);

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

/// Inserts a sheet (pillowing) around the hexes whose centroid lies in the
/// box [lo, hi]: every interior quad between the region and the rest is
/// replaced by a new hex, region-side vertices are duplicated and pulled
/// toward the region by `shrink` of their distance to the region centroid.
/// Returns false (mesh unchanged) when the region is empty, everything, or
/// its interface is not a manifold surface (pillowing would then leave a
/// non-manifold mesh).
bool pillow_box(Hex_mesh& mesh, const Point3& lo, const Point3& hi, double shrink = 0.25);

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

}  // namespace hexcmap::generate
