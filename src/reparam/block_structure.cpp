#include "hexcmap/reparam/block_structure.h"

#include <algorithm>
#include <string>
#include <utility>

namespace hexcmap {
namespace {

std::array<std::uint32_t, 4> sorted_quad(const Hex_vertices& h, int side) {
  std::array<std::uint32_t, 4> q{};
  for (int m = 0; m < 4; ++m) q[m] = h[hex_faces_outward[side][m]];
  std::sort(q.begin(), q.end());
  return q;
}

[[noreturn]] void fail(std::size_t block, const std::string& what) {
  throw Block_structure_error("block structure: block " + std::to_string(block) + ": " + what);
}

}  // namespace

std::vector<std::uint32_t> quad_partners(const Hex_mesh& mesh) {
  const std::size_t n = mesh.hexes.size() * 6;
  std::vector<std::pair<std::array<std::uint32_t, 4>, std::uint32_t>> keys(n);
  for (std::size_t q = 0; q < n; ++q) keys[q] = {sorted_quad(mesh.hexes[q / 6], static_cast<int>(q % 6)), static_cast<std::uint32_t>(q)};
  std::sort(keys.begin(), keys.end());
  std::vector<std::uint32_t> partner(n, ~0u);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (keys[i].first == keys[i + 1].first) {
      partner[keys[i].second] = keys[i + 1].second;
      partner[keys[i + 1].second] = keys[i].second;
      ++i;
    }
  return partner;
}

Block_partition block_partition_of(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks) {
  const std::vector<std::vector<std::uint32_t>> at = hexes_at_vertices(mesh);
  const std::vector<std::uint32_t> partner = quad_partners(mesh);
  Block_partition p;
  p.block_of_hex.assign(mesh.hexes.size(), ~0u);
  // The lattice faces of a cell: (direction d = 2 axis + side, its 4 corner
  // positions dx + 2 dy + 4 dz).
  std::array<std::array<int, 4>, 6> cell_face{};
  for (int d = 0; d < 6; ++d) {
    int m = 0;
    for (int c = 0; c < 8; ++c)
      if ((c >> (d / 2) & 1) == d % 2) cell_face[d][m++] = c;
  }
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block_lattice& l = blocks[b];
    for (const int s : l.size)
      if (s < 1) fail(b, "a size below 1");
    if (l.vertices.size() != static_cast<std::size_t>(l.size[0] + 1) * (l.size[1] + 1) * (l.size[2] + 1))
      fail(b, "holds " + std::to_string(l.vertices.size()) + " vertex ids, not (a+1)(b+1)(c+1)");
    for (const std::uint32_t v : l.vertices)
      if (v >= mesh.points.size()) fail(b, "vertex id " + std::to_string(v) + " is not a vertex of the mesh");
  }
  struct Cell_face {
    std::uint32_t quad;
    std::size_t block;
  };
  std::vector<Cell_face> lattice_boundary;  // quads on a lattice's boundary, checked once every hex has its block
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const Block_lattice& l = blocks[b];
    for (int k = 0; k < l.size[2]; ++k)
      for (int j = 0; j < l.size[1]; ++j)
        for (int i = 0; i < l.size[0]; ++i) {
          std::array<std::uint32_t, 8> corner{};
          for (int c = 0; c < 8; ++c) corner[c] = l.at(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2));
          std::array<std::uint32_t, 8> sorted = corner;
          std::sort(sorted.begin(), sorted.end());
          std::uint32_t hex = ~0u;
          for (const std::uint32_t h : at[corner[0]]) {
            Hex_vertices v = mesh.hexes[h];
            std::sort(v.begin(), v.end());
            if (std::equal(v.begin(), v.end(), sorted.begin())) hex = h;
          }
          if (hex == ~0u)
            fail(b, "cell (" + std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) + ") is no hex of the mesh");
          if (p.block_of_hex[hex] != ~0u) fail(b, "hex " + std::to_string(hex) + " is in two blocks");
          p.block_of_hex[hex] = static_cast<std::uint32_t>(b);
          const std::array<int, 3> cell{i, j, k};
          for (int d = 0; d < 6; ++d) {
            if (cell[d / 2] != (d % 2 ? l.size[d / 2] - 1 : 0)) continue;  // not on the lattice's boundary
            std::array<std::uint32_t, 4> q{};
            for (int m = 0; m < 4; ++m) q[m] = corner[cell_face[d][m]];
            std::sort(q.begin(), q.end());
            for (int side = 0; side < 6; ++side)
              if (sorted_quad(mesh.hexes[hex], side) == q) lattice_boundary.push_back({hex * 6 + static_cast<std::uint32_t>(side), b});
          }
        }
  }
  for (std::size_t h = 0; h < p.block_of_hex.size(); ++h)
    if (p.block_of_hex[h] == ~0u) throw Block_structure_error("block structure: hex " + std::to_string(h) + " is in no block");
  for (const Cell_face& f : lattice_boundary) {
    const std::uint32_t other = partner[f.quad];
    if (other != ~0u && p.block_of_hex[other / 6] == f.block) p.cut_quads.push_back(f.quad);
  }
  return p;
}

}  // namespace hexcmap
