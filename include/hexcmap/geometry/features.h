// hexcmap/geometry/features.h -- sharp features of a hex mesh's boundary:
// which vertices are corners, which lie on feature curves, which on the
// smooth part of the surface (plain arrays in; CGAL's AABB tree inside).
//
// A feature edge is a boundary edge where the outward normals of its two
// boundary quads differ by more than `angle_degrees`, or whose number of
// hexes is not 2 (a boundary singular edge: valence 1 at a convex crease,
// 3 at a concave one).  A corner is a boundary vertex with 1 or at least 3
// feature edges, or with 2 that turn by more than `corner_degrees`.  The
// alignment keeps corners where they are, slides feature-curve vertices
// along the input's feature edges, and surface vertices on its boundary.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

/// Where a vertex lies: inside, on the boundary surface, on a feature curve
/// (not a corner), or at a corner.
enum class Vertex_role : std::uint8_t { interior, surface, curve, corner };

/// The feature edges and corners of a mesh's boundary, as detect_features
/// finds them.
struct Boundary_features {
  std::vector<Vertex_role> role;                   ///< by vertex
  std::vector<std::array<std::uint32_t, 2>> edges; ///< the feature edges
  ///@{ Vertices of role corner, and of role curve.
  std::size_t corners = 0, curve_vertices = 0;
  ///@}
};

/// \pre the mesh builds (build_hex_map)
Boundary_features detect_features(const Hex_mesh& mesh, double angle_degrees = 35.0, double corner_degrees = 50.0);

/// The feature edges of a mesh as segments to project onto.
class Feature_curves {
 public:
  /// The segments of features.edges, on the points of `mesh`.
  /// \pre `features` detected on `mesh`
  Feature_curves(const Hex_mesh& mesh, const Boundary_features& features);
  ~Feature_curves();
  Feature_curves(const Feature_curves&) = delete;
  Feature_curves& operator=(const Feature_curves&) = delete;
  bool empty() const;  ///< whether there is no feature edge
  /// The closest point on any feature edge.  \pre !empty()
  Point3 closest_point(const Point3& p) const;
  /// The same, and the unit direction of the feature edge it lies on.
  Point3 closest_point(const Point3& p, Point3& tangent) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace hexcmap
