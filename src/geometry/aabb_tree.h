// src/geometry/aabb_tree.h -- internal to the geometry module: the CGAL AABB
// tree over a vector of kernel objects it owns (the triangles of
// Boundary_surface, the segments of Feature_curves) and the kernel point of
// a plain one.  Not installed.
#pragma once

#include <vector>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap::geometry_detail {

using K = CGAL::Simple_cartesian<double>;

/// The kernel point of `p`.
inline K::Point_3 kernel_point(const Point3& p) { return {p[0], p[1], p[2]}; }

/// An AABB tree over `objects` (K::Triangle_3, K::Segment_3, ...) with the
/// CGAL primitive template `Primitive` (AABB_triangle_primitive,
/// AABB_segment_primitive) on iterators into them.  Fill `objects`, then
/// insert them into `tree`; they must not change after that.
template <class Object, template <class...> class Primitive>
struct Owned_aabb_tree {
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive<K, typename std::vector<Object>::const_iterator>>>;
  std::vector<Object> objects;
  Tree tree;
};

}  // namespace hexcmap::geometry_detail
