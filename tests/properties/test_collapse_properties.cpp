// RapidCheck properties of sheet collapse on generated meshes (mirroring
// the collapse lemma of proofs/): any sequence of collapses that the
// predicate allows keeps every invariant or is rolled back untouched.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <set>
#include <random>
#include <string>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/order/removal_order.h"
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

TEST(CollapseProperties, CollapsesKeepInvariantsOrChangeNothing) {
  // The invariants alone would hold if collapse_sheet refused every sheet:
  // the attempts that collapse are counted, and at least half of them
  // must (measured: 114 of 149 attempts, 77 %, on these meshes; the
  // refusals are sheets that touch themselves or whose collapse would take a
  // vertex from a hex outside them, see collapse_refusal).
  std::size_t tried = 0, collapsed = 0;
  const bool ok = rc::check("collapses keep invariants or change nothing", [&] {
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
      ++tried;
      collapsed += r.done;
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
  });
  EXPECT_TRUE(ok);
  RecordProperty("collapsed", std::to_string(collapsed) + " of " + std::to_string(tried));
  EXPECT_GE(2 * collapsed, tried) << collapsed << " of " << tried << " collapse attempts were done";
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

/// The candidates' keys in `h` as it is (remove_candidates' Candidate_key).
std::set<Candidate_key> candidate_keys(Hex_map& h) {
  const Singularity_structure s = extract_singularity(h);
  Base_complex bc;
  extract_base_complex(h, s, bc);
  std::set<Candidate_key> keys;
  for (const auto& b : base_complex_sheets(bc, h, s)) {
    if (!b.candidate) continue;
    Candidate_key key;
    for (const std::uint32_t block : b.sheet.hexes)
      for (const Dart d : block_hexes(bc, h, block)) key.push_back(hex_id(h.lcc, d));
    std::sort(key.begin(), key.end());
    keys.insert(std::move(key));
  }
  return keys;
}

/// Per hex, the sorted origins (Vertex_data::origin) of its 8 vertices:
/// what a hex the collapse did not touch keeps.
std::vector<std::array<std::uint32_t, 8>> hex_origins(const Hex_map& h) {
  const Hex_mesh m = export_hex_mesh(h);
  const Vertex_tags tags = vertex_tags(h);
  std::vector<std::array<std::uint32_t, 8>> out;
  for (const auto& hv : m.hexes) {
    std::array<std::uint32_t, 8> o{};
    for (int i = 0; i < 8; ++i) o[i] = tags.origin[hv[i]];
    std::sort(o.begin(), o.end());
    out.push_back(o);
  }
  return out;
}

TEST(CollapseProperties, CandidateKeysAfterARemovalNameTheSameHexes) {
  // align's greedy loop skips the candidates it rolled back by their keys
  // (hex ids) across the removals it keeps, and a removal renumbers the
  // hexes.  (1) Without keys_after_removal an old key names other hexes
  // after the removal (required to occur: the old loop, which kept the keys
  // as they were, then tried a rolled-back candidate again, and a key naming
  // another candidate would skip that one untried; how often an old key
  // names another candidate is recorded, not required: no case here had
  // one).  (2) keys_after_removal moves each key of a candidate disjoint from the
  // removed one to the same hexes: every hex of it that shares no vertex
  // with the removed hexes keeps its vertices' origins.
  std::size_t stale_names_another = 0, stale = 0, moved_keys = 0;
  const bool ok = rc::check("candidate keys after a removal name the same hexes", [&] {
    Hex_mesh m = *rc::gen::arbitrary<bool>()
                     ? generate::singular_torus(*rc::gen::element(3, 5), *rc::gen::inRange(1, 3), *rc::gen::inRange(4, 7))
                     : generate::offset_pillow_pair(*rc::gen::inRange(1, 3), 3, 1);
    // The generators' own order (structured, as meshers write it) or a random one.
    std::mt19937_64 rng(*rc::gen::arbitrary<std::uint64_t>());
    if (*rc::gen::arbitrary<bool>()) generate::random_relabeling(m, rng);
    Hex_map h;
    build_hex_map(m, h);
    const std::set<Candidate_key> before = candidate_keys(h);
    const auto origins_before = hex_origins(h);
    const Hex_mesh arrays_before = export_hex_mesh(h);
    const Removal_trace t = remove_candidates(h, 1);
    RC_PRE(t.steps.size() == 1u);
    const Candidate_key& removed = t.steps[0].candidate;
    RC_ASSERT(arrays_before.hexes.size() == h.number_of_hexes() + removed.size());  // keys_after_removal's \pre
    std::vector<char> near(arrays_before.points.size(), 0);
    for (const auto x : removed)
      for (const auto v : arrays_before.hexes[x]) near[v] = 1;
    const std::set<Candidate_key> after = candidate_keys(h);
    const auto origins_after = hex_origins(h);
    for (const Candidate_key& key : before) {
      if (key == removed) continue;
      const std::set<Candidate_key> moved = keys_after_removal({key}, removed);
      const bool disjoint = std::none_of(key.begin(), key.end(),
                                         [&](std::uint32_t x) { return std::binary_search(removed.begin(), removed.end(), x); });
      RC_ASSERT(moved.size() == (disjoint ? 1u : 0u));
      if (!disjoint) continue;
      const Candidate_key& k2 = *moved.begin();
      RC_ASSERT(k2.size() == key.size());
      for (std::size_t i = 0; i < key.size(); ++i) {
        const auto& hv = arrays_before.hexes[key[i]];
        if (std::any_of(hv.begin(), hv.end(), [&](std::uint32_t v) { return near[v] != 0; })) continue;
        RC_ASSERT(k2[i] < origins_after.size());
        RC_ASSERT(origins_after[k2[i]] == origins_before[key[i]]);
      }
      ++moved_keys;
      stale += k2 != key;
      if (k2 != key && after.count(key)) ++stale_names_another;
    }
  });
  EXPECT_TRUE(ok);
  EXPECT_GT(moved_keys, 0u) << "no candidate key was moved: the property checked nothing";
  EXPECT_GT(stale, 0u) << "no old key named other hexes after a removal";
  RecordProperty("old_key_names_another_candidate", std::to_string(stale_names_another));
}

}  // namespace
}  // namespace hexcmap
