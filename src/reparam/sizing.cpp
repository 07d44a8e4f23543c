// src/reparam/sizing.cpp -- step 4 of the re-parameterization
// (reparameterize.h, §5.2): the B-edges grouped into sheets, each group's
// representative length delta (eq. 2), the weight w from the paper's eq. 3
// bisected to the hex count closest to the target, and the moves of
// classes of equal-length groups that bring the count closer.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "reparameterization.h"

namespace hexcmap::reparam_detail {
namespace {

/// Relative difference below which two lengths or changes count as equal:
/// far above the rounding of sums and rigid motions (1e-16 relative),
/// far below any difference of edge lengths a mesh means.
constexpr double relative_tie = 1e-9;

}  // namespace

int Reparameterization::find_root(int g) {
  while (parent_[g] != g) g = parent_[g] = parent_[parent_[g]];
  return g;
}

void Reparameterization::size_groups() {
  parent_.resize(edges_.size());
  std::iota(parent_.begin(), parent_.end(), 0);
  for (const auto& be : block_edges_)
    for (int axis = 0; axis < 3; ++axis)
      for (int e = 1; e < 4; ++e) parent_[find_root(be[4 * axis + e].id)] = find_root(be[4 * axis].id);
  std::vector<int> group_of_root(edges_.size(), -1);
  int groups = 0;
  for (std::size_t e = 0; e < edges_.size(); ++e) {
    int& g = group_of_root[find_root(static_cast<int>(e))];
    if (g < 0) g = groups++;
    edges_[e].group = g;
  }
  report_.sheet_groups = static_cast<std::size_t>(groups);
  // Mean hex edge length over each block's edges (an edge on a B-face
  // once for each block that holds it).
  double total = 0;
  std::size_t count = 0;
  std::vector<std::uint64_t> block_edges;
  for (const Block& k : blocks_) {
    block_edges.clear();
    for (const auto& corners : k.corners)
      for (const auto& e : hex_edges)
        block_edges.push_back(edge_key(corners[lattice_corner[e[0]]], corners[lattice_corner[e[1]]]));
    std::sort(block_edges.begin(), block_edges.end());
    block_edges.erase(std::unique(block_edges.begin(), block_edges.end()), block_edges.end());
    for (const std::uint64_t e : block_edges)
      total += distance(mesh_.points[k.vertex[e >> 32]], mesh_.points[k.vertex[e & 0xffffffffu]]);
    count += block_edges.size();
  }
  const double mean_edge = count ? total / static_cast<double>(count) : 1.0;
  delta_.assign(groups, 0.0);
  std::vector<int> members(groups, 0);
  for (const B_edge& e : edges_) delta_[e.group] += e.length / mean_edge, ++members[e.group];
  for (int g = 0; g < groups; ++g) delta_[g] = std::max(delta_[g] / members[g], 1e-12);
  merge_equal_deltas();
  const std::size_t target = options_.target_hexes ? options_.target_hexes : mesh_.hexes.size();
  report_.target_hexes = target;
  double volume_sum = 0;
  for (const auto& be : block_edges_)
    volume_sum += delta_[edges_[be[0].id].group] * delta_[edges_[be[4].id].group] * delta_[edges_[be[8].id].group];
  const double w0 = std::cbrt(static_cast<double>(target) / volume_sum);
  report_.w_eq3 = w0;
  // Bisect for the smallest w whose count reaches the target, then keep
  // it or the count just below, whichever is closer to the target.
  double lo = w0 / 64, hi = w0 * 64;
  for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = (lo + hi) / 2;
    (estimate(mid) >= target ? hi : lo) = mid;
  }
  const std::size_t above = estimate(hi), below = estimate(lo);
  const bool take_below = target - std::min(target, below) <= above - target && below > 0;
  report_.w = take_below ? lo : hi;
  group_n_.assign(groups, 0);
  for (int g = 0; g < groups; ++g) group_n_[g] = count_of(g, report_.w);
  // One class of equal-length groups at a time by one hex edge each, the
  // move that brings the count closest to the target first (ties: the
  // least relative change from w delta, then the move that adds), while a
  // move brings it closer. Groups of one length move together, so the
  // sizes are those of the geometry, not of its labelling: a symmetric
  // mesh stays symmetric.
  const std::vector<std::vector<int>> classes = equal_delta_classes();
  std::size_t hexes = estimate(group_n_);
  const auto gap = [&](std::size_t n) { return n > target ? n - target : target - n; };
  const auto move = [&](const std::vector<int>& c, int step) {
    for (const int g : c) group_n_[g] += step;
  };
  while (hexes != target) {
    int best_class = -1, best_step = 0;
    std::size_t best_count = hexes;
    double best_change = 0;
    for (std::size_t c = 0; c < classes.size(); ++c)
      for (const int step : {-1, 1}) {
        const int g = classes[c].front();
        if (group_n_[g] + step < std::max(1, options_.min_group_edges)) continue;
        move(classes[c], step);
        const std::size_t n = estimate(group_n_);
        move(classes[c], -step);
        const double change = std::abs((group_n_[g] + step) / (report_.w * delta_[g]) - 1);
        const bool tied = best_class >= 0 && gap(n) == gap(best_count);
        const bool less_change = change < best_change - relative_tie * best_change;
        const bool same_change = !less_change && change <= best_change + relative_tie * best_change;
        if (gap(n) < gap(best_count) || (tied && (less_change || (same_change && step > best_step))))
          best_class = static_cast<int>(c), best_step = step, best_count = n, best_change = change;
      }
    if (best_class < 0) break;
    move(classes[best_class], best_step);
    hexes = best_count;
  }
  report_.estimated_hexes = hexes;
  for (B_edge& e : edges_) e.n = group_n_[e.group];
}

void Reparameterization::merge_equal_deltas() {
  std::vector<int> order(delta_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return delta_[a] < delta_[b]; });
  for (std::size_t i = 1; i < order.size(); ++i) {
    const double previous = delta_[order[i - 1]];
    if (delta_[order[i]] - previous <= relative_tie * previous) delta_[order[i]] = previous;
  }
}

std::vector<std::vector<int>> Reparameterization::equal_delta_classes() const {
  std::map<double, std::vector<int>> by_length;
  for (std::size_t g = 0; g < delta_.size(); ++g) by_length[delta_[g]].push_back(static_cast<int>(g));
  std::vector<std::vector<int>> classes;
  for (auto& [length, groups] : by_length) classes.push_back(std::move(groups));
  return classes;
}

std::size_t Reparameterization::estimate(const std::vector<int>& n) const {
  std::size_t total = 0;
  for (const auto& be : block_edges_)
    total += static_cast<std::size_t>(n[edges_[be[0].id].group]) * n[edges_[be[4].id].group] * n[edges_[be[8].id].group];
  return total;
}

int Reparameterization::count_of(int group, double w) const {
  return std::max(std::max(1, options_.min_group_edges), static_cast<int>(std::lround(w * delta_[group])));
}

std::size_t Reparameterization::estimate(double w) const {
  std::vector<int> n(delta_.size());
  for (std::size_t g = 0; g < n.size(); ++g) n[g] = count_of(static_cast<int>(g), w);
  return estimate(n);
}

}  // namespace hexcmap::reparam_detail
