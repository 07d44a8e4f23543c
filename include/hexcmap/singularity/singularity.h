// hexcmap/singularity/singularity.h -- the singularity structure S (§3.1).
//
// Valence of an edge = number of hexes around it.  An edge is irregular when
// it is interior with valence != 4 or on the boundary with valence != 2.
// A singular curve is a maximal chain of irregular edges of one valence and
// one kind (interior / boundary); it is open (ends at singular nodes) or
// closed (a ring with no node).  A singular node is a vertex where the
// irregular edges do not continue as one chain of one type: it has 1 or 3+
// irregular edges, or 2 of different valence or kind.
//
// S is held as a Boost.Graph: graph vertices are singular nodes, graph edges
// are singular curves.  A closed curve has no node: it is a self-loop on an
// extra graph vertex marked `ring_anchor` (not counted as a singular node).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <boost/graph/adjacency_list.hpp>

#include "hexcmap/cmap/hex_map.h"

namespace hexcmap {

/// The type of a mesh edge: its valence and whether it is on the boundary.
struct Edge_valence {
  int valence = 0;       ///< hexes around the edge
  bool boundary = false; ///< some quad at the edge is on the boundary
  /// Interior with valence != 4, or on the boundary with valence != 2.
  bool irregular() const { return boundary ? valence != 2 : valence != 4; }
};

/// Turns around the edge of d (beta2 then beta3).  \pre d is a dart of a valid Hex_map.
Edge_valence edge_valence(const Lcc& m, Dart_const d);

/// "I3", "B1", ...: the histogram key of an edge type.
std::string valence_key(const Edge_valence& e);

/// A vertex of the Singularity_graph: a singular node, or a ring anchor.
struct Singular_node {
  std::uint32_t vertex = 0;  ///< mesh vertex id (for a ring anchor: the ring's first vertex)
  Dart dart{};               ///< a dart whose origin is the node
  bool ring_anchor = false;  ///< graph vertex that only carries a closed curve
};

/// An edge of the Singularity_graph: a singular curve.
struct Singular_curve {
  std::vector<Dart> darts;             ///< one dart per mesh edge, each running along the curve
  std::vector<std::uint32_t> vertices; ///< darts.size()+1 ids; first == last when closed
  Edge_valence type;  ///< the type of each of its mesh edges
  bool closed = false;  ///< a ring: a self-loop on a ring anchor
};

/// S as a graph: singular nodes (and ring anchors) joined by singular curves.
using Singularity_graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                                Singular_node, Singular_curve>;

/// The singularity structure S of a mesh, with its counts.
struct Singularity_structure {
  Singularity_graph graph;  ///< the nodes and curves
  std::map<std::string, std::size_t> histogram;  ///< irregular mesh edges by valence_key
  std::size_t irregular_edges = 0;  ///< mesh edges that are irregular
  std::size_t singular_nodes = 0;  ///< graph vertices that are not ring anchors
  ///@{ Singular curves with two ends, and rings.
  std::size_t open_curves = 0, closed_curves = 0;
  ///@}
  /// curves by kind: "I3 open" -> count, ...
  std::map<std::string, std::size_t> curves_by_type;
};

/// Extracts S: every edge's valence, the irregular edges, their chains.
/// Linear in the darts.
Singularity_structure extract_singularity(Hex_map& map);

/// A canonical text of S that does not depend on vertex or hex numbering nor
/// on geometry: the sorted curves, each as its type, open/closed, the
/// degrees of its end nodes (and its length in edges when `with_lengths`),
/// then the sorted node degrees.  Equal signatures are necessary for two
/// structures to be isomorphic labelled graphs; tests use it to compare S
/// across relabelings, transforms and round trips.
std::string signature(const Singularity_structure& s, bool with_lengths = true);

}  // namespace hexcmap
