// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MODIFY_TOPOLOGY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MODIFY_TOPOLOGY_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/genus_zero_maps.h>
#include <CGAL/Global_conformal_parameterization/punch_holes.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// The conformal map that `modify_topology()` measures a mesh with.
enum class Map_method
{
  SPHERE,          ///< Closed genus 0: `conformal_map_to_sphere()`.
  DISK,            ///< Genus 0 with one boundary loop: `conformal_map_to_disk()`.
  HOLOMORPHIC_FORM ///< Any other mesh: the most uniform form of `Holomorphic_one_forms`, integrated.
};

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// \brief returns the name of a `Map_method`, for reports.
/// \param method the method.
/// \return "sphere", "disk" or "holomorphic form".
inline const char* map_method_name(Map_method method)
{
  switch(method)
  {
    case Map_method::SPHERE: return "sphere";
    case Map_method::DISK: return "disk";
    default: return "holomorphic form";
  }
}

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// Why `modify_topology()` stopped punching holes.
enum class Topology_modification_stop
{
  MAX_HOLES,       ///< The next step would punch more than `max_holes` holes in all.
  NO_IMPROVEMENT,  ///< The next step did not make the map more uniform; it was not kept.
  NO_CANDIDATE,    ///< No vertex is far enough from the boundary and the zeros of the form.
  /// The next hole did not leave a valid mesh of the same genus with one more
  /// boundary loop (it cut off a part thinner than the hole); it was not kept.
  HOLE_NOT_A_DISK,
  FAILED           ///< Invalid input or options, or a map could not be computed: see the result's code.
};

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// \brief returns the name of a `Topology_modification_stop`, for reports.
/// \param stop the reason.
/// \return "max_holes", "no_improvement", "no_candidate", "hole_not_a_disk" or "failed".
inline const char* topology_modification_stop_name(Topology_modification_stop stop)
{
  switch(stop)
  {
    case Topology_modification_stop::MAX_HOLES: return "max_holes";
    case Topology_modification_stop::NO_IMPROVEMENT: return "no_improvement";
    case Topology_modification_stop::NO_CANDIDATE: return "no_candidate";
    case Topology_modification_stop::HOLE_NOT_A_DISK: return "hole_not_a_disk";
    default: return "failed";
  }
}

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// Options of `modify_topology()`.
struct Topology_modification_options
{
  /// Largest number of holes to punch in all (>= 0).
  int max_holes = 3;
  /// Geodesic radius of each hole (see `punch_holes()`), as a fraction of the
  /// diagonal of the bounding box of the input (>= 0; 0 removes the faces
  /// around the seed).
  double relative_radius = 0.02;
  /// A seed is more than `separation` times the hole radius, plus the longest
  /// edge of the input, from the boundary (which holds the earlier holes) and
  /// from the zeros of the form, along edges (>= 1, so that a hole never
  /// touches the boundary).
  double separation = 4.;
  /// Evaluation budget of the search for the most uniform form
  /// (`Holomorphic_one_forms::most_uniform_form()`), per start.
  int form_evaluations = 400;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of `modify_topology()` given as named parameters, over the defaults.
template <class NamedParameters>
Topology_modification_options topology_modification_options(const NamedParameters& np)
{
  Topology_modification_options options;
  read_parameter(np, parameter_tags::max_holes_t(), options.max_holes);
  read_parameter(np, parameter_tags::relative_radius_t(), options.relative_radius);
  read_parameter(np, parameter_tags::separation_t(), options.separation);
  read_parameter(np, parameter_tags::form_evaluations_t(), options.form_evaluations);
  return options;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// What `modify_topology()` did.
/// \tparam Point_3 the point type of the input mesh.
template <class Point_3>
struct Topology_modification_result
{
  Error_code code = Error_code::OK; ///< `Error_code::OK`, or why the input or a map was rejected.
  std::string message;  ///< Details of a failure.
  /// Why the loop ended.
  Topology_modification_stop stop = Topology_modification_stop::MAX_HOLES;
  /// Non-uniformity of the map of the input (first), then after each kept
  /// step: strictly decreasing.
  std::vector<double> non_uniformity;
  /// The map measured at each entry of `non_uniformity`.
  std::vector<Map_method> methods;
  /// The vertex around which each kept hole was punched, in order, as a point
  /// of the input (vertices of the intermediate meshes do not survive).
  std::vector<Point_3> seeds;
  /// Faces removed by each kept hole.
  std::vector<std::size_t> removed_faces;
  /// The hole radius used (absolute).
  double radius = 0.;
  /// Non-uniformity after the step that was tried and not kept
  /// (`NO_IMPROVEMENT`), NaN otherwise.
  double rejected_non_uniformity = std::numeric_limits<double>::quiet_NaN();
  /// Closed genus-0 input: the non-uniformity of the disk left by the first
  /// hole, measured only to place the second hole of the first step; NaN otherwise.
  double intermediate_disk_non_uniformity = std::numeric_limits<double>::quiet_NaN();
  /// Number of holes kept.
  std::size_t holes_punched() const { return seeds.size(); }
};

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class Point_3>
std::array<double, 3> difference_3(const Point_3& p, const Point_3& q)
{
  return {{CGAL::to_double(p.x()) - CGAL::to_double(q.x()), CGAL::to_double(p.y()) - CGAL::to_double(q.y()),
           CGAL::to_double(p.z()) - CGAL::to_double(q.z())}};
}

template <class Point_3>
double distance_between(const Point_3& p, const Point_3& q)
{
  const std::array<double, 3> d = difference_3(p, q);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

inline double triangle_area(const std::array<double, 3>& u, const std::array<double, 3>& v)
{
  const double x = u[1] * v[2] - u[2] * v[1], y = u[2] * v[0] - u[0] * v[2], z = u[0] * v[1] - u[1] * v[0];
  return 0.5 * std::sqrt(x * x + y * y + z * z);
}

template <class Point_2>
std::array<double, 3> difference_2(const Point_2& p, const Point_2& q)
{
  return {{CGAL::to_double(p.x()) - CGAL::to_double(q.x()), CGAL::to_double(p.y()) - CGAL::to_double(q.y()), 0.}};
}

// A mesh measured by its conformal map, and the vertex where the next hole goes.
template <class TriangleMesh>
struct Measured_mesh
{
  Error_code code = Error_code::OK;
  std::string message;
  Map_method method = Map_method::SPHERE;
  double non_uniformity = 0.;
  int genus = 0;
  std::size_t boundary_loops = 0;
  bool has_seed = false;
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor seed;
};

// Computes the map of `tm` chosen by its topology (see `modify_topology()`),
// its non-uniformity (the area-weighted standard deviation of the log of the
// face factors, image area over surface area; for the sphere the image of a
// face is its chord triangle, for the planar maps this is
// `Map_distortion::log_area_scale_std`) and, among the vertices farther than
// `margin` from the border and the zeros of the form, the one whose star has
// the smallest factor.
template <class TriangleMesh, class Solver>
Measured_mesh<TriangleMesh> measure_mesh(const TriangleMesh& tm, const Solver& solver, int form_evaluations,
                                         double margin)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::Point_2 Point_2;
  const auto vpm = get(CGAL::vertex_point, tm);

  Measured_mesh<TriangleMesh> result;
  const Surface_topology<TriangleMesh> topology(tm);
  if(!topology.is_valid())
  {
    result.code = topology.error_code();
    result.message = topology.error_message();
    return result;
  }
  result.genus = topology.genus();
  result.boundary_loops = topology.number_of_boundary_loops();
  // Holes go away from the border and from the zeros of the form, where the
  // factor vanishes whatever the shape.
  std::vector<vertex_descriptor> avoided;
  for(vertex_descriptor v : vertices(tm))
    if(CGAL::is_border(v, tm))
      avoided.push_back(v);
  auto avoided_distance = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  distance_along_edges(tm, vpm, avoided, std::numeric_limits<double>::infinity(), avoided_distance);

  auto image_area = get(CGAL::dynamic_face_property_t<double>(), tm);
  if(topology.is_closed() && topology.genus() == 0)
  {
    result.method = Map_method::SPHERE;
    auto sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), tm);
    const Genus_zero_map_result map = conformal_map_to_sphere(tm, sphere, parameters::sparse_linear_solver(solver));
    result.code = map.code;
    result.message = map.message;
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h = halfedge(f, tm);
      const Point_3& a = get(sphere, source(h, tm));
      put(image_area, f, triangle_area(difference_3(get(sphere, target(h, tm)), a),
                                       difference_3(get(sphere, target(next(h, tm), tm)), a)));
    }
  }
  else
  {
    auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), tm);
    if(topology.genus() == 0 && topology.number_of_boundary_loops() == 1)
    {
      // The Riemann map is fixed by its centre: the vertex farthest from the
      // boundary, which depends on the shape only.
      result.method = Map_method::DISK;
      vertex_descriptor centre = *vertices(tm).begin();
      for(vertex_descriptor v : vertices(tm))
        if(get(avoided_distance, v) > get(avoided_distance, centre))
          centre = v;
      const Genus_zero_map_result map = conformal_map_to_disk(tm, centre, uv, parameters::sparse_linear_solver(solver));
      result.code = map.code;
      result.message = map.message;
    }
    else
    {
      result.method = Map_method::HOLOMORPHIC_FORM;
      const Holomorphic_one_forms<TriangleMesh, Solver> forms(tm, Holomorphic_options(), solver);
      result.code = forms.error_code();
      result.message = forms.error_message();
      if(forms.is_valid())
      {
        const Eigen::VectorXcd c = forms.most_uniform_form(form_evaluations);
        std::vector<typename Holomorphic_one_forms<TriangleMesh, Solver>::Zero_point> zeros;
        result.code = forms.integrate(c, uv);
        if(result.code == Error_code::OK)
          result.code = forms.zeros(c, zeros);
        if(result.code != Error_code::OK)
          result.message = get_error_message(result.code);
        for(const auto& zero : zeros)
          avoided.push_back(zero.vertex);
        if(!zeros.empty())
          distance_along_edges(tm, vpm, avoided, std::numeric_limits<double>::infinity(), avoided_distance);
      }
    }
    for(face_descriptor f : faces(tm))
    {
      const halfedge_descriptor h = halfedge(f, tm);
      const Point_2& a = get(uv, h);
      put(image_area, f, triangle_area(difference_2(get(uv, next(h, tm)), a),
                                       difference_2(get(uv, next(next(h, tm), tm)), a)));
    }
  }
  if(result.code != Error_code::OK)
    return result;

  // Star factors and the non-uniformity.
  auto star_image = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  auto star_area = get(CGAL::dynamic_vertex_property_t<double>(), tm);
  for(vertex_descriptor v : vertices(tm))
  {
    put(star_image, v, 0.);
    put(star_area, v, 0.);
  }
  Area_scale_statistics scales;
  for(face_descriptor f : faces(tm))
  {
    const halfedge_descriptor h = halfedge(f, tm);
    const Point_3& a = get(vpm, source(h, tm));
    const double area = triangle_area(difference_3(get(vpm, target(h, tm)), a),
                                      difference_3(get(vpm, target(next(h, tm), tm)), a));
    for(vertex_descriptor v : vertices_around_face(h, tm))
    {
      put(star_image, v, get(star_image, v) + get(image_area, f));
      put(star_area, v, get(star_area, v) + area);
    }
    scales.add(area, get(image_area, f) / area);
  }
  Map_distortion measured;
  scales.write(measured);
  result.non_uniformity = measured.log_area_scale_std;

  double smallest = std::numeric_limits<double>::infinity();
  for(vertex_descriptor v : vertices(tm))
  {
    const double factor = get(star_image, v) / get(star_area, v);
    if(get(avoided_distance, v) > margin && factor < smallest)
    {
      smallest = factor;
      result.seed = v;
      result.has_seed = true;
    }
  }
  return result;
}

} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// Automatic topology modification (Gu & Yau, SGP 2003, section 6.2 and
/// figure 8): punches small holes where the conformal map shrinks the surface
/// most, as long as each step makes the map more uniform.
///
/// Measure: the non-uniformity of a mesh is the area-weighted standard
/// deviation over its faces of the log of the conformal factor (image area
/// over surface area) of its canonical conformal map, chosen by topology: a
/// closed genus-0 mesh is mapped to the sphere (`conformal_map_to_sphere()`,
/// the image of a face being its chord triangle), a disk to the unit disk
/// centred at the vertex farthest from the boundary (`conformal_map_to_disk()`),
/// any other mesh by its most uniform holomorphic form
/// (`Holomorphic_one_forms::most_uniform_form()`), integrated. For the planar
/// maps it is `Map_distortion::log_area_scale_std`; it does not depend on the
/// scale of the map, so meshes of different topologies compare.
///
/// Step: on the map of the current mesh, take the vertex whose star has the
/// smallest conformal factor (image area of its faces over their area) among
/// those far enough (see `Topology_modification_options::separation`) from
/// the boundary, which holds the earlier holes, and from the zeros of the
/// form, where the factor vanishes whatever the shape; punch a hole there with
/// `punch_holes()`. A step from a closed genus-0 mesh punches a second hole
/// where the map of the resulting disk shrinks most: one hole alone leaves a
/// disk, whose Riemann map spreads the small hole over the whole unit circle
/// and is far less uniform than the sphere map (Spot the cow: 4.4 against
/// 2.0), and which has no holomorphic form. The step is kept if the
/// non-uniformity strictly decreased; otherwise the loop stops with the last
/// kept mesh. It stops also before exceeding `max_holes` holes, when no vertex
/// is far enough, or when a hole cut the mesh instead of adding a boundary loop.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` and `FaceListGraph`,
///         default constructible, with an internal `vertex_point` property.
/// \param tm the input mesh (any valid mesh; not modified).
/// \param out the output mesh: a copy of `tm` with the kept holes (cleared
///        first, left empty on failure). Must not be `tm` (`Error_code::ERROR_WRONG_PARAMETER`, `tm` untouched).
/// \param options the number of holes, their size and their separation.
/// \param np optional named parameters: `vertex_point_map` of `tm` and
///        `sparse_linear_solver` (a model of `SparseLinearAlgebraWithFactorTraits_d`,
///        default `Default_solver_traits`).
/// \return the non-uniformity of the input and after each kept step, the
///         seeds, and why the loop stopped; on failure the code of the
///         validation of `tm`, `Error_code::ERROR_WRONG_PARAMETER` for options out of
///         range, or the error of a map.
template <class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Topology_modification_result<typename boost::property_traits<
  typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
modify_topology(const TriangleMesh& tm, TriangleMesh& out,
                const Topology_modification_options& options = Topology_modification_options(),
                const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  typedef typename internal::Solver_from_parameters<NamedParameters>::type Solver;
  Topology_modification_result<Point_3> result;
  auto fail = [&result](Error_code code, const std::string& message) {
    result.code = code;
    result.message = message;
    result.stop = Topology_modification_stop::FAILED;
    return result;
  };
  if(&out == &tm)
    return fail(Error_code::ERROR_WRONG_PARAMETER, "the output mesh must not be the input mesh");
  CGAL::clear(out);
  if(options.max_holes < 0 || !(options.relative_radius >= 0.) || !std::isfinite(options.relative_radius) ||
     !(options.separation >= 1.) || !std::isfinite(options.separation) || options.form_evaluations < 1)
    return fail(Error_code::ERROR_WRONG_PARAMETER, "need max_holes >= 0, a finite relative_radius >= 0, a finite separation "
                                       ">= 1 and form_evaluations >= 1");
  const Validation_report report = validate_triangle_mesh(tm, np);
  if(!report.is_valid())
    return fail(report.code, report.message);

  // Three meshes: the current one, and the one or two punched in a step.
  // All carry their points in their internal property map.
  TriangleMesh meshes[3];
  int current = 0;
  CGAL::copy_face_graph(tm, meshes[0], np);
  const Solver solver = internal::Solver_from_parameters<NamedParameters>::get(np);
  const auto vpm = get(CGAL::vertex_point, meshes[0]);
  CGAL::Bbox_3 box;
  for(auto v : vertices(meshes[0]))
    box += get(vpm, v).bbox();
  double diagonal = 0., longest_edge = 0.;
  for(int i = 0; i < 3; ++i)
    diagonal += CGAL::square(box.max(i) - box.min(i));
  for(auto h : halfedges(meshes[0]))
    longest_edge = std::max(longest_edge, internal::distance_between(get(vpm, source(h, meshes[0])),
                                                                     get(vpm, target(h, meshes[0]))));
  result.radius = options.relative_radius * std::sqrt(diagonal);
  const double margin = options.separation * result.radius + longest_edge;

  internal::Measured_mesh<TriangleMesh> measured =
    internal::measure_mesh(meshes[0], solver, options.form_evaluations, margin);
  if(measured.code != Error_code::OK)
    return fail(measured.code, measured.message);
  result.non_uniformity.push_back(measured.non_uniformity);
  result.methods.push_back(measured.method);
  for(;;)
  {
    const int holes = (measured.genus == 0 && measured.boundary_loops == 0) ? 2 : 1;
    if(int(result.holes_punched()) + holes > options.max_holes)
    {
      result.stop = Topology_modification_stop::MAX_HOLES;
      break;
    }
    // Hole k is punched into mesh k + 1 of the step, counted from the current one.
    internal::Measured_mesh<TriangleMesh> step = measured;
    std::vector<Point_3> seeds;
    std::vector<std::size_t> removed;
    bool complete = true;
    for(int k = 0; k < holes; ++k)
    {
      const TriangleMesh& from = meshes[(current + k) % 3];
      TriangleMesh& to = meshes[(current + k + 1) % 3];
      if(!step.has_seed)
      {
        result.stop = Topology_modification_stop::NO_CANDIDATE;
        complete = false;
        break;
      }
      seeds.push_back(get(get(CGAL::vertex_point, from), step.seed));
      const Hole_punching_result punched =
        punch_holes(from, std::vector<typename GT::vertex_descriptor>{step.seed}, result.radius, to);
      internal::Measured_mesh<TriangleMesh> next;
      if(punched.code == Error_code::OK)
        next = internal::measure_mesh(to, solver, options.form_evaluations, margin);
      if(punched.code != Error_code::OK || next.genus != step.genus || next.boundary_loops != step.boundary_loops + 1)
      {
        result.stop = Topology_modification_stop::HOLE_NOT_A_DISK;
        complete = false;
        break;
      }
      if(next.code != Error_code::OK)
        return fail(next.code, next.message);
      if(holes == 2 && k == 0)
        result.intermediate_disk_non_uniformity = next.non_uniformity;
      removed.push_back(punched.removed_faces);
      step = next;
    }
    if(!complete)
      break;
    if(!(step.non_uniformity < measured.non_uniformity))
    {
      result.stop = Topology_modification_stop::NO_IMPROVEMENT;
      result.rejected_non_uniformity = step.non_uniformity;
      break;
    }
    result.seeds.insert(result.seeds.end(), seeds.begin(), seeds.end());
    result.removed_faces.insert(result.removed_faces.end(), removed.begin(), removed.end());
    result.non_uniformity.push_back(step.non_uniformity);
    result.methods.push_back(step.method);
    measured = step;
    current = (current + holes) % 3;
  }
  CGAL::copy_face_graph(meshes[current], out);
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationTopologyModification
/// `modify_topology()` with its options as named parameters (see
/// `parameters`): `max_holes`, `relative_radius`, `separation` and
/// `form_evaluations` (the fields of `Topology_modification_options`), beside
/// `vertex_point_map` and `sparse_linear_solver`.
/// \param tm the input mesh (not modified).
/// \param out the output mesh, as above.
/// \param np the named parameters.
template <class TriangleMesh, class NamedParameters,
          std::enable_if_t<internal::Is_named_parameters<NamedParameters>::value, int> = 0>
Topology_modification_result<typename boost::property_traits<
  typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::value_type>
modify_topology(const TriangleMesh& tm, TriangleMesh& out, const NamedParameters& np)
{
  return modify_topology(tm, out, internal::topology_modification_options(np), np);
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MODIFY_TOPOLOGY_H
