// src/reparam/reparameterize.cpp -- the re-parameterization's entry points,
// its stages in order (Reparameterization::run) and the analysis of the
// partition they start from: the blocks' hexes, the face quads, the mesh
// edges on B-edges and the nodes.  The stages are in the files that
// reparameterization.h lists.
#include "hexcmap/reparam/reparameterize.h"

#include <algorithm>
#include <chrono>
#include <unordered_map>

#include "hexcmap/core/stopwatch.h"
#include "reparameterization.h"

namespace hexcmap {
namespace reparam_detail {
namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

void Reparameterization::check_structure() {
  analyze_mesh();
  for (std::size_t b = 0; b < blocks_.size(); ++b) frame_block(b);
  find_edges();
  find_faces();
}

Reparam_result Reparameterization::run() {
  const auto t0 = Clock::now();
  check_structure();
  for (B_face& f : faces_) parameterize_face(f);
  block_params_.resize(blocks_.size());
  for (std::size_t b = 0; b < blocks_.size(); ++b) parameterize_block(b);
  report_.seconds_parameterization = seconds_since(t0);
  const auto t1 = Clock::now();
  size_groups();
  Reparam_result result = sample();
  report_.seconds_sampling = seconds_since(t1);
  return result;
}

void Reparameterization::analyze_mesh() {
  const std::size_t hexes = mesh_.hexes.size();
  if (block_of_.size() != hexes)
    throw Block_structure_error("block structure: " + std::to_string(block_of_.size()) + " block ids for " +
                                std::to_string(hexes) + " hexes");
  std::uint32_t count = 0;
  for (const std::uint32_t b : block_of_) {
    if (b >= hexes) throw Block_structure_error("block structure: block id " + std::to_string(b) + " with " + std::to_string(hexes) + " hexes");
    count = std::max(count, b + 1);
  }
  blocks_.resize(count);
  position_.resize(hexes);
  for (std::uint32_t h = 0; h < hexes; ++h) {
    Block& k = blocks_[block_of_[h]];
    position_[h] = static_cast<std::uint32_t>(k.hexes.size());
    k.hexes.push_back(h);
  }
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    if (blocks_[b].hexes.empty()) fail(b, "no hexes");
  partner_ = quad_partners(mesh_);
  cut_.assign(hexes * 6, 0);
  for (const std::uint32_t q : partition_.cut_quads) {
    if (q >= hexes * 6) throw Block_structure_error("block structure: cut quad " + std::to_string(q) + " is no quad of the mesh");
    const std::uint32_t o = partner_[q];
    if (o == none || block_of_[o / 6] != block_of_[q / 6])
      fail(block_of_[q / 6], "cut quad " + std::to_string(q) + " does not lie between two of its hexes");
    cut_[q] = cut_[o] = 1;
  }
  struct Edge_info {
    std::uint32_t hexes = 0, face_quads = 0, hex = 0;
    bool boundary = false;
  };
  std::unordered_map<std::uint64_t, Edge_info> info;
  info.reserve(hexes * 4);
  for (std::uint32_t h = 0; h < hexes; ++h)
    for (const auto& e : hex_edges) {
      Edge_info& i = info[edge_key(mesh_.hexes[h][e[0]], mesh_.hexes[h][e[1]])];
      ++i.hexes, i.hex = h;
    }
  for (std::uint32_t q = 0; q < hexes * 6; ++q) {
    if (!is_face_quad(q) || (partner_[q] != none && partner_[q] < q)) continue;  // each face quad once
    const auto& h = mesh_.hexes[q / 6];
    const auto& side = hex_faces_outward[q % 6];
    for (int m = 0; m < 4; ++m) {
      Edge_info& i = info[edge_key(h[side[m]], h[side[(m + 1) % 4]])];
      ++i.face_quads;
      i.boundary = i.boundary || partner_[q] == none;
    }
  }
  std::vector<std::uint32_t> b_edges_at(mesh_.points.size(), 0);
  b_edge_.reserve(info.size() / 4);
  for (const auto& [key, i] : info) {
    const bool irregular = i.boundary ? i.hexes != 2 : i.hexes != 4;
    if (!irregular && i.face_quads < 3) continue;
    if (i.face_quads == 0) fail(block_of_[i.hex], "a B-edge inside it (mesh edge " + std::to_string(key >> 32) + "-" +
                                                     std::to_string(key & 0xffffffffu) + ")");
    b_edge_.insert(key);
    ++b_edges_at[key >> 32], ++b_edges_at[key & 0xffffffffu];
  }
  node_.assign(mesh_.points.size(), 0);
  for (std::size_t v = 0; v < mesh_.points.size(); ++v) {
    if (b_edges_at[v] == 1) {
      std::size_t block = 0;
      for (std::uint32_t h = 0; h < hexes; ++h)
        if (std::find(mesh_.hexes[h].begin(), mesh_.hexes[h].end(), v) != mesh_.hexes[h].end()) block = block_of_[h], h = static_cast<std::uint32_t>(hexes);
      fail(block, "a B-edge ends at vertex " + std::to_string(v) + ", which is no node");
    }
    node_[v] = b_edges_at[v] >= 3;
  }
}

}  // namespace reparam_detail

Reparam_result reparameterize(const Hex_mesh& mesh, const Block_partition& blocks, const Reparam_options& options,
                              Reparam_report& report) {
  report = {};
  return reparam_detail::Reparameterization(mesh, blocks, nullptr, options, report).run();
}

std::string block_structure_problem(const Hex_mesh& mesh, const Block_partition& blocks) {
  Reparam_report report;
  try {
    reparam_detail::Reparameterization(mesh, blocks, nullptr, {}, report).check_structure();
  } catch (const Block_structure_error& e) {
    return e.what();
  }
  return {};
}

Reparam_result reparameterize(const Hex_mesh& mesh, const std::vector<Block_lattice>& blocks,
                              const Reparam_options& options, Reparam_report& report) {
  const Block_partition partition = block_partition_of(mesh, blocks);
  report = {};
  return reparam_detail::Reparameterization(mesh, partition, &blocks, options, report).run();
}

}  // namespace hexcmap
