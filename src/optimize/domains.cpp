#include "hexcmap/optimize/domains.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "hexcmap/reparam/volume_map.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double pi = 3.14159265358979323846;
/// A pass is followed by another only if it raised the scaled Jacobian
/// minimum or mean by more than this (smaller gains are not worth a pass:
/// on the published meshes a pass costs as much as the re-parameterization).
constexpr double min_gain = 1e-4;

/// A lattice frame change that keeps orientation: the view's axis d is the
/// lattice's axis `axis[d]`, read backwards when flip[d].
struct Frame {
  std::array<int, 3> axis{};
  std::array<bool, 3> flip{};
};

/// The 24 orientation-keeping frames of a lattice.
const std::vector<Frame>& proper_frames() {
  static const std::vector<Frame> frames = [] {
    std::vector<Frame> out;
    std::array<int, 3> p{0, 1, 2};
    do {
      const int inversions = (p[0] > p[1]) + (p[0] > p[2]) + (p[1] > p[2]);
      for (int f = 0; f < 8; ++f) {
        const int flips = (f & 1) + (f >> 1 & 1) + (f >> 2 & 1);
        if ((inversions + flips) % 2) continue;
        out.push_back({p, {(f & 1) != 0, (f >> 1 & 1) != 0, (f >> 2 & 1) != 0}});
      }
    } while (std::next_permutation(p.begin(), p.end()));
    return out;
  }();
  return frames;
}

/// A block lattice seen in a frame.
struct View {
  const Block_lattice* lattice = nullptr;
  Frame frame;
  std::array<int, 3> size{};
  View(const Block_lattice& l, const Frame& f) : lattice(&l), frame(f) {
    for (int d = 0; d < 3; ++d) size[d] = l.size[f.axis[d]];
  }
  std::uint32_t at(int i, int j, int k) const {
    const std::array<int, 3> x{i, j, k};
    std::array<int, 3> c{};
    for (int d = 0; d < 3; ++d) c[frame.axis[d]] = frame.flip[d] ? size[d] - x[d] : x[d];
    return lattice->at(c[0], c[1], c[2]);
  }
};

/// A domain: its blocks as a region over its own vertex numbering, which
/// vertices are fixed, and each vertex's parameter.
struct Domain {
  std::vector<std::uint32_t> vertex;  ///< by domain vertex: its mesh vertex
  Hex_region region;
  std::vector<char> fixed;
  std::vector<Param3> param;
  std::array<Param3, 2> extent{};
  bool consistent = true;  ///< every vertex got one parameter from all its blocks

  /// Adds a view's hexes; `place(i, j, k)` gives a lattice point's parameter
  /// and whether it lies on the domain's boundary.
  template <class Place>
  void add(const View& v, std::unordered_map<std::uint32_t, std::uint32_t>& local, Place&& place) {
    std::vector<std::uint32_t> id(static_cast<std::size_t>(v.size[0] + 1) * (v.size[1] + 1) * (v.size[2] + 1));
    const auto flat = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * (v.size[1] + 1) + j) * (v.size[0] + 1) + i; };
    for (int k = 0; k <= v.size[2]; ++k)
      for (int j = 0; j <= v.size[1]; ++j)
        for (int i = 0; i <= v.size[0]; ++i) {
          const std::uint32_t m = v.at(i, j, k);
          const auto [it, added] = local.emplace(m, static_cast<std::uint32_t>(vertex.size()));
          const auto [u, on_boundary] = place(i, j, k);
          if (added) {
            vertex.push_back(m), fixed.push_back(on_boundary), param.push_back(u);
          } else {
            fixed[it->second] = fixed[it->second] || on_boundary;
            for (int d = 0; d < 3; ++d) consistent = consistent && std::abs(param[it->second][d] - u[d]) < 1e-9;
          }
          id[flat(i, j, k)] = it->second;
        }
    for (int k = 0; k < v.size[2]; ++k)
      for (int j = 0; j < v.size[1]; ++j)
        for (int i = 0; i < v.size[0]; ++i) {
          std::array<std::uint32_t, 8> h{};
          for (int c = 0; c < 8; ++c) h[c] = id[flat(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2))];
          region.corners.push_back(h);
        }
  }

  void finish() {
    extent[0].fill(1e300), extent[1].fill(-1e300);
    for (const Param3& u : param)
      for (int d = 0; d < 3; ++d) extent[0][d] = std::min(extent[0][d], u[d]), extent[1][d] = std::max(extent[1][d], u[d]);
    region.position.resize(vertex.size());
  }
};

/// The edge domains: for each interior B-edge (a chain of lattice points
/// along a block's cube edge, held by 3 or more distinct blocks that fan
/// around it), the fan in order.
std::vector<Domain> edge_domains(const std::vector<Block_lattice>& blocks, bool regular) {
  // B-edge (its points, the direction with the smaller first point) -> (block, frame putting it on z).
  std::map<std::vector<std::uint32_t>, std::vector<std::pair<std::size_t, Frame>>> around;
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (const Frame& f : proper_frames()) {
      const View v(blocks[b], f);
      std::vector<std::uint32_t> chain(v.size[2] + 1);
      for (int k = 0; k <= v.size[2]; ++k) chain[k] = v.at(0, 0, k);
      if (chain.front() > chain.back() || (chain.front() == chain.back() && chain[1] > chain[chain.size() - 2])) continue;
      around[chain].push_back({b, f});
    }
  std::vector<Domain> out;
  for (const auto& [chain, views] : around) {
    const std::size_t n = views.size();
    if (n < 3 || (n == 4 && !regular)) continue;
    std::vector<std::size_t> seen;
    for (const auto& bv : views) seen.push_back(bv.first);
    std::sort(seen.begin(), seen.end());
    if (std::adjacent_find(seen.begin(), seen.end()) != seen.end()) continue;  // a block around it twice
    // Fan order: block s's x = 0 face is block s + 1's y = 0 face.
    std::vector<View> fan{View(blocks[views[0].first], views[0].second)};
    std::vector<char> used(n, 0);
    used[0] = 1;
    bool closed = false;
    while (true) {
      const std::uint32_t right = fan.back().at(0, 1, 0);
      std::size_t next = n;
      for (std::size_t c = 0; c < n && next == n; ++c) {
        const View w(blocks[views[c].first], views[c].second);
        if (w.at(1, 0, 0) == right) next = c;
      }
      if (next == n) break;
      if (next == 0) {
        closed = fan.size() == n;
        break;
      }
      if (used[next]) break;
      used[next] = 1;
      fan.emplace_back(blocks[views[next].first], views[next].second);
    }
    if (!closed) continue;
    bool sizes = true;
    for (std::size_t s = 0; s < n; ++s) sizes = sizes && fan[s].size[1] == fan[(s + 1) % n].size[0];
    if (!sizes) continue;
    Domain d;
    std::unordered_map<std::uint32_t, std::uint32_t> local;
    for (std::size_t s = 0; s < n; ++s) {
      const View& v = fan[s];
      d.add(v, local, [&](int i, int j, int k) {
        const auto [x, y] = fan_parameter(i, j, static_cast<int>(s), static_cast<int>(n));
        const bool boundary = i == v.size[0] || j == v.size[1] || k == 0 || k == v.size[2];
        return std::pair{Param3{x, y, static_cast<double>(k)}, boundary};
      });
    }
    if (!d.consistent) continue;
    d.finish();
    out.push_back(std::move(d));
  }
  return out;
}

/// The face domains: for each B-face two distinct blocks hold, the two as one cuboid.
std::vector<Domain> face_domains(const std::vector<Block_lattice>& blocks) {
  // B-face (its points, sorted) -> (block, a frame putting it at z = top).
  std::map<std::vector<std::uint32_t>, std::vector<std::pair<std::size_t, Frame>>> held;
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    std::vector<std::vector<std::uint32_t>> faces_seen;
    for (const Frame& f : proper_frames()) {
      const View v(blocks[b], f);
      std::vector<std::uint32_t> face;
      for (int j = 0; j <= v.size[1]; ++j)
        for (int i = 0; i <= v.size[0]; ++i) face.push_back(v.at(i, j, v.size[2]));
      std::sort(face.begin(), face.end());
      if (std::find(faces_seen.begin(), faces_seen.end(), face) != faces_seen.end()) continue;
      faces_seen.push_back(face);
      held[face].push_back({b, f});
    }
  }
  std::vector<Domain> out;
  for (const auto& [face, views] : held) {
    if (views.size() != 2 || views[0].first == views[1].first) continue;
    const View lower(blocks[views[0].first], views[0].second);
    // The upper block's frame with the face at z = 0, matching the lower's top point by point.
    const View* upper = nullptr;
    std::vector<View> candidates;
    for (const Frame& f : proper_frames()) candidates.emplace_back(blocks[views[1].first], f);
    for (const View& w : candidates) {
      if (w.size[0] != lower.size[0] || w.size[1] != lower.size[1]) continue;
      bool same = true;
      for (int j = 0; j <= w.size[1] && same; ++j)
        for (int i = 0; i <= w.size[0] && same; ++i) same = w.at(i, j, 0) == lower.at(i, j, lower.size[2]);
      if (same) {
        upper = &w;
        break;
      }
    }
    if (!upper) continue;
    Domain d;
    std::unordered_map<std::uint32_t, std::uint32_t> local;
    for (int part = 0; part < 2; ++part) {
      const View& v = part == 0 ? lower : *upper;
      d.add(v, local, [&](int i, int j, int k) {
        const bool boundary = i == 0 || j == 0 || i == v.size[0] || j == v.size[1] || (part == 0 ? k == 0 : k == v.size[2]);
        return std::pair{Param3{static_cast<double>(i), static_cast<double>(j), static_cast<double>(part * lower.size[2] + k)},
                         boundary};
      });
    }
    if (!d.consistent) continue;
    d.finish();
    out.push_back(std::move(d));
  }
  return out;
}

enum class Outcome { taken, folded, clamped, no_better };

struct Proposal {
  Outcome outcome = Outcome::no_better;
  std::vector<Point3> position;  ///< by domain vertex, when taken
};

double hex_quality(const Hex_region& r, const std::vector<Point3>& position, std::size_t h) {
  Hex_points p;
  for (int c = 0; c < 8; ++c) p[lattice_corner[c]] = position[r.corners[h][c]];
  return scaled_jacobian(p);
}

/// The domain re-sampled from the current mesh (see the header's guard).
Proposal propose(Domain& d, const Hex_mesh& mesh) {
  Proposal out;
  for (std::size_t v = 0; v < d.vertex.size(); ++v) d.region.position[v] = mesh.points[d.vertex[v]];
  std::vector<Param3> solved = d.param;
  solve_region(d.region, d.fixed, solved, Region_weights::mean_value);
  for (const Param3& u : solved)
    for (const double x : u)
      if (!std::isfinite(x)) return {Outcome::folded, {}};
  if (count_region_folds(d.region, solved) > 0) return {Outcome::folded, {}};
  const Region_sampler sampler(d.region, solved, d.extent);
  out.position = d.region.position;
  for (std::size_t v = 0; v < d.vertex.size(); ++v) {
    if (d.fixed[v]) continue;
    bool clamped = false;
    out.position[v] = sampler.at(d.param[v], clamped);
    if (clamped) return {Outcome::clamped, {}};
  }
  double min_before = 1e300, min_after = 1e300, sum_before = 0, sum_after = 0;
  for (std::size_t h = 0; h < d.region.corners.size(); ++h) {
    const double a = hex_quality(d.region, d.region.position, h), b = hex_quality(d.region, out.position, h);
    min_before = std::min(min_before, a), min_after = std::min(min_after, b);
    sum_before += a, sum_after += b;
  }
  out.outcome = min_after >= min_before && sum_after > sum_before ? Outcome::taken : Outcome::no_better;
  return out;
}

/// Greedy colouring: domains that share a vertex get different colours;
/// the classes, each in domain order.
std::vector<std::vector<std::size_t>> colour_classes(const std::vector<Domain>& domains, std::size_t vertices) {
  std::vector<std::vector<std::uint32_t>> at(vertices);
  std::vector<int> colour(domains.size(), -1);
  std::vector<std::vector<std::size_t>> classes;
  std::vector<char> taken;
  for (std::size_t d = 0; d < domains.size(); ++d) {
    taken.assign(classes.size() + 1, 0);
    for (const std::uint32_t v : domains[d].vertex)
      for (const std::uint32_t e : at[v]) taken[colour[e]] = 1;
    const int c = static_cast<int>(std::find(taken.begin(), taken.end(), 0) - taken.begin());
    colour[d] = c;
    if (c == static_cast<int>(classes.size())) classes.emplace_back();
    classes[c].push_back(d);
    for (const std::uint32_t v : domains[d].vertex) at[v].push_back(static_cast<std::uint32_t>(d));
  }
  return classes;
}

}  // namespace

std::array<double, 2> fan_parameter(double i, double j, int sector, int valence) {
  const double t = 4.0 / valence;
  const double rho = std::pow(std::hypot(i, j), t), theta = t * std::atan2(j, i) + 2 * pi * sector / valence;
  return {rho * std::cos(theta), rho * std::sin(theta)};
}

Domain_report optimize_domains(Hex_mesh& mesh, const std::vector<Block_lattice>& blocks, const Domain_options& o) {
  if (o.max_passes < 0) throw std::invalid_argument("optimize_domains: max_passes " + std::to_string(o.max_passes) + " < 0");
  const auto t0 = Clock::now();
  Domain_report r;
  r.before = r.after = summarize_quality(mesh);
  std::vector<Domain> edges = edge_domains(blocks, o.regular_edges);
  std::vector<Domain> faces = o.face_domains ? face_domains(blocks) : std::vector<Domain>{};
  r.edge_domains = edges.size(), r.face_domains = faces.size();
  const auto edge_classes = colour_classes(edges, mesh.points.size());
  const auto face_classes = colour_classes(faces, mesh.points.size());
  std::unique_ptr<tbb::global_control> limit;
  if (o.threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, o.threads);
  const auto run = [&](std::vector<Domain>& domains, const std::vector<std::vector<std::size_t>>& classes) {
    std::vector<Proposal> proposals(domains.size());
    for (const auto& members : classes) {
      tbb::parallel_for(std::size_t{0}, members.size(), [&](std::size_t m) {
        proposals[members[m]] = propose(domains[members[m]], mesh);
      });
      for (const std::size_t d : members) {
        Proposal& p = proposals[d];
        switch (p.outcome) {
          case Outcome::taken:
            ++r.taken;
            for (std::size_t v = 0; v < domains[d].vertex.size(); ++v) mesh.points[domains[d].vertex[v]] = p.position[v];
            break;
          case Outcome::folded: ++r.folded; break;
          case Outcome::clamped: ++r.clamped; break;
          case Outcome::no_better: ++r.no_better; break;
        }
        p.position = {};
      }
    }
  };
  for (int pass = 0; pass < o.max_passes; ++pass) {
    const Quality_summary start = r.after;
    run(edges, edge_classes);
    run(faces, face_classes);
    ++r.passes;
    r.after = summarize_quality(mesh);
    if (!(r.after.min > start.min + min_gain || r.after.mean > start.mean + min_gain)) break;
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace hexcmap
