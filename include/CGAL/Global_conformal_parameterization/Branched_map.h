// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// The map of a holomorphic form, branched at its zeros: a map to the plane
/// that is linear on the triangles of a refinement of the input mesh. Most
/// triangles are input faces; the others are pieces of input faces, where a
/// zero of the form was made a vertex of the map (and, in a conformal atlas,
/// where a handle separator cuts a face). Every triangle is mapped with
/// positive orientation: around a simple zero the triangles turn twice.
///
/// Vertex i is input vertex `input_vertices[i]` for i smaller than
/// `input_vertices.size()`, and new vertex `i - input_vertices.size()`
/// otherwise, at `new_vertices[i - input_vertices.size()]` on the input mesh.
/// Triangle t has corners `triangles[t]` (counterclockwise, as the input
/// face it lies in, `triangle_faces[t]`), mapped to `corner_uv[t]`.
///
/// \tparam TriangleMesh the input mesh type.
template <class TriangleMesh>
struct Branched_map
{
  /// Vertex descriptor of the input mesh.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// Face descriptor of the input mesh.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// A point of the input mesh: a face and barycentric coordinates with
  /// respect to `source(halfedge(f))`, `target(halfedge(f))` and
  /// `target(next(halfedge(f)))`, as `CGAL::Polygon_mesh_processing::Face_location`.
  typedef std::pair<face_descriptor, std::array<double, 3> > Face_location;

  /// A vertex around which the map turns more than once.
  struct Branch_point
  {
    std::size_t vertex = 0; ///< The vertex.
    int multiplicity = 0;   ///< The map turns `multiplicity + 1` times around it (the order of the zero).
  };

  Error_code code = OK;  ///< `OK`, or why there is no map (the arrays are then empty).
  std::string message;   ///< Details of a failure.

  std::vector<vertex_descriptor> input_vertices;         ///< The first vertices: those of the input, in the order of `vertices(tm)`.
  std::vector<Face_location> new_vertices;               ///< Where each of the other vertices lies.
  std::vector<std::array<double, 3> > points;            ///< The position of every vertex.
  std::vector<std::array<std::size_t, 3> > triangles;    ///< The vertices of each triangle.
  std::vector<face_descriptor> triangle_faces;           ///< The input face each triangle lies in.
  std::vector<std::array<std::complex<double>, 3> > corner_uv; ///< The image of each triangle's corners.
  /// The chart of each triangle (in a `Conformal_atlas`; empty otherwise).
  std::vector<int> triangle_charts;
  /// The zeros: the vertices around which the map turns more than once.
  std::vector<Branch_point> branch_points;
  /// Input faces that the plain map of the form (`Holomorphic_one_forms::integrate()`)
  /// maps with reversed or zero orientation.
  std::size_t folded_faces = 0;
  /// Input faces made of more than one triangle.
  std::size_t split_faces = 0;
  /// Distortion of this map (its `flipped_faces` is 0 on success).
  Map_distortion distortion;

  /// Number of vertices.
  std::size_t number_of_vertices() const { return points.size(); }
  /// Number of triangles.
  std::size_t number_of_triangles() const { return triangles.size(); }
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H
