// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in Indexed_mesh.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>

#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>
#include <boost/graph/graph_traits.hpp>
#include <algorithm>
#include <array>
#include <iterator>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::vector<int> faces_of_edges(const Indexed_mesh& m, const std::vector<int>& edges)
{
  std::vector<int> faces;
  faces.reserve(2 * edges.size());
  for(int e : edges)
  {
    const int h = m.edge_halfedge[std::size_t(e)];
    faces.push_back(Indexed_mesh::face_of(h));
    if(m.twin[std::size_t(h)] != no_index)
      faces.push_back(Indexed_mesh::face_of(m.twin[std::size_t(h)]));
  }
  std::sort(faces.begin(), faces.end());
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  return faces;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<char> border_vertices(const Indexed_mesh& m)
{
  std::vector<char> border(m.number_of_vertices, 0);
  for(std::size_t h = 0; h < 3 * m.number_of_faces; ++h)
    if(m.twin[h] == no_index)
      border[m.source(int(h))] = border[m.target(int(h))] = 1;
  return border;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<std::vector<int> > boundary_loops(const Indexed_mesh& m)
{
  const std::size_t nh = 3 * m.number_of_faces;
  std::vector<int> border_out(m.number_of_vertices, no_index);
  for(std::size_t h = 0; h < nh; ++h)
    if(m.twin[h] == no_index)
      border_out[m.source(int(h))] = int(h);
  std::vector<char> seen(nh, 0);
  std::vector<std::vector<int> > loops;
  for(std::size_t h = 0; h < nh; ++h)
  {
    if(m.twin[h] != no_index || seen[h])
      continue;
    loops.emplace_back();
    for(int c = int(h); !seen[c]; c = border_out[m.target(c)])
    {
      seen[c] = 1;
      loops.back().push_back(c);
    }
  }
  return loops;
}

CGAL_GCP_INLINE_FUNCTION
void index_edges(Indexed_mesh& mesh)
{
  const std::size_t nh = mesh.face_vertex.size();
  assign_large(mesh.vertex_halfedge, mesh.number_of_vertices, no_index);
  for(std::size_t h = 0; h < nh; ++h)
  {
    int& out = mesh.vertex_halfedge[mesh.face_vertex[h]];
    if(out == no_index || mesh.twin[h] == no_index)
      out = int(h);
  }
  assign_large(mesh.halfedge_edge, nh);
  assign_large(mesh.halfedge_sign, nh);
  mesh.edge_vertices.clear();
  mesh.edge_halfedge.clear();
  reserve_large(mesh.edge_vertices, nh / 2 + 1);
  reserve_large(mesh.edge_halfedge, nh / 2 + 1);
  for(std::size_t h = 0; h < nh; ++h)
  {
    const int t = mesh.twin[h];
    const int a = mesh.source(int(h)), b = mesh.target(int(h));
    mesh.halfedge_sign[h] = (a < b) ? 1 : -1;
    if(t != no_index && t < int(h))
    {
      mesh.halfedge_edge[h] = mesh.halfedge_edge[t];
      continue;
    }
    mesh.halfedge_edge[h] = int(mesh.edge_vertices.size());
    mesh.edge_vertices.push_back({{a < b ? a : b, a < b ? b : a}});
    mesh.edge_halfedge.push_back(int(h));
  }
  mesh.number_of_edges = mesh.edge_vertices.size();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_IMPL_H
