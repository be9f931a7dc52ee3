// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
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

/// Sentinel of `Indexed_mesh` index arrays.
constexpr int no_index = -1;

// A compact, index-based copy of a valid triangle mesh's combinatorics and
// coordinates. Every algorithm of the package runs on this copy: flat arrays
// are cache friendly, need no per-element allocation, and make the results
// independent of the halfedge data structure the user chose.
//
// Conventions:
// - halfedge h = 3 f + i runs from face_vertex[3f+i] to face_vertex[3f+(i+1)%3];
// - each face is rotated so that its smallest vertex index is corner 0, and
//   edges are numbered in order of first appearance over h = 0, 1, 2, ...;
//   with the user's vertex and face order this makes every result the same
//   for `Surface_mesh`, `Polyhedron_3`, or any other model;
// - an edge is oriented from its smaller to its larger vertex index; a
//   1-form stores its integral along that direction, and
//   halfedge_sign[h] = +1 when h runs in that direction, -1 otherwise.
struct Indexed_mesh
{
  std::size_t number_of_vertices = 0;
  std::size_t number_of_edges = 0;
  std::size_t number_of_faces = 0;

  std::vector<int> face_vertex;            // 3F, source of halfedge h
  std::vector<int> twin;                   // 3F, opposite halfedge, no_index on the border
  std::vector<int> halfedge_edge;          // 3F
  std::vector<signed char> halfedge_sign;  // 3F, +1 or -1
  std::vector<std::array<int, 2> > edge_vertices; // E, (smaller, larger)
  std::vector<int> edge_halfedge;          // E, a halfedge of the edge (the interior one on the border)
  std::vector<int> vertex_halfedge;        // V, a halfedge leaving the vertex (see for_each_vertex_neighbor)
  std::vector<std::array<double, 3> > points; // V

  static int face_of(int h) { return h / 3; }
  static int next(int h) { return h - h % 3 + (h % 3 + 1) % 3; }
  static int prev(int h) { return h - h % 3 + (h % 3 + 2) % 3; }
  int source(int h) const { return face_vertex[h]; }
  int target(int h) const { return face_vertex[next(h)]; }
  bool is_border_edge(int e) const { return twin[edge_halfedge[e]] == no_index; }

  // Calls f(neighbor, edge) for each edge at vertex v, turning from
  // vertex_halfedge[v] across the faces around v: the halfedge after h is the
  // twin of prev(h). A border vertex starts at its outgoing border halfedge
  // and ends with the incoming one. No storage: the twin array is the
  // adjacency.
  template <class Function>
  void for_each_vertex_neighbor(int v, Function f) const
  {
    const int start = vertex_halfedge[v];
    int h = start;
    do
    {
      f(target(h), halfedge_edge[h]);
      const int p = prev(h);
      if(twin[p] == no_index)
      {
        f(source(p), halfedge_edge[p]);
        return;
      }
      h = twin[p];
    } while(h != start);
  }

  double squared_length(int e) const
  {
    const std::array<double, 3>& p = points[edge_vertices[e][0]];
    const std::array<double, 3>& q = points[edge_vertices[e][1]];
    const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
    return dx * dx + dy * dy + dz * dz;
  }
};

// The descriptors of the user's mesh, in the order of `Indexed_mesh` indices,
// so results can be written back into the caller's property maps.
template <class TriangleMesh>
struct Mesh_descriptors
{
  typedef boost::graph_traits<TriangleMesh> GT;
  std::vector<typename GT::vertex_descriptor> vertices;
  std::vector<typename GT::face_descriptor> faces;
  std::vector<typename GT::halfedge_descriptor> halfedges; // 3F, the face halfedge of index h
  std::vector<typename GT::edge_descriptor> edges;          // as edges(tm) lists them
  std::vector<signed char> edge_orientation;                // +1 if halfedge(e, tm) runs smaller -> larger
};

// The faces on either side of `edges`, each once, in increasing order.
CGAL_GCP_INLINE_FUNCTION
std::vector<int> faces_of_edges(const Indexed_mesh& m, const std::vector<int>& edges);

// Per vertex, 1 if it is on a border edge.
CGAL_GCP_INLINE_FUNCTION
std::vector<char> border_vertices(const Indexed_mesh& m);

// The boundary loops, each as its border face halfedges in order: the
// border halfedge a -> b is followed by the border halfedge leaving b.
CGAL_GCP_INLINE_FUNCTION
std::vector<std::vector<int> > boundary_loops(const Indexed_mesh& m);

// Numbers the edges of a mesh whose face_vertex and twin arrays are set, in
// order of first appearance over the halfedges, and fills halfedge_edge,
// halfedge_sign, edge_vertices, edge_halfedge and vertex_halfedge (the
// outgoing border halfedge at a border vertex, so that turning around it
// meets every face).
CGAL_GCP_INLINE_FUNCTION
void index_edges(Indexed_mesh& mesh);

// Builds the indexed copy of `tm`, which must be a valid triangle mesh (see
// `validate_triangle_mesh`). O(V + F) time; nothing is written into `tm`.
template <class TriangleMesh, class VertexPointMap>
void build_indexed_mesh(const TriangleMesh& tm, VertexPointMap vpm,
                        Indexed_mesh& mesh, Mesh_descriptors<TriangleMesh>& descriptors)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  auto vertex_index = get(CGAL::dynamic_vertex_property_t<int>(), tm);
  auto halfedge_index = get(CGAL::dynamic_halfedge_property_t<int>(), tm);

  mesh = Indexed_mesh();
  descriptors = Mesh_descriptors<TriangleMesh>();
  // Counted by iteration: for some models (Surface_mesh with garbage)
  // num_vertices() and num_faces() include removed elements.
  mesh.number_of_vertices = std::size_t(std::distance(vertices(tm).begin(), vertices(tm).end()));
  mesh.number_of_faces = std::size_t(std::distance(faces(tm).begin(), faces(tm).end()));
  const std::size_t nh = 3 * mesh.number_of_faces;

  reserve_large(descriptors.vertices, mesh.number_of_vertices);
  reserve_large(mesh.points, mesh.number_of_vertices);
  int vi = 0;
  for(vertex_descriptor v : vertices(tm))
  {
    put(vertex_index, v, vi++);
    descriptors.vertices.push_back(v);
    const auto& p = get(vpm, v);
    mesh.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
  }

  assign_large(mesh.face_vertex, nh);
  assign_large(descriptors.halfedges, nh);
  reserve_large(descriptors.faces, mesh.number_of_faces);
  int fi = 0;
  for(face_descriptor f : faces(tm))
  {
    descriptors.faces.push_back(f);
    std::array<halfedge_descriptor, 3> hs;
    hs[0] = halfedge(f, tm);
    hs[1] = next(hs[0], tm);
    hs[2] = next(hs[1], tm);
    // source(hs[i]) = target(hs[i - 1]).
    const int vs[3] = {get(vertex_index, target(hs[2], tm)), get(vertex_index, target(hs[0], tm)),
                       get(vertex_index, target(hs[1], tm))};
    // Rotate so that corner 0 holds the smallest vertex index.
    const int first = vs[0] < vs[1] ? (vs[0] < vs[2] ? 0 : 2) : (vs[1] < vs[2] ? 1 : 2);
    for(int i = 0; i < 3; ++i)
    {
      const int c = (first + i) % 3;
      const int h = 3 * fi + i;
      mesh.face_vertex[h] = vs[c];
      descriptors.halfedges[h] = hs[c];
      put(halfedge_index, hs[c], h);
    }
    ++fi;
  }

  assign_large(mesh.twin, nh);
  for(std::size_t h = 0; h < nh; ++h)
  {
    const halfedge_descriptor opp = opposite(descriptors.halfedges[h], tm);
    mesh.twin[h] = is_border(opp, tm) ? no_index : get(halfedge_index, opp);
  }
  index_edges(mesh);
  // Edge descriptors as `edges(tm)` gives them: for some models (Surface_mesh)
  // `edge(h, tm)` remembers h, so `halfedge(edge(h, tm), tm)` is not canonical.
  assign_large(descriptors.edges, mesh.number_of_edges);
  assign_large(descriptors.edge_orientation, mesh.number_of_edges);
  for(typename GT::edge_descriptor ed : edges(tm))
  {
    const halfedge_descriptor hd = halfedge(ed, tm);
    const bool border = is_border(hd, tm);
    const int h = get(halfedge_index, border ? opposite(hd, tm) : hd);
    descriptors.edges[mesh.halfedge_edge[h]] = ed;
    descriptors.edge_orientation[mesh.halfedge_edge[h]] =
      static_cast<signed char>(border ? -mesh.halfedge_sign[h] : mesh.halfedge_sign[h]);
  }
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INDEXED_MESH_H
