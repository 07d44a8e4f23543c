// hexcmap/geometry/boundary_surface.h -- the boundary of a hex mesh as a
// surface to measure against and project onto (plain arrays in, CGAL's
// AABB tree inside).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// The boundary quads of a hex mesh (quads of one hex only), each listed
/// with outward orientation.  \pre the mesh builds (build_hex_map)
std::vector<std::array<std::uint32_t, 4>> boundary_quads(const Hex_mesh& mesh);

/// The boundary of a hex mesh as triangles: each boundary quad split into
/// four around its centroid (symmetric, unlike a diagonal split).
class Boundary_surface {
 public:
  /// The surface of boundary_quads(mesh).  \pre the mesh builds (build_hex_map)
  explicit Boundary_surface(const Hex_mesh& mesh);
  ~Boundary_surface();
  Boundary_surface(const Boundary_surface&) = delete;
  Boundary_surface& operator=(const Boundary_surface&) = delete;

  /// The closest point of the surface to p.
  Point3 closest_point(const Point3& p) const;
  /// The same, and the unit normal of the triangle it lies on.
  Point3 closest_point(const Point3& p, Point3& normal) const;
  double distance(const Point3& p) const;  ///< from p to its closest point
  /// The same, the search starting from `hint` (a point of the surface
  /// near p's closest point: faster, same result), which becomes p's
  /// closest point.  Queries are safe from several threads at once (the
  /// tree is built, once, by the first; hausdorff_halves makes that one
  /// before it starts its threads).
  double distance(const Point3& p, Point3& hint) const;
  /// Where the closest point lies: on boundary quad `quad` (vertex ids of
  /// the mesh the surface was made from) with bilinear-free weights
  /// `weights` of its 4 vertices (barycentric in the quad's centroid fan;
  /// they sum to 1, and the point is sum weights[i] * vertex i).
  struct Location {
    std::array<std::uint32_t, 4> quad{};  ///< \see Location
    std::array<double, 4> weights{};       ///< \see Location
  };
  /// The closest point of the surface to p, and where it lies.
  Point3 closest_point(const Point3& p, Location& where) const;
  /// Length of the diagonal of the surface's bounding box.
  double diagonal() const { return diagonal_; }
  /// Points that sample the surface: its vertices and quad centroids (what
  /// the untangler's coverage term and the coverage repair pull toward).
  const std::vector<Point3>& samples() const { return samples_; }
  /// Points that sample the surface for measuring it: each triangle on a
  /// barycentric grid of `steps` per edge, so its corners, edge points
  /// (midpoints included for even steps) and inner points.  Vertices and
  /// centroids alone miss where two surfaces part between them, inside a
  /// triangle; they are the grid of 1 step (each triangle's corners), with
  /// repeats.
  /// With `except`, the triangles `except` also holds (the same three
  /// points) are left out: their samples are at distance 0 from it.
  /// \pre steps >= 1
  std::vector<Point3> fine_samples(int steps, const Boundary_surface* except = nullptr) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::vector<std::array<std::uint32_t, 4>> quads_;  ///< triangle t lies in quads_[t / 4], after corner t % 4
  std::vector<Point3> samples_;
  double diagonal_ = 0;
};

/// Grid steps of the Hausdorff measure: `measure` for what is reported and
/// for the geometry step's scores, `search` for the coverage repair's many
/// trial moves (cover_reference; 3 times fewer distance queries).  On the
/// alignments of Li et al. meshes checked, 32 steps move the ratio by at
/// most 0.0001 from `measure`; `search` gives up to 0.0005 less.
struct Hausdorff_steps {
  ///@{
  static constexpr int measure = 8, search = 4;  ///< \see Hausdorff_steps
  ///@}
};

/// The two halves of the sampled Hausdorff distance between surfaces a and
/// b (each one's fine_samples(steps, other) against the other's triangles:
/// the triangles both hold are skipped, being at distance 0), not
/// scaled, and the sample of b farthest from a (the first of them, in
/// fine_samples() order).
struct Hausdorff_halves {
  ///@{ The largest distance of a's samples to b, and of b's to a.
  double a_to_b = 0, b_to_a = 0;
  ///@}
  Point3 farthest_of_b{};  ///< the sample of b at distance b_to_a from a
  /// The sampled Hausdorff distance: the larger half.
  double max() const { return a_to_b > b_to_a ? a_to_b : b_to_a; }
};
/// The Hausdorff_halves of a and b, sampled on a grid of `steps` per
/// triangle edge.  \pre steps >= 1
Hausdorff_halves hausdorff_halves(const Boundary_surface& a, const Boundary_surface& b,
                                  int steps = Hausdorff_steps::measure);

/// Sampled symmetric Hausdorff distance between the boundaries of two
/// meshes (hausdorff_halves), divided by the bounding-box diagonal of
/// `reference`'s boundary.
double hausdorff_ratio(const Hex_mesh& mesh, const Hex_mesh& reference);
/// The same against a reference surface already built (its AABB tree is
/// not built again), on a grid of `steps`.
double hausdorff_ratio(const Hex_mesh& mesh, const Boundary_surface& reference, int steps = Hausdorff_steps::measure);

}  // namespace hexcmap
