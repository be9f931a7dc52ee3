// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in tree_cotree.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/tree_cotree.h>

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

CGAL_GCP_INLINE_FUNCTION
void reset_tree(Rooted_tree& tree, std::size_t n, int root)
{
  tree.root = root;
  assign_large(tree.parent_edge, n, no_index);
  assign_large(tree.parent_node, n, no_index);
  assign_large(tree.depth, n, 0);
  tree.order.clear();
  reserve_large(tree.order, n);
}

CGAL_GCP_INLINE_FUNCTION
void breadth_first_vertex_tree(const Indexed_mesh& m, int root, Rooted_tree& tree)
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

CGAL_GCP_INLINE_FUNCTION
void shortest_path_tree(const Indexed_mesh& m, int root, const std::vector<double>& length,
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

CGAL_GCP_INLINE_FUNCTION
std::vector<int> decreasing_order(const std::vector<double>& weight)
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

CGAL_GCP_INLINE_FUNCTION
void dual_spanning_forest(const Indexed_mesh& m, const std::vector<int>& order, std::vector<char>& kept)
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

CGAL_GCP_INLINE_FUNCTION
void breadth_first_dual_tree(const Indexed_mesh& m, const std::vector<char>& tree_edge, bool has_border,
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

CGAL_GCP_INLINE_FUNCTION
void compute_tree_cotree(const Indexed_mesh& m, int root_vertex, bool shortest_loops,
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

CGAL_GCP_INLINE_FUNCTION
std::vector<int> generator_loop(const Indexed_mesh& m, const Tree_cotree& tc, int e)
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

CGAL_GCP_INLINE_FUNCTION
std::vector<signed char> dual_cocycle(const Indexed_mesh& m, const Tree_cotree& tc, int k_edge,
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

CGAL_GCP_INLINE_FUNCTION
std::vector<char> cut_graph(const Indexed_mesh& m, const Tree_cotree& tc, bool closed)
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

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_IMPL_H
