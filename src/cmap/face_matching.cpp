#include "face_matching.h"

#include <algorithm>
#include <numeric>
#include <sstream>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/local_hex.h"

namespace hexcmap::detail {
namespace {

using Key = std::array<std::uint32_t, 4>;

Key face_vertices(const Hex_mesh& mesh, std::uint32_t fs) {
  const auto& h = mesh.hexes[fs / 6];
  const auto& o = hex_faces_outward[fs % 6];
  return {h[o[0]], h[o[1]], h[o[2]], h[o[3]]};
}

Key sorted_key(Key k) {
  std::sort(k.begin(), k.end());
  return k;
}

std::string face_name(const Key& k) {
  std::ostringstream s;
  s << "quad (" << k[0] << ' ' << k[1] << ' ' << k[2] << ' ' << k[3] << ')';
  return s.str();
}

std::string id_list(const std::vector<std::uint32_t>& ids, std::size_t shown = 12) {
  std::ostringstream s;
  for (std::size_t i = 0; i < ids.size() && i < shown; ++i) s << (i ? ", " : "") << ids[i];
  if (ids.size() > shown) s << ", ... (" << ids.size() << " in all)";
  return s.str();
}

/// +1 when the two outward cycles run opposite ways (consistent orientation),
/// -1 when they run the same way (one hex mirrored), 0 when the quads share
/// their vertices but not as a cycle (twisted).
int relative_orientation(const Key& a, const Key& b) {
  int j = 0;
  while (b[j] != a[0]) ++j;
  if (b[(j + 1) % 4] == a[3] && b[(j + 2) % 4] == a[2]) return +1;
  if (b[(j + 1) % 4] == a[1] && b[(j + 2) % 4] == a[2]) return -1;
  return 0;
}

/// Signed volume term of quad slot fs (outward order of its hex) for the
/// divergence theorem: 6 x the volume its two triangles cone to the origin.
double outward_volume(const Hex_mesh& mesh, std::uint32_t fs) {
  const Key k = face_vertices(mesh, fs);
  const auto& a = mesh.points[k[0]];
  double v = 0;
  for (int t = 1; t < 3; ++t) {
    const auto& b = mesh.points[k[t]];
    const auto& c = mesh.points[k[t + 1]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v;
}

struct Union_find {
  std::vector<std::uint32_t> parent;
  explicit Union_find(std::size_t n) : parent(n) {
    std::iota(parent.begin(), parent.end(), 0u);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

int position_in_hex(const Hex_vertices& h, std::uint32_t v) {
  for (int i = 0; i < 8; ++i)
    if (h[i] == v) return i;
  return -1;
}

}  // namespace

void check_hex_ids(const Hex_mesh& mesh) {
  const std::size_t nv = mesh.points.size(), nh = mesh.hexes.size();
  for (std::size_t h = 0; h < nh; ++h) {
    const auto& hv = mesh.hexes[h];
    for (int i = 0; i < 8; ++i) {
      if (hv[i] >= nv)
        throw Build_error("hex " + std::to_string(h) + ": vertex id " + std::to_string(hv[i]) +
                          " out of range (" + std::to_string(nv) + " vertices)");
      for (int j = 0; j < i; ++j)
        if (hv[i] == hv[j])
          throw Build_error("hex " + std::to_string(h) + " repeats vertex " +
                            std::to_string(hv[i]));
    }
  }
}

Face_matching match_faces(const Hex_mesh& mesh) {
  const std::size_t nv = mesh.points.size(), nh = mesh.hexes.size();
  if (nh == 0) throw Build_error("the mesh has no hexahedra");
  if (nh > (no_face - 1) / 6) throw Build_error("too many hexahedra for 32-bit ids");
  check_hex_ids(mesh);
  // Bucket the quads by their smallest vertex (CSR), then match inside buckets.
  std::vector<std::uint32_t> start(nv + 1, 0);
  for (std::uint32_t fs = 0; fs < 6 * nh; ++fs) ++start[sorted_key(face_vertices(mesh, fs))[0] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::uint32_t> bucket(6 * nh), fill(start.begin(), start.end() - 1);
  for (std::uint32_t fs = 0; fs < 6 * nh; ++fs)
    bucket[fill[sorted_key(face_vertices(mesh, fs))[0]]++] = fs;
  fill.clear();
  fill.shrink_to_fit();

  Face_matching m;
  m.opposite.assign(6 * nh, no_face);
  std::vector<std::pair<Key, std::uint32_t>> local;
  for (std::size_t v = 0; v < nv; ++v) {
    local.clear();
    for (std::uint32_t i = start[v]; i < start[v + 1]; ++i)
      local.emplace_back(sorted_key(face_vertices(mesh, bucket[i])), bucket[i]);
    std::sort(local.begin(), local.end());
    for (std::size_t i = 0; i < local.size();) {
      std::size_t j = i + 1;
      while (j < local.size() && local[j].first == local[i].first) ++j;
      if (j - i >= 3) {
        std::vector<std::uint32_t> hexes;
        for (std::size_t k = i; k < j; ++k) hexes.push_back(local[k].second / 6);
        throw Build_error(face_name(local[i].first) + " is shared by " +
                          std::to_string(j - i) + " hexes: " + id_list(hexes));
      }
      if (j - i == 2) {
        const std::uint32_t a = local[i].second, b = local[i + 1].second;
        if (a / 6 == b / 6)
          throw Build_error("hex " + std::to_string(a / 6) + " is glued to itself along " +
                            face_name(local[i].first));
        if (relative_orientation(face_vertices(mesh, a), face_vertices(mesh, b)) == 0)
          throw Build_error("hexes " + std::to_string(a / 6) + " and " + std::to_string(b / 6) +
                            " list " + face_name(local[i].first) +
                            " in incompatible vertex orders (twisted quad)");
        m.opposite[a] = b;
        m.opposite[b] = a;
      }
      i = j;
    }
  }
  // Two hexes of a manifold mesh share at most one quad; sharing all six is a
  // duplicated hex.
  for (std::size_t h = 0; h < nh; ++h)
    for (int f = 0; f < 6; ++f) {
      const std::uint32_t o = m.opposite[6 * h + f];
      if (o == no_face || o / 6 < h) continue;
      int count = 0;
      for (int g = 0; g < 6; ++g)
        if (m.opposite[6 * h + g] != no_face && m.opposite[6 * h + g] / 6 == o / 6) ++count;
      if (count >= 2)
        throw Build_error("hexes " + std::to_string(h) + " and " + std::to_string(o / 6) +
                          " share " + std::to_string(count) + " quads" +
                          (count == 6 ? " (duplicate hexes)" : " (not a manifold hex mesh)"));
    }
  m.boundary_faces = static_cast<std::size_t>(
      std::count(m.opposite.begin(), m.opposite.end(), no_face));
  return m;
}

void check_given_matching(const Hex_mesh& mesh, Face_matching& m) {
  check_hex_ids(mesh);
  const std::size_t slots = 6 * mesh.hexes.size();
  if (m.opposite.size() != slots) throw Build_error("gluing table has the wrong size");
  for (std::uint32_t a = 0; a < slots; ++a) {
    const std::uint32_t b = m.opposite[a];
    if (b == no_face) continue;
    if (b >= slots || m.opposite[b] != a)
      throw Build_error("gluing of quad " + std::to_string(a % 6) + " of hex " +
                        std::to_string(a / 6) + " is not symmetric");
    if (a / 6 == b / 6)
      throw Build_error("hex " + std::to_string(a / 6) + " is glued to itself");
    if (sorted_key(face_vertices(mesh, a)) != sorted_key(face_vertices(mesh, b)) ||
        relative_orientation(face_vertices(mesh, a), face_vertices(mesh, b)) != 1)
      throw Build_error("hexes " + std::to_string(a / 6) + " and " + std::to_string(b / 6) +
                        " are glued along quads that are not the same oriented quad");
  }
  m.boundary_faces = static_cast<std::size_t>(std::count(m.opposite.begin(), m.opposite.end(), no_face));
}

std::size_t check_dart_gluing(const Hex_mesh& mesh, const std::vector<std::uint32_t>& beta3) {
  const std::size_t nh = mesh.hexes.size(), nv = mesh.points.size();
  if (beta3.size() != 24 * nh) throw Build_error("dart gluing table has the wrong size");
  for (std::size_t h = 0; h < nh; ++h)
    for (const auto v : mesh.hexes[h])
      if (v >= nv)
        throw Build_error("hex " + std::to_string(h) + ": vertex id " + std::to_string(v) + " out of range (" +
                          std::to_string(nv) + " vertices)");
  auto dart = [](std::uint32_t x) {
    return "hex " + std::to_string(x / 24) + " slot " + std::to_string(x % 24);
  };
  auto vertex = [&](std::uint32_t x, bool at_target) {
    const int s = static_cast<int>(x % 24);
    return mesh.hexes[x / 24][at_target ? local_hex::target(s) : local_hex::origin(s)];
  };
  auto next = [](std::uint32_t x) { return x - x % 24 + static_cast<std::uint32_t>(local_hex::next(x % 24)); };
  auto previous = [](std::uint32_t x) { return x - x % 4 + (x % 4 + 3) % 4; };
  // Corner 8 h + c of each hex, joined across the glued darts: the 0-orbits.
  Union_find corners(8 * nh);
  std::size_t free_quads = 0;
  for (std::uint32_t x = 0; x < beta3.size(); ++x) {
    const std::uint32_t y = beta3[x];
    if (y == no_face) {
      if (x % 4 == 0) ++free_quads;
      if (beta3[next(x)] != no_face)
        throw Build_error(dart(x) + " is 3-free but the next dart of its quad is not");
      continue;
    }
    if (y >= beta3.size() || beta3[y] != x) throw Build_error("the gluing of " + dart(x) + " is not symmetric");
    if (x / 4 == y / 4) throw Build_error(dart(x) + " is glued to a dart of its own quad");
    if (beta3[next(x)] != previous(y))
      throw Build_error("the gluing of " + dart(x) + " and " + dart(y) + " is not quad to quad, reversed");
    if (vertex(x, false) != vertex(y, true) || vertex(x, true) != vertex(y, false))
      throw Build_error(dart(x) + " and " + dart(y) + " are glued but do not join the same vertices reversed");
    corners.unite(8 * (x / 24) + static_cast<std::uint32_t>(local_hex::origin(static_cast<int>(x % 24))),
                  8 * (y / 24) + static_cast<std::uint32_t>(local_hex::target(static_cast<int>(y % 24))));
  }
  std::vector<std::uint32_t> orbit(nv, no_face);
  for (std::uint32_t c = 0; c < 8 * nh; ++c) {
    const std::uint32_t v = mesh.hexes[c / 8][c % 8], o = corners.find(c);
    if (orbit[v] == no_face) orbit[v] = o;
    else if (orbit[v] != o)
      throw Build_error("vertex " + std::to_string(v) + " is two vertices of the gluing: corners of hexes " +
                        std::to_string(orbit[v] / 8) + " and " + std::to_string(c / 8) +
                        " at it are not connected across glued quads");
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (orbit[v] == no_face) throw Build_error("vertex " + std::to_string(v) + " is in no hex");
  return free_quads;
}

std::size_t orient_consistently(Hex_mesh& mesh, const Face_matching& m,
                                std::vector<std::string>& warnings) {
  const std::size_t nh = mesh.hexes.size();
  std::vector<std::int8_t> sign(nh, 0);
  std::vector<std::uint32_t> component, queue;
  std::size_t flipped = 0;
  for (std::uint32_t seed = 0; seed < nh; ++seed) {
    if (sign[seed] != 0) continue;
    // Relative orientation by flooding across glued quads.
    component.clear();
    queue.assign(1, seed);
    sign[seed] = 1;
    while (!queue.empty()) {
      const std::uint32_t h = queue.back();
      queue.pop_back();
      component.push_back(h);
      for (int f = 0; f < 6; ++f) {
        const std::uint32_t o = m.opposite[6 * h + f];
        if (o == no_face) continue;
        const int rel = relative_orientation(face_vertices(mesh, 6 * h + f), face_vertices(mesh, o));
        const std::int8_t want = static_cast<std::int8_t>(sign[h] * rel);
        if (sign[o / 6] == 0) {
          sign[o / 6] = want;
          queue.push_back(o / 6);
        } else if (sign[o / 6] != want) {
          throw Build_error("hex orientations cannot be made consistent around hexes " +
                            std::to_string(h) + " and " + std::to_string(o / 6) +
                            " (non-orientable hex connectivity)");
        }
      }
    }
    // Volume enclosed by the component's boundary, quads oriented as the seed:
    // positive when the seed's vertex order is the geometric one.  This does
    // not depend on interior tangling.
    double volume = 0;
    for (const std::uint32_t h : component)
      for (int f = 0; f < 6; ++f)
        if (m.opposite[6 * h + f] == no_face) volume += sign[h] * outward_volume(mesh, 6 * h + f);
    const std::int8_t mirrored_sign = volume >= 0 ? -1 : 1;
    std::vector<std::uint32_t> mirrored_hexes;
    for (const std::uint32_t h : component)
      if (sign[h] == mirrored_sign) mirrored_hexes.push_back(h);
    if (mirrored_hexes.empty()) continue;
    if (mirrored_hexes.size() < component.size()) {
      std::sort(mirrored_hexes.begin(), mirrored_hexes.end());
      // A hex of the smaller class whose own vertex order encloses a positive
      // volume is not listed mirrored: flipping it would invert it.  It and
      // its neighbour across a quad where the classes meet both lie on the
      // same side of that quad (their outward cycles run the same way): the
      // hexes overlap, the mesh folds there, and no order orients both.
      std::vector<std::uint32_t> folded;
      for (const std::uint32_t h : mirrored_hexes) {
        double own = 0;
        for (int f = 0; f < 6; ++f) own += outward_volume(mesh, 6 * static_cast<std::uint32_t>(h) + f);
        if (own > 0) folded.push_back(h);
      }
      for (const std::uint32_t h : folded)
        for (int f = 0; f < 6; ++f) {
          const std::uint32_t o = m.opposite[6 * h + f];
          if (o == no_face || sign[o / 6] == mirrored_sign) continue;
          throw Build_error("hexes " + std::to_string(h) + " and " + std::to_string(o / 6) +
                            " overlap: both lie on the same side of their shared " +
                            face_name(face_vertices(mesh, 6 * h + f)) +
                            " (each positively oriented in its own vertex order, the quad listed the "
                            "same way round by both), so no vertex order orients them consistently; " +
                            std::to_string(folded.size()) + " of " + std::to_string(component.size()) +
                            " hexes of a connected part fold over their neighbours this way: " +
                            id_list(folded));
        }
      throw Build_error(std::to_string(mirrored_hexes.size()) + " of " +
                        std::to_string(component.size()) +
                        " hexes of a connected part have a vertex order mirrored against their "
                        "neighbours: " + id_list(mirrored_hexes));
    }
    for (const std::uint32_t h : component) mesh.hexes[h] = mirrored(mesh.hexes[h]);
    flipped += component.size();
    warnings.push_back("all " + std::to_string(component.size()) +
                       " hexes of the connected part of hex " + std::to_string(seed) +
                       " had a mirrored vertex order; re-oriented");
  }
  return flipped;
}

Star_classes star_classes(const Hex_mesh& mesh, const Face_matching& m) {
  const std::size_t nh = mesh.hexes.size();
  Union_find corners(8 * nh), edges(12 * nh);
  for (std::uint32_t fs = 0; fs < 6 * nh; ++fs) {
    const std::uint32_t o = m.opposite[fs];
    if (o == no_face || o < fs) continue;
    const auto& h1 = mesh.hexes[fs / 6];
    const auto& h2 = mesh.hexes[o / 6];
    const auto& q = hex_faces_outward[fs % 6];
    for (int i = 0; i < 4; ++i) {
      const int a1 = q[i], b1 = q[(i + 1) % 4];
      const int a2 = position_in_hex(h2, h1[a1]), b2 = position_in_hex(h2, h1[b1]);
      corners.unite(8 * (fs / 6) + a1, 8 * (o / 6) + a2);
      edges.unite(12 * (fs / 6) + local_hex::edge_index(a1, b1),
                  12 * (o / 6) + local_hex::edge_index(a2, b2));
    }
  }
  Star_classes r;
  r.corner.resize(8 * nh);
  r.edge.resize(12 * nh);
  for (std::uint32_t c = 0; c < 8 * nh; ++c) r.corner[c] = corners.find(c);
  for (std::uint32_t e = 0; e < 12 * nh; ++e) r.edge[e] = edges.find(e);
  return r;
}

void check_manifold(const Hex_mesh& mesh, const Face_matching& m, bool allow_multi_edges) {
  const std::size_t nh = mesh.hexes.size();
  const Star_classes classes = star_classes(mesh, m);
  // Each edge class is one edge of the map; two classes on one vertex pair
  // are hexes meeting along an edge with no quad between them.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edge_classes;
  for (std::uint32_t s = 0; s < 12 * nh && !allow_multi_edges; ++s) {
    if (classes.edge[s] != s) continue;
    const auto& h = mesh.hexes[s / 12];
    const auto& e = hex_edges[s % 12];
    const std::uint64_t a = std::min(h[e[0]], h[e[1]]), b = std::max(h[e[0]], h[e[1]]);
    edge_classes.emplace_back(a << 32 | b, s / 12);
  }
  std::sort(edge_classes.begin(), edge_classes.end());
  for (std::size_t i = 1; i < edge_classes.size(); ++i)
    if (edge_classes[i].first == edge_classes[i - 1].first)
      throw Build_error("non-manifold edge (" + std::to_string(edge_classes[i].first >> 32) + " " +
                        std::to_string(edge_classes[i].first & 0xffffffffu) +
                        "): hexes " + std::to_string(edge_classes[i - 1].second) + " and " +
                        std::to_string(edge_classes[i].second) +
                        " meet along it with no quad between them");
  std::vector<std::uint32_t> first_class(mesh.points.size(), no_face);
  for (std::uint32_t c = 0; c < 8 * nh; ++c) {
    if (classes.corner[c] != c) continue;
    const std::uint32_t v = mesh.hexes[c / 8][c % 8];
    if (first_class[v] != no_face)
      throw Build_error("non-manifold vertex " + std::to_string(v) + ": hexes " +
                        std::to_string(first_class[v] / 8) + " and " + std::to_string(c / 8) +
                        " meet only at this vertex");
    first_class[v] = c;
  }
}

}  // namespace hexcmap::detail
