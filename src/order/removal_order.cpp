// src/order/removal_order.cpp -- the orders in which base-complex
// sheets are removed by collapse: the greedy loop of §4.1
// (remove_candidates: the top-ranked candidate first, falling back to the
// next when a collapse is refused or rolled back) and the beam search over
// removal orders (search_removals); and the renaming of candidate keys
// across a removal.
#include <algorithm>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/order/removal_order.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {

std::set<Candidate_key> keys_after_removal(const std::set<Candidate_key>& keys, const Candidate_key& removed) {
  std::set<Candidate_key> out;
  for (const Candidate_key& key : keys) {
    Candidate_key moved;
    moved.reserve(key.size());
    for (const std::uint32_t x : key) {
      const auto below = std::lower_bound(removed.begin(), removed.end(), x);
      if (below != removed.end() && *below == x) break;  // a removed hex: the key names nothing now
      moved.push_back(x - static_cast<std::uint32_t>(below - removed.begin()));
    }
    if (moved.size() == key.size()) out.insert(std::move(moved));
  }
  return out;
}

Removal_trace remove_candidates(Hex_map& h, std::size_t max_removals, double alpha,
                                const Removal_progress& progress, const std::set<Candidate_key>& skip) {
  Removal_trace trace;
  // Candidates whose collapse failed (ids survive a rebuild), and those the
  // caller skips.
  std::set<Candidate_key> failed = skip;
  std::size_t reported = 0;  // removals already passed to `progress`
  bool counted = false;      // candidates_at_start set
  for (;;) {
    const Singularity_structure s = extract_singularity(h);
    Base_complex bc;
    extract_base_complex(h, s, bc);
    if (!bc.error.empty()) {
      trace.stopped = "base-complex: " + bc.error;
      break;
    }
    if (trace.steps.empty()) {
      trace.components_before = bc.components;
    } else if (reported < trace.steps.size()) {  // once per removal, not per rolled-back retry
      trace.steps.back().components_after = bc.components;
      reported = trace.steps.size();
      if (progress) progress(trace.steps.back(), reported);
    }
    trace.components_after = bc.components;
    if (trace.steps.size() >= max_removals) {
      trace.stopped = "reached the limit of " + std::to_string(max_removals) + " removals";
      break;
    }
    const auto sheets = base_complex_sheets(bc, h, s, alpha);
    std::size_t candidates = 0;
    for (const auto& b : sheets) candidates += b.candidate;
    if (!counted) trace.candidates_at_start = candidates, counted = true;
    bool removed = false, rebuilt = false;
    for (const auto& b : sheets) {
      if (!b.candidate) break;  // ranked: candidates first
      Candidate_key key;
      for (const std::uint32_t block : b.sheet.hexes)
        for (const Dart d : block_hexes(bc, h, block)) key.push_back(hex_id(h.lcc, d));
      std::sort(key.begin(), key.end());
      if (failed.count(key)) continue;
      const Collapse_report r = collapse_base_complex_sheet(h, bc, b);
      if (r.done) {
        trace.steps.push_back({b.width, h.number_of_hexes(), 0, b.weight, std::move(key)});
        failed.clear();  // the removal renumbered the hexes: old keys name nothing now
        removed = true;
        break;
      }
      failed.insert(key);
      if (r.rebuilt) {  // bc's darts are stale: detect again
        rebuilt = true;
        break;
      }
    }
    if (!removed && !rebuilt) {
      trace.stopped = candidates ? "no candidate could be collapsed" : "no candidate left";
      break;
    }
  }
  return trace;
}

namespace {

struct Search_state {
  Hex_mesh arrays;
  Vertex_tags tags;
  Removal_trace trace;
  double weight_sum = 0;
};

bool better(const Search_state& a, const Search_state& b) {
  if (a.trace.components_after != b.trace.components_after)
    return a.trace.components_after < b.trace.components_after;
  return a.weight_sum < b.weight_sum;
}

}  // namespace

Removal_trace search_removals(Hex_map& h, const Search_options& o) {
  const Hex_mesh start = export_hex_mesh(h);
  const Vertex_tags start_tags = vertex_tags(h);
  // The greedy order first: the search keeps whichever is better.
  Search_state greedy{{}, {}, remove_candidates(h, o.max_removals, o.alpha), 0};
  for (const auto& step : greedy.trace.steps) greedy.weight_sum += step.weight;
  greedy.arrays = export_hex_mesh(h);
  greedy.tags = vertex_tags(h);

  Search_state root{start, start_tags, {}, 0};
  {
    Hex_map m;
    build_hex_map(root.arrays, m);
    const Singularity_structure s = extract_singularity(m);
    Base_complex bc;
    extract_base_complex(m, s, bc);
    root.trace.components_before = root.trace.components_after = bc.components;
    for (const auto& b : base_complex_sheets(bc, m, s, o.alpha)) root.trace.candidates_at_start += b.candidate;
  }
  std::vector<Search_state> beam{root};
  Search_state best = root;
  std::size_t collapses = 0;
  while (!beam.empty() && collapses < o.max_collapses) {
    std::vector<Search_state> children;
    for (Search_state& state : beam) {
      if (state.trace.steps.size() >= o.max_removals) continue;
      Hex_map m;
      build_hex_map(state.arrays, m);
      Singularity_structure s = extract_singularity(m);
      Base_complex bc;
      extract_base_complex(m, s, bc);
      if (!bc.error.empty()) continue;
      std::size_t candidates = 0;
      for (const auto& b : base_complex_sheets(bc, m, s, o.alpha)) candidates += b.candidate;
      for (std::size_t k = 0; k < candidates && collapses < o.max_collapses; ++k) {
        // Each trial on a fresh copy; candidate k of the same ranking.
        Hex_map trial;
        rebuild_hex_map(trial, state.arrays, state.tags);
        const Singularity_structure ts = extract_singularity(trial);
        Base_complex tbc;
        extract_base_complex(trial, ts, tbc);
        const auto sheets = base_complex_sheets(tbc, trial, ts, o.alpha);
        ++collapses;
        const Collapse_report r = collapse_base_complex_sheet(trial, tbc, sheets[k]);
        if (!r.done) continue;
        const Singularity_structure after_s = extract_singularity(trial);
        Base_complex after;
        extract_base_complex(trial, after_s, after);
        if (!after.error.empty()) continue;
        Search_state child{export_hex_mesh(trial), vertex_tags(trial), state.trace, state.weight_sum + sheets[k].weight};
        child.trace.steps.push_back({sheets[k].width, trial.number_of_hexes(), after.components, sheets[k].weight, {}});
        child.trace.components_after = after.components;
        children.push_back(std::move(child));
      }
    }
    std::sort(children.begin(), children.end(), better);
    if (children.size() > o.beam_width) children.resize(o.beam_width);
    if (o.progress && !children.empty()) o.progress(children.front().trace.steps.back(), children.front().trace.steps.size());
    for (const auto& c : children)
      if (better(c, best)) best = c;
    beam = std::move(children);
  }
  const bool keep_greedy = !better(best, greedy);  // ties go to greedy
  Search_state& chosen = keep_greedy ? greedy : best;
  chosen.trace.greedy_components_after = greedy.trace.components_after;
  chosen.trace.stopped = keep_greedy ? "search: greedy order kept (" + greedy.trace.stopped + ")"
                                            : "search: " + std::to_string(collapses) + " trial collapses";
  rebuild_hex_map(h, chosen.arrays, chosen.tags);
  return chosen.trace;
}

}  // namespace hexcmap
