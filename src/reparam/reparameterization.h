// src/reparam/reparameterization.h -- internal to the re-parameterization
// (hexcmap/reparam/reparameterize.h, whose numbered steps name the parts
// here): the entities of a block structure (B-edges, B-faces, blocks in
// their cube frames) and the Reparameterization that maps and samples them.
// Its members are defined by step:
//   reparameterize.cpp    the entry points, the stages in order, the analysis
//                         of the partition (face quads, B-edge edges, nodes)
//   block_frames.cpp      step 1: each block's six faces and cube frame
//   b_edges_faces.cpp     step 1: each B-edge and B-face once, and the
//                         blocks' views of them
//   parameterization.cpp  steps 2-3: B-edges, B-faces and blocks onto the
//                         unit interval, square and cube; their folds
//   sizing.cpp            step 4: the hex edges of each sheet group
//   sampling.cpp          step 5: the output lattices mapped back to space
// Not installed.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "hexcmap/reparam/reparameterize.h"
#include "hexcmap/reparam/volume_map.h"
#include "param_cells.h"

namespace hexcmap::reparam_detail {

using namespace param_cells;

constexpr std::uint32_t none = ~0u;

/// A block's view of a B-edge: which one, and whether it runs the other way.
struct Edge_view {
  int id = -1;
  bool reversed = false;
};

struct B_edge {
  std::vector<std::uint32_t> verts;  ///< mesh vertices along it
  std::vector<double> t;             ///< arc length parameter of each, 0 .. 1
  double length = 0;
  int group = -1;
  int n = 0;                            ///< hex edges of the output along it
  std::vector<std::uint32_t> samples;   ///< n + 1 output vertex ids
};

/// How a block's view (i, j) of a B-face reads the face's own grid:
/// (x, y) = transpose ? (j, i) : (i, j), then each flipped or not.
struct Face_sym {
  bool transpose = false, flip_p = false, flip_q = false;
  std::pair<int, int> apply(int i, int j, int P, int Q) const {  // P, Q: the face's dims
    const int x = transpose ? j : i, y = transpose ? i : j;
    return {flip_p ? P - x : x, flip_q ? Q - y : y};
  }
  /// The view's (s, t) of the face's parameter `st`.
  Param2 view_param(const Param2& st) const {
    const double x = flip_p ? 1 - st[0] : st[0], y = flip_q ? 1 - st[1] : st[1];
    return transpose ? Param2{y, x} : Param2{x, y};
  }
};
/// Block face f: normal axis f / 2 at side f % 2; its view's axes (p, q)
/// are the two other axes in increasing order.
constexpr std::array<std::array<int, 2>, 3> face_axes = {{{1, 2}, {0, 2}, {0, 1}}};

/// A B-face: a disc of quads in the frame (s, t) of the first block that
/// holds it.
struct B_face {
  std::vector<std::uint32_t> verts;                 ///< by face vertex: its mesh vertex
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< face vertices, counter-clockwise in (s, t)
  std::vector<char> fixed;                          ///< by face vertex: on the face's boundary loop
  std::vector<Param2> st;
  bool boundary = false;  ///< held by one block: on the mesh's boundary (set by sample())
  /// Sides 0 (s, 0), 1 (1, t), 2 (s, 1), 3 (0, t), each toward increasing s or t.
  std::array<Edge_view, 4> sides{};
  std::array<std::vector<std::uint32_t>, 4> side_verts;  ///< face vertices along each side, in its direction
  std::array<std::uint32_t, 4> corner{};                 ///< face vertex at (s, t) = (x, y), index x + 2 y
  int np = 0, nq = 0;
  std::vector<std::uint32_t> samples;  ///< (np+1)(nq+1), p fastest
};

/// A block's view of a B-face: which one, the symmetry from the view's
/// (p, q) to the face's (s, t), and the face vertex of each block vertex on it.
struct Face_view {
  int id = -1;
  Face_sym sym;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> vertices;  ///< (block vertex, face vertex)
};

/// A block of the partition in its cube frame.  Block vertices are the
/// mesh vertices of its hexes, those on a cut once per side.
struct Block {
  std::vector<std::uint32_t> hexes;                   ///< mesh hexes, increasing
  std::vector<std::array<std::uint32_t, 8>> corners;  ///< by hex of the block: block vertex at lattice corner dx + 2 dy + 4 dz
  std::vector<std::uint32_t> vertex;                  ///< by block vertex: its mesh vertex
  std::vector<char> boundary;                         ///< by block vertex: on a face of the block
  std::array<std::uint32_t, 8> cube_corner{};         ///< block vertex at cube corner dx + 2 dy + 4 dz
  std::array<std::vector<std::uint32_t>, 12> edge_chain;               ///< block vertices along cube edge e, toward +axis
  std::array<std::vector<std::array<std::uint32_t, 4>>, 6> face_quads;  ///< by cube face: block vertices, outward
  std::array<std::vector<std::uint32_t>, 6> face_quad_ids;              ///< the same quads as hex * 6 + side
  std::uint32_t vtk(std::size_t hex, int position) const { return corners[hex][lattice_corner[position]]; }
};

/// The patches of a block's boundary between B-edges (block_frames.cpp).
struct Block_surface;

class Reparameterization {
 public:
  /// `frames`: when given, each block's cube frame is its lattice's.
  Reparameterization(const Hex_mesh& mesh, const Block_partition& partition, const std::vector<Block_lattice>* frames,
                     const Reparam_options& o, Reparam_report& r)
      : mesh_(mesh), partition_(partition), block_of_(partition.block_of_hex), frames_(frames), options_(o), report_(r) {}

  /// Runs steps 1-5 (reparameterize.h) and fills the report.
  Reparam_result run();
  /// Runs step 1 only (the blocks' frames, B-edges and B-faces): throws
  /// Block_structure_error where run() would.
  void check_structure();

 private:
  [[noreturn]] void fail(std::size_t block, const std::string& what) const {
    throw Block_structure_error("block structure: block " + std::to_string(block) + ": " + what);
  }

  bool is_face_quad(std::uint32_t q) const {
    const std::uint32_t o = partner_[q];
    return o == none || block_of_[o / 6] != block_of_[q / 6] || cut_[q];
  }

  // ---- reparameterize.cpp
  /// The blocks' hexes, the face quads, the B-edge mesh edges and the nodes.
  void analyze_mesh();
  bool on_b_edge(std::uint32_t a, std::uint32_t b) const { return b_edge_.count(edge_key(a, b)) != 0; }

  // ---- block_frames.cpp
  /// Block b's vertices, its faces (the patches of its boundary between
  /// B-edges), and its cube frame; throws when it is no topological cube.
  void frame_block(std::size_t b);
  /// Block b's vertices: the corners of its hexes glued across the quads
  /// inside it; which of them lie on its boundary.
  void glue_block_vertices(std::size_t b);
  /// Block b's boundary quads, outward (their vertices marked in the
  /// block's `boundary`), and their patches between B-edges; throws unless
  /// the boundary is closed and has 6 patches.
  Block_surface block_surface(std::size_t b);
  /// The boundary loop of each patch and the positions of its 4 corners
  /// in it; throws unless each patch is a disc with 4 nodes on its loop.
  void trace_face_loops(std::size_t b, Block_surface& s) const;
  /// Block b's cube frame from its patches: the corners labelled, the
  /// faces' quads and the cube edges' chains; throws unless the patches
  /// are glued as a cube's faces.
  void frame_cube(std::size_t b, const Block_surface& s);

  // ---- b_edges_faces.cpp
  /// The B-edges along the blocks' cube edges, each once; block_edges_.
  void find_edges();
  /// The B-edge a sequence of mesh vertices runs along, and its direction.
  Edge_view view_of(const std::vector<std::uint32_t>& seq, std::size_t block) const;
  /// The B-faces: a block's face whose quads no earlier face holds from
  /// their other side defines one (in that block's frame); the other
  /// holder reads it through the symmetry its corners give.
  void find_faces();
  /// The B-face of block b's face f, in the block's frame (its view's identity).
  B_face define_face(std::size_t b, int f, std::vector<std::uint32_t>& slot, Face_view& view);

  // ---- parameterization.cpp
  /// Parameter of position i along a view of a B-edge.
  double edge_param(const Edge_view& v, int i) const;
  /// The face's (s, t): its sides by their B-edges, its interior by
  /// solve_face (mean value, then uniform weights if that folds).
  void parameterize_face(B_face& f);
  /// Solves the face's interior: each vertex the mean value combination of
  /// its ordered 1-ring (for k quads around it, the 2k-gon of its edge
  /// neighbours and the opposite corners), or the uniform one of its edge
  /// neighbours; returns its folded triangles.
  std::size_t solve_face(B_face& f, bool mean_value);
  /// Block b's parameters: its boundary from its B-faces, its interior by
  /// solve_block (mean value, then uniform weights if that folds).
  void parameterize_block(std::size_t b);
  /// The block as a region of its own vertices.
  Hex_region region(std::size_t b) const;
  /// Solves the block's interior (volume_map.h), from the cube's centre.
  void solve_block(std::size_t b, bool mean_value);
  /// Block b's folded tets.
  std::size_t count_folds(std::size_t b) const;
  /// The face's parameter-space triangles: each quad cut into 4 at its centroid.
  Cells<2> face_cells(const B_face& f) const;
  /// The face's folded triangles.
  std::size_t count_folds(const B_face& f) const;

  // ---- sizing.cpp
  /// The root of B-edge g in parent_ (union-find, path halving).
  int find_root(int g);
  /// The sheet groups of the B-edges and the hex edges n of each (step 4).
  void size_groups();
  /// Gives groups whose representative lengths differ only by rounding one
  /// bit-identical length (the smallest of them), so that they round
  /// together and the sizes do not depend on the order of the sums, that
  /// is on the mesh's labelling or frame.
  void merge_equal_deltas();
  /// The groups in classes of one representative length, each class in
  /// group order, the classes by increasing length.
  std::vector<std::vector<int>> equal_delta_classes() const;
  /// The hexes with each group's count n[group].
  std::size_t estimate(const std::vector<int>& n) const;
  /// The count of `group` at weight w: max(min_group_edges, 1, round(w delta)).
  int count_of(int group, double w) const;
  /// The hexes with every group's count at weight w.
  std::size_t estimate(double w) const;

  // ---- sampling.cpp
  /// Appends an output point (and its role when options_.features is given).
  std::uint32_t add_point(const Point3& p, Vertex_role role);
  /// The output: nodes, B-edge points by arc length, then each B-face's and
  /// block's lattice points and the blocks' hexes.
  Reparam_result sample();
  /// Output id of position x of a B-edge view with n samples.
  std::uint32_t edge_sample(const Edge_view& v, int x) const;
  /// The face's (np + 1)(nq + 1) samples: its sides from its B-edges, its
  /// interior located in face_cells.
  void sample_face(B_face& f);
  /// Block b's output lattice and its hexes: its faces from the B-faces, its
  /// interior from its volume map.
  void sample_block(std::size_t b);

  const Hex_mesh& mesh_;
  const Block_partition& partition_;
  const std::vector<std::uint32_t>& block_of_;
  const std::vector<Block_lattice>* frames_;
  const Reparam_options& options_;
  Reparam_report& report_;
  std::vector<Block> blocks_;
  std::vector<std::uint32_t> position_;  ///< by hex: its index in its block
  std::vector<std::uint32_t> partner_;   ///< quad_partners
  std::vector<char> cut_;                ///< by quad: a cut quad (either side)
  std::unordered_set<std::uint64_t> b_edge_;  ///< mesh edges on B-edges
  std::vector<char> node_;               ///< by mesh vertex
  std::vector<B_edge> edges_;
  std::vector<B_face> faces_;
  std::vector<std::uint32_t> face_of_quad_, quad_in_face_;  ///< by quad hex * 6 + side of the block defining the face
  std::unordered_map<std::uint64_t, std::pair<int, int>> segment_;  ///< mesh edge -> (B-edge, segment)
  std::vector<std::array<Edge_view, 12>> block_edges_;
  std::vector<std::array<Face_view, 6>> block_faces_;
  std::vector<std::vector<Param3>> block_params_;
  std::vector<int> parent_;
  std::vector<double> delta_;
  std::vector<int> group_n_;
  Reparam_result out_;
};

}  // namespace hexcmap::reparam_detail
