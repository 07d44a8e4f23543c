#include "hexcmap/geometry/hex_rings.h"

#include <cstdint>

namespace hexcmap {

void grow_by_hex_rings(const Hex_mesh& mesh, std::vector<char>& in, int rings) {
  if (rings <= 0) return;
  const std::vector<std::vector<std::uint32_t>> hexes_at = hexes_at_vertices(mesh);
  std::vector<std::uint32_t> front;
  for (std::uint32_t v = 0; v < in.size(); ++v)
    if (in[v]) front.push_back(v);
  for (int r = 0; r < rings; ++r) {
    std::vector<std::uint32_t> next;
    for (const std::uint32_t v : front)
      for (const std::uint32_t h : hexes_at[v])
        for (const std::uint32_t w : mesh.hexes[h])
          if (!in[w]) in[w] = 1, next.push_back(w);
    front = std::move(next);
  }
}

}  // namespace hexcmap
