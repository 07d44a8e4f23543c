#include "hexcmap/report/base_complex_info.h"

#include "hexcmap/base_complex/base_complex.h"
#include "hexcmap/cmap/build.h"
#include "hexcmap/cmap/topology.h"
#include "stage_clock.h"

namespace hexcmap {

Base_complex_info analyze_base_complex(Hex_mesh& mesh, const Stage_callback& on_stage) {
  Base_complex_info info;
  Stage_clock clock(info.times, on_stage);
  Hex_map h;
  info.warnings = clock.run("build", [&] { return build_hex_map(mesh, h); }).warnings;
  // The builder's postcondition is a valid map (V1..V6, checked on every
  // generated and published mesh by the tests and by `hexcmap info`); B2
  // compares chi(B) with chi(H) taken from H's boundary.
  const Singularity_structure s = clock.run("singularity", [&] { return extract_singularity(h); });
  Base_complex bc;
  clock.run("base-complex", [&] { extract_base_complex(h, s, bc); return 0; });
  const Base_complex_report r = clock.run("invariants", [&] { return check_base_complex(bc, h, s); });
  info.hexes = h.number_of_hexes();
  info.nodes = bc.nodes;
  info.edges = bc.edges;
  info.faces = bc.faces;
  info.components = bc.components;
  info.blocks = bc.blocks.size();
  info.cut_surfaces = bc.cut_surfaces;
  info.singular_edges = bc.singular_edges;
  info.regular_edges = bc.regular_edges;
  info.euler = bc.euler;
  info.euler_mesh = bc.error.empty() ? mesh_euler_from_boundary(bc, h) : 0;
  info.valid = r.ok();
  info.validity = r.ok() ? "valid" : r.failed;
  info.hex_component = bc.hex_component;
  info.hex_block = bc.hex_block;
  if (bc.error.empty()) {
    const Lcc& bm = bc.map.lcc;
    for (auto it = bm.one_dart_per_cell<1>().begin(); it != bm.one_dart_per_cell<1>().end(); ++it) {
      B_edge_line l;
      const auto chain = edge_chain(bc, h, it);
      for (const Dart d : chain) l.line.vertices.push_back(vertex_id(h.lcc, d));
      l.line.vertices.push_back(vertex_id(h.lcc, h.lcc.beta(chain.back(), 1)));
      const Edge_valence e = edge_valence(h.lcc, chain.front());
      l.singular = e.irregular();
      l.valence = e.valence;
      l.boundary = e.boundary;
      info.b_edges.push_back(std::move(l));
    }
    for (std::uint32_t b = 0; b < bc.blocks.size(); ++b) {
      Block_lattice lattice;
      lattice.size = bc.blocks[b].size;
      lattice.vertices.resize(static_cast<std::size_t>(lattice.size[0] + 1) * (lattice.size[1] + 1) * (lattice.size[2] + 1));
      const std::vector<Dart> hexes = block_hexes(bc, h, b);
      const int a = lattice.size[0], bb = lattice.size[1];
      for (std::size_t n = 0; n < hexes.size(); ++n) {
        const int i = static_cast<int>(n % a), j = static_cast<int>(n / a % bb), k = static_cast<int>(n / a / bb);
        const auto corners = hex_corners(h.lcc, hexes[n]);
        for (int c = 0; c < 8; ++c)
          lattice.vertices[lattice.index(i + (c & 1), j + (c >> 1 & 1), k + (c >> 2))] = corners[lattice_corner[c]];
      }
      info.block_lattices.push_back(std::move(lattice));
    }
  }
  info.singularity_signature = signature(s, false);
  return info;
}

}  // namespace hexcmap
