#include "hexcmap/cmap/split_nonmanifold.h"

#include <algorithm>
#include <sstream>

#include "face_matching.h"
#include "hexcmap/cmap/build_error.h"

namespace hexcmap {

std::string Split_report::summary() const {
  if (!changed()) return "";
  std::ostringstream s;
  s << "non-manifold input split: " << split_vertices.size() << " vertices duplicated (" << copy_of.size()
    << " copies appended from id " << first_copy << ")";
  for (std::size_t i = 0; i < split_vertices.size() && i < 8; ++i) s << (i ? ", " : ": ") << split_vertices[i];
  if (split_vertices.size() > 8) s << ", ...";
  if (!pinched_edges.empty()) {
    s << "; " << pinched_edges.size() << " pinched edges";
    for (std::size_t i = 0; i < pinched_edges.size() && i < 8; ++i)
      s << (i ? ", " : ": ") << "(" << pinched_edges[i].first << " " << pinched_edges[i].second << ")";
    if (pinched_edges.size() > 8) s << ", ...";
  }
  return s.str();
}

Split_report split_nonmanifold(Hex_mesh& mesh) {
  const detail::Face_matching matching = detail::match_faces(mesh);
  const detail::Star_classes classes = detail::star_classes(mesh, matching);
  const std::size_t nh = mesh.hexes.size();
  Split_report r;
  r.first_copy = static_cast<std::uint32_t>(mesh.points.size());
  // Pinched edges, by their ids before the split: two edge classes, one pair.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edge_classes;
  for (std::uint32_t e = 0; e < 12 * nh; ++e)
    if (classes.edge[e] == e) {
      const auto& h = mesh.hexes[e / 12];
      const auto& ends = hex_edges[e % 12];
      edge_classes.emplace_back(edge_key(h[ends[0]], h[ends[1]]), e);
    }
  std::sort(edge_classes.begin(), edge_classes.end());
  for (std::size_t i = 1; i < edge_classes.size(); ++i)
    if (edge_classes[i].first == edge_classes[i - 1].first &&
        (r.pinched_edges.empty() ||
         r.pinched_edges.back() != std::pair<std::uint32_t, std::uint32_t>(
                                       static_cast<std::uint32_t>(edge_classes[i].first >> 32),
                                       static_cast<std::uint32_t>(edge_classes[i].first))))
      r.pinched_edges.emplace_back(static_cast<std::uint32_t>(edge_classes[i].first >> 32),
                                   static_cast<std::uint32_t>(edge_classes[i].first));
  // One id per corner class: the first class of a vertex (its lowest corner,
  // i.e. lowest hex) keeps the id, the others are numbered on in corner order.
  std::vector<std::uint32_t> id_of_class(8 * nh, detail::no_face);
  std::vector<std::uint8_t> kept(mesh.points.size(), 0);
  for (std::uint32_t c = 0; c < 8 * nh; ++c) {
    if (classes.corner[c] != c) continue;  // roots are the smallest corners: met first
    const std::uint32_t v = mesh.hexes[c / 8][c % 8];
    if (!kept[v]) {
      kept[v] = 1;
      id_of_class[c] = v;
    } else {
      id_of_class[c] = r.first_copy + static_cast<std::uint32_t>(r.copy_of.size());
      r.copy_of.push_back(v);
    }
  }
  auto new_id = [&](std::uint32_t corner) { return id_of_class[classes.corner[corner]]; };
  // An edge pinched with both ends' fans connected is not mended by the
  // split: say so, in the ids before it, and leave the mesh as it was.
  auto new_ends = [&](std::uint32_t e) {
    const auto& ends = hex_edges[e % 12];
    return edge_key(new_id(8 * (e / 12) + ends[0]), new_id(8 * (e / 12) + ends[1]));
  };
  for (std::size_t i = 1; i < edge_classes.size(); ++i)
    for (std::size_t j = i; j > 0 && edge_classes[j - 1].first == edge_classes[i].first; --j)
      if (new_ends(edge_classes[j - 1].second) == new_ends(edge_classes[i].second))
        throw Build_error("non-manifold edge (" + std::to_string(edge_classes[i].first >> 32) + " " +
                          std::to_string(edge_classes[i].first & 0xffffffffu) + "): hexes " +
                          std::to_string(edge_classes[j - 1].second / 12) + " and " +
                          std::to_string(edge_classes[i].second / 12) +
                          " meet along it in two fans joined at both of its ends; splitting vertices "
                          "cannot separate them");
  for (const std::uint32_t v : r.copy_of) mesh.points.push_back(mesh.points[v]);
  for (std::uint32_t c = 0; c < 8 * nh; ++c) mesh.hexes[c / 8][c % 8] = new_id(c);
  r.split_vertices = r.copy_of;
  std::sort(r.split_vertices.begin(), r.split_vertices.end());
  r.split_vertices.erase(std::unique(r.split_vertices.begin(), r.split_vertices.end()), r.split_vertices.end());
  return r;
}

}  // namespace hexcmap
