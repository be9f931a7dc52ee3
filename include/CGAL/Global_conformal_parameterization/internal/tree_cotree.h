// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>

#include <boost/pending/disjoint_sets.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// A directed edge: 2 e when traversed from the smaller to the larger vertex
// index of edge e, 2 e + 1 in the opposite direction.
inline int directed_edge(int e, bool reversed) { return 2 * e + (reversed ? 1 : 0); }
inline int edge_of(int de) { return de / 2; }
inline int direction_sign(int de) { return (de % 2 == 0) ? 1 : -1; }

// A rooted spanning tree given by parent pointers, with nodes listed in the
// order they were reached (parents before children).
struct Rooted_tree
{
  int root = no_index;
  std::vector<int> parent_edge;  // per node, no_index at the root
  std::vector<int> parent_node;  // per node, no_index at the root
  std::vector<int> order;        // nodes, parents first
  std::vector<int> depth;        // per node, number of tree edges to the root
};

// The tree-cotree decomposition of a mesh (Eppstein 2003): a spanning tree T of
// the vertices, a spanning tree C of the dual graph over edges not in T, and
// the leftover edges, each of which closes one homology generator.
// On a bordered mesh the dual graph has one extra node, index F, adjacent to
// every face across a border edge; the leftovers are then 2g + b - 1.
struct Tree_cotree
{
  Rooted_tree primal;              // over vertices
  Rooted_tree dual;                // over faces (+ the border node)
  std::vector<double> distance;    // per vertex, along T from its root (graph distance for BFS)
  std::vector<char> in_primal_tree;  // per edge
  std::vector<char> in_dual_tree;    // per edge
  std::vector<int> leftovers;      // edges, shortest loop first
};

// Every search below walks the mesh's own arrays (turning around vertices,
// crossing halfedges to faces): no adjacency lists are built, since on large
// meshes allocating and filling fresh memory costs more than the searches.

// A tree of n nodes, none reached yet.
CGAL_GCP_INLINE_FUNCTION
void reset_tree(Rooted_tree& tree, std::size_t n, int root);

inline void attach(Rooted_tree& tree, int node, int parent, int edge)
{
  tree.parent_node[node] = parent;
  tree.parent_edge[node] = edge;
  tree.depth[node] = tree.depth[parent] + 1;
}

// A binary min-heap of node indices keyed by `key`, with decrease-key:
// V entries at most, where a heap of (key, node) pairs with lazy deletion
// would hold one entry per relaxed edge. Ties go to the smaller index, so the
// search does not depend on the heap's internals.
class Indexed_min_heap
{
public:
  Indexed_min_heap(std::size_t n, const std::vector<double>& key) : key_(key), position_(large_vector(n, absent)) {}

  bool empty() const { return heap_.empty(); }

  // Inserts `node`, or moves it up after its key decreased.
  void push_or_decrease(int node)
  {
    if(position_[node] == absent)
    {
      position_[node] = int(heap_.size());
      heap_.push_back(node);
    }
    sift_up(position_[node]);
  }

  int pop()
  {
    const int top = heap_.front();
    position_[top] = done;
    const int last = heap_.back();
    heap_.pop_back();
    if(!heap_.empty())
    {
      heap_.front() = last;
      position_[last] = 0;
      sift_down(0);
    }
    return top;
  }

  bool is_done(int node) const { return position_[node] == done; }

private:
  static constexpr int absent = -1, done = -2;

  bool less(int a, int b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }

  void place(int node, int i)
  {
    heap_[i] = node;
    position_[node] = i;
  }

  void sift_up(int i)
  {
    const int node = heap_[i];
    while(i > 0 && less(node, heap_[(i - 1) / 2]))
    {
      place(heap_[(i - 1) / 2], i);
      i = (i - 1) / 2;
    }
    place(node, i);
  }

  void sift_down(int i)
  {
    const int n = int(heap_.size()), node = heap_[i];
    for(;;)
    {
      int child = 2 * i + 1;
      if(child >= n)
        break;
      if(child + 1 < n && less(heap_[child + 1], heap_[child]))
        ++child;
      if(!less(heap_[child], node))
        break;
      place(heap_[child], i);
      i = child;
    }
    place(node, i);
  }

  const std::vector<double>& key_;
  std::vector<int> position_;
  std::vector<int> heap_;
};

// Breadth-first tree of the vertices from `root`.
CGAL_GCP_INLINE_FUNCTION
void breadth_first_vertex_tree(const Indexed_mesh& m, int root, Rooted_tree& tree);

// Dijkstra from `root` with edge weights `length`; fills `distance`.
CGAL_GCP_INLINE_FUNCTION
void shortest_path_tree(const Indexed_mesh& m, int root, const std::vector<double>& length,
                        Rooted_tree& tree, std::vector<double>& distance);

// The order of `weight` from the largest to the smallest, ties in index order
// (a stable sort), by a radix sort of the weights' bit patterns: for
// non-negative doubles the order of the patterns as unsigned integers is the
// order of the values.
CGAL_GCP_INLINE_FUNCTION
std::vector<int> decreasing_order(const std::vector<double>& weight);

// The dual node across halfedge h: the face of its twin, or the border node.
inline int dual_neighbor(const Indexed_mesh& m, int h)
{
  const int t = m.twin[h];
  return t == no_index ? int(m.number_of_faces) : Indexed_mesh::face_of(t);
}

// Kruskal's rule over the dual graph (faces and the border node): the edges
// in `order` are taken in turn and kept, in `kept`, when they join two
// components. Edges already flagged in `kept` are not considered again.
CGAL_GCP_INLINE_FUNCTION
void dual_spanning_forest(const Indexed_mesh& m, const std::vector<int>& order, std::vector<char>& kept);

// The tree of the dual graph over the edges flagged in `tree_edge`, rooted
// at `root` and reached breadth first; with `tree_edge` spanning, this is a
// rooted spanning tree. The border node (index F, present when `has_border`)
// has its border edges as links.
CGAL_GCP_INLINE_FUNCTION
void breadth_first_dual_tree(const Indexed_mesh& m, const std::vector<char>& tree_edge, bool has_border,
                             int root, Rooted_tree& tree);

// Tree-cotree decomposition rooted at `root_vertex`.
// With `shortest_loops`, T is a shortest-path tree (Dijkstra on edge lengths)
// and C a maximum spanning tree of the dual graph for the weight
// d(root, u) + |uv| + d(root, v) of each edge uv: the leftover edges then give
// the greedy system of loops of Erickson & Whittlesey (SODA 2005), the shortest
// system of loops through the root. Otherwise both trees are breadth-first.
CGAL_GCP_INLINE_FUNCTION
void compute_tree_cotree(const Indexed_mesh& m, int root_vertex, bool shortest_loops,
                         Tree_cotree& tc);

// The closed loop through the root closed by leftover edge e, as directed
// edges: e from its smaller to its larger vertex, then up the tree to the
// lowest common ancestor and back down to the start.
CGAL_GCP_INLINE_FUNCTION
std::vector<int> generator_loop(const Indexed_mesh& m, const Tree_cotree& tc, int e);


// The integer cocycle dual to leftover edge `k_edge`: 1 on it, 0 on T and on
// the other leftovers, and on C the values that make it closed. It is the
// dual loop through k_edge and the path of C between its two sides: each
// face on that path, from both sides up to their lowest common ancestor,
// gets its parent edge's value from the closedness of the face. Values are in
// {-1, 0, 1}; the work is the length of the path, whose edges (k_edge
// first, then the parent edges set) are the cocycle's `support`.
CGAL_GCP_INLINE_FUNCTION
std::vector<signed char> dual_cocycle(const Indexed_mesh& m, const Tree_cotree& tc, int k_edge,
                                      std::vector<int>& support);

// Edges to cut along to open the mesh into one topological disk: interior
// edges not in a spanning tree of the faces, pruned of dangling branches.
// The face tree prefers the edges of C, so on a closed mesh it is C and the
// cut graph is T plus the leftovers, pruned.
CGAL_GCP_INLINE_FUNCTION
std::vector<char> cut_graph(const Indexed_mesh& m, const Tree_cotree& tc, bool closed);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/tree_cotree_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H
