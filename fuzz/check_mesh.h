// The postcondition every successful parse must meet; a violation is a bug,
// reported to libFuzzer as a crash.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hexcmap/core/hex_mesh.h"
#include "hexcmap/io/read_report.h"

namespace hexcmap::fuzz {

[[noreturn]] inline void violated(const char* what) {
  std::fprintf(stderr, "Hex_mesh invariant violated: %s\n", what);
  std::abort();
}

inline void check_mesh(const Hex_mesh& m, const io::Read_report& r) {
  if (m.hexes.empty()) violated("no hexes");
  if (r.format.empty()) violated("report.format empty");
  std::vector<bool> used(m.points.size(), false);
  for (const Hex_vertices& h : m.hexes)
    for (int i = 0; i < 8; ++i) {
      if (h[i] >= m.points.size()) violated("id out of range");
      for (int j = 0; j < i; ++j)
        if (h[i] == h[j]) violated("repeated vertex");
      used[h[i]] = true;
    }
  for (bool u : used)
    if (!u) violated("unused vertex");
  for (const Point3& p : m.points)
    for (double c : p)
      if (!std::isfinite(c)) violated("non-finite coordinate");
}

}  // namespace hexcmap::fuzz
