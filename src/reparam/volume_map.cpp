#include "hexcmap/reparam/volume_map.h"

#include "hexcmap/reparam/block_structure.h"
#include "param_cells.h"

namespace hexcmap {
namespace {

using namespace param_cells;

constexpr std::uint32_t none = ~0u;

/// The region's parameter-space tets (Hex_split), the centroids after the
/// region's vertices.
Cells<3> region_cells(const Hex_region& region, const std::vector<Param3>& param) {
  Cells<3> c;
  for (std::size_t v = 0; v < region.position.size(); ++v) c.add(param[v], region.position[v]);
  const Hex_split& hs = hex_split();
  c.cells.reserve(region.corners.size() * 24);
  for (const auto& corners : region.corners) {
    std::array<std::uint32_t, 15> local{};
    std::copy(corners.begin(), corners.end(), local.begin());
    for (int f = 0; f < 6; ++f) {
      std::array<std::uint32_t, 4> q{};
      for (int m = 0; m < 4; ++m) q[m] = local[hs.face_corners[f][m]];
      local[8 + f] = c.centroid(q);
    }
    local[14] = c.centroid(corners);
    for (int t = 0; t < 24; ++t) {
      const auto& tet = hs.tets[t];
      c.cells.push_back({local[tet[0]], local[tet[1]], local[tet[2]], local[tet[3]]});
      c.sign.push_back(hs.sign[t]);
    }
  }
  return c;
}

}  // namespace

void solve_region(const Hex_region& region, const std::vector<char>& fixed, std::vector<Param3>& u,
                  Region_weights weights) {
  const bool mean_value = weights == Region_weights::mean_value;
  const std::size_t nv = region.position.size();
  int n = 0;
  const std::vector<int> unknown = number_unknowns(fixed, n);
  // The hexes around each vertex, as hex * 8 + its lattice corner there.
  const Incidences<8> star(nv, region.corners);
  const auto vtk = [&](std::size_t hex, int position) { return region.corners[hex][lattice_corner[position]]; };
  Triplets tr;
  tr.reserve(static_cast<std::size_t>(n) * (mean_value ? 27 : 7));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 3), guess(n, 3);
  std::vector<std::uint32_t> slot(nv, none), nb;
  std::vector<Point3> points;
  std::vector<std::array<std::uint32_t, 4>> quads;
  std::vector<double> w;
  const auto neighbour = [&](std::uint32_t v) {
    if (slot[v] == none) slot[v] = static_cast<std::uint32_t>(nb.size()), nb.push_back(v), points.push_back(region.position[v]);
    return slot[v];
  };
  for (std::uint32_t v = 0; v < nv; ++v) {
    const int r = unknown[v];
    if (r < 0) continue;
    for (int d = 0; d < 3; ++d) guess(r, d) = u[v][d];
    tr.emplace_back(r, r, 1.0);
    nb.clear(), points.clear(), quads.clear();
    for (std::uint32_t s = star.start[v]; s < star.start[v + 1]; ++s) {
      const std::size_t p = star.at[s] / 8;
      const int c = lattice_corner[star.at[s] % 8];  // its core/hex_mesh.h position
      if (mean_value) {
        for (const auto& side : hex_faces_outward) {
          if (std::find(side.begin(), side.end(), c) != side.end()) continue;
          std::array<std::uint32_t, 4> q{};
          for (int m = 0; m < 4; ++m) q[m] = neighbour(vtk(p, side[m]));
          quads.push_back(q);
        }
      } else {
        for (const auto& e : hex_edges)
          if (e[0] == c || e[1] == c) neighbour(vtk(p, e[0] == c ? e[1] : e[0]));
      }
    }
    if (mean_value)
      w = link_weights(region.position[v], points, quads);
    else
      w.assign(nb.size(), 1.0 / static_cast<double>(nb.size()));
    for (std::size_t m = 0; m < nb.size(); ++m) {
      slot[nb[m]] = none;
      if (unknown[nb[m]] >= 0)
        tr.emplace_back(r, unknown[nb[m]], -w[m]);
      else
        for (int d = 0; d < 3; ++d) rhs(r, d) += w[m] * u[nb[m]][d];
    }
  }
  Sparse a(n, n);
  a.setFromTriplets(tr.begin(), tr.end());
  const Eigen::MatrixXd x = solve_system(a, rhs, guess);
  for (std::size_t v = 0; v < nv; ++v)
    if (unknown[v] >= 0) u[v] = {x(unknown[v], 0), x(unknown[v], 1), x(unknown[v], 2)};
}

std::size_t count_region_folds(const Hex_region& region, const std::vector<Param3>& param) {
  const Cells<3> c = region_cells(region, param);
  std::size_t folded = 0;
  for (std::size_t t = 0; t < c.cells.size(); ++t) {
    const auto& q = c.cells[t];
    folded += !(c.sign[t] * volume(c.param[q[0]], c.param[q[1]], c.param[q[2]], c.param[q[3]]) > 0);
  }
  return folded;
}

struct Region_sampler::Impl {
  Cells<3> cells;
  Locator<3> locator;
  Impl(Cells<3> c, const Box<3>& extent) : cells(std::move(c)), locator(cells.param, cells.cells, extent) {}
};

Region_sampler::Region_sampler(const Hex_region& region, const std::vector<Param3>& param,
                               const std::array<Param3, 2>& extent)
    : impl_(std::make_unique<Impl>(region_cells(region, param), extent)) {}

Region_sampler::~Region_sampler() = default;

Point3 Region_sampler::at(const Param3& u, bool& clamped) const {
  const auto [cell, w] = impl_->locator.locate(u, clamped);
  const Cells<3>& c = impl_->cells;
  Point3 p{0, 0, 0};
  for (int m = 0; m < 4; ++m)
    for (int d = 0; d < 3; ++d) p[d] += w[m] * c.position[c.cells[cell][m]][d];
  return p;
}

}  // namespace hexcmap
