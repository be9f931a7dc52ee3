// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H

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
inline void reset_tree(Rooted_tree& tree, std::size_t n, int root)
{
  tree.root = root;
  assign_large(tree.parent_edge, n, no_index);
  assign_large(tree.parent_node, n, no_index);
  assign_large(tree.depth, n, 0);
  tree.order.clear();
  reserve_large(tree.order, n);
}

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
inline void breadth_first_vertex_tree(const Indexed_mesh& m, int root, Rooted_tree& tree)
{
  reset_tree(tree, m.number_of_vertices, root);
  std::vector<char> reached = large_vector<char>(m.number_of_vertices, 0);
  reached[root] = 1;
  tree.order.push_back(root);
  for(std::size_t head = 0; head < tree.order.size(); ++head)
  {
    const int v = tree.order[head];
    m.for_each_vertex_neighbor(v, [&](int w, int e) {
      if(reached[w])
        return;
      reached[w] = 1;
      attach(tree, w, v, e);
      tree.order.push_back(w);
    });
  }
}

// Dijkstra from `root` with edge weights `length`; fills `distance`.
inline void shortest_path_tree(const Indexed_mesh& m, int root, const std::vector<double>& length,
                               Rooted_tree& tree, std::vector<double>& distance)
{
  reset_tree(tree, m.number_of_vertices, root);
  assign_large(distance, m.number_of_vertices, std::numeric_limits<double>::infinity());
  distance[root] = 0.;
  Indexed_min_heap heap(m.number_of_vertices, distance);
  heap.push_or_decrease(root);
  while(!heap.empty())
  {
    const int v = heap.pop();
    tree.order.push_back(v);
    if(tree.parent_node[v] != no_index)
      tree.depth[v] = tree.depth[tree.parent_node[v]] + 1;
    m.for_each_vertex_neighbor(v, [&](int w, int e) {
      const double d = distance[v] + length[e];
      if(heap.is_done(w) || !(d < distance[w]))
        return;
      distance[w] = d;
      tree.parent_node[w] = v;
      tree.parent_edge[w] = e;
      heap.push_or_decrease(w);
    });
  }
}

// The order of `weight` from the largest to the smallest, ties in index order
// (a stable sort), by a radix sort of the weights' bit patterns: for
// non-negative doubles the order of the patterns as unsigned integers is the
// order of the values.
inline std::vector<int> decreasing_order(const std::vector<double>& weight)
{
  const std::size_t n = weight.size();
  std::vector<std::uint64_t> key = large_vector<std::uint64_t>(n), key_buffer = large_vector<std::uint64_t>(n);
  std::vector<int> order = large_vector<int>(n), order_buffer = large_vector<int>(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &weight[i], sizeof bits);
    key[i] = ~bits; // increasing ~bits is decreasing weight
    order[i] = int(i);
  }
  const int digit_bits = 8; // 256 buckets: the scattered writes stay in cache
  const std::size_t buckets = std::size_t(1) << digit_bits;
  std::vector<std::size_t> count(buckets);
  for(int shift = 0; shift < 64; shift += digit_bits)
  {
    std::fill(count.begin(), count.end(), 0);
    for(std::uint64_t k : key)
      ++count[(k >> shift) & (buckets - 1)];
    if(n == 0 || count[(key[0] >> shift) & (buckets - 1)] == n)
      continue; // every key has this digit: the pass would not move anything
    std::size_t sum = 0;
    for(std::size_t& c : count)
    {
      const std::size_t here = c;
      c = sum;
      sum += here;
    }
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t slot = count[(key[i] >> shift) & (buckets - 1)]++;
      key_buffer[slot] = key[i];
      order_buffer[slot] = order[i];
    }
    key.swap(key_buffer);
    order.swap(order_buffer);
  }
  return order;
}

// The dual node across halfedge h: the face of its twin, or the border node.
inline int dual_neighbor(const Indexed_mesh& m, int h)
{
  const int t = m.twin[h];
  return t == no_index ? int(m.number_of_faces) : Indexed_mesh::face_of(t);
}

// Kruskal's rule over the dual graph (faces and the border node): the edges
// in `order` are taken in turn and kept, in `kept`, when they join two
// components. Edges already flagged in `kept` are not considered again.
inline void dual_spanning_forest(const Indexed_mesh& m, const std::vector<int>& order, std::vector<char>& kept)
{
  const std::size_t nodes = m.number_of_faces + 1;
  std::vector<int> rank = large_vector<int>(nodes, 0), parent = large_vector<int>(nodes);
  std::iota(parent.begin(), parent.end(), 0);
  // Property maps of namespace boost, whose get() and put() argument-dependent
  // lookup finds: with raw pointers, disjoint_sets' unqualified get() finds
  // only what is declared before it, and Boost.Graph headers included earlier
  // (CGAL's Polygon Mesh Processing includes them) declare other get()s in
  // boost::detail that hide boost's get() on pointers.
  typedef boost::iterator_property_map<int*, boost::typed_identity_property_map<int> > Int_map;
  boost::disjoint_sets<Int_map, Int_map> sets(Int_map(rank.data()), Int_map(parent.data()));
  for(int e : order)
  {
    const int h = m.edge_halfedge[e];
    const int a = sets.find_set(Indexed_mesh::face_of(h)), b = sets.find_set(dual_neighbor(m, h));
    if(a == b)
      continue;
    sets.link(a, b);
    kept[e] = 1;
  }
}

// The tree of the dual graph over the edges flagged in `tree_edge`, rooted
// at `root` and reached breadth first; with `tree_edge` spanning, this is a
// rooted spanning tree. The border node (index F, present when `has_border`)
// has its border edges as links.
inline void breadth_first_dual_tree(const Indexed_mesh& m, const std::vector<char>& tree_edge, bool has_border,
                                    int root, Rooted_tree& tree)
{
  const int border_node = int(m.number_of_faces);
  const std::size_t nodes = m.number_of_faces + (has_border ? 1 : 0);
  reset_tree(tree, nodes, root);
  std::vector<char> reached = large_vector<char>(nodes, 0);
  reached[root] = 1;
  tree.order.push_back(root);
  auto visit = [&](int node, int parent, int e) {
    if(reached[node] || !tree_edge[e])
      return;
    reached[node] = 1;
    attach(tree, node, parent, e);
    tree.order.push_back(node);
  };
  for(std::size_t head = 0; head < tree.order.size(); ++head)
  {
    const int f = tree.order[head];
    if(f == border_node)
    {
      for(std::size_t e = 0; e < m.number_of_edges; ++e)
        if(m.is_border_edge(int(e)))
          visit(Indexed_mesh::face_of(m.edge_halfedge[e]), f, int(e));
      continue;
    }
    for(int h = 3 * f; h < 3 * f + 3; ++h)
      visit(dual_neighbor(m, h), f, m.halfedge_edge[h]);
  }
}

// Tree-cotree decomposition rooted at `root_vertex`.
// With `shortest_loops`, T is a shortest-path tree (Dijkstra on edge lengths)
// and C a maximum spanning tree of the dual graph for the weight
// d(root, u) + |uv| + d(root, v) of each edge uv: the leftover edges then give
// the greedy system of loops of Erickson & Whittlesey (SODA 2005), the shortest
// system of loops through the root. Otherwise both trees are breadth-first.
inline void compute_tree_cotree(const Indexed_mesh& m, int root_vertex, bool shortest_loops,
                                Tree_cotree& tc)
{
  const std::size_t ne = m.number_of_edges, nf = m.number_of_faces;
  std::vector<double> length;
  if(shortest_loops)
  {
    assign_large(length, ne);
    for(std::size_t e = 0; e < ne; ++e)
      length[e] = std::sqrt(m.squared_length(int(e)));
    shortest_path_tree(m, root_vertex, length, tc.primal, tc.distance);
  }
  else
  {
    breadth_first_vertex_tree(m, root_vertex, tc.primal);
    assign_large(tc.distance, m.number_of_vertices);
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      tc.distance[v] = double(tc.primal.depth[v]);
  }
  assign_large(tc.in_primal_tree, ne, char(0));
  for(int e : tc.primal.parent_edge)
    if(e != no_index)
      tc.in_primal_tree[e] = 1;

  // The loop length of every edge not in T, and whether there is a border.
  bool has_border = false;
  std::vector<int> dual_edges;
  std::vector<double> loop_length;
  reserve_large(dual_edges, ne - m.number_of_vertices + 1);
  reserve_large(loop_length, ne - m.number_of_vertices + 1);
  for(std::size_t e = 0; e < ne; ++e)
  {
    if(tc.in_primal_tree[e])
      continue;
    has_border = has_border || m.is_border_edge(int(e));
    dual_edges.push_back(int(e));
    loop_length.push_back(tc.distance[m.edge_vertices[e][0]] + (shortest_loops ? length[e] : 1.) +
                          tc.distance[m.edge_vertices[e][1]]);
  }
  const int dual_root = has_border ? int(nf) : 0;

  // C: the maximum spanning tree, or all non-T edges for a breadth-first C
  // (the search then keeps the first link reaching each face).
  assign_large(tc.in_dual_tree, ne, char(0));
  if(shortest_loops)
  {
    std::vector<int> order = decreasing_order(loop_length);
    for(int& i : order)
      i = dual_edges[i];
    dual_spanning_forest(m, order, tc.in_dual_tree);
  }
  else
    for(int e : dual_edges)
      tc.in_dual_tree[e] = 1;
  breadth_first_dual_tree(m, tc.in_dual_tree, has_border, dual_root, tc.dual);
  std::fill(tc.in_dual_tree.begin(), tc.in_dual_tree.end(), 0);
  for(int e : tc.dual.parent_edge)
    if(e != no_index)
      tc.in_dual_tree[e] = 1;

  std::vector<std::pair<double, int> > rest;
  for(std::size_t i = 0; i < dual_edges.size(); ++i)
    if(!tc.in_dual_tree[dual_edges[i]])
      rest.push_back(std::make_pair(loop_length[i], dual_edges[i]));
  std::sort(rest.begin(), rest.end());
  tc.leftovers.clear();
  for(const auto& r : rest)
    tc.leftovers.push_back(r.second);
}

// The closed loop through the root closed by leftover edge e, as directed
// edges: e from its smaller to its larger vertex, then up the tree to the
// lowest common ancestor and back down to the start.
inline std::vector<int> generator_loop(const Indexed_mesh& m, const Tree_cotree& tc, int e)
{
  int u = m.edge_vertices[e][0], w = m.edge_vertices[e][1];
  std::vector<int> up_from_w, up_from_u;
  // A tree edge from child c to its parent runs in the reverse of its
  // (smaller, larger) orientation when the child is the larger vertex.
  auto step_up = [&](int& v, std::vector<int>& path) {
    const int pe = tc.primal.parent_edge[v];
    path.push_back(directed_edge(pe, m.edge_vertices[pe][1] == v));
    v = tc.primal.parent_node[v];
  };
  while(tc.primal.depth[w] > tc.primal.depth[u]) step_up(w, up_from_w);
  while(tc.primal.depth[u] > tc.primal.depth[w]) step_up(u, up_from_u);
  while(u != w) { step_up(w, up_from_w); step_up(u, up_from_u); }

  std::vector<int> loop;
  loop.reserve(1 + up_from_w.size() + up_from_u.size());
  loop.push_back(directed_edge(e, false));
  loop.insert(loop.end(), up_from_w.begin(), up_from_w.end());
  for(auto it = up_from_u.rbegin(); it != up_from_u.rend(); ++it)
    loop.push_back(*it ^ 1); // down from the ancestor: the reverse direction
  return loop;
}


// The integer cocycle dual to leftover edge `k_edge`: 1 on it, 0 on T and on
// the other leftovers, and on C the values that make it closed. It is the
// dual loop through k_edge and the path of C between its two sides: each
// face on that path, from both sides up to their lowest common ancestor,
// gets its parent edge's value from the closedness of the face. Values are in
// {-1, 0, 1}; the work is the length of the path, whose edges (k_edge
// first, then the parent edges set) are the cocycle's `support`.
inline std::vector<signed char> dual_cocycle(const Indexed_mesh& m, const Tree_cotree& tc, int k_edge,
                                             std::vector<int>& support)
{
  std::vector<signed char> zeta = large_vector<signed char>(m.number_of_edges, 0);
  zeta[k_edge] = 1;
  support.assign(1, k_edge);
  const Rooted_tree& c = tc.dual;
  auto close_face = [&](int f) {
    const int pe = c.parent_edge[f];
    int sum = 0, pe_sign = 0;
    for(int h = 3 * f; h < 3 * f + 3; ++h)
    {
      if(m.halfedge_edge[h] == pe)
        pe_sign = m.halfedge_sign[h];
      else
        sum += m.halfedge_sign[h] * zeta[m.halfedge_edge[h]];
    }
    zeta[pe] = static_cast<signed char>(-pe_sign * sum);
    support.push_back(pe);
    return c.parent_node[f];
  };
  const int h = m.edge_halfedge[k_edge];
  int a = Indexed_mesh::face_of(h), b = dual_neighbor(m, h);
  while(c.depth[a] > c.depth[b]) a = close_face(a);
  while(c.depth[b] > c.depth[a]) b = close_face(b);
  while(a != b)
  {
    a = close_face(a);
    b = close_face(b);
  }
  return zeta;
}

// Edges to cut along to open the mesh into one topological disk: interior
// edges not in a spanning tree of the faces, pruned of dangling branches.
// The face tree prefers the edges of C, so on a closed mesh it is C and the
// cut graph is T plus the leftovers, pruned.
inline std::vector<char> cut_graph(const Indexed_mesh& m, const Tree_cotree& tc, bool closed)
{
  const std::size_t ne = m.number_of_edges;
  std::vector<char> cut = large_vector<char>(ne, 0);
  std::size_t remaining = 0;
  std::vector<int> candidates; // vertices that may have one edge of the cut graph
  if(closed && !tc.leftovers.empty())
  {
    // T plus the leftovers, pruned, is their 2-core: the leftovers and the
    // subtree of T spanning their ends. Walking up from each end marks the
    // ends' paths to the root, each tree edge once; every marked vertex then
    // has two marked edges or more except perhaps the root, at the top of a
    // stem above the highest branch point, which the pruning removes. The
    // cost is the length of the loops, not the size of the mesh.
    for(int e : tc.leftovers)
    {
      cut[e] = 1;
      ++remaining;
      for(int v : m.edge_vertices[e])
        for(; v != tc.primal.root && !cut[tc.primal.parent_edge[v]]; v = tc.primal.parent_node[v])
        {
          cut[tc.primal.parent_edge[v]] = 1;
          ++remaining;
        }
    }
    candidates.push_back(tc.primal.root);
  }
  else
  {
    std::vector<char> glued;
    if(closed)
      glued = tc.in_dual_tree;
    else
    {
      // A spanning forest of the faces through interior edges, preferring the
      // edges of C, then the other edges not in T, then those of T.
      std::vector<int> order;
      reserve_large(order, ne);
      for(int preference = 2; preference >= 0; --preference)
        for(std::size_t e = 0; e < ne; ++e)
          if(!m.is_border_edge(int(e)) &&
             (tc.in_dual_tree[e] ? 2 : (tc.in_primal_tree[e] ? 0 : 1)) == preference)
            order.push_back(int(e));
      assign_large(glued, ne, char(0));
      dual_spanning_forest(m, order, glued);
    }
    std::vector<int> degree = large_vector<int>(m.number_of_vertices, 0);
    for(std::size_t e = 0; e < ne; ++e)
    {
      const bool border = m.is_border_edge(int(e));
      cut[e] = !glued[e] && !border;
      remaining += cut[e] ? 1 : 0;
      if(cut[e] || border)
        for(int v : m.edge_vertices[e])
          ++degree[v];
    }
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      if(degree[v] == 1)
        candidates.push_back(int(v));
  }

  // Prune: a vertex whose only cut or border edge is a cut edge loses it.
  int last_removed = no_index;
  while(!candidates.empty())
  {
    const int v = candidates.back();
    candidates.pop_back();
    int edges_left = 0, dangling = no_index;
    m.for_each_vertex_neighbor(v, [&](int, int e) {
      if(cut[e])
        dangling = e;
      if(cut[e] || m.is_border_edge(e))
        ++edges_left;
    });
    if(edges_left != 1 || dangling == no_index)
      continue; // not dangling, or its one edge is a border edge
    cut[dangling] = 0;
    --remaining;
    last_removed = dangling;
    for(int w : m.edge_vertices[dangling])
      if(w != v)
        candidates.push_back(w);
  }
  // A closed sphere prunes to nothing; one edge keeps it a disk.
  if(closed && remaining == 0 && last_removed != no_index)
    cut[last_removed] = 1;
  return cut;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H
