#include "hexcmap/collapse/refine.h"

#include <unordered_map>
#include <unordered_set>

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {
namespace {

/// The 4 edges of a hex along each local axis, as corner positions: x, y, z.
constexpr int axis_edges[3][4][2] = {{{0, 1}, {3, 2}, {4, 5}, {7, 6}},
                                     {{0, 3}, {1, 2}, {4, 7}, {5, 6}},
                                     {{0, 4}, {1, 5}, {2, 6}, {3, 7}}};

/// The two halves of hex `h` split across `axis`, given the midpoint of
/// each of its 4 edges along that axis (in axis_edges order).
std::array<Hex_vertices, 2> halves(const Hex_vertices& h, int axis, const std::array<std::uint32_t, 4>& m) {
  switch (axis) {
    case 0:
      return {{{h[0], m[0], m[1], h[3], h[4], m[2], m[3], h[7]}, {m[0], h[1], h[2], m[1], m[2], h[5], h[6], m[3]}}};
    case 1:
      return {{{h[0], h[1], m[1], m[0], h[4], h[5], m[3], m[2]}, {m[0], m[1], h[2], h[3], m[2], m[3], h[6], h[7]}}};
    default:
      return {{{h[0], h[1], h[2], h[3], m[0], m[1], m[2], m[3]}, {m[0], m[1], m[2], m[3], h[4], h[5], h[6], h[7]}}};
  }
}

std::size_t components_of(Hex_map& map, const Singularity_structure& s) {
  Base_complex bc;
  extract_base_complex(map, s, bc);
  return bc.error.empty() ? bc.components : 0;
}

}  // namespace

std::string refine_refusal(const Sheet& sheet) {
  if (!sheet.orientable) return "the sheet is non-orientable";
  if (sheet.self_intersecting) return "the sheet is self-intersecting";
  if (sheet.hexes.empty()) return "the sheet has no hex";
  return "";
}

Refine_invariants refine_invariants(Hex_map& map) {
  const Singularity_structure s = extract_singularity(map);
  return {signature(s, false), count_cells(map).euler(), components_of(map, s)};
}

Refine_report refine_sheet(Hex_map& map, const Sheet& sheet, const Refine_invariants* known) {
  Refine_report r;
  r.hexes_before = r.hexes_after = map.number_of_hexes();
  r.reason = refine_refusal(sheet);
  if (!r.reason.empty()) return r;
  const Hex_mesh before = export_hex_mesh(map);
  const Vertex_tags tags_before = vertex_tags(map);
  const Refine_invariants invariants = known ? *known : refine_invariants(map);

  Hex_mesh after = before;
  Vertex_tags tags = tags_before;
  std::unordered_map<std::uint64_t, std::uint32_t> midpoint;
  for (const Dart e : sheet.edges) {
    const std::uint32_t a = vertex_id(map.lcc, e), b = vertex_id(map.lcc, map.lcc.beta(e, 1));
    const auto id = static_cast<std::uint32_t>(after.points.size());
    midpoint.emplace(edge_key(a, b), id);
    const Point3 &pa = after.points[a], &pb = after.points[b];
    after.points.push_back({(pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2});
    tags.flags.push_back(0);
    tags.origin.push_back(tags.origin[a]);
    r.midpoints.push_back({a, b});
  }
  for (const std::uint32_t h : sheet.hexes) {
    const Hex_vertices hv = before.hexes[h];
    int axis = -1;
    std::array<std::uint32_t, 4> m{};
    for (int k = 0; k < 3 && axis < 0; ++k) {
      bool all = true;
      for (int i = 0; i < 4 && all; ++i) {
        const auto it = midpoint.find(edge_key(hv[axis_edges[k][i][0]], hv[axis_edges[k][i][1]]));
        all = it != midpoint.end();
        if (all) m[i] = it->second;
      }
      if (all) axis = k;
    }
    if (axis < 0) {
      r.reason = "hex " + std::to_string(h) + " of the sheet has no 4 parallel edges of it";
      r.midpoints.clear();
      return r;
    }
    const auto [first, second] = halves(hv, axis, m);
    after.hexes[h] = first;
    after.hexes.push_back(second);
  }
  try {
    rebuild_hex_map(map, after, tags);
    const Singularity_structure s1 = extract_singularity(map);
    if (count_cells(map).euler() != invariants.euler) r.reason = "the Euler characteristic changed";
    else if (signature(s1, false) != invariants.signature) r.reason = "the singularity structure changed";
    else if (components_of(map, s1) != invariants.components)
      r.reason = "the number of base-complex components changed";
  } catch (const Build_error& e) {
    r.reason = std::string("the split is not a hex mesh: ") + e.what();
  }
  if (!r.reason.empty()) {
    Hex_mesh back = before;
    rebuild_hex_map(map, back, tags_before);
    r.midpoints.clear();
  }
  r.done = r.reason.empty();
  r.hexes_after = map.number_of_hexes();
  return r;
}

}  // namespace hexcmap
