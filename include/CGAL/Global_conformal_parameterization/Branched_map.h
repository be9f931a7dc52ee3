// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <complex>
#include <cstddef>
#include <string>
#include <type_traits>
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

  Error_code code = Error_code::OK;  ///< `Error_code::OK`, or why there is no map (the arrays are then empty).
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
  /// 0 when the map is that of the form solved on the input mesh. Where a
  /// fold of that map cannot be mapped again within a disk of input faces, the
  /// form (the same coefficients, Laplacian and solver type) is solved again on the input mesh with every
  /// face split into four at its edges' midpoints, twice at most and to at
  /// most 4 million faces: the number of such splits. The triangles still lie in the input faces, but the
  /// corner images then differ from `Holomorphic_one_forms::integrate()`'s by
  /// the discretization error.
  std::size_t refinements = 0;
  /// Distortion of this map (its `flipped_faces` is 0 on success).
  Map_distortion distortion;

  /// Number of vertices.
  std::size_t number_of_vertices() const { return points.size(); }
  /// Number of triangles.
  std::size_t number_of_triangles() const { return triangles.size(); }
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// \brief adds the triangles of a branched map (or of a conformal atlas's
/// map) to a mesh, with their corner images: the mesh on which the map, cut
/// into charts, is linear on every face, for `write_textured_obj()`,
/// `sample_geometry_image()` or any function reading per-corner UVs.
///
/// Vertex i of `map` becomes the i-th vertex added and triangle t the t-th
/// face added, with the corners of `triangles[t]` in their order; so, on an
/// empty `Surface_mesh`, vertex and face indices are those of `map`.
///
/// \tparam TriangleMesh the input mesh type of `map`.
/// \tparam PolygonMesh a model of `MutableFaceGraph`.
/// \tparam HalfedgeUVMap a writable property map from the halfedges of
///         `PolygonMesh` to a 2D point type constructible from two doubles.
/// \param map a branched map with `map.code == Error_code::OK`.
/// \param out the mesh the triangles are added to.
/// \param uv_map receives, for each halfedge h of each new face, the image
///        of the corner at `target(h)`.
/// \param np optional named parameters:
///   - `vertex_point_map` of `out` (default `get(CGAL::vertex_point, out)`),
///     whose points are constructed from three doubles;
///   - `face_patch_map`: a writable property map from the faces of `out` to
///     `int`, which receives the chart of each face (in an atlas's map).
/// \return `Error_code::OK`; `map.code` (nothing added) when the map is not valid;
///         `Error_code::ERROR_NON_MANIFOLD_EDGE` if `out` refused a triangle (a valid map
///         added to an empty mesh is a manifold: this does not happen).
template <class TriangleMesh, class PolygonMesh, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Error_code branched_map_to_mesh(const Branched_map<TriangleMesh>& map, PolygonMesh& out, HalfedgeUVMap uv_map,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  if(map.code != Error_code::OK)
    return map.code;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, out));
  typedef typename boost::property_traits<std::remove_const_t<decltype(vpm)> >::value_type Point_3;
  constexpr bool with_charts = !parameters::is_default_parameter<NamedParameters, internal_np::face_patch_t>::value;
  std::vector<vertex_descriptor> vertex(map.points.size());
  for(std::size_t i = 0; i < map.points.size(); ++i)
  {
    vertex[i] = add_vertex(out);
    put(vpm, vertex[i], Point_3(map.points[i][0], map.points[i][1], map.points[i][2]));
  }
  for(std::size_t t = 0; t < map.triangles.size(); ++t)
  {
    const std::array<std::size_t, 3>& c = map.triangles[t];
    const std::array<vertex_descriptor, 3> corners{{vertex[c[0]], vertex[c[1]], vertex[c[2]]}};
    const face_descriptor f = CGAL::Euler::add_face(corners, out);
    if(f == boost::graph_traits<PolygonMesh>::null_face())
      return Error_code::ERROR_NON_MANIFOLD_EDGE;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, out), out))
      for(std::size_t k = 0; k < 3; ++k)
        if(target(h, out) == corners[k])
          put(uv_map, h, Point_2(map.corner_uv[t][k].real(), map.corner_uv[t][k].imag()));
    if constexpr(with_charts)
      put(get_parameter(np, internal_np::face_patch), f, map.triangle_charts.empty() ? 0 : map.triangle_charts[t]);
  }
  return Error_code::OK;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_BRANCHED_MAP_H
