// hexcmap/geometry/boundary_surface.h -- the boundary of a hex mesh as a
// surface to measure against and project onto (plain arrays in, CGAL's
// AABB tree inside).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hexcmap/io/hex_mesh.h"

namespace hexcmap {

/// The boundary quads of a hex mesh (quads of one hex only), each listed
/// with outward orientation.  \pre the mesh builds (build_hex_map)
std::vector<std::array<std::uint32_t, 4>> boundary_quads(const Hex_mesh& mesh);

/// The boundary of a hex mesh as triangles: each boundary quad split into
/// four around its centroid (symmetric, unlike a diagonal split).
class Boundary_surface {
 public:
  explicit Boundary_surface(const Hex_mesh& mesh);
  ~Boundary_surface();
  Boundary_surface(const Boundary_surface&) = delete;
  Boundary_surface& operator=(const Boundary_surface&) = delete;

  /// The closest point of the surface to p.
  Point3 closest_point(const Point3& p) const;
  double distance(const Point3& p) const;
  /// Length of the diagonal of the surface's bounding box.
  double diagonal() const { return diagonal_; }
  /// Points that sample the surface: its vertices and quad centroids.
  const std::vector<Point3>& samples() const { return samples_; }

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  std::vector<Point3> samples_;
  double diagonal_ = 0;
};

/// Sampled symmetric Hausdorff distance between the boundaries of two
/// meshes (each one's samples against the other's surface), divided by the
/// bounding-box diagonal of `reference`'s boundary.
double hausdorff_ratio(const Hex_mesh& mesh, const Hex_mesh& reference);

}  // namespace hexcmap
