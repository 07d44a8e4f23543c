#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hexcmap/generate/generators.h"
#include "hexcmap/quality/scaled_jacobian.h"

namespace hexcmap {
namespace {

Hex_points unit_cube() {
  return {{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};
}

// Reference values from ../shared/notes/geometry.md.
TEST(ScaledJacobian, UnitCubeAndBox) {
  EXPECT_DOUBLE_EQ(scaled_jacobian(unit_cube()), 1.0);
  EXPECT_DOUBLE_EQ(scaled_jacobian_corners(unit_cube()), 1.0);
  Hex_points box = unit_cube();
  for (auto& p : box) p = {p[0] * 1, p[1] * 2, p[2] * 3};
  EXPECT_NEAR(scaled_jacobian(box), 1.0, 1e-15);
}

TEST(ScaledJacobian, Shear) {
  for (const double s : {0.5, 1.0}) {
    Hex_points p = unit_cube();
    for (auto& q : p) q[0] += s * q[1];
    EXPECT_NEAR(scaled_jacobian(p), 1 / std::sqrt(1 + s * s), 1e-12) << s;
  }
  Hex_points p = unit_cube();
  for (auto& q : p) q[0] += q[1];
  EXPECT_NEAR(scaled_jacobian(p), 0.70710678, 1e-8);
}

TEST(ScaledJacobian, TwistedTop) {
  for (const double deg : {60.0, 90.0}) {
    const double t = deg * std::acos(-1.0) / 180;
    Hex_points p = unit_cube();
    for (int i = 4; i < 8; ++i) {
      const double x = p[i][0] - 0.5, y = p[i][1] - 0.5;
      p[i][0] = 0.5 + x * std::cos(t) - y * std::sin(t);
      p[i][1] = 0.5 + x * std::sin(t) + y * std::cos(t);
    }
    const double expect = 1 / std::sqrt(1 + 2 * std::pow(std::sin(t / 2), 2));
    EXPECT_NEAR(scaled_jacobian(p), expect, 1e-12) << deg;
  }
}

TEST(ScaledJacobian, CornerPushedToCentre) {
  Hex_points p = unit_cube();
  p[6] = {0.5, 0.5, 0.5};
  EXPECT_NEAR(scaled_jacobian_corners(p), -0.76980036, 1e-8);
  EXPECT_NEAR(scaled_jacobian(p), -0.76980036, 1e-8);
}

TEST(ScaledJacobian, MirroredIsMinusOne) {
  Hex_points p = unit_cube();
  std::swap(p[0], p[4]), std::swap(p[1], p[5]), std::swap(p[2], p[6]), std::swap(p[3], p[7]);
  EXPECT_DOUBLE_EQ(scaled_jacobian(p), -1.0);
  Hex_points q = unit_cube();
  std::swap(q[1], q[3]), std::swap(q[5], q[7]);
  EXPECT_DOUBLE_EQ(scaled_jacobian(q), -1.0);
}

TEST(ScaledJacobian, CentreCatchesWhatCornersMiss) {
  // All 8 corner values positive, the centre value negative (found by a
  // random search on a quarter-unit lattice).
  const Hex_points p = {{{-1.25, 1.0, -1.0}, {0.25, 1.0, 0.75}, {1.0, 0.25, -0.25},
                         {-1.25, 0.5, 1.0}, {-0.75, -0.25, 0.75}, {0.75, 1.25, 1.0},
                         {0.0, 1.5, 1.0}, {-0.5, -0.25, 1.25}}};
  EXPECT_NEAR(scaled_jacobian_corners(p), 0.0591827, 1e-6);
  EXPECT_NEAR(scaled_jacobian(p), -0.3447201, 1e-6);
}

TEST(ScaledJacobian, ValuesAreTheCornersThenTheCentre) {
  const Hex_points p = {{{-1.25, 1.0, -1.0}, {0.25, 1.0, 0.75}, {1.0, 0.25, -0.25},
                         {-1.25, 0.5, 1.0}, {-0.75, -0.25, 0.75}, {0.75, 1.25, 1.0},
                         {0.0, 1.5, 1.0}, {-0.5, -0.25, 1.25}}};
  const std::array<double, 9> v = scaled_jacobian_values(p);
  EXPECT_DOUBLE_EQ(*std::min_element(v.begin(), v.begin() + 8), scaled_jacobian_corners(p));
  EXPECT_DOUBLE_EQ(v[8], scaled_jacobian(p));  // here the centre is the minimum
  for (const double x : scaled_jacobian_values(unit_cube())) EXPECT_DOUBLE_EQ(x, 1.0);
  Hex_points flat = unit_cube();
  flat[4] = flat[0];  // a vanishing edge at corner 0
  EXPECT_EQ(scaled_jacobian_values(flat)[0], degenerate_value);
}

TEST(ScaledJacobian, DegenerateHexGetsDocumentedValue) {
  Hex_points p = unit_cube();
  p[1] = p[0];  // zero-length edge
  EXPECT_TRUE(is_degenerate(p));
  EXPECT_EQ(scaled_jacobian(p), degenerate_value);
  EXPECT_EQ(scaled_jacobian_corners(p), degenerate_value);
  EXPECT_FALSE(is_degenerate(unit_cube()));
}

TEST(QualitySummary, GridAndInvertedCounts) {
  Hex_mesh m = generate::grid(2, 2, 2);
  Quality_summary q = summarize_quality(m);
  EXPECT_DOUBLE_EQ(q.min, 1.0);
  EXPECT_DOUBLE_EQ(q.mean, 1.0);
  EXPECT_EQ(q.inverted, 0u);
  m.points[13] = {1.0, 1.0, 2.5};  // centre vertex pushed out of the block
  q = summarize_quality(m);
  EXPECT_GT(q.inverted, 0u);
  EXPECT_LT(q.min, 0.0);
  m.points[13] = m.points[12];  // collapse an edge
  q = summarize_quality(m);
  EXPECT_GE(q.degenerate, 1u);
  EXPECT_EQ(q.min, degenerate_value);
  EXPECT_EQ(scaled_jacobians(m).size(), 8u);
}

}  // namespace
}  // namespace hexcmap
