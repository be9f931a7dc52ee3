// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H

#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/double_cover.h>
#include <CGAL/Global_conformal_parameterization/internal/genus_zero.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/property_map/property_map.hpp>

#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// What `conformal_map_to_sphere()` and `conformal_map_to_disk()` return.
struct Genus_zero_map_result
{
  Error_code code = OK;            ///< `OK`, or why nothing was computed.
  std::string message;             ///< Details of a failure.
  Map_distortion distortion;       ///< Angle error and flipped faces of the map (for the sphere: of the chord triangles).
  double normalization_residual = 0.; ///< Sphere: distance of the area centre to the origin. Disk: largest \f$||w| - 1|\f$ on the boundary.
  int normalization_iterations = 0;   ///< Sphere: Moebius centring iterations.
};


/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// Conformal map of a closed genus-0 mesh onto the unit sphere (Haker et al.,
/// IEEE TVCG 2000): a Laplace problem with a dipole in a face, whose solution
/// maps the mesh to the plane with that face at infinity. The discrete dipole
/// is accurate only away from its face, so two such maps are computed with one
/// factorization (poles in two distant faces) and each vertex takes its image
/// from the one whose pole is farther, after a fitted Moebius transformation
/// brings them together. Then inverse stereographic projection, then Moebius
/// transformations until the surface's area is centred at the origin (which
/// fixes the map up to a rotation).
/// \param tm the mesh (closed, genus 0); not modified.
/// \param sphere_map a writable property map from vertices to a 3D point type, filled with points of the unit sphere.
/// \param np optional named parameters: `vertex_point_map`, `geom_traits`, `sparse_linear_solver`.
/// \return the distortion of the map (a count of flipped faces, if any) and the centring residual.
template <class TriangleMesh, class VertexPointMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_sphere(const TriangleMesh& tm, VertexPointMap sphere_map,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  Genus_zero_map_result result;
  Surface_topology<TriangleMesh> topology(tm, Topology_options(), np);
  if(!topology.is_valid() || !topology.is_closed() || topology.genus() != 0)
  {
    result.code = !topology.is_valid() ? topology.error_code() : ERROR_WRONG_PARAMETER;
    result.message = !topology.is_valid() ? topology.error_message()
                                          : "the sphere map needs a closed mesh of genus 0";
    return result;
  }
  const internal::Indexed_mesh& m = topology.data().mesh;
  auto solver = internal::Solver_from_parameters<NamedParameters>::get(np);
  std::vector<std::array<double, 3> > points;
  result.code = internal::sphere_map(m, solver, points, result.normalization_residual,
                                     result.normalization_iterations, result.message);
  if(result.code != OK)
    return result;
  result.distortion = internal::spherical_distortion(m, points);
  const auto& d = topology.descriptors();
  for(std::size_t v = 0; v < points.size(); ++v)
    put(sphere_map, d.vertices[v], Point_3(points[v][0], points[v][1], points[v][2]));
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// Conformal map of a topological disk onto the unit disk sending `centre` to
/// 0 (a discrete Riemann map). The disk is doubled into a sphere; its map to
/// the plane with a pole in the mirror of a face at `centre` (the dipole
/// method of `conformal_map_to_sphere()`) sends the boundary to a circle
/// (by the mirror symmetry, up to discretization); it is scaled to radius 1
/// and composed with the disk automorphism that sends `centre` to 0.
/// \param tm the mesh (genus 0, one boundary loop); not modified.
/// \param centre an interior vertex of `tm`.
/// \param uv_map a writable property map from halfedges to a 2D point type: the image of
///        the corner at `target(h)` in `face(h)` (all corners of a vertex get the same point).
/// \param np optional named parameters: `vertex_point_map`, `geom_traits`, `sparse_linear_solver`.
/// \return the distortion and the largest distance of a boundary image to the unit circle.
template <class TriangleMesh, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_disk(const TriangleMesh& tm,
                                            typename boost::graph_traits<TriangleMesh>::vertex_descriptor centre,
                                            HalfedgeUVMap uv_map,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
  typedef std::complex<double> Complex;
  Genus_zero_map_result result;
  Surface_topology<TriangleMesh> topology(tm, Topology_options(), np);
  if(!topology.is_valid() || topology.genus() != 0 || topology.number_of_boundary_loops() != 1)
  {
    result.code = !topology.is_valid() ? topology.error_code() : ERROR_WRONG_PARAMETER;
    result.message = !topology.is_valid() ? topology.error_message()
                                          : "the disk map needs a topological disk (genus 0, one boundary loop)";
    return result;
  }
  const internal::Indexed_mesh& m = topology.data().mesh;
  const auto& d = topology.descriptors();
  int c = internal::no_index;
  for(std::size_t v = 0; v < d.vertices.size(); ++v)
    if(d.vertices[v] == centre)
      c = int(v);
  const std::vector<char> on_border = internal::border_vertices(m);
  // A face at the centre, which must be interior.
  int centre_face = internal::no_index;
  for(std::size_t h = 0; h < 3 * m.number_of_faces; ++h)
    if(m.source(int(h)) == c)
      centre_face = internal::Indexed_mesh::face_of(int(h));
  if(c == internal::no_index || centre_face == internal::no_index || on_border[c])
  {
    result.code = ERROR_WRONG_PARAMETER;
    result.message = "the centre must be an interior vertex of the mesh";
    return result;
  }

  const internal::Double_cover cover = internal::build_double_cover(m);
  auto solver = internal::Solver_from_parameters<NamedParameters>::get(np);
  std::vector<std::vector<Complex> > maps;
  result.code = internal::dipole_maps(cover.mesh, solver, std::vector<int>{int(m.number_of_faces) + centre_face},
                                      maps, result.message);
  if(result.code != OK)
    return result;
  const std::vector<Complex>& z = maps[0];
  // Zero at the centroid of the centre face, whose mirror holds the pole: a
  // symmetric pair, so the boundary maps to a circle.
  const Complex zero = (z[m.face_vertex[3 * centre_face]] + z[m.face_vertex[3 * centre_face + 1]] +
                        z[m.face_vertex[3 * centre_face + 2]]) / 3.;
  std::vector<Complex> w(m.number_of_vertices);
  for(std::size_t v = 0; v < w.size(); ++v)
    w[v] = z[v] - zero;
  double radius = 0.;
  std::size_t boundary_vertices = 0;
  for(std::size_t v = 0; v < w.size(); ++v)
    if(on_border[v])
    {
      radius += std::abs(w[v]);
      ++boundary_vertices;
    }
  radius /= double(boundary_vertices);
  const Complex a = w[c] / radius;
  for(Complex& x : w)
    x = (x / radius - a) / (1. - std::conj(a) * x / radius);
  for(std::size_t v = 0; v < w.size(); ++v)
    if(on_border[v])
      result.normalization_residual = std::max(result.normalization_residual, std::abs(std::abs(w[v]) - 1.));

  std::vector<Complex> corners(3 * m.number_of_faces);
  for(std::size_t h = 0; h < corners.size(); ++h)
    corners[h] = w[m.face_vertex[h]];
  result.distortion = internal::measure_distortion(m, corners);
  if(result.distortion.flipped_faces * 2 > m.number_of_faces) // the doubled sheet came out mirrored
  {
    for(Complex& x : corners) x = std::conj(x);
    result.distortion = internal::measure_distortion(m, corners);
  }
  for(std::size_t h = 0; h < corners.size(); ++h)
  {
    const Complex& p = corners[internal::Indexed_mesh::next(int(h))];
    put(uv_map, d.halfedges[h], Point_2(p.real(), p.imag()));
  }
  return result;
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H
