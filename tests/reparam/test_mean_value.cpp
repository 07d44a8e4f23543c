// Mean value weights (reparam/mean_value.h): exact values on symmetric
// inputs, the on-triangle case, degenerate inputs, and as properties linear
// precision on random star-shaped polygons and polyhedra, positivity on
// convex ones, and independence of orientation, triangle order and a
// similarity transform.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>

#include "hexcmap/geometry/point_ops.h"
#include "hexcmap/reparam/mean_value.h"

namespace hexcmap {
namespace {

using Triangles = std::vector<std::array<std::uint32_t, 3>>;
constexpr double pi = std::numbers::pi;

Point3 add(const Point3& a, const Point3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Point3 scaled(double s, const Point3& a) { return {s * a[0], s * a[1], s * a[2]}; }
double norm(const Point3& a) { return std::sqrt(dot(a, a)); }

/// sum_i w_i p_i
Point3 combination(const std::vector<double>& w, const std::vector<Point3>& p) {
  Point3 r{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) r = add(r, scaled(w[i], p[i]));
  return r;
}
double sum(const std::vector<double>& w) {
  double s = 0;
  for (const double x : w) s += x;
  return s;
}
double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

/// A uniformly random rotation, as the rows of its matrix, from a random unit quaternion.
using Rotation = std::array<Point3, 3>;
Rotation random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  double q[4], n = 0;
  for (double& x : q) {
    x = g(rng);
    n += x * x;
  }
  for (double& x : q) x /= std::sqrt(n);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}
Point3 rotated(const Rotation& r, const Point3& p) { return {dot(r[0], p), dot(r[1], p), dot(r[2], p)}; }
Point3 random_point(std::mt19937_64& rng, double half_width) {
  std::uniform_real_distribution<double> d(-half_width, half_width);
  return {d(rng), d(rng), d(rng)};
}

/// A closed triangulated surface, triangles oriented outward.
struct Surface {
  std::vector<Point3> points;
  Triangles triangles;
  std::map<Point3, std::uint32_t> ids;
  std::uint32_t vertex(const Point3& p) {
    const auto [it, added] = ids.try_emplace(p, static_cast<std::uint32_t>(points.size()));
    if (added) points.push_back(p);
    return it->second;
  }
};

/// The octahedron with corners +-e_k, each triangle cut `subdivisions` times
/// into 4 at its edge midpoints, pushed onto the unit sphere.  Convex.
Surface octahedron(int subdivisions) {
  Surface s;
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      for (const double sz : {-1.0, 1.0}) {
        const std::uint32_t a = s.vertex({sx, 0, 0}), b = s.vertex({0, sy, 0}), c = s.vertex({0, 0, sz});
        // det[a, b, c] = sx sy sz: swap two corners where it is negative.
        if (sx * sy * sz > 0) s.triangles.push_back({a, b, c});
        else s.triangles.push_back({a, c, b});
      }
  for (int k = 0; k < subdivisions; ++k) {
    Triangles coarse;
    coarse.swap(s.triangles);
    for (const auto& t : coarse) {
      std::uint32_t m[3];
      for (int i = 0; i < 3; ++i) m[i] = s.vertex(unit(add(s.points[t[i]], s.points[t[(i + 1) % 3]])));
      s.triangles.push_back({t[0], m[0], m[2]});
      s.triangles.push_back({m[0], t[1], m[1]});
      s.triangles.push_back({m[2], m[1], t[2]});
      s.triangles.push_back({m[0], m[1], m[2]});
    }
  }
  return s;
}

/// The boundary of the 2x2x2 cube of lattice points {-1, 0, 1}^3: 24 unit
/// quads, each cut into 2 triangles along its diagonal through its face's
/// centre (a split the cube's symmetries keep), or into 4 at its centroid.
Surface cube_surface(bool four_per_quad) {
  Surface s;
  for (int a = 0; a < 3; ++a)
    for (const double side : {-1.0, 1.0})
      for (const double u0 : {-1.0, 0.0})
        for (const double v0 : {-1.0, 0.0}) {
          // (u, v) along axes a+1, a+2: counter-clockwise in (u, v) faces +e_a.
          const double uv[4][2] = {{u0, v0}, {u0 + 1, v0}, {u0 + 1, v0 + 1}, {u0, v0 + 1}};
          std::array<Point3, 4> q;
          for (int k = 0; k < 4; ++k) {
            q[k][a] = side;
            q[k][(a + 1) % 3] = uv[k][0];
            q[k][(a + 2) % 3] = uv[k][1];
          }
          if (side < 0) std::swap(q[1], q[3]);
          // Start at the face centre, the corner with (u, v) = (0, 0).
          while (q[0][(a + 1) % 3] != 0 || q[0][(a + 2) % 3] != 0) std::rotate(q.begin(), q.begin() + 1, q.end());
          std::array<std::uint32_t, 4> id;
          for (int k = 0; k < 4; ++k) id[k] = s.vertex(q[k]);
          if (four_per_quad) {
            const std::uint32_t m = s.vertex(scaled(0.25, add(add(q[0], q[1]), add(q[2], q[3]))));
            for (int k = 0; k < 4; ++k) s.triangles.push_back({id[k], id[(k + 1) % 4], m});
          } else {
            s.triangles.push_back({id[0], id[1], id[2]});
            s.triangles.push_back({id[0], id[2], id[3]});
          }
        }
  return s;
}

// ---------------------------------------------------------------- 2D

TEST(MeanValue2d, RegularPolygonGivesEqualWeights) {
  std::mt19937_64 rng(7);
  const Rotation r = random_rotation(rng);
  const Point3 c{1.5, -2, 0.25};
  for (const int n : {3, 4, 6, 11}) {
    std::vector<Point3> ring;
    for (int j = 0; j < n; ++j) ring.push_back(add(c, rotated(r, {std::cos(2 * pi * j / n), std::sin(2 * pi * j / n), 0})));
    const std::vector<double> w = mean_value_weights_2d(c, ring);
    ASSERT_EQ(w.size(), std::size_t(n));
    for (const double x : w) EXPECT_NEAR(x, 1.0 / n, 1e-14) << "n = " << n;
  }
}

TEST(MeanValue2d, DegenerateRingsThrow) {
  const Point3 o{0, 0, 0};
  const std::vector<Point3> square{{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  EXPECT_THROW(mean_value_weights_2d(o, {{1, 0, 0}, {0, 1, 0}}), std::domain_error);             // < 3 points
  EXPECT_THROW(mean_value_weights_2d({0, 1, 0}, square), std::domain_error);                     // at a ring point
  EXPECT_THROW(mean_value_weights_2d({0.5, 0.5, 0}, square), std::domain_error);                 // on an edge: a = pi
  EXPECT_THROW(mean_value_weights_2d(o, {{1, 0, 0}, {2, 0, 0}, {3, 0, 0}}), std::domain_error);  // one ray: all a = 0
}

// A star-shaped polygon around a random centre in a random plane: angle gaps
// below pi, radii in [0.2, 2], all radii equal (convex) half the time.  Mean
// value weights are positive on every star-shaped ring, convex or not.
RC_GTEST_PROP(MeanValueProperties, Weights2dArePositiveWithLinearPrecisionOnStarShapedPolygons, ()) {
  const int n = *rc::gen::inRange(3, 13);
  const bool convex = *rc::gen::arbitrary<bool>();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  std::uniform_real_distribution<double> gap_d(0.1, 1), radius_d(0.2, 2), angle_d(0, 2 * pi);
  std::vector<double> gaps(n);
  do {
    for (double& g : gaps) g = gap_d(rng);
    const double total = sum(gaps);
    for (double& g : gaps) g *= 2 * pi / total;
  } while (*std::max_element(gaps.begin(), gaps.end()) > pi - 0.05);
  const Rotation r = random_rotation(rng);
  const Point3 c = random_point(rng, 10);
  const double r0 = radius_d(rng);
  double angle = angle_d(rng);
  std::vector<Point3> ring;
  for (int j = 0; j < n; ++j) {
    const double radius = convex ? r0 : radius_d(rng);
    ring.push_back(add(c, rotated(r, {radius * std::cos(angle), radius * std::sin(angle), 0})));
    angle += gaps[j];
  }
  const std::vector<double> w = mean_value_weights_2d(c, ring);
  RC_ASSERT(w.size() == ring.size());
  RC_ASSERT(std::abs(sum(w) - 1) < 1e-12);
  RC_ASSERT(distance(combination(w, ring), c) < 1e-9 * std::max(1.0, norm(c)));
  for (const double x : w) RC_ASSERT(x > 0);
}

// ---------------------------------------------------------------- 3D

TEST(MeanValue3d, CentreOfACubeSurfaceHasSymmetricWeights) {
  const Surface s = cube_surface(false);
  ASSERT_EQ(s.points.size(), 26u);
  ASSERT_EQ(s.triangles.size(), 48u);
  const std::vector<double> w = mean_value_weights_3d({0, 0, 0}, s.points, s.triangles);
  // Class by the number of nonzero coordinates: 1 face centre, 2 edge midpoint, 3 corner.
  std::map<int, std::vector<double>> by_class;
  for (std::size_t i = 0; i < s.points.size(); ++i)
    by_class[int(std::count_if(s.points[i].begin(), s.points[i].end(), [](double x) { return x != 0; }))].push_back(w[i]);
  ASSERT_EQ(by_class[1].size(), 6u);
  ASSERT_EQ(by_class[2].size(), 12u);
  ASSERT_EQ(by_class[3].size(), 8u);
  for (const auto& [k, ws] : by_class)
    for (const double x : ws) {
      EXPECT_NEAR(x, ws.front(), 1e-14) << "class " << k;
      EXPECT_GT(x, 0) << "class " << k;
    }
  EXPECT_NEAR(sum(w), 1, 1e-14);
  EXPECT_LT(norm(combination(w, s.points)), 1e-14);
  // The same for the translated cube with its triangles flipped to face inward.
  Triangles inward = s.triangles;
  for (auto& t : inward) std::swap(t[1], t[2]);
  std::vector<Point3> moved = s.points;
  for (auto& p : moved) p = add(p, {3, -1, 2});
  EXPECT_LT(max_difference(mean_value_weights_3d({3, -1, 2}, moved, inward), w), 1e-14);
}

TEST(MeanValue3d, CentreOnATriangleGetsItsBarycentricCoordinates) {
  // A tetrahedron, the centre on its face z = 0 (and, second, on an edge).
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Triangles t{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_LT(max_difference(mean_value_weights_3d({0.2, 0.3, 0}, p, t), {0.5, 0.2, 0.3, 0}), 1e-14);
  EXPECT_LT(max_difference(mean_value_weights_3d({0.25, 0, 0}, p, t), {0.75, 0.25, 0, 0}), 1e-14);
}

TEST(MeanValue3d, TrianglesSeenEdgeOnAddNothing) {
  // The octahedron, its corner (1,0,0) split along its ray into A = (1,0,0)
  // for the triangles above z = 0 and B = (2,0,0) for those below, the two
  // cracks closed by triangles A B (0,+-1,0) in the plane z = 0, which holds
  // the centre.  Those add nothing; the other triangles keep their
  // directions, so the octahedron's equal weights stay, but (1,0,0)'s, half
  // from each side, becomes half at A and a quarter at B (at distance 2):
  // in 23rds, 2 for A, 1 for B, 4 for each other corner.
  const std::vector<Point3> p{{1, 0, 0}, {2, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const Triangles t{{0, 3, 5}, {0, 5, 4}, {1, 6, 3}, {1, 4, 6}, {2, 5, 3},
                    {2, 4, 5}, {2, 3, 6}, {2, 6, 4}, {3, 0, 1}, {0, 4, 1}};
  const std::vector<double> expected{2. / 23, 1. / 23, 4. / 23, 4. / 23, 4. / 23, 4. / 23, 4. / 23};
  EXPECT_LT(max_difference(mean_value_weights_3d({0, 0, 0}, p, t), expected), 1e-14);
  // Moved, so that rounding leaves the walls' det and s_i just off zero.
  std::mt19937_64 rng(3);
  const Rotation r = random_rotation(rng);
  const Point3 shift{0.7, -1.3, 2.9};
  std::vector<Point3> moved;
  for (const auto& x : p) moved.push_back(add(shift, rotated(r, x)));
  EXPECT_LT(max_difference(mean_value_weights_3d(shift, moved, t), expected), 1e-12);
}

TEST(MeanValue3d, DegenerateInputThrows) {
  const std::vector<Point3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const Triangles t{{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  EXPECT_THROW(mean_value_weights_3d({0, 0, 0}, p, t), std::domain_error);         // at a corner
  EXPECT_THROW(mean_value_weights_3d({0.1, 0.1, 0.1}, p, {}), std::domain_error);  // no triangles
  EXPECT_THROW(mean_value_weights_3d({0.1, 0.1, 0.1}, p, {{0, 1, 4}}), std::out_of_range);
  // A flat triangle, both sides: in its plane outside it, every triangle is
  // skipped; off its plane, the two sides cancel.
  const Triangles flat{{0, 1, 2}, {0, 2, 1}};
  EXPECT_THROW(mean_value_weights_3d({2, 2, 0}, p, flat), std::domain_error);
  EXPECT_THROW(mean_value_weights_3d({0.2, 0.2, 0.5}, p, flat), std::domain_error);
}

// A polyhedron around a random centre: an octahedron (subdivided 0-2 times)
// or the cube surface with 4 triangles per quad (both convex), the centre
// moved off their centre of symmetry, mapped by a random affine map (convex
// still), and half the time each point's distance to the centre scaled in
// [0.3, 2] (star-shaped around it, not convex); plus one point no triangle
// uses.  The offset matters: about the centre of symmetry, any weights that
// are alike on alike points reproduce the centre, right or not.
RC_GTEST_PROP(MeanValueProperties, Weights3dHaveLinearPrecisionAndIgnoreOrientationOrderAndSimilarity, ()) {
  const int shape = *rc::gen::inRange(0, 4);
  const bool convex = *rc::gen::arbitrary<bool>();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  Surface s = shape < 3 ? octahedron(shape) : cube_surface(true);
  const Point3 offset = random_point(rng, 0.3);  // |x| + |y| + |z| < 1: inside every shape
  const Rotation r1 = random_rotation(rng), r2 = random_rotation(rng);
  std::uniform_real_distribution<double> stretch_d(0.5, 2), radius_d(0.3, 2);
  const Point3 stretch{stretch_d(rng), stretch_d(rng), stretch_d(rng)}, shift = random_point(rng, 5);
  auto affine = [&](const Point3& p) {
    Point3 q = rotated(r1, p);
    for (int k = 0; k < 3; ++k) q[k] *= stretch[k];
    return add(shift, rotated(r2, q));
  };
  const Point3 c = affine(offset);
  for (auto& p : s.points) {
    p = affine(p);
    if (!convex) p = add(c, scaled(radius_d(rng), sub(p, c)));
  }
  const std::size_t unused = s.points.size();
  s.points.push_back(random_point(rng, 5));

  const std::vector<double> w = mean_value_weights_3d(c, s.points, s.triangles);
  RC_ASSERT(w.size() == s.points.size());
  RC_ASSERT(w[unused] == 0.0);
  RC_ASSERT(std::abs(sum(w) - 1) < 1e-12);
  RC_ASSERT(distance(combination(w, s.points), c) < 1e-8 * std::max(1.0, norm(c)));
  if (convex)
    for (std::size_t i = 0; i < unused; ++i) RC_ASSERT(w[i] > 0);

  Triangles flipped = s.triangles;
  for (auto& t : flipped) std::swap(t[0], t[1]);
  RC_ASSERT(max_difference(mean_value_weights_3d(c, s.points, flipped), w) < 1e-12);
  Triangles shuffled = s.triangles;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  RC_ASSERT(max_difference(mean_value_weights_3d(c, s.points, shuffled), w) < 1e-12);

  const Rotation r3 = random_rotation(rng);
  const Point3 shift3 = random_point(rng, 5);
  const double factor = std::exp(std::uniform_real_distribution<double>(std::log(0.1), std::log(10))(rng));
  auto similar = [&](const Point3& p) { return add(shift3, scaled(factor, rotated(r3, p))); };
  std::vector<Point3> moved;
  for (const auto& p : s.points) moved.push_back(similar(p));
  RC_ASSERT(max_difference(mean_value_weights_3d(similar(c), moved, s.triangles), w) < 1e-10);
}

}  // namespace
}  // namespace hexcmap
