// hexcmap/reparam/volume_map.h -- a region of hexes mapped to parameter
// space the way the re-parameterization (reparam/reparameterize.h, the
// paper's §5.1) maps a block, and mapped back: what the blocks of the
// re-parameterization and the domains of the structure optimization
// (optimize/domains.h, §5.3) are solved and sampled by.  Plain arrays;
// Eigen inside.
//
// The map is piecewise linear over the 24-tet split of each hex (one tet per
// edge of each quad, with the quad's centroid and the hex's, a centroid's
// parameter and position the means of its corners').  Free vertices are
// solved as the weighted mean of their neighbours with the fixed vertices'
// parameters given: Ju-Schaefer-Warren 3D mean value weights over the link
// of a vertex's hexes (each hex's 3 quads away from it, each cut into 4
// triangles at its centroid whose weight goes to the quad's corners), or
// uniform weights over its edge neighbours (a Tutte map).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "hexcmap/core/hex_mesh.h"

namespace hexcmap {

using Param3 = std::array<double, 3>;  ///< a point of parameter space (u, v, w)

/// Hexes over their own vertex numbering.
struct Hex_region {
  std::vector<Point3> position;                       ///< by region vertex
  std::vector<std::array<std::uint32_t, 8>> corners;  ///< by hex: region vertex at lattice corner dx + 2 dy + 4 dz
};

/// The weights solve_region solves with: Ju-Schaefer-Warren mean value
/// weights, or uniform weights over the edge neighbours (see above).
enum class Region_weights { mean_value, uniform };

/// Solves the parameters of the free vertices (fixed[v] == 0): each the
/// weighted mean of its neighbours' (see above), the fixed ones as `param`
/// holds them; `param`'s free entries are the iterative solver's start.
/// Systems over 2000 unknowns by Jacobi-preconditioned BiCGSTAB, sparse LU
/// if that does not converge; smaller ones by sparse LU.
/// \pre param.size() == fixed.size() == region.position.size(); every hex
///      of a free vertex's star is in the region (a free vertex lies inside it)
void solve_region(const Hex_region& region, const std::vector<char>& fixed, std::vector<Param3>& param,
                  Region_weights weights);

/// The region's tets whose parameter-space volume has not the sign of their
/// image in their hex's own unit cube (folded; degenerate ones included).
std::size_t count_region_folds(const Hex_region& region, const std::vector<Param3>& param);

/// Maps parameter points back to space through the region's parameter-space
/// tets: the point's tet is found among bucketed tets (a uniform grid over
/// `extent`, not a scan) and its position interpolated barycentrically; a
/// point no tet holds goes to the tet it is least outside of, its
/// barycentric coordinates clamped, and is reported as clamped.
class Region_sampler {
 public:
  /// `extent`: lower and upper corner of the box the points to map lie in.
  Region_sampler(const Hex_region& region, const std::vector<Param3>& param,
                 const std::array<Param3, 2>& extent = {Param3{0, 0, 0}, Param3{1, 1, 1}});
  ~Region_sampler();
  Region_sampler(const Region_sampler&) = delete;
  Region_sampler& operator=(const Region_sampler&) = delete;
  /// The position of parameter point u; `clamped` says whether no tet held u.
  Point3 at(const Param3& u, bool& clamped) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hexcmap
