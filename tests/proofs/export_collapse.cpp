// export_collapse -- the cases of the differential test of collapse_sheet
// against the Coq model (proofs/Sheet_collapse.v, extracted to OCaml and run
// by tests/proofs/diff_collapse.ml).
//
// For case k = 0 .. N-1 it generates a mesh (grids, pillowed grids, singular
// columns and tori, pillowed box pairs, twisted O-grid rings; random
// relabeling and hex frames), builds the map, picks a random dart e and
// writes the map before (darts in index form 24 hex + slot), e, and what the
// code does with the sheet of e: collapse_sheet (checked, rolled back on a
// failed postcondition) and collapse_sheet_unchecked (the bare contractions),
// with the map after each.  The model reads the map before and e only.
// A last case is the slit map of proofs/Sheet_cells.v (slit_mesh).
//
// Usage: export_collapse N [seed] > cases.txt
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/hex_index.h"
#include "hexcmap/collapse/collapse.h"
#include "hexcmap/generate/generators.h"
#include "hexcmap/sheets/sheets.h"

namespace {

using namespace hexcmap;

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s.empty() ? "-" : s;
}

/// The map as n and the beta1, beta2, beta3 arrays (-1: free).  Darts are
/// numbered 24 hex + slot (Dart_data) when that numbers them 0 .. n-1, each
/// once (a valid map after renumber); else in container order ("enumerated").
void write_map(std::ostream& os, const char* tag, const Hex_map& map) {
  const Lcc& m = map.lcc;
  std::vector<Dart_const> darts;
  for (auto it = m.darts().begin(); it != m.darts().end(); ++it) darts.push_back(it);
  const std::size_t n = darts.size();
  std::unordered_map<const void*, long> index;
  bool by_slot = true;
  std::vector<char> seen(n, 0);
  for (const Dart_const d : darts) {
    const std::uint64_t x = 24ull * m.info(d).hex + m.info(d).slot;
    if (x >= n || seen[x]) by_slot = false;
    else seen[x] = 1;
  }
  for (std::size_t i = 0; i < n; ++i)
    index[&*darts[i]] = by_slot ? static_cast<long>(24ull * m.info(darts[i]).hex + m.info(darts[i]).slot)
                                : static_cast<long>(i);
  std::vector<long> beta[3];
  for (int i = 1; i <= 3; ++i) {
    beta[i - 1].assign(n, -1);
    for (const Dart_const d : darts)
      if (!m.is_free(d, i)) beta[i - 1][index[&*d]] = index.at(&*m.beta(d, i));
  }
  os << tag << ' ' << n << ' ' << (by_slot ? "slots" : "enumerated") << '\n';
  for (int i = 0; i < 3; ++i) {
    for (std::size_t x = 0; x < n; ++x) os << (x ? " " : "") << beta[i][x];
    os << '\n';
  }
}

Hex_mesh generated(std::size_t k, std::mt19937_64& rng, std::string& what) {
  const auto pick = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  Hex_mesh m;
  switch (k % 6) {
    case 0: {
      const int a = pick(1, 4), b = pick(1, 4), c = pick(1, 4);
      m = generate::grid(a, b, c);
      what = "grid " + std::to_string(a) + "x" + std::to_string(b) + "x" + std::to_string(c);
      break;
    }
    case 1: {
      const int a = pick(3, 4), b = pick(3, 4), c = pick(2, 4);
      m = generate::grid(a, b, c);
      const double hx = pick(1, 2) + 0.5, hz = pick(1, c - 1) + 0.5;
      const bool ok = generate::pillow_box(m, {0.5, 0.5, 0.5}, {hx, 2.5, hz});
      what = "pillowed grid " + std::to_string(a) + "x" + std::to_string(b) + "x" + std::to_string(c) +
             (ok ? "" : " (not pillowed)");
      break;
    }
    case 2: {
      const int n = std::vector<int>{3, 5, 6}[pick(0, 2)], s = pick(1, 2), l = pick(1, 4);
      m = generate::singular_column(n, s, l);
      what = "singular column " + std::to_string(n) + "/" + std::to_string(s) + "/" + std::to_string(l);
      break;
    }
    case 3: {
      const int n = pick(0, 1) ? 3 : 5, seg = pick(3, 5);
      m = generate::singular_torus(n, 1, seg);
      what = "singular torus " + std::to_string(n) + "/1/" + std::to_string(seg);
      break;
    }
    case 4: {
      const int h = pick(1, 2), off = pick(0, 2);
      m = generate::offset_pillow_pair(1, h, off);
      what = "offset pillow pair 1/" + std::to_string(h) + "/" + std::to_string(off);
      break;
    }
    default: {
      const int seg = pick(3, 4), q = pick(0, 3);
      m = generate::twisted_ogrid_ring(1, 1, seg, q);
      what = "twisted o-grid ring 1/1/" + std::to_string(seg) + "/" + std::to_string(q);
      break;
    }
  }
  generate::random_relabeling(m, rng);
  generate::random_hex_frames(m, rng);
  return m;
}

/// Six unit cubes, as slit_map of proofs/Sheet_cells.v: h0 at (0,0,0) and h1
/// at (0,1,0) form a sheet along z, h2, h3 sit on their top caps and h4, h5
/// under their bottom caps; h3 and h5 have their own corners on the plane
/// y = 1 away from the sheet, so h2-h3 and h4-h5 are not glued (a slit).  The
/// bare contractions split the merged vertices and edges at the slit and chi
/// goes from 1 to 2: collapse_sheet must roll back, checked_collapse refuse.
Hex_mesh slit_mesh() {
  Hex_mesh m;
  std::unordered_map<std::string, std::uint32_t> ids;
  const auto at = [&](int x, int y, int z, bool own) {
    const std::string key = std::to_string(x) + ' ' + std::to_string(y) + ' ' + std::to_string(z) + (own ? "'" : "");
    const auto [it, fresh] = ids.emplace(key, static_cast<std::uint32_t>(m.points.size()));
    if (fresh) m.points.push_back({double(x), double(y), double(z)});
    return it->second;
  };
  // Corners in VTK order; `own` gives h3 and h5 their corners at y = 1
  // that are not on the sheet's caps.
  const auto cube = [&](int x, int y, int z, bool own) {
    const auto v = [&](int dx, int dy, int dz) { return at(x + dx, y + dy, z + dz, own && dy == 0 && (dz == 1) == (z > 0)); };
    m.hexes.push_back({v(0, 0, 0), v(1, 0, 0), v(1, 1, 0), v(0, 1, 0), v(0, 0, 1), v(1, 0, 1), v(1, 1, 1), v(0, 1, 1)});
  };
  cube(0, 0, 0, false);
  cube(0, 1, 0, false);
  cube(0, 0, 1, false);
  cube(0, 1, 1, true);
  cube(0, 0, -1, false);
  cube(0, 1, -1, true);
  return m;
}

/// Writes case k: the map before, the edge dart e, and what collapse_sheet
/// and collapse_sheet_unchecked do with the sheet of e.
void write_case(std::size_t k, const std::string& what, Hex_mesh mesh, Hex_index::Idx e) {
  Hex_map checked, raw;
  build_hex_map(mesh, checked);
  build_hex_map(mesh, raw);
  std::cout << "case " << k << ' ' << what << '\n';
  write_map(std::cout, "before", checked);
  std::cout << "edge " << e << '\n';
  const Collapse_report r = collapse_sheet(checked, sheet_of(checked, dart_of(checked, e)));
  const std::string refusal = collapse_refusal(raw, sheet_of(raw, dart_of(raw, e)));
  std::cout << "checked " << (r.done ? "done" : !refusal.empty() ? "refused" : "rolledback") << ' '
            << one_line(r.reason) << '\n';
  if (r.done) write_map(std::cout, "after", checked);
  const std::string why = collapse_sheet_unchecked(raw, sheet_of(raw, dart_of(raw, e)));
  std::cout << "raw " << (why.empty() ? "done" : why == refusal ? "refused" : "failed") << ' ' << one_line(why) << '\n';
  if (why.empty()) write_map(std::cout, "after", raw);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t cases = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 600;
  const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 23;
  std::ios::sync_with_stdio(false);
  std::cout << "cases " << cases + 1 << '\n';
  for (std::size_t k = 0; k < cases; ++k) {
    std::mt19937_64 rng(seed * 1000003 + k);
    std::string what;
    Hex_mesh mesh = generated(k, rng, what);
    const std::size_t n = 24 * mesh.hexes.size();
    write_case(k, what, mesh, static_cast<Hex_index::Idx>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)));
  }
  // The slit: the edge is a dart of h0 whose sheet is {h0, h1}.
  Hex_mesh slit = slit_mesh();
  Hex_map probe;
  build_hex_map(slit, probe);
  for (Hex_index::Idx e = 0; e < 24; ++e) {
    std::vector<std::uint32_t> hexes = sheet_of(probe, dart_of(probe, e)).hexes;
    std::sort(hexes.begin(), hexes.end());
    if (hexes == std::vector<std::uint32_t>{0, 1}) {
      write_case(cases, "slit", slit, e);
      break;
    }
  }
  std::cout << "end\n";
  return 0;
}
