#include "finish_mesh.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include "hexcmap/io/input_error.h"

namespace hexcmap::io::detail {
namespace {

[[noreturn]] void fail_hex(const std::string& name, const Hex_locator& locate, std::size_t h,
                           const std::string& what) {
  const Hex_location at = locate ? locate(h) : Hex_location{h, 0};
  throw Input_error(name, at.line, "hex " + std::to_string(at.number) + ": " + what);
}

}  // namespace

void finish_mesh(Hex_mesh& mesh, const std::string& name, unsigned id_base,
                 const Hex_locator& locate, Read_report& report) {
  const std::size_t n = mesh.points.size();
  constexpr std::uint32_t unused = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> new_id(n, unused);

  for (std::size_t h = 0; h < mesh.hexes.size(); ++h) {
    const Hex_vertices& hex = mesh.hexes[h];
    for (int i = 0; i < 8; ++i) {
      if (hex[i] >= n)
        fail_hex(name, locate, h,
                 "vertex " + std::to_string(std::uint64_t{hex[i]} + id_base) +
                     " is out of range (the file has " + std::to_string(n) + " vertices)");
      for (int j = 0; j < i; ++j)
        if (hex[i] == hex[j])
          fail_hex(name, locate, h,
                   "repeats vertex " + std::to_string(std::uint64_t{hex[i]} + id_base));
      new_id[hex[i]] = 0;  // mark used
    }
  }

  for (std::size_t v = 0; v < n; ++v)
    if (new_id[v] != unused)
      for (const double c : mesh.points[v])
        if (std::fabs(c) > max_coordinate)
          throw Input_error(name, 0,
                            "vertex " + std::to_string(v + id_base) + " has coordinate " + number_text(c) +
                                ", beyond +-" + number_text(max_coordinate) +
                                ", where the geometry computations would overflow; scale the mesh down");

  std::uint32_t next = 0;
  std::size_t first_unused = n;
  for (std::size_t v = 0; v < n; ++v) {
    if (new_id[v] == unused) {
      if (first_unused == n) first_unused = v;
    } else {
      new_id[v] = next++;
    }
  }
  const std::size_t dropped = n - next;
  report.unused_vertices_dropped = dropped;
  if (dropped == 0) return;

  for (std::size_t v = 0; v < n; ++v)
    if (new_id[v] != unused) mesh.points[new_id[v]] = mesh.points[v];  // new_id[v] <= v
  mesh.points.resize(next);
  mesh.points.shrink_to_fit();
  for (Hex_vertices& hex : mesh.hexes)
    for (std::uint32_t& v : hex) v = new_id[v];
  report.warnings.push_back("dropped " + std::to_string(dropped) + " of " + std::to_string(n) +
                            " vertices that no hex uses (first: vertex " +
                            std::to_string(first_unused + id_base) +
                            "); the others are renumbered in file order");
}

std::string number_text(double v) {
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace hexcmap::io::detail
