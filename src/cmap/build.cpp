#include "hexcmap/cmap/build.h"

#include <algorithm>
#include <array>
#include <exception>
#include <thread>

#include "face_matching.h"
#include "hexcmap/cmap/local_hex.h"

namespace hexcmap {
namespace {

/// One vertex attribute per mesh vertex, with Vertex_data (id, 0, id).
void create_vertices(const Hex_mesh& mesh, Hex_map& map) {
  Lcc& m = map.lcc;
  map.vertices.reserve(mesh.points.size());
  for (std::uint32_t v = 0; v < mesh.points.size(); ++v) {
    const auto& p = mesh.points[v];
    map.vertices.push_back(m.create_vertex_attribute(Map_point(p[0], p[1], p[2])));
    m.info_of_attribute<0>(map.vertices.back()) = Vertex_data{v, 0, v};
  }
}

/// Creates the 24 darts of hex h, linked by beta1 and beta2, and registers it.
void create_hex(const Hex_mesh& mesh, std::uint32_t h, Hex_map& map, std::array<Dart, 24>& d) {
  Lcc& m = map.lcc;
  const auto& hv = mesh.hexes[h];
  for (int s = 0; s < 24; ++s) {
    d[s] = m.create_dart(map.vertices[hv[local_hex::origin(s)]]);
    m.info(d[s]) = Dart_data{h, static_cast<std::uint32_t>(s)};
  }
  for (int s = 0; s < 24; ++s) {
    m.basic_link_beta_1(d[s], d[local_hex::next(s)]);
    if (local_hex::beta2[s] > s) m.basic_link_beta_for_involution<2>(d[s], d[local_hex::beta2[s]]);
  }
  map.hex_darts.push_back(d[0]);
}

/// Creates the darts of every hex and links beta1, beta2 and, across the
/// matched quads, beta3.  \pre the matching is consistent and oriented.
void create_darts(const Hex_mesh& mesh, const detail::Face_matching& matching, Hex_map& map) {
  Lcc& m = map.lcc;
  create_vertices(mesh, map);
  map.hex_darts.reserve(mesh.hexes.size());
  std::array<Dart, 24> d;
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h) {
    const auto& hv = mesh.hexes[h];
    create_hex(mesh, h, map, d);
    // Glue to the already built neighbours: the dart a->b of this quad meets
    // the dart b->a of the neighbour's quad.
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t o = matching.opposite[6 * h + f];
      if (o == detail::no_face || o / 6 > h) continue;
      const auto& nv = mesh.hexes[o / 6];
      const Dart other_first = dart_at_slot(m, map.hex_darts[o / 6], 4 * static_cast<int>(o % 6));
      for (int i = 0; i < 4; ++i) {
        const int s = 4 * f + i;
        Dart e = other_first;
        for (int j = 0; j < 4; ++j, e = m.beta(e, 1)) {
          const int t = 4 * static_cast<int>(o % 6) + j;
          if (nv[local_hex::origin(t)] == hv[local_hex::target(s)] &&
              nv[local_hex::target(t)] == hv[local_hex::origin(s)]) {
            m.basic_link_beta_for_involution<3>(d[s], e);
            break;
          }
        }
      }
    }
  }
}

/// Records the face counts of `mesh` in `report` when `boundary` of its
/// hex faces lie on the boundary: each interior face is two hex faces.
void record_face_counts(const Hex_mesh& mesh, std::size_t boundary, Build_report& report) {
  report.boundary_faces = boundary;
  report.interior_faces = (6 * mesh.hexes.size() - boundary) / 2;
}

}  // namespace

Build_report build_hex_map(Hex_mesh& mesh, Hex_map& map) {
  map.clear();
  Build_report report;
  detail::Face_matching matching = detail::match_faces(mesh);
  report.reoriented_hexes = detail::orient_consistently(mesh, matching, report.warnings);
  if (report.reoriented_hexes > 0) matching = detail::match_faces(mesh);
  // The manifold check reads only the arrays: run it on the second core
  // while this one creates the darts (both are ~1/3 of the build).
  std::exception_ptr manifold_error;
  std::thread manifold([&] {
    try {
      detail::check_manifold(mesh, matching);
    } catch (...) {
      manifold_error = std::current_exception();
    }
  });
  struct Join {
    std::thread& t;
    ~Join() { if (t.joinable()) t.join(); }
  } join{manifold};
  record_face_counts(mesh, matching.boundary_faces, report);

  create_darts(mesh, matching, map);
  manifold.join();
  if (manifold_error) {
    map.clear();
    std::rethrow_exception(manifold_error);
  }
  return report;
}

Build_report build_glued_hex_map(const Hex_mesh& mesh, const std::vector<std::uint32_t>& opposite,
                                 Hex_map& map) {
  map.clear();
  Build_report report;
  detail::Face_matching matching{opposite, 0};
  detail::check_given_matching(mesh, matching);
  detail::check_manifold(mesh, matching, /*allow_multi_edges=*/true);
  record_face_counts(mesh, matching.boundary_faces, report);
  create_darts(mesh, matching, map);
  return report;
}

Build_report build_dart_glued_hex_map(const Hex_mesh& mesh, const std::vector<std::uint32_t>& beta3,
                                      Hex_map& map) {
  map.clear();
  Build_report report;
  record_face_counts(mesh, detail::check_dart_gluing(mesh, beta3), report);
  create_vertices(mesh, map);
  map.hex_darts.reserve(mesh.hexes.size());
  std::vector<Dart> darts(beta3.size());
  std::array<Dart, 24> d;
  for (std::uint32_t h = 0; h < mesh.hexes.size(); ++h) {
    create_hex(mesh, h, map, d);
    std::copy(d.begin(), d.end(), darts.begin() + 24 * std::size_t{h});
  }
  for (std::uint32_t x = 0; x < beta3.size(); ++x)
    if (beta3[x] != detail::no_face && beta3[x] > x)
      map.lcc.basic_link_beta_for_involution<3>(darts[x], darts[beta3[x]]);
  return report;
}

void rebuild_hex_map(Hex_map& map, Hex_mesh& arrays, const Vertex_tags& tags) {
  build_hex_map(arrays, map);
  set_vertex_tags(map, tags);
}

}  // namespace hexcmap
