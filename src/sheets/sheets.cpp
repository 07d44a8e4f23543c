#include "hexcmap/sheets/sheets.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

#include "hexcmap/cmap/edge_ring.h"

namespace hexcmap {
namespace {

/// Walks the class of d: darts closed under beta1 beta1, beta2, beta3, each
/// with a sign that flips at every step.  Calls visit(dart, sign) once per
/// dart; returns false when a dart is met with both signs.
template <class Visit>
bool walk_class(Lcc& m, Dart d, std::unordered_map<const void*, int>& sign, Visit&& visit) {
  bool orientable = true;
  std::vector<std::pair<Dart, int>> stack{{d, 1}};
  sign[&*d] = 1;
  visit(d, 1);
  while (!stack.empty()) {
    const auto [x, sx] = stack.back();
    stack.pop_back();
    const Dart next[3] = {m.beta(x, 1, 1), m.beta(x, 2), m.is_free(x, 3) ? Dart() : m.beta(x, 3)};
    for (int i = 0; i < 3; ++i) {
      if (i == 2 && m.is_free(x, 3)) continue;
      const Dart y = next[i];
      const auto [it, fresh] = sign.try_emplace(&*y, -sx);
      if (fresh) {
        visit(y, -sx);
        stack.push_back({y, -sx});
      } else if (it->second != -sx) {
        orientable = false;
      }
    }
  }
  return orientable;
}

/// The darts around the edge of d with d's origin, one per hex, from a
/// boundary side when the edge is on the boundary.
std::vector<Dart> ring(Lcc& m, Dart d) {
  std::vector<Dart> r;
  for_each_around_edge(m, d, [&](Dart x) { r.push_back(x); });
  return r;
}

}  // namespace

Sheet sheet_of(Hex_map& map, Dart d) {
  Lcc& m = map.lcc;
  std::unordered_map<const void*, int> sign;
  Sheet s;
  std::map<std::uint32_t, int> darts_per_hex;
  std::vector<Dart> members;
  s.orientable = walk_class(m, d, sign, [&](Dart x, int) {
    ++darts_per_hex[hex_id(m, x)];
    members.push_back(x);
  });
  // One dart per edge of the class (the positive one when orientable).
  std::set<const void*> covered;
  for (const Dart x : members) {
    if (covered.count(&*x) || (s.orientable && sign[&*x] < 0)) continue;
    s.edges.push_back(x);
    for (const Dart y : ring(m, x)) covered.insert(&*y), covered.insert(&*m.beta(y, 2));
  }
  for (const auto& [hex, n] : darts_per_hex) {
    s.hexes.push_back(hex);
    if (n > 8) s.self_intersecting = true;
  }
  return s;
}

std::vector<Sheet> extract_sheets(Hex_map& map) {
  Lcc& m = map.lcc;
  std::vector<Sheet> sheets;
  const auto mark = m.get_new_mark();
  for (auto it = m.darts().begin(); it != m.darts().end(); ++it) {
    if (m.is_marked(it, mark)) continue;
    std::unordered_map<const void*, int> sign;
    walk_class(m, it, sign, [&](Dart x, int) { m.mark(x, mark); });
    sheets.push_back(sheet_of(map, it));
  }
  m.negate_mark(mark);  // every dart is in some class: all marked
  m.free_mark(mark);
  return sheets;
}

}  // namespace hexcmap

namespace hexcmap {

std::vector<Base_complex_sheet> base_complex_sheets(Base_complex& bc, Hex_map& h,
                                                    const Singularity_structure& s, double alpha) {
  Hex_map& b = bc.map;  // walked with a mark, which is freed again
  Lcc& bm = b.lcc;
  // Singular curves by hex edge, and the vertices on them.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> curve_length;
  std::set<std::uint32_t> on_curve;
  for (auto [e, end] = boost::edges(s.graph); e != end; ++e) {
    const Singular_curve& c = s.graph[*e];
    for (std::size_t i = 0; i + 1 < c.vertices.size(); ++i)
      curve_length[{std::min(c.vertices[i], c.vertices[i + 1]), std::max(c.vertices[i], c.vertices[i + 1])}] =
          c.darts.size();
    on_curve.insert(c.vertices.begin(), c.vertices.end());
  }
  std::vector<Base_complex_sheet> result;
  for (Sheet& sheet : extract_sheets(b)) {
    Base_complex_sheet r;
    r.blocks = sheet.hexes.size();
    std::set<std::uint32_t> components;
    for (const std::uint32_t block : sheet.hexes) components.insert(bc.blocks[block].component);
    r.outside = bc.components - components.size();
    r.width = edge_chain(bc, h, sheet.edges.front()).size();
    if (!sheet.orientable) r.reason = "non-orientable (Moebius) sheet: no left and right surface";
    else if (sheet.self_intersecting) r.reason = "self-intersecting (entangled) sheet";
    if (sheet.orientable) {
      // F_l at the origins, F_r at the targets of the positive darts.
      std::set<std::pair<std::uint32_t, std::uint32_t>> left_seen, right_seen;
      for (const Dart e : sheet.edges)
        for (const Dart x : ring(bm, e)) {
          const Dart l = bm.beta(x, 0, 2), rr = bm.beta(x, 1, 2);
          if (left_seen.insert({hex_id(bm, l), bm.info(l).slot / 4}).second) {
            r.left.push_back(l);
            r.area += face_quads(bc, h, l).size();
          }
          if (right_seen.insert({hex_id(bm, rr), bm.info(rr).slot / 4}).second) r.right.push_back(rr);
        }
    }
    r.weight = static_cast<double>(r.area) + alpha * static_cast<double>(r.width * r.width) +
               static_cast<double>(r.outside);
    // §4.2 on every parallel B-edge of the middle part.
    for (const Dart e : sheet.edges) {
      if (!r.reason.empty()) break;
      const auto chain = edge_chain(bc, h, e);
      const Edge_valence type = edge_valence(h.lcc, chain.front());
      const std::uint32_t u = vertex_id(h.lcc, chain.front()), w = vertex_id(h.lcc, h.lcc.beta(chain.back(), 1));
      if (!type.irregular()) {
        if (on_curve.count(u) && on_curve.count(w))
          r.reason = "regular B-edge " + std::to_string(u) + "-" + std::to_string(w) +
                     " has both end nodes on singular curves (criterion 1)";
      } else {
        const auto a = vertex_id(h.lcc, chain.front()), c = vertex_id(h.lcc, h.lcc.beta(chain.front(), 1));
        const std::size_t length = curve_length.at({std::min(a, c), std::max(a, c)});
        if (chain.size() >= length)
          r.reason = "singular B-edge " + std::to_string(u) + "-" + std::to_string(w) + " is a whole " +
                     valence_key(type) + " curve (criterion 2)";
      }
    }
    r.candidate = r.reason.empty();
    r.sheet = std::move(sheet);
    result.push_back(std::move(r));
  }
  std::stable_sort(result.begin(), result.end(), [](const auto& x, const auto& y) {
    if (x.candidate != y.candidate) return x.candidate;
    return x.candidate && x.weight < y.weight;
  });
  return result;
}

}  // namespace hexcmap
