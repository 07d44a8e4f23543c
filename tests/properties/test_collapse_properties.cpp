// RapidCheck properties of sheet collapse on generated meshes (mirroring
// the collapse lemma of proofs/): any sequence of collapses that the
// predicate allows keeps every invariant or is rolled back untouched.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/io/vtk.h"
#include "test_support.h"

namespace hexcmap {
namespace {

Hex_mesh drawn_mesh() {
  switch (*rc::gen::inRange(0, 3)) {
    case 0: {
      Hex_mesh m = generate::grid(*rc::gen::inRange(2, 5), *rc::gen::inRange(2, 5), *rc::gen::inRange(2, 5));
      if (*rc::gen::arbitrary<bool>()) generate::pillow_box(m, {0.5, 0.5, 0.5}, {2.5, 2.5, 1.5});
      return m;
    }
    case 1:
      return generate::singular_column(*rc::gen::element(3, 5, 6), *rc::gen::inRange(1, 3), *rc::gen::inRange(2, 5));
    default:
      return generate::singular_torus(*rc::gen::element(3, 5), 2, *rc::gen::inRange(4, 8));
  }
}

RC_GTEST_PROP(CollapseProperties, CollapsesKeepInvariantsOrChangeNothing, ()) {
  Hex_mesh m = drawn_mesh();
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  Hex_map h;
  build_hex_map(m, h);
  const std::int64_t euler = count_cells(h).euler();
  const std::string sig = signature(extract_singularity(h), false);
  const int attempts = *rc::gen::inRange(1, 4);
  for (int i = 0; i < attempts; ++i) {
    auto sheets = extract_sheets(h);
    const std::size_t pick = *rc::gen::inRange<std::size_t>(0, sheets.size());
    const Hex_mesh before = export_hex_mesh(h);
    const std::size_t hexes = h.number_of_hexes(), removed = sheets[pick].hexes.size();
    const Collapse_report r = collapse_sheet(h, sheets[pick]);
    const auto kept = [&before](bool ok) { return test::or_write_counterexample(ok, before, "hexcmap_collapse.vtk"); };
    RC_ASSERT(kept(check_validity(h, nullptr, true).ok()));
    RC_ASSERT(kept(count_cells(h).euler() == euler));
    RC_ASSERT(kept(signature(extract_singularity(h), false) == sig));
    if (r.done) {
      RC_ASSERT(kept(h.number_of_hexes() + removed == hexes));
    } else {
      const Hex_mesh after = export_hex_mesh(h);  // untouched
      RC_ASSERT(kept(after.hexes == before.hexes && after.points == before.points));
    }
  }
}

RC_GTEST_PROP(CollapseProperties, RemovalLoopKeepsSingularitiesAndNeverAddsComponents, ()) {
  // Tori have candidates (the sheets across the cuts of their rings): the
  // greedy loop and the search keep S, never raise the component count, and
  // search is never worse than greedy (whose count it reports); whatever
  // they leave reads back.
  Hex_mesh m = generate::singular_torus(*rc::gen::element(3, 5), *rc::gen::inRange(1, 3), *rc::gen::inRange(4, 7));
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_relabeling(m, rng);
  Hex_map greedy, searched;
  build_hex_map(m, greedy);
  build_hex_map(m, searched);
  const std::string sig = signature(extract_singularity(greedy), false);
  const Removal_trace g = remove_candidates(greedy, 50);
  Search_options o;
  o.max_collapses = 10;
  const Removal_trace s = search_removals(searched, o);
  RC_TAG(g.steps.size());
  RC_ASSERT(g.components_after <= g.components_before);
  RC_ASSERT(s.components_after <= g.components_after);
  RC_ASSERT(s.greedy_components_after == g.components_after);  // the greedy run the search reports
  for (std::size_t i = 1; i < g.steps.size(); ++i) RC_ASSERT(g.steps[i].components_after <= g.steps[i - 1].components_after);
  for (Hex_map* h : {&greedy, &searched}) {
    RC_ASSERT(check_validity(*h).ok());
    RC_ASSERT(signature(extract_singularity(*h), false) == sig);
    Hex_mesh back = export_hex_mesh(*h);
    Hex_map again;
    build_hex_map(back, again);  // throws if it is no hex mesh
  }
}

RC_GTEST_PROP(CollapseProperties, GreedyRemovalAlignsAnOffsetPillowPair, ()) {
  // Two pillowed boxes, one raised by k layers (95 components): the greedy
  // loop removes the two k-layer slabs and stops at the aligned minimum, 57
  // (see offset_pillow_pair; h > 2k so the slabs rank before the overlap).
  const int k = *rc::gen::inRange(1, 4);
  const int w = *rc::gen::inRange(1, 4);
  const int h = *rc::gen::inRange(2 * k + 1, 2 * k + 3);
  Hex_mesh m = generate::offset_pillow_pair(w, h, k);
  std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
  generate::random_rigid_transform(m, rng);
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  const auto dump_on_failure = [&m](bool ok) {
    return test::or_write_counterexample(ok, m, "hexcmap_offset_pillow_pair.vtk");
  };
  Hex_map hm;
  build_hex_map(m, hm);
  const std::string sig = signature(extract_singularity(hm), false);
  const Hex_mesh before = export_hex_mesh(hm);
  const Removal_trace none = remove_candidates(hm, 0);  // no removal allowed: nothing changes
  const Hex_mesh after_none = export_hex_mesh(hm);
  RC_ASSERT(dump_on_failure(none.steps.empty() && after_none.hexes == before.hexes &&
                            after_none.points == before.points));
  const Removal_trace t = remove_candidates(hm, 1000);
  RC_TAG("w=" + std::to_string(w) + " h=" + std::to_string(h) + " k=" + std::to_string(k));
  RC_ASSERT(dump_on_failure(t.components_before == 95));
  RC_ASSERT(dump_on_failure(t.components_after == 57));
  RC_ASSERT(dump_on_failure(t.steps.size() == 2));
  RC_ASSERT(dump_on_failure(check_validity(hm, nullptr, true).ok()));
  RC_ASSERT(dump_on_failure(signature(extract_singularity(hm), false) == sig));
}

}  // namespace
}  // namespace hexcmap
