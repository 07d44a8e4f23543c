// RapidCheck properties on generated meshes.  Each property mirrors a lemma
// of proofs/ (see proofs/README.md).  A failing case is written, after
// shrinking, to $TMPDIR/hexcmap-counterexample-<property>.vtk.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "hexcmap/cmap/topology.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/io.h"
#include "hexcmap/singularity/singularity.h"
#include "test_support.h"

namespace hexcmap {
namespace {

std::filesystem::path temp_dir() {
  const char* t = std::getenv("TMPDIR");
  return t ? t : "/tmp";
}

/// Fails the property with the report, after writing the mesh for ParaView.
void require_valid(const Hex_map& map, const Hex_mesh& mesh, const char* property) {
  // Both the dart-by-dart V1 and CGAL's own is_valid().
  const Validity_report r = check_validity(map, nullptr, /*cgal_is_valid=*/true);
  if (r.ok()) return;
  const auto file = temp_dir() / (std::string("hexcmap-counterexample-") + property + ".vtk");
  try {
    io::write_vtk(file.string(), mesh);
  } catch (...) {
  }
  RC_FAIL(r.to_string() + " (mesh written to " + file.string() + ")");
}

/// A generated mesh of known kind: a grid, a singular column or a torus,
/// possibly with pillowed sheets, from RapidCheck-drawn parameters.
struct Drawn {
  Hex_mesh mesh;
  std::string kind;
};

Drawn draw_mesh() {
  const int kind = *rc::gen::inRange(0, 3);
  Drawn d;
  if (kind == 0) {
    const int nx = *rc::gen::inRange(1, 5), ny = *rc::gen::inRange(1, 5), nz = *rc::gen::inRange(1, 5);
    d.mesh = generate::grid(nx, ny, nz);
    d.kind = "grid";
  } else if (kind == 1) {
    const int n = *rc::gen::element(3, 4, 5, 6);
    d.mesh = generate::singular_column(n, *rc::gen::inRange(1, 3), *rc::gen::inRange(1, 4));
    d.kind = "column";
  } else {
    d.mesh = generate::singular_torus(*rc::gen::element(3, 5), 1, *rc::gen::inRange(3, 7));
    d.kind = "torus";
  }
  return d;
}

using test::transformed;

struct Invariants {
  std::map<std::string, std::size_t> histogram;
  std::int64_t euler;
  std::string signature;
  std::size_t boundary_faces;
  bool operator==(const Invariants&) const = default;
};

Invariants invariants_of(Hex_mesh mesh) {
  Hex_map map;
  build_hex_map(mesh, map);
  const Singularity_structure s = extract_singularity(map);
  const Cell_counts c = count_cells(map);
  return {s.histogram, c.euler(), signature(s), c.boundary_faces};
}

RC_GTEST_PROP(HexMapProperties, BuiltMapIsValid, ()) {
  Drawn d = draw_mesh();
  d.mesh = transformed(d.mesh, *rc::gen::arbitrary<std::uint64_t>());
  Hex_map map;
  build_hex_map(d.mesh, map);
  require_valid(map, d.mesh, "BuiltMapIsValid");
  RC_ASSERT(map.lcc.number_of_darts() == 24 * d.mesh.hexes.size());
  for (std::uint32_t h = 0; h < d.mesh.hexes.size(); ++h)
    RC_ASSERT(hex_corners(map.lcc, map.hex_darts[h]) == d.mesh.hexes[h]);
}

RC_GTEST_PROP(HexMapProperties, InvariantUnderTransformAndRelabeling, ()) {
  const Drawn d = draw_mesh();
  const Invariants before = invariants_of(d.mesh);
  const Invariants after = invariants_of(transformed(d.mesh, *rc::gen::arbitrary<std::uint64_t>()));
  RC_ASSERT(before == after);
}

RC_GTEST_PROP(HexMapProperties, ColumnsHaveKnownStructure, ()) {
  const int n = *rc::gen::element(3, 5, 6);
  const int s = *rc::gen::inRange(1, 3), layers = *rc::gen::inRange(1, 5);
  Hex_mesh m = transformed(generate::singular_column(n, s, layers), *rc::gen::arbitrary<std::uint64_t>());
  Hex_map map;
  build_hex_map(m, map);
  const Singularity_structure st = extract_singularity(map);
  RC_ASSERT(st.histogram.at("I" + std::to_string(n)) == static_cast<std::size_t>(layers));
  RC_ASSERT(st.histogram.at("B1") == static_cast<std::size_t>(n * layers + 4 * n * s));
  RC_ASSERT(st.singular_nodes == static_cast<std::size_t>(2 * n + 2));
  RC_ASSERT(st.open_curves == static_cast<std::size_t>(3 * n + 1));
  RC_ASSERT(count_cells(map).euler() == 1);
}

RC_GTEST_PROP(HexMapProperties, RandomSheetInsertionsStayValid, ()) {
  // Random sheet insertions: boxes on a grid (refused when the interface
  // would not be a manifold surface).
  Hex_mesh m = generate::grid(*rc::gen::inRange(2, 5), *rc::gen::inRange(2, 5), *rc::gen::inRange(2, 5));
  const int sheets = *rc::gen::inRange(1, 4);
  int inserted = 0;
  for (int i = 0; i < sheets; ++i) {
    Point3 lo, hi;
    for (int k = 0; k < 3; ++k) {
      const double a = *rc::gen::inRange(-1, 5) + 0.5, b = *rc::gen::inRange(-1, 5) + 0.5;
      lo[k] = std::min(a, b), hi[k] = std::max(a, b);
    }
    inserted += generate::pillow_box(m, lo, hi);
  }
  RC_TAG(inserted);
  Hex_map map;
  build_hex_map(m, map);
  require_valid(map, m, "RandomSheetInsertionsStayValid");
  RC_ASSERT(count_cells(map).euler() == 1);
  const Invariants before = invariants_of(m);
  RC_ASSERT(invariants_of(transformed(m, *rc::gen::arbitrary<std::uint64_t>())) == before);
}

RC_GTEST_PROP(HexMapProperties, WriteThenReadIsIsomorphic, ()) {
  Drawn d = draw_mesh();
  d.mesh = transformed(d.mesh, *rc::gen::arbitrary<std::uint64_t>());
  Hex_map original;
  build_hex_map(d.mesh, original);
  const bool vtk = *rc::gen::arbitrary<bool>();
  const auto file = temp_dir() / ("hexcmap-roundtrip-" + std::to_string(::getpid()) + (vtk ? ".vtk" : ".mesh"));
  io::write_mesh(file.string(), d.mesh);
  Hex_mesh back = io::read_mesh(file.string());
  std::filesystem::remove(file);
  RC_ASSERT(back.points == d.mesh.points);
  RC_ASSERT(back.hexes == d.mesh.hexes);
  Hex_map reread;
  build_hex_map(back, reread);
  RC_ASSERT(original.lcc.is_isomorphic_to(reread.lcc));  // darts, Dart_data, vertex ids, points
}

RC_GTEST_PROP(HexMapProperties, UnsewThenSewRestoresMap, ()) {
  // Lemma sew_unsew_inverse: unsew every 3-sewn pair, then sew them again.
  Hex_mesh m = transformed(draw_mesh().mesh, *rc::gen::arbitrary<std::uint64_t>());
  Hex_map map, reference;
  build_hex_map(m, map);
  build_hex_map(m, reference);
  std::vector<std::pair<Dart, Dart>> pairs;
  for (auto it = map.lcc.darts().begin(); it != map.lcc.darts().end(); ++it)
    if (!map.lcc.is_free(it, 3) && Dart(it) < map.lcc.beta(it, 3)) pairs.emplace_back(it, map.lcc.beta(it, 3));
  for (auto& [a, b] : pairs) map.lcc.unlink_beta<3>(a);
  for (auto& [a, b] : pairs) {
    RC_ASSERT(map.lcc.is_free(a, 3));
    RC_ASSERT(map.lcc.is_free(b, 3));
  }
  for (auto& [a, b] : pairs) map.lcc.basic_link_beta_for_involution<3>(a, b);
  require_valid(map, m, "UnsewThenSewRestoresMap");
  RC_ASSERT(map.lcc.is_isomorphic_to(reference.lcc));
}

RC_GTEST_PROP(HexMapProperties, OrbitsPartitionDarts, ()) {
  // Lemma orbits_partition: the i-cells' orbits cover every dart exactly once.
  Hex_mesh m = transformed(draw_mesh().mesh, *rc::gen::arbitrary<std::uint64_t>());
  Hex_map map;
  build_hex_map(m, map);
  Lcc& lcc = map.lcc;
  auto check = [&](auto dim) {
    constexpr unsigned i = decltype(dim)::value;
    const auto mark = lcc.get_new_mark();
    std::size_t covered = 0, cells = 0;
    for (auto c = lcc.one_dart_per_cell<i>().begin(); c != lcc.one_dart_per_cell<i>().end(); ++c, ++cells)
      for (auto d = lcc.darts_of_cell<i>(c).begin(); d != lcc.darts_of_cell<i>(c).end(); ++d) {
        RC_ASSERT(!lcc.is_marked(d, mark));  // in no other orbit
        lcc.mark(d, mark);
        ++covered;
      }
    lcc.free_mark(mark);
    RC_ASSERT(covered == lcc.number_of_darts());
    return cells;
  };
  const Cell_counts c = count_cells(map);
  RC_ASSERT(check(std::integral_constant<unsigned, 0>{}) == c.vertices);
  RC_ASSERT(check(std::integral_constant<unsigned, 1>{}) == c.edges);
  RC_ASSERT(check(std::integral_constant<unsigned, 2>{}) == c.faces);
  RC_ASSERT(check(std::integral_constant<unsigned, 3>{}) == c.hexes);
}

}  // namespace
}  // namespace hexcmap
