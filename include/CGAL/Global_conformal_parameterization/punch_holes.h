// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PUNCH_HOLES_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PUNCH_HOLES_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/validate.h>
#include <CGAL/Global_conformal_parameterization/internal/foreign_vertex.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

namespace internal {

// Distance along edges from every vertex to the nearest of `sources`, by
// multi-source Dijkstra; vertices farther than `limit` (or unreachable) get
// infinity.
template <class TriangleMesh, class VertexPointMap, class VertexRange, class VertexDoubleMap>
void distance_along_edges(const TriangleMesh& tm, VertexPointMap vpm, const VertexRange& sources, double limit,
                          VertexDoubleMap distance)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef std::pair<double, vertex_descriptor> Entry;
  for(vertex_descriptor v : vertices(tm))
    put(distance, v, std::numeric_limits<double>::infinity());
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(vertex_descriptor s : sources)
  {
    put(distance, s, 0.);
    queue.push(Entry(0., s));
  }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > get(distance, top.second))
      continue;
    for(auto h : halfedges_around_target(halfedge(top.second, tm), tm))
    {
      const vertex_descriptor w = source(h, tm);
      const auto& p = get(vpm, w);
      const auto& q = get(vpm, top.second);
      const double dx = CGAL::to_double(p.x()) - CGAL::to_double(q.x()),
                   dy = CGAL::to_double(p.y()) - CGAL::to_double(q.y()),
                   dz = CGAL::to_double(p.z()) - CGAL::to_double(q.z());
      const double d = top.first + std::sqrt(dx * dx + dy * dy + dz * dz);
      if(d <= limit && d < get(distance, w))
      {
        put(distance, w, d);
        queue.push(Entry(d, w));
      }
    }
  }
}

} // namespace internal

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// What `punch_holes()` did.
struct Hole_punching_result
{
  Error_code code = Error_code::OK;           ///< `Error_code::OK`, or why the punched copy is not a valid mesh (it is still written).
  std::string message;            ///< Details of a failure.
  std::size_t removed_faces = 0;  ///< Number of faces removed.
};

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// Topology modification (Gu & Yau, SGP 2003, section 6.2): copies `tm` into
/// `out` without the faces that have a vertex within geodesic distance
/// `radius` of a seed vertex (distance along edges, by Dijkstra from all
/// seeds at once; `radius = 0` removes the faces around each seed). Each seed
/// whose removed region is a disk away from the boundary and from the other
/// seeds' regions adds one boundary loop and leaves the genus unchanged.
/// `tm` is not modified. The copy is validated: if holes touched (leaving a
/// non-manifold vertex) or cut the mesh apart, the code says so.
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`.
/// \tparam VertexRange a range of `vertex_descriptor`s of `tm`.
/// \param tm the input mesh.
/// \param seeds the vertices around which holes are punched (each a vertex of `tm`).
/// \param radius the geodesic radius, >= 0.
/// \param out the output mesh (cleared first), another object than `tm`.
/// \param np optional named parameters: `vertex_point_map` of `tm` (default `get(CGAL::vertex_point, tm)`).
/// \return the number of removed faces and the validation of `out`;
///         `Error_code::ERROR_WRONG_PARAMETER` (and `out` untouched) for a radius that is
///         negative or not finite, a seed that is not a vertex of `tm`, or `out` being `tm`.
template <class TriangleMesh, class VertexRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Hole_punching_result punch_holes(const TriangleMesh& tm, const VertexRange& seeds, double radius,
                                 TriangleMesh& out, const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  Hole_punching_result result;
  if(!(radius >= 0.) || !std::isfinite(radius))
  {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    result.message = "the radius must be finite and >= 0";
    return result;
  }
  if(&out == &tm)
  {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    result.message = "the output mesh must not be the input mesh";
    return result;
  }
  result.message = internal::foreign_vertex_message(tm, seeds, "seed");
  if(!result.message.empty())
  {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    return result;
  }
  const auto vpm = parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                                get_const_property_map(CGAL::vertex_point, tm));

  auto distance = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  internal::distance_along_edges(tm, vpm, seeds, radius, distance);

  CGAL::clear(out);
  std::vector<std::pair<face_descriptor, face_descriptor> > face_pairs;
  CGAL::copy_face_graph(tm, out, CGAL::parameters::face_to_face_output_iterator(std::back_inserter(face_pairs)));
  for(const auto& faces_pair : face_pairs)
  {
    bool inside = false;
    for(vertex_descriptor v : vertices_around_face(halfedge(faces_pair.first, tm), tm))
      inside = inside || get(distance, v) <= radius;
    if(inside)
    {
      CGAL::Euler::remove_face(halfedge(faces_pair.second, out), out);
      ++result.removed_faces;
    }
  }
  const Validation_report report = validate_triangle_mesh(out);
  if(!report.is_valid())
  {
    result.code = report.code;
    result.message = "the punched mesh is not valid: " + report.message;
  }
  return result;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_PUNCH_HOLES_H
