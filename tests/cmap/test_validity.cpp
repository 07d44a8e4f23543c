#include <gtest/gtest.h>

#include <array>
#include <string>

#include "hexcmap/cmap/validity.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

struct Built {
  Hex_mesh mesh;
  Hex_map map;
  explicit Built(Hex_mesh m) : mesh(std::move(m)) { build_hex_map(mesh, map); }
};

TEST(Validity, GridAndColumnsAreValid) {
  for (Hex_mesh m : {generate::grid(3, 3, 3), generate::singular_column(3, 1, 2),
                     generate::singular_column(6, 2, 3)}) {
    Built b(std::move(m));
    EXPECT_VALID_HEX_MAP(b.map);
  }
}

TEST(Validity, V1_CgalValidityCatchesABrokenInvolution) {
  Built b(generate::grid(2, 2, 2));
  // beta3 made one-sided: d -> e but e stays free.
  Dart d = nullptr;
  for (auto it = b.map.lcc.darts().begin(); it != b.map.lcc.darts().end(); ++it)
    if (!b.map.lcc.is_free(it, 3)) { d = it; break; }
  ASSERT_NE(d, nullptr);
  const Dart e = b.map.lcc.beta(d, 3);
  b.map.lcc.dart_link_beta<3>(d, b.map.lcc.beta(e, 1));  // d -> x but x does not point back
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::cgal_valid) << r.to_string();
  EXPECT_NE(r.detail.find("beta3 is not an involution"), std::string::npos) << r.detail;
  EXPECT_FALSE(b.map.lcc.is_valid());  // CGAL agrees
  b.map.lcc.dart_link_beta<3>(d, e);
  EXPECT_TRUE(b.map.lcc.is_valid());
  EXPECT_VALID_HEX_MAP(b.map);
}

TEST(Validity, V1_VertexAttributeMustFollowTheOrbit) {
  Built b(generate::grid(2, 1, 1));
  Lcc& m = b.map.lcc;
  const Dart d = m.beta(b.map.hex_darts[0], 1);  // a dart at vertex 1
  const Vertex_handle old = m.vertex_attribute(d);
  m.set_dart_attribute<0>(d, b.map.vertices[0]);  // only this dart changes
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::cgal_valid) << r.to_string();
  EXPECT_NE(r.detail.find("0-orbit"), std::string::npos) << r.detail;
  EXPECT_FALSE(m.is_valid());  // CGAL agrees
  m.set_dart_attribute<0>(d, old);
  // set_dart_attribute also moved vertex 0's dart to d: V6 sees it.
  EXPECT_EQ(check_validity(b.map).failed, Validity_clause::cached_data);
  m.set_dart_of_attribute<0>(b.map.vertices[0], b.map.hex_darts[0]);
  EXPECT_VALID_HEX_MAP(b.map);
}

TEST(Validity, V2_TwoFreeDart) {
  Built b(generate::grid(1, 1, 1));
  Dart d = b.map.hex_darts[0];
  Dart e = b.map.lcc.beta(d, 2);
  b.map.lcc.unlink_beta<2>(d);
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::only_3_free) << r.to_string();
  EXPECT_NE(r.to_string().find("2-free"), std::string::npos);
  b.map.lcc.basic_link_beta_for_involution<2>(d, e);
  EXPECT_VALID_HEX_MAP(b.map);
}

TEST(Validity, V3_TriangleFaces) {
  Hex_map map;
  map.lcc.make_tetrahedron(Map_point(0, 0, 0), Map_point(1, 0, 0), Map_point(0, 1, 0),
                           Map_point(0, 0, 1));
  const Validity_report r = check_validity(map);
  EXPECT_EQ(r.failed, Validity_clause::quad_faces) << r.to_string();
  EXPECT_NE(r.detail.find("length 3"), std::string::npos) << r.detail;
}

TEST(Validity, V4_QuadPillowIsNoHexahedron) {
  // A volume of two quads glued along their 4 edges: all faces quads, closed.
  Hex_map map;
  Lcc& m = map.lcc;
  std::array<Vertex_handle, 4> v;
  for (int i = 0; i < 4; ++i) {
    v[i] = m.create_vertex_attribute(Map_point(i & 1, i >> 1, 0));
    m.info_of_attribute<0>(v[i]) = Vertex_data{static_cast<std::uint32_t>(i), 0};
    map.vertices.push_back(v[i]);
  }
  std::array<Dart, 4> a, b;
  const int cycle[4] = {0, 1, 3, 2};
  for (int i = 0; i < 4; ++i) a[i] = m.create_dart(v[cycle[i]]);
  for (int i = 0; i < 4; ++i) b[i] = m.create_dart(v[cycle[(4 - i) % 4]]);
  for (int i = 0; i < 4; ++i) {
    m.basic_link_beta_1(a[i], a[(i + 1) % 4]);
    m.basic_link_beta_1(b[i], b[(i + 1) % 4]);
  }
  // a[i] runs c[i] -> c[i+1]; b[j] runs c[-j] -> c[-j-1]: a[i] ~ b[3-i].
  for (int i = 0; i < 4; ++i) m.basic_link_beta_for_involution<2>(a[i], b[3 - i]);
  map.hex_darts.push_back(a[0]);
  const Validity_report r = check_validity(map);
  EXPECT_EQ(r.failed, Validity_clause::hexahedral_volumes) << r.to_string();
  EXPECT_EQ(r.element, "hex 0");
}

TEST(Validity, V5_QuadsSewnAtTheirOneCommonVertexMakeNoManifold) {
  // A 2 x 1 x 1 grid, hex A in x <= 1 and hex B in x >= 1.  A's bottom quad
  // (z = 0) and B's front quad (y = 0) have one vertex in common, (1, 0, 0);
  // 3-sewn to each other with that vertex onto itself, every dart clause
  // still holds, but that vertex's link becomes an annulus (Euler
  // characteristic 0) where a boundary vertex needs a disk.  (Sewn along a
  // common edge instead, the two quads give a valid map: the edge becomes
  // an interior edge of valence 2.)
  Built b(generate::grid(2, 1, 1));
  Lcc& m = b.map.lcc;
  const auto is = [&](Dart d, const std::array<double, 3>& p) {
    const Map_point& q = m.point(d);
    return q.x() == p[0] && q.y() == p[1] && q.z() == p[2];
  };
  // The 3-free dart from `from` to `to` whose quad has `axis` coordinate 0
  // and x within [x0, x0 + 1].
  const auto free_dart = [&](int axis, double x0, const std::array<double, 3>& from, const std::array<double, 3>& to) {
    for (auto it = m.darts().begin(); it != m.darts().end(); ++it) {
      if (!m.is_free(it, 3) || !is(it, from) || !is(m.beta(it, 1), to)) continue;
      bool in_quad = true;
      Dart d = it;
      do {
        const Map_point& q = m.point(d);
        in_quad = in_quad && q[axis] == 0 && q.x() >= x0 && q.x() <= x0 + 1;
        d = m.beta(d, 1);
      } while (d != Dart(it));
      if (in_quad) return Dart(it);
    }
    return Dart(nullptr);
  };
  const Dart bottom_of_a = free_dart(2, 0, {0, 0, 0}, {1, 0, 0}), front_of_b = free_dart(1, 1, {1, 0, 0}, {1, 0, 1});
  ASSERT_NE(bottom_of_a, nullptr);
  ASSERT_NE(front_of_b, nullptr);
  ASSERT_TRUE(m.is_sewable<3>(bottom_of_a, front_of_b));
  EXPECT_VALID_HEX_MAP(b.map);
  m.sew<3>(bottom_of_a, front_of_b);  // merges the vertex attributes the quads now share
  b.map.vertices.clear();
  for (auto v = m.vertex_attributes().begin(); v != m.vertex_attributes().end(); ++v) {
    m.info_of_attribute<0>(v).id = static_cast<std::uint32_t>(b.map.vertices.size());
    b.map.vertices.push_back(v);
  }
  ASSERT_EQ(b.map.vertices.size(), 9u);  // 12 less the 3 merged pairs
  const Validity_report r = check_validity(b.map);
  ASSERT_EQ(r.failed, Validity_clause::closed_manifold_boundary) << r.to_string();
  EXPECT_NE(r.detail.find("Euler characteristic 0, a disk has 1"), std::string::npos) << r.detail;
  const Map_point& p = m.point_of_vertex_attribute(b.map.vertices[std::stoul(r.element.substr(7))]);
  EXPECT_EQ(p, Map_point(1, 0, 0)) << r.element;
}

TEST(Validity, V6_HexIdDisagreesWithOrbit) {
  Built b(generate::grid(2, 1, 1));
  Dart d = b.map.lcc.beta(b.map.hex_darts[1], 2, 1);
  b.map.lcc.info(d).hex = 0;
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::cached_data) << r.to_string();
  EXPECT_EQ(r.element, "hex 1");
  EXPECT_NE(r.detail.find("holds a dart labelled hex 0"), std::string::npos) << r.detail;
}

TEST(Validity, V6_VertexTableDisagrees) {
  Built b(generate::grid(1, 1, 1));
  b.map.lcc.info_of_attribute<0>(b.map.vertices[5]).id = 4;
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::cached_data) << r.to_string();
  EXPECT_EQ(r.element, "vertex 5");
}

TEST(Validity, V6_UnregisteredDarts) {
  Built b(generate::grid(2, 1, 1));
  b.map.hex_darts.pop_back();
  const Validity_report r = check_validity(b.map);
  EXPECT_EQ(r.failed, Validity_clause::cached_data) << r.to_string();
  EXPECT_NE(r.detail.find("24 darts belong to no registered hex"), std::string::npos) << r.detail;
}

TEST(Validity, ReportText) {
  EXPECT_EQ(Validity_report{}.to_string(), "valid");
  const Validity_report r{Validity_clause::quad_faces, "hex 3 (dart slot 1)", "beta1 cycle of length 5"};
  EXPECT_EQ(r.to_string(), "V3 quad faces: hex 3 (dart slot 1): beta1 cycle of length 5");
}

}  // namespace
}  // namespace hexcmap
