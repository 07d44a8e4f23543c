// hexcmap/order/removal_order.h -- the orders in which candidates are
// removed by collapse: the greedy loop of §4.1 (the top-ranked candidate
// first) and a beam search over removal orders, on top of
// collapse/collapse.h's operations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "hexcmap/collapse/collapse.h"

namespace hexcmap {

/// A candidate by the ids of its hexes, sorted: ids are kept by a rollback
/// (the map is rebuilt from its arrays), so a key names the same candidate
/// in the map as it was.
using Candidate_key = std::vector<std::uint32_t>;

/// `keys` (in the map before a removal) in the map after the removal of the
/// candidate `removed` (its key before it): a collapse renumbers the
/// surviving hexes in the order of their old ids, so hex x becomes x minus
/// the removed ids below it.  A key is not valid across a removal without
/// this: the same ids then name other hexes, possibly another candidate.
/// Keys that share a hex with `removed` are dropped (those hexes are gone).
/// \pre the removal took exactly the hexes of `removed`
std::set<Candidate_key> keys_after_removal(const std::set<Candidate_key>& keys, const Candidate_key& removed);

/// One step of the greedy loop (§4.1) as recorded by `remove_candidates`.
struct Removal_step {
  ///@{ The candidate's width T; the map's hexes and B's components after it.
  std::size_t width = 0, hexes_after = 0, components_after = 0;
  ///@}
  double weight = 0;  ///< the candidate's W
  /// The removed candidate, as before the removal (remove_candidates only;
  /// empty in the steps of search_removals' trace).
  Candidate_key candidate;
};

/// What remove_candidates or search_removals did.
struct Removal_trace {
  ///@{ B's components before and after the loop, and the candidates before it.
  std::size_t components_before = 0, components_after = 0, candidates_at_start = 0;
  ///@}
  std::vector<Removal_step> steps;  ///< one per removal, in order
  std::string stopped;  ///< why the loop ended
  /// search_removals only: the components the greedy order it also ran
  /// reached (never fewer than components_after).
  std::size_t greedy_components_after = 0;
};

/// The combinatorial part of the alignment loop: detect and rank candidates,
/// collapse the top-ranked one (falling back to the next when a collapse is
/// refused or rolled back), re-extract S and B, repeat until no candidate is
/// left or `max_removals` are done.  Merged vertices are placed by the rule
/// of collapse_sheet; no smoothing or untangling is done here.
/// `progress`, when given, is called after each removal.  Candidates in
/// `skip` (keys in the map as it is on entry) are passed over until the
/// first removal (which renumbers the hexes), as if their collapse had
/// failed: the caller rejected them (align's geometry check).
using Removal_progress = std::function<void(const Removal_step&, std::size_t removals)>;
/// Runs the loop described at Removal_progress on `h`.
Removal_trace remove_candidates(Hex_map& h, std::size_t max_removals, double alpha = 6.0,
                                const Removal_progress& progress = {}, const std::set<Candidate_key>& skip = {});

/// `--order search`: a beam search over removal orders.  From each of the
/// `beam_width` best states (fewest components, then lowest sum of W) every
/// candidate is tried (collapsed on a copy, all checks on), the children
/// ranked the same way, and the best `beam_width` kept; until no state has a
/// candidate or `max_removals` are done.  The greedy order is run too and
/// the better of the two results is kept, so the result is never worse than
/// greedy.  Budget: at most `max_collapses` trial collapses (then the best
/// state so far is taken); each costs a rebuild and a base-complex
/// extraction of the current mesh.
struct Search_options {
  std::size_t max_removals = 1000;  ///< the most removals on any path of the search
  double alpha = 6.0;               ///< of the weights W (Base_complex_sheet)
  std::size_t beam_width = 1;       ///< states kept at each level
  std::size_t max_collapses = 400;  ///< budget of trial collapses
  Removal_progress progress;  ///< called with the best child of each level
};
/// Runs the search described at Search_options on `h`, leaving the better
/// of its result and greedy's in `h`.
Removal_trace search_removals(Hex_map& h, const Search_options& options);

}  // namespace hexcmap
