#include "hexcmap/report/mesh_info.h"

#include <tuple>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/singularity/singularity.h"
#include "stage_clock.h"

namespace hexcmap {
Mesh_info analyze_mesh(Hex_mesh& mesh, const Stage_callback& on_stage) {
  Mesh_info info;
  Stage_clock clock(info.times, on_stage);
  Hex_map map;
  const Build_report build = clock.run("build", [&] { return build_hex_map(mesh, map); });
  info.warnings = build.warnings;
  Cell_counts cells;
  const Validity_report validity = clock.run("validity", [&] { return check_validity(map, &cells); });
  info.valid = validity.ok();
  info.validity = validity.to_string();
  if (!info.valid) cells = clock.run("cells", [&] { return count_cells(map); });
  info.vertices = cells.vertices;
  info.hexes = cells.hexes;
  info.edges = cells.edges;
  info.faces = cells.faces;
  info.boundary_faces = cells.boundary_faces;
  info.boundary_vertices = cells.boundary_vertices;
  info.euler = cells.euler();
  const Singularity_structure s = clock.run("singularity", [&] { return extract_singularity(map); });
  std::tie(info.valence_histogram, info.irregular_edges, info.singular_nodes, info.open_curves, info.closed_curves,
           info.curves_by_type) =
      std::tie(s.histogram, s.irregular_edges, s.singular_nodes, s.open_curves, s.closed_curves, s.curves_by_type);
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
    const Singular_curve& c = s.graph[*e];
    info.curves.push_back({valence_key(c.type), c.type.valence, c.type.boundary, c.closed,
                           Polyline{c.vertices}});
  }
  clock.run("quality", [&] {
    info.quality = summarize_quality(mesh);
    info.scaled_jacobian = scaled_jacobians(mesh);
    return 0;
  });
  return info;
}

std::vector<std::string> check_hex_mesh(Hex_mesh& mesh) {
  Hex_map map;
  Build_report build = build_hex_map(mesh, map);
  const Validity_report validity = check_validity(map);
  if (!validity.ok()) throw Build_error("invalid map: " + validity.to_string());
  return std::move(build.warnings);
}

}  // namespace hexcmap
