#include "hexcmap/report/mesh_info.h"

#include <chrono>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "hexcmap/cmap/validity.h"
#include "hexcmap/singularity/singularity.h"

namespace hexcmap {
namespace {

class Stage_clock {
 public:
  Stage_clock(Mesh_info& info, const Stage_callback& cb) : info_(info), cb_(cb) {}
  template <class F>
  auto run(const std::string& stage, F&& f) {
    if (cb_) cb_(stage);
    const auto t0 = std::chrono::steady_clock::now();
    struct Record {
      Mesh_info& info;
      const std::string& stage;
      std::chrono::steady_clock::time_point t0;
      ~Record() {
        info.times.push_back(
            {stage, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()});
      }
    } record{info_, stage, t0};
    return f();
  }

 private:
  Mesh_info& info_;
  const Stage_callback& cb_;
};

}  // namespace

Mesh_info analyze_mesh(Hex_mesh& mesh, const Stage_callback& on_stage) {
  Mesh_info info;
  Stage_clock clock(info, on_stage);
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
  info.valence_histogram = s.histogram;
  info.irregular_edges = s.irregular_edges;
  info.singular_nodes = s.singular_nodes;
  info.open_curves = s.open_curves;
  info.closed_curves = s.closed_curves;
  info.curves_by_type = s.curves_by_type;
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
