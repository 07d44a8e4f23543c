// split_nonmanifold: hexes meeting only along edges or at vertices are
// rejected by the builder, and build once their vertices are split per fan.
#include <gtest/gtest.h>

#include <map>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/split_nonmanifold.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

using test::build_error;

/// a and b in one mesh, b moved by `shift`; points at the same place are one vertex.
Hex_mesh glued(const Hex_mesh& a, Hex_mesh b, const Point3& shift) {
  Hex_mesh m = a;
  std::map<Point3, std::uint32_t> at;
  for (std::uint32_t v = 0; v < a.points.size(); ++v) at[a.points[v]] = v;
  std::vector<std::uint32_t> id(b.points.size());
  for (std::uint32_t v = 0; v < b.points.size(); ++v) {
    Point3 p = b.points[v];
    for (int k = 0; k < 3; ++k) p[k] += shift[k];
    const auto [it, fresh] = at.try_emplace(p, static_cast<std::uint32_t>(m.points.size()));
    if (fresh) m.points.push_back(p);
    id[v] = it->second;
  }
  for (auto h : b.hexes) {
    for (auto& v : h) v = id[v];
    m.hexes.push_back(h);
  }
  return m;
}

struct Case {
  const char* what;
  Hex_mesh mesh;
  std::size_t copies, pinched, vertices;  // vertices: of the parts apart
  const char* rejected_for;
};

std::vector<Case> cases(int nx, int ny, int nz) {
  const Hex_mesh a = generate::grid(nx, ny, nz), b = generate::grid(2, 1, 3);
  const std::size_t apart = a.points.size() + b.points.size();
  const double x = nx, y = ny, z = nz;
  std::vector<Case> r;
  // b's edge x=0, y=0 (3 hex edges) on a's edge x=nx, y=ny.
  r.push_back({"along an edge chain", glued(a, b, {x, y, 0}), 4, 3, apart, "non-manifold edge"});
  // b's corner (0,0,0) on a's corner (nx,ny,nz).
  r.push_back({"at a vertex", glued(a, b, {x, y, z}), 1, 0, apart, "non-manifold vertex"});
  // b's edge x=0, z=0 (two hex edges, along y) on a's top edge x = nx, z = nz.
  r.push_back({"along a top edge", glued(a, generate::grid(1, 2, 1), {x, 0, z}),
               std::size_t(std::min(2, ny) + 1), std::size_t(std::min(2, ny)),
               a.points.size() + generate::grid(1, 2, 1).points.size(), "non-manifold edge"});
  return r;
}

TEST(SplitNonmanifold, GluedGridsAreRejectedThenBuildAfterTheSplit) {
  for (int size = 1; size <= 3; ++size)
    for (std::uint64_t seed = 0; seed < 3; ++seed)
      for (Case& c : cases(size, size + 1, 3)) {
        SCOPED_TRACE(std::string(c.what) + ", size " + std::to_string(size) + ", seed " + std::to_string(seed));
        Hex_mesh m = seed == 0 ? c.mesh : test::transformed(c.mesh, seed);
        const std::string refused = build_error(m);
        EXPECT_NE(refused.find(c.rejected_for), std::string::npos) << refused;
        const std::size_t points = m.points.size();
        const Hex_mesh before = m;
        const Split_report r = split_nonmanifold(m);
        EXPECT_EQ(r.copy_of.size(), c.copies);
        EXPECT_EQ(r.split_vertices.size(), c.copies);  // each split vertex is in two fans
        EXPECT_EQ(r.pinched_edges.size(), c.pinched);
        EXPECT_EQ(r.first_copy, points);
        EXPECT_EQ(m.points.size(), c.vertices);
        EXPECT_NE(r.summary().find("non-manifold input split"), std::string::npos);
        // Points keep their places; hexes keep their ids and order, and a
        // changed id is a copy of the one it replaced.
        ASSERT_EQ(m.hexes.size(), before.hexes.size());
        for (std::size_t v = 0; v < points; ++v) EXPECT_EQ(m.points[v], before.points[v]);
        for (std::size_t i = 0; i < r.copy_of.size(); ++i) EXPECT_EQ(m.points[points + i], before.points[r.copy_of[i]]);
        for (std::size_t h = 0; h < m.hexes.size(); ++h)
          for (int k = 0; k < 8; ++k) {
            const std::uint32_t now = m.hexes[h][k], was = before.hexes[h][k];
            EXPECT_TRUE(now == was || (now >= points && r.copy_of[now - points] == was));
          }
        Hex_map map;
        ASSERT_TRUE(test::builds(m, map));
        EXPECT_VALID_HEX_MAP(map);
        EXPECT_EQ(count_cells(map).euler(), 2);  // two balls
        // Splitting again finds nothing.
        EXPECT_FALSE(split_nonmanifold(m).changed());
      }
}

TEST(SplitNonmanifold, ThreeGridsAtOneVertexGiveTwoCopies) {
  const Hex_mesh a = generate::grid(1, 1, 1);
  Hex_mesh m = glued(a, a, {1, 1, 1});  // the second cube's (0,0,0) on the first's (1,1,1), vertex 7
  // A third cube far off, its corner 0 tied to the same vertex.
  Hex_mesh c = a;
  const std::uint32_t base = static_cast<std::uint32_t>(m.points.size());
  for (auto p : c.points) m.points.push_back({p[0] + 5, p[1], p[2]});
  for (auto h : c.hexes) {
    for (auto& v : h) v = v == 0 ? 7 : base + v;
    m.hexes.push_back(h);
  }
  ASSERT_NE(build_error(m).find("non-manifold vertex"), std::string::npos);
  const Split_report r = split_nonmanifold(m);
  EXPECT_EQ(r.split_vertices, (std::vector<std::uint32_t>{7}));
  EXPECT_EQ(r.copy_of, (std::vector<std::uint32_t>{7, 7}));
  EXPECT_EQ(build_error(m), "");
}

TEST(SplitNonmanifold, ManifoldMeshesAreUnchanged) {
  Hex_mesh pillowed = generate::grid(4, 4, 4);
  ASSERT_TRUE(generate::pillow_box(pillowed, {1, 1, 1}, {2, 2, 2}));
  for (const Hex_mesh& original :
       {generate::grid(3, 2, 2), generate::singular_column(5, 2, 2), generate::singular_torus(3, 1, 5),
        generate::offset_pillow_pair(1, 2, 1), generate::twisted_ogrid_ring(2, 1, 4, 1), pillowed,
        test::transformed(generate::singular_column(3, 1, 2), 9)}) {
    Hex_mesh m = original;
    const Split_report r = split_nonmanifold(m);
    EXPECT_FALSE(r.changed());
    EXPECT_TRUE(r.split_vertices.empty());
    EXPECT_TRUE(r.pinched_edges.empty());
    EXPECT_EQ(r.summary(), "");
    EXPECT_EQ(m.points, original.points);
    EXPECT_EQ(m.hexes, original.hexes);
  }
}

TEST(SplitNonmanifold, FaultsSplittingCannotMendStayErrors) {
  Hex_mesh m = generate::grid(2, 1, 1);
  m.hexes.push_back(m.hexes[1]);
  EXPECT_THROW(split_nonmanifold(m), Build_error);
  // A 2 x 2 x 3 grid without two diagonal hexes of its middle layer: the
  // other two meet along the central edge only, and both its ends have a
  // connected star (through the layers below and above).
  Hex_mesh pinched = generate::grid(2, 2, 3);
  pinched.hexes.erase(pinched.hexes.begin() + 7);
  pinched.hexes.erase(pinched.hexes.begin() + 4);
  ASSERT_NE(build_error(pinched).find("non-manifold edge (13 22)"), std::string::npos) << build_error(pinched);
  // With a cube at its corner (2, 2, 3) too, which alone the split would mend.
  for (Hex_mesh m : {pinched, glued(pinched, generate::grid(1, 1, 1), {2, 2, 3})}) {
    const Hex_mesh before = m;
    try {
      split_nonmanifold(m);
      ADD_FAILURE() << "no Build_error";
    } catch (const Build_error& e) {
      EXPECT_NE(std::string(e.what()).find("non-manifold edge (13 22)"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("splitting vertices cannot separate them"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(m.points, before.points);  // left as it was
    EXPECT_EQ(m.hexes, before.hexes);
  }
  Hex_mesh corner_only = glued(generate::grid(2, 2, 3), generate::grid(1, 1, 1), {2, 2, 3});
  EXPECT_EQ(split_nonmanifold(corner_only).copy_of.size(), 1u);
}

}  // namespace
}  // namespace hexcmap
