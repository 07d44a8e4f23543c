#include "hexcmap/geometry/shape.h"

#include <chrono>

#include "hexcmap/core/stopwatch.h"
#include "hexcmap/geometry/smooth.h"
#include "hexcmap/geometry/untangle.h"

namespace hexcmap {
namespace {

using Clock = std::chrono::steady_clock;

/// Every hex of `mesh` below `floor` gets its vertices' positions in
/// `back`, again for the hexes that puts below it, until none is (every hex
/// of `back` is at or above `floor`, so a hex all put back is too).
/// Returns the vertices put back.
std::size_t put_back_below(Hex_mesh& mesh, const Hex_mesh& back, double floor) {
  std::size_t moved = 0;
  std::vector<char> done(mesh.points.size(), 0);
  for (bool again = true; again;) {
    again = false;
    const std::vector<double> sj = scaled_jacobians(mesh);
    for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
      if (sj[h] >= floor) continue;
      for (const auto v : mesh.hexes[h])
        if (!done[v]) done[v] = 1, mesh.points[v] = back.points[v], again = true, ++moved;
    }
  }
  return moved;
}

}  // namespace

Shape_report optimize_shape(Hex_mesh& mesh, const Boundary_surface& surface, const Feature_curves& curves,
                            const std::vector<Vertex_role>& role, const Shape_options& o) {
  Shape_report r;
  r.before = r.after = summarize_quality(mesh);
  if (r.before.inverted > 0 || mesh.hexes.empty()) return r;
  r.ran = true;
  const Hex_mesh start = mesh;
  auto t = Clock::now();

  Untangle_options energy;
  energy.sliding_weight = o.sliding_weight;
  energy.coverage_weight = o.coverage_weight;
  energy.slide_refresh_iterations = 10;
  untangle_sliding(mesh, surface, curves, role, energy);
  smooth(mesh, surface, curves, role);
  polish(mesh, surface, curves, role);
  r.seconds_energy = seconds_since(t);

  t = Clock::now();
  r.reverted = put_back_below(mesh, start, r.before.min);
  r.seconds_guard = seconds_since(t);

  t = Clock::now();
  const Hex_mesh guarded = mesh;
  Smoothing_options mean;
  mean.hold_minimum = true;
  smooth(mesh, surface, curves, role, mean);
  polish(mesh, surface, curves, role);
  // The smoothing's and the polish's rule lets a minimum within 1e-9 of
  // the old one count as a tie: what that lost is put back, exactly.
  r.reverted += put_back_below(mesh, guarded, r.before.min);
  r.after = summarize_quality(mesh);
  r.seconds_mean = seconds_since(t);
  return r;
}

}  // namespace hexcmap
