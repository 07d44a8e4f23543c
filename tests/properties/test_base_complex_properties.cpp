// RapidCheck properties of the base-complex on generated meshes (mirroring
// proofs/Partition.v).
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <map>
#include <random>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/generate/generators.h"
#include "test_support.h"

namespace hexcmap {
namespace {

struct Counts {
  std::size_t components, blocks, nodes, edges, faces;
  std::int64_t euler;
  bool operator==(const Counts&) const = default;
};

/// Extracts B, requires every invariant, returns its counts.
Counts complex_of(Hex_mesh mesh) {
  test::Complex c(std::move(mesh));
  const Base_complex_report r = check_base_complex(c.bc, c.h, c.s);
  RC_ASSERT(c.bc.error.empty());
  if (!r.ok()) RC_FAIL(r.failed);
  return {c.bc.components, c.bc.blocks.size(), c.bc.nodes, c.bc.edges, c.bc.faces, c.bc.euler};
}

using test::transformed;

RC_GTEST_PROP(BaseComplexProperties, GridIsOneComponent, ()) {
  const Hex_mesh g = generate::grid(*rc::gen::inRange(1, 6), *rc::gen::inRange(1, 6), *rc::gen::inRange(1, 6));
  const Counts c = complex_of(transformed(g, *rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(c.components == 1u);
  RC_ASSERT(c.blocks == 1u);
  RC_ASSERT(c.nodes == 8u && c.edges == 12u && c.faces == 6u);
}

RC_GTEST_PROP(BaseComplexProperties, GluedGridBlocksWithoutSingularityAreOneComponent, ()) {
  // Two separately made grids glued along their common face x = nx (the
  // second one's vertices there merged into the first's): no singularity
  // appears, so the result is one component, one block.
  const int nx = *rc::gen::inRange(1, 4), ny = *rc::gen::inRange(1, 4), nz = *rc::gen::inRange(1, 4);
  const int extra = *rc::gen::inRange(1, 4);
  Hex_mesh a = generate::grid(nx, ny, nz);
  const Hex_mesh b = generate::grid(extra, ny, nz);
  std::map<std::array<double, 3>, std::uint32_t> at;
  for (std::uint32_t v = 0; v < a.points.size(); ++v) at[a.points[v]] = v;
  std::vector<std::uint32_t> id(b.points.size());
  for (std::uint32_t v = 0; v < b.points.size(); ++v) {
    const Point3 p{b.points[v][0] + nx, b.points[v][1], b.points[v][2]};
    const auto it = at.find(p);
    if (it != at.end()) id[v] = it->second;
    else id[v] = static_cast<std::uint32_t>(a.points.size()), a.points.push_back(p);
  }
  for (auto h : b.hexes) {
    for (auto& v : h) v = id[v];
    a.hexes.push_back(h);
  }
  const Counts c = complex_of(transformed(a, *rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(c.components == 1u);
  RC_ASSERT(c.blocks == 1u);
}

RC_GTEST_PROP(BaseComplexProperties, ColumnsHaveOneComponentPerSector, ()) {
  const int n = *rc::gen::element(3, 5, 6);
  const Counts c = complex_of(transformed(
      generate::singular_column(n, *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 4)),
      *rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(c.components == static_cast<std::size_t>(n));
  RC_ASSERT(c.nodes == static_cast<std::size_t>(2 + 4 * n));
  RC_ASSERT(c.euler == 1);
}

RC_GTEST_PROP(BaseComplexProperties, InvariantsHoldOnGeneratedMeshes, ()) {
  // Grids with random sheet insertions, columns and tori, randomly moved and
  // renumbered: every invariant holds and the counts do not change.
  const int kind = *rc::gen::inRange(0, 3);
  Hex_mesh m;
  if (kind == 0) {
    m = generate::grid(*rc::gen::inRange(2, 6), *rc::gen::inRange(2, 6), *rc::gen::inRange(2, 6));
    for (int i = 0, n = *rc::gen::inRange(0, 3); i < n; ++i) {
      Point3 lo, hi;
      for (int k = 0; k < 3; ++k) {
        const double a = *rc::gen::inRange(-1, 6) + 0.5, b = *rc::gen::inRange(-1, 6) + 0.5;
        lo[k] = std::min(a, b), hi[k] = std::max(a, b);
      }
      generate::pillow_box(m, lo, hi);
    }
  } else if (kind == 1) {
    m = generate::singular_column(*rc::gen::element(3, 4, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 4));
  } else {
    m = generate::singular_torus(*rc::gen::element(3, 5), 1, *rc::gen::inRange(3, 8));
  }
  const Counts before = complex_of(m);
  RC_ASSERT(complex_of(transformed(m, *rc::gen::arbitrary<std::uint64_t>())) == before);
}

}  // namespace
}  // namespace hexcmap
