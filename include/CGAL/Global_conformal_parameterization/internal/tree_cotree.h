// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_TREE_COTREE_H

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>

#include <boost/property_map/property_map.hpp> // before disjoint_sets: get() on raw pointers
#include <boost/pending/disjoint_sets.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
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
  std::vector<int> depth;          // per vertex, number of T edges to the root
  std::vector<char> in_primal_tree;  // per edge
  std::vector<char> in_dual_tree;    // per edge
  std::vector<int> leftovers;      // edges, shortest loop first
};

// An undirected graph in compressed rows, with 32-bit indices: the links of
// node v are [first[v], first[v + 1]), each to `neighbor` through mesh edge
// `edge`. (Boost's compressed_sparse_row_graph was measured first: with its
// 64-bit indices and arc copies, building it cost more than the searches.)
struct Adjacency
{
  std::vector<int> first, neighbor, edge;
};

// Links (a_i, b_i) standing for mesh edges edges_i.
inline Adjacency make_adjacency(std::size_t n, const std::vector<std::array<int, 2> >& links,
                                const std::vector<int>& edges)
{
  Adjacency g;
  g.first.assign(n + 1, 0);
  for(const std::array<int, 2>& l : links)
  {
    ++g.first[l[0] + 1];
    ++g.first[l[1] + 1];
  }
  std::partial_sum(g.first.begin(), g.first.end(), g.first.begin());
  g.neighbor.resize(g.first.back());
  g.edge.resize(g.first.back());
  std::vector<int> fill(g.first.begin(), g.first.end() - 1);
  for(std::size_t i = 0; i < links.size(); ++i)
  {
    const int a = links[i][0], b = links[i][1];
    g.neighbor[fill[a]] = b;
    g.edge[fill[a]++] = edges[i];
    g.neighbor[fill[b]] = a;
    g.edge[fill[b]++] = edges[i];
  }
  return g;
}

inline void reset_tree(Rooted_tree& tree, std::size_t n, int root)
{
  tree.root = root;
  tree.parent_edge.assign(n, no_index);
  tree.parent_node.assign(n, no_index);
  tree.order.clear();
  tree.order.reserve(n);
}

inline void breadth_first_tree(const Adjacency& g, int root, Rooted_tree& tree)
{
  const std::size_t n = g.first.size() - 1;
  reset_tree(tree, n, root);
  std::vector<char> reached(n, 0);
  reached[root] = 1;
  tree.order.push_back(root);
  for(std::size_t head = 0; head < tree.order.size(); ++head)
  {
    const int v = tree.order[head];
    for(int i = g.first[v]; i < g.first[v + 1]; ++i)
    {
      const int w = g.neighbor[i];
      if(reached[w])
        continue;
      reached[w] = 1;
      tree.parent_node[w] = v;
      tree.parent_edge[w] = g.edge[i];
      tree.order.push_back(w);
    }
  }
}

// Dijkstra from `root` with edge weights `length`; fills `distance`.
inline void shortest_path_tree(const Adjacency& g, int root, const std::vector<double>& length,
                               Rooted_tree& tree, std::vector<double>& distance)
{
  const std::size_t n = g.first.size() - 1;
  reset_tree(tree, n, root);
  distance.assign(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  typedef std::pair<double, int> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  distance[root] = 0.;
  queue.push(Entry(0., root));
  while(!queue.empty())
  {
    const int v = queue.top().second;
    queue.pop();
    if(done[v])
      continue;
    done[v] = 1;
    tree.order.push_back(v);
    for(int i = g.first[v]; i < g.first[v + 1]; ++i)
    {
      const int w = g.neighbor[i];
      const double d = distance[v] + length[g.edge[i]];
      if(!done[w] && d < distance[w])
      {
        distance[w] = d;
        tree.parent_node[w] = v;
        tree.parent_edge[w] = g.edge[i];
        queue.push(Entry(d, w));
      }
    }
  }
}

// Maximum spanning forest by Kruskal's rule over `links`, taken in the order of
// decreasing `weight`; returns which links were kept.
inline std::vector<char> maximum_spanning_forest(std::size_t n, const std::vector<std::array<int, 2> >& links,
                                                 const std::vector<double>& weight)
{
  std::vector<int> by_weight(links.size());
  std::iota(by_weight.begin(), by_weight.end(), 0);
  std::stable_sort(by_weight.begin(), by_weight.end(),
                   [&](int a, int b) { return weight[a] > weight[b]; });
  std::vector<int> rank(n, 0), parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  boost::disjoint_sets<int*, int*> sets(rank.data(), parent.data());
  std::vector<char> kept(links.size(), 0);
  for(int i : by_weight)
  {
    const int a = sets.find_set(links[i][0]), b = sets.find_set(links[i][1]);
    if(a == b)
      continue;
    sets.link(a, b);
    kept[i] = 1;
  }
  return kept;
}

// The links kept by `selected`.
inline Adjacency make_sub_adjacency(std::size_t n, const std::vector<std::array<int, 2> >& links,
                                    const std::vector<int>& edges, const std::vector<char>& selected)
{
  std::vector<std::array<int, 2> > kept_links;
  std::vector<int> kept_edges;
  for(std::size_t i = 0; i < links.size(); ++i)
    if(selected[i])
    {
      kept_links.push_back(links[i]);
      kept_edges.push_back(edges[i]);
    }
  return make_adjacency(n, kept_links, kept_edges);
}

// The dual node across halfedge h: the face of its twin, or the border node.
inline int dual_neighbor(const Indexed_mesh& m, int h)
{
  const int t = m.twin[h];
  return t == no_index ? int(m.number_of_faces) : Indexed_mesh::face_of(t);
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
  const std::size_t nv = m.number_of_vertices, ne = m.number_of_edges, nf = m.number_of_faces;
  std::vector<double> length(ne, 1.);
  if(shortest_loops)
    for(std::size_t e = 0; e < ne; ++e)
      length[e] = std::sqrt(m.squared_length(int(e)));

  // Primal tree.
  std::vector<int> all_edges(ne);
  std::iota(all_edges.begin(), all_edges.end(), 0);
  const Adjacency vertex_graph = make_adjacency(nv, m.edge_vertices, all_edges);
  if(shortest_loops)
    shortest_path_tree(vertex_graph, root_vertex, length, tc.primal, tc.distance);
  else
    breadth_first_tree(vertex_graph, root_vertex, tc.primal);

  tc.in_primal_tree.assign(ne, 0);
  tc.depth.assign(nv, 0);
  if(!shortest_loops)
    tc.distance.assign(nv, 0.);
  for(int v : tc.primal.order)
    if(tc.primal.parent_edge[v] != no_index)
    {
      tc.in_primal_tree[tc.primal.parent_edge[v]] = 1;
      tc.depth[v] = tc.depth[tc.primal.parent_node[v]] + 1;
      if(!shortest_loops)
        tc.distance[v] = tc.distance[tc.primal.parent_node[v]] + 1.;
    }

  // Dual tree over the edges not in T.
  bool has_border = false;
  std::vector<std::array<int, 2> > dual_links;
  std::vector<int> dual_edges;
  std::vector<double> loop_length;
  dual_links.reserve(ne - nv + 1);
  dual_edges.reserve(ne - nv + 1);
  loop_length.reserve(ne - nv + 1);
  for(std::size_t e = 0; e < ne; ++e)
  {
    if(tc.in_primal_tree[e])
      continue;
    const int h = m.edge_halfedge[e];
    has_border = has_border || m.is_border_edge(int(e));
    dual_links.push_back({{Indexed_mesh::face_of(h), dual_neighbor(m, h)}});
    dual_edges.push_back(int(e));
    loop_length.push_back(tc.distance[m.edge_vertices[e][0]] + length[e] + tc.distance[m.edge_vertices[e][1]]);
  }
  const std::size_t dual_nodes = nf + (has_border ? 1 : 0);
  const int dual_root = has_border ? int(nf) : 0;
  if(shortest_loops)
    breadth_first_tree(make_sub_adjacency(dual_nodes, dual_links, dual_edges,
                                          maximum_spanning_forest(dual_nodes, dual_links, loop_length)),
                       dual_root, tc.dual);
  else
    breadth_first_tree(make_adjacency(dual_nodes, dual_links, dual_edges), dual_root, tc.dual);

  tc.in_dual_tree.assign(ne, 0);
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
  while(tc.depth[w] > tc.depth[u]) step_up(w, up_from_w);
  while(tc.depth[u] > tc.depth[w]) step_up(u, up_from_u);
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
// the other leftovers, and on C the values that make it closed, found by
// peeling C from its leaves. Values are in {-1, 0, 1}.
inline std::vector<signed char> dual_cocycle(const Indexed_mesh& m, const Tree_cotree& tc, int k_edge)
{
  std::vector<signed char> zeta(m.number_of_edges, 0);
  zeta[k_edge] = 1;
  const std::vector<int>& order = tc.dual.order;
  for(auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const int f = *it;
    const int pe = tc.dual.parent_edge[f];
    if(pe == no_index || f >= int(m.number_of_faces))
      continue;
    int sum = 0, pe_sign = 0;
    for(int h = 3 * f; h < 3 * f + 3; ++h)
    {
      if(m.halfedge_edge[h] == pe) { pe_sign = m.halfedge_sign[h]; continue; }
      sum += m.halfedge_sign[h] * zeta[m.halfedge_edge[h]];
    }
    zeta[pe] = static_cast<signed char>(-pe_sign * sum);
  }
  return zeta;
}

// Edges to cut along to open the mesh into one topological disk: interior
// edges not in a spanning tree of the faces, pruned of dangling branches.
// The face tree prefers the edges of C, so on a closed mesh it is C and the
// cut graph is T plus the leftovers, pruned.
inline std::vector<char> cut_graph(const Indexed_mesh& m, const Tree_cotree& tc, bool closed)
{
  const std::size_t ne = m.number_of_edges, nf = m.number_of_faces;
  std::vector<char> cut(ne, 0);
  std::vector<char> glued(ne, 0);
  if(closed)
    glued = tc.in_dual_tree;
  else
  {
    std::vector<std::array<int, 2> > links;
    std::vector<double> preference;
    std::vector<int> link_edges;
    for(std::size_t e = 0; e < ne; ++e)
    {
      if(m.is_border_edge(int(e)))
        continue;
      const int h = m.edge_halfedge[e];
      links.push_back({{Indexed_mesh::face_of(h), Indexed_mesh::face_of(m.twin[h])}});
      link_edges.push_back(int(e));
      preference.push_back(tc.in_dual_tree[e] ? 2. : (tc.in_primal_tree[e] ? 0. : 1.));
    }
    const std::vector<char> kept = maximum_spanning_forest(nf, links, preference);
    for(std::size_t i = 0; i < links.size(); ++i)
      glued[link_edges[i]] = kept[i];
  }

  std::vector<int> degree(m.number_of_vertices, 0);
  for(std::size_t e = 0; e < ne; ++e)
  {
    cut[e] = !glued[e] && !m.is_border_edge(int(e));
    if(cut[e] || m.is_border_edge(int(e)))
      for(int v : m.edge_vertices[e])
        ++degree[v];
  }
  // Incident cut edges of each vertex, to prune in O(V + E).
  std::vector<int> first(m.number_of_vertices + 1, 0), incident;
  for(std::size_t e = 0; e < ne; ++e)
    if(cut[e])
      for(int v : m.edge_vertices[e])
        ++first[v + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  incident.resize(first.back());
  std::vector<int> fill(first.begin(), first.end() - 1);
  for(std::size_t e = 0; e < ne; ++e)
    if(cut[e])
      for(int v : m.edge_vertices[e])
        incident[fill[v]++] = int(e);

  std::vector<int> stack;
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(degree[v] == 1)
      stack.push_back(int(v));
  int last_removed = no_index;
  std::size_t remaining = std::count(cut.begin(), cut.end(), 1);
  while(!stack.empty())
  {
    const int v = stack.back();
    stack.pop_back();
    if(degree[v] != 1)
      continue;
    for(int i = first[v]; i < first[v + 1]; ++i)
    {
      const int e = incident[i];
      if(!cut[e])
        continue;
      cut[e] = 0;
      --remaining;
      last_removed = e;
      for(int w : m.edge_vertices[e])
        if(--degree[w] == 1)
          stack.push_back(w);
      break;
    }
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
