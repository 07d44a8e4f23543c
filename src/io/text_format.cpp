#include "text_format.h"

#include <cmath>
#include <stdexcept>

#include "finish_mesh.h"

namespace hexcmap::io::detail {

void check_writable(const std::string& path, const Hex_mesh& mesh,
                    const std::vector<Polyline>& lines) {
  // Refuse to write a file our own readers would reject.
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("cannot write '" + path + "': " + what);
  };
  const std::size_t n = mesh.points.size();
  for (std::size_t v = 0; v < n; ++v)
    for (double c : mesh.points[v])
      if (!std::isfinite(c)) fail("point " + std::to_string(v) + " is not finite");
      else if (std::fabs(c) > max_coordinate)
        fail("point " + std::to_string(v) + " has a coordinate beyond +-1e30, which the readers refuse");
  for (std::size_t h = 0; h < mesh.hexes.size(); ++h)
    for (std::uint32_t v : mesh.hexes[h])
      if (v >= n)
        fail("hex " + std::to_string(h) + " uses vertex " + std::to_string(v) + " but there are " +
             std::to_string(n) + " points");
  for (std::size_t l = 0; l < lines.size(); ++l) {
    if (lines[l].vertices.empty()) fail("polyline " + std::to_string(l) + " is empty");
    for (std::uint32_t v : lines[l].vertices)
      if (v >= n)
        fail("polyline " + std::to_string(l) + " uses vertex " + std::to_string(v) +
             " but there are " + std::to_string(n) + " points");
  }
}

}  // namespace hexcmap::io::detail
