// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H

#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/genus_zero.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// When `conformal_map_to_sphere()` and `conformal_map_to_disk()` minimize
/// the angle distortion of their map (see `Genus_zero_map_options`).
enum class Angle_optimization
{
  WHEN_NEEDED, ///< Only when the linear conformal map is not one-to-one (the default).
  ALWAYS       ///< Always: lower angle errors, at the cost of several factorizations of a matrix of twice the size.
};

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// Options of `conformal_map_to_sphere()` and `conformal_map_to_disk()`.
struct Genus_zero_map_options
{
  /// When to minimize the angle distortion of the map.
  Angle_optimization angle_optimization = Angle_optimization::WHEN_NEEDED;
  /// Largest number of Newton steps of the minimization (>= 0; `Error_code::ERROR_WRONG_PARAMETER` otherwise).
  int max_optimization_steps = 100;
  /// The minimization stops when a step lowers the energy by less than this
  /// fraction of it (finite, >= 0; `Error_code::ERROR_WRONG_PARAMETER` otherwise).
  double optimization_tolerance = 1e-7;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of the genus-0 maps given as named parameters, over the defaults.
template <class NamedParameters>
Genus_zero_map_options genus_zero_map_options(const NamedParameters& np)
{
  Genus_zero_map_options options;
  read_parameter(np, parameter_tags::angle_optimization_t(), options.angle_optimization);
  read_parameter(np, parameter_tags::max_optimization_steps_t(), options.max_optimization_steps);
  read_parameter(np, parameter_tags::optimization_tolerance_t(), options.optimization_tolerance);
  return options;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// How a genus-0 map was obtained.
enum class Genus_zero_method
{
  LINEAR_CONFORMAL, ///< The linear conformal map (dipole maps for the sphere, harmonic measure and cotangent weights for the disk) was one-to-one.
  UNTANGLED,        ///< It was not; untangled by minimizing a regularized conformal energy (Garanzha et al. 2021) until every face turns the right way.
  POSITIVE_WEIGHTS  ///< Untangling failed too: the map comes from the same construction with the cotangent weights raised to be positive, which makes it one-to-one.
};

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// The name of a `Genus_zero_method`, as in reports.
inline const char* genus_zero_method_name(Genus_zero_method method)
{
  switch(method)
  {
    case Genus_zero_method::LINEAR_CONFORMAL: return "linear conformal map";
    case Genus_zero_method::UNTANGLED: return "untangled linear conformal map";
    default: return "positive-weight map";
  }
}

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// What `conformal_map_to_sphere()` and `conformal_map_to_disk()` return.
///
/// With `code == Error_code::OK` the map is one-to-one: every face image (the chord
/// triangle on the sphere, the triangle in the disk) turns the right way,
/// decided with exact predicates on the coordinates written into the
/// output map, the sphere is covered once, the boundary of a disk is on the
/// unit circle and every other point inside it. Faces that a conformal map
/// shrinks below what double precision resolves are counted in
/// `collapsed_faces` (with a warning in `message`); they still turn the
/// right way.
struct Genus_zero_map_result
{
  Error_code code = Error_code::OK;            ///< `Error_code::OK`, or why no one-to-one map was found.
  std::string message;             ///< Details of a failure, or a warning (collapsed faces) with `Error_code::OK`.
  /// Angle error and area scale of the map (for the sphere: of the chord
  /// triangles); `flipped_faces` counts exactly the faces that turn the wrong way
  /// (0 when `code == Error_code::OK`).
  Map_distortion distortion;
  /// Faces whose image has its longest edge below \f$2^{-40}\f$ (about
  /// \f$10^{-12}\f$, in units of the sphere's or the disk's radius): their
  /// shape is resolved by fewer than 12 bits of the coordinates.
  std::size_t collapsed_faces = 0;
  Genus_zero_method method = Genus_zero_method::LINEAR_CONFORMAL; ///< How the map was obtained.
  bool angle_optimized = false;    ///< Whether the angle distortion was minimized.
  int optimization_steps = 0;      ///< Newton steps of the minimization.
  /// Mean conformal distortion \f$\sigma_1/\sigma_2 + \sigma_2/\sigma_1\f$ of the faces,
  /// weighted by area (2 for a conformal map), before the minimization.
  double conformal_energy_before = 0.;
  double conformal_energy = 0.;    ///< The same measure for the map returned.
  /// Sphere: distance of the area centre of the image to the origin. Disk: largest
  /// \f$||w| - 1|\f$ on the boundary.
  double normalization_residual = 0.;
  int normalization_iterations = 0;   ///< Sphere: Moebius centring iterations.
  /// Disk: the image of the centre (0 unless the disk automorphism that sends it
  /// to 0 would have made a face turn the wrong way).
  std::complex<double> centre_image = 0.;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// Faces whose image has its longest edge below 2^-40.
inline std::size_t count_collapsed_faces(const Indexed_mesh& m, const std::vector<Point_array>& x)
{
  const double resolution = std::ldexp(1., -40);
  std::size_t count = 0;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    double longest = 0.;
    for(int i = 0; i < 3; ++i)
    {
      const std::array<double, 3> e = difference(x[std::size_t(m.face_vertex[3 * f + std::size_t((i + 1) % 3)])],
                                                 x[std::size_t(m.face_vertex[3 * f + std::size_t(i)])]);
      longest = std::max(longest, std::sqrt(dot(e, e)));
    }
    count += longest < resolution;
  }
  return count;
}

inline void report_collapsed_faces(const Indexed_mesh& m, const std::vector<Point_array>& x,
                                   Genus_zero_map_result& result)
{
  result.collapsed_faces = count_collapsed_faces(m, x);
  if(result.collapsed_faces > 0)
    result.message = "warning: " + std::to_string(result.collapsed_faces) +
                     " faces are shrunk below 1e-12 of the radius (a conformal map crowds protrusions "
                     "exponentially); they are resolved by fewer than 12 bits of the coordinates";
}

// Untangling (when `untangle`) or the minimization of the angle distortion
// of `x` keeping it one-to-one, recorded in `result`. True when untangling
// left every face turning the right way, or the minimization ran.
template <class SolverTraits>
bool optimize_map(const Indexed_mesh& m, Image_surface surface, const std::vector<char>& fixed, bool untangle,
                  SolverTraits& solver, const Genus_zero_map_options& options, Genus_zero_map_result& result,
                  std::vector<Point_array>& x)
{
  Conformal_energy_settings settings;
  settings.surface = surface;
  settings.untangle = untangle;
  settings.max_iterations = untangle ? 60 : options.max_optimization_steps;
  settings.tolerance = options.optimization_tolerance;
  const Conformal_energy_descent descent = minimize_conformal_energy(m, fixed, solver, settings, x);
  result.optimization_steps += descent.iterations;
  if(!untangle)
    result.angle_optimized = true;
  return !untangle || descent.converged;
}

// Three vertices far apart on the sphere, marked: the first one, the one
// farthest from it, the one farthest from both.
inline std::vector<char> spread_vertices(const std::vector<Point_array>& x)
{
  std::vector<char> marked(x.size(), 0);
  std::vector<std::size_t> chosen{0};
  while(chosen.size() < 3 && chosen.size() < x.size())
  {
    std::size_t best = 0;
    double farthest = -1.;
    for(std::size_t v = 0; v < x.size(); ++v)
    {
      double nearest = std::numeric_limits<double>::infinity();
      for(std::size_t c : chosen)
      {
        const std::array<double, 3> d = difference(x[v], x[c]);
        nearest = std::min(nearest, dot(d, d));
      }
      if(nearest > farthest)
      {
        farthest = nearest;
        best = v;
      }
    }
    chosen.push_back(best);
  }
  for(std::size_t c : chosen)
    marked[c] = 1;
  return marked;
}

// The face farthest (by its centroid) from the faces `chosen`.
inline int farthest_face(const Indexed_mesh& m, const std::vector<int>& chosen)
{
  double farthest = -1.;
  int best = 0;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for(int c : chosen)
    {
      const std::array<double, 3> d = difference(face_centroid(m, int(f)), face_centroid(m, c));
      nearest = std::min(nearest, dot(d, d));
    }
    if(nearest > farthest)
    {
      farthest = nearest;
      best = int(f);
    }
  }
  return best;
}

// The positive-weight map of `m` without the face `pole`, put on the sphere
// by project_from_interior_point() and centred. If some faces turn the wrong
// way there (thin triangles, whose circumscribed caps are wide), the planar
// map's angle distortion is minimized first (with the pole face's corners
// fixed), which rounds them. False if that does not help, or a solve fails.
template <class SolverTraits>
bool positive_weight_sphere_map(const Indexed_mesh& m, int pole, SolverTraits& solver,
                                const Genus_zero_map_options& options, const std::vector<double>& areas,
                                Genus_zero_map_result& result, std::vector<Point_array>& points)
{
  const Indexed_mesh disk = without_face(m, pole);
  const std::array<int, 3> corners{{m.face_vertex[3 * std::size_t(pole)], m.face_vertex[3 * std::size_t(pole) + 1],
                                    m.face_vertex[3 * std::size_t(pole) + 2]}};
  std::vector<Point_array> plane;
  if(!positive_weight_plane_map(disk, corners, solver, plane) ||
     !count_image_orientations(disk, Image_surface::PLANE, plane).all_positive())
    return false;
  points = project_from_interior_point(plane, corners);
  if(!is_bijective_sphere_map(m, points))
  {
    std::vector<char> fixed(m.number_of_vertices, 0);
    for(int c : corners)
      fixed[std::size_t(c)] = 1;
    optimize_map(disk, Image_surface::PLANE, fixed, false, solver, options, result, plane);
    points = project_from_interior_point(plane, corners);
    if(!is_bijective_sphere_map(m, points))
      return false;
  }
  result.normalization_residual =
    center_by_moebius(points, areas, 200, result.normalization_iterations,
                      [&m](const std::vector<Point_array>& x) { return is_bijective_sphere_map(m, x); });
  return true;
}

template <class SolverTraits>
void map_to_sphere(const Indexed_mesh& m, SolverTraits& solver, const Genus_zero_map_options& options,
                   Genus_zero_map_result& result, std::vector<Point_array>& points)
{
  const std::vector<double> areas = vertex_areas(m);
  const std::vector<char> none_fixed(m.number_of_vertices, 0);
  auto centre = [&](std::vector<Point_array>& x) {
    result.normalization_residual =
      center_by_moebius(x, areas, 200, result.normalization_iterations,
                        [&m](const std::vector<Point_array>& y) { return is_bijective_sphere_map(m, y); });
  };
  std::vector<std::vector<Point_array> > candidates = linear_sphere_maps(m, solver, areas);
  // The valid candidate of least mean angle error, else the one with the
  // fewest faces turned over, untangled.
  bool found = false;
  double least = std::numeric_limits<double>::infinity();
  for(std::vector<Point_array>& candidate : candidates)
    if(is_bijective_sphere_map(m, candidate))
    {
      const double e = spherical_distortion(m, candidate).angle_mean_deg;
      if(e < least)
      {
        least = e;
        points.swap(candidate);
        found = true;
      }
    }
  if(found)
  {
    // Centred on to round-off, if it stays one-to-one.
    std::vector<Point_array> centred = points;
    center_by_moebius(centred, areas, 200, result.normalization_iterations,
                      [](const std::vector<Point_array>&) { return true; });
    if(is_bijective_sphere_map(m, centred))
      points.swap(centred);
  }
  if(!found && !candidates.empty())
  {
    std::size_t fewest = std::numeric_limits<std::size_t>::max();
    for(std::vector<Point_array>& candidate : candidates)
    {
      const Orientation_counts counts = count_image_orientations(m, Image_surface::UNIT_SPHERE, candidate);
      if(counts.negative + counts.flat < fewest)
      {
        fewest = counts.negative + counts.flat;
        points = candidate;
      }
    }
    result.method = Genus_zero_method::UNTANGLED;
    found = optimize_map(m, Image_surface::UNIT_SPHERE, none_fixed, true, solver, options, result, points) &&
            is_bijective_sphere_map(m, points);
  }
  if(!found)
  {
    // Pole faces to try: the largest, then the farthest from the previous ones.
    result.method = Genus_zero_method::POSITIVE_WEIGHTS;
    std::vector<int> poles{largest_face(m)};
    for(int attempt = 0; attempt < 3 && !found; ++attempt)
    {
      found = positive_weight_sphere_map(m, poles.back(), solver, options, areas, result, points);
      poles.push_back(farthest_face(m, poles));
    }
  }
  if(!found)
  {
    result.code = Error_code::ERROR_MAP_NOT_BIJECTIVE;
    result.message = "neither the linear conformal map, untangled, nor the positive-weight maps (one-to-one in exact "
                     "arithmetic; tried 3 pole faces) are one-to-one in double precision";
    if(!points.empty())
      result.distortion = spherical_distortion(m, points);
    return;
  }
  result.conformal_energy_before = mean_conformal_distortion(m, Image_surface::UNIT_SPHERE, points);
  if(result.method != Genus_zero_method::LINEAR_CONFORMAL || options.angle_optimization == Angle_optimization::ALWAYS)
  {
    // Three vertices held fixed take away the Moebius transformations, which
    // the energy of a fine mesh hardly sees (only through the
    // discretization): the steps would otherwise creep along them at a rate
    // of 1e-5 of the energy per step. A coarse mesh's energy does see them
    // (the chord triangles of an icosahedron moved by a Moebius
    // transformation are no longer equilateral): a few steps with every
    // vertex free follow.
    optimize_map(m, Image_surface::UNIT_SPHERE, spread_vertices(points), false, solver, options, result, points);
    Genus_zero_map_options free_steps = options;
    free_steps.max_optimization_steps = std::min(options.max_optimization_steps, 10);
    optimize_map(m, Image_surface::UNIT_SPHERE, none_fixed, false, solver, free_steps, result, points);
    centre(points);
  }
  const std::array<double, 3> c = weighted_centre(points, areas);
  result.normalization_residual = std::sqrt(dot(c, c));
  result.conformal_energy = mean_conformal_distortion(m, Image_surface::UNIT_SPHERE, points);
  result.distortion = spherical_distortion(m, points);
  report_collapsed_faces(m, points, result);
}

// The interior vertex farthest from the boundary (along edges), or no_index.
inline int deepest_interior_vertex(const Indexed_mesh& m, const std::vector<char>& on_border)
{
  std::vector<double> distance(m.number_of_vertices, std::numeric_limits<double>::infinity());
  typedef std::pair<double, int> Entry;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry> > queue;
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(on_border[v])
    {
      distance[v] = 0.;
      queue.push(Entry(0., int(v)));
    }
  while(!queue.empty())
  {
    const Entry top = queue.top();
    queue.pop();
    if(top.first > distance[std::size_t(top.second)])
      continue;
    m.for_each_vertex_neighbor(top.second, [&](int w, int e) {
      const double d = top.first + std::sqrt(m.squared_length(e));
      if(d < distance[std::size_t(w)])
      {
        distance[std::size_t(w)] = d;
        queue.push(Entry(d, w));
      }
    });
  }
  int deepest = no_index;
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(!on_border[v] && (deepest == no_index || distance[v] > distance[std::size_t(deepest)]))
      deepest = int(v);
  return deepest;
}

// The images on the unit circle of the boundary vertices of a disk under its
// Riemann map sending `centre` to 0: the harmonic measure of a boundary arc
// seen from the centre is its image's length over 2 pi. Discretely, the flux
// out of each boundary vertex of the Green's function of the centre (L u = 1
// at the centre, u = 0 on the boundary) is the measure of the vertex's dual
// arc, split between the arc's halves on either side of the vertex in
// proportion to their lengths. Without a centre (no interior vertex) the
// measure is the dual arcs' share of the boundary length. A measure that
// is not positive (negative cotangent weights can make one so, and a
// boundary vertex without interior neighbour has none) is raised to a part
// in a million of the length share, so that the boundary vertices keep
// their order on the circle. False if a solve fails.
// (Exponentially crowded parts of the boundary get more room than the
// Riemann map gives them; see the least gap below.)
template <class SolverTraits>
bool boundary_on_circle(const Indexed_mesh& m, const std::vector<int>& loop, const std::vector<double>& weights,
                        Dirichlet_laplacian<SolverTraits>& laplacian, int centre, std::vector<Complex>& z)
{
  const std::size_t n = loop.size();
  std::vector<double> length(n), measure(n, 0.); // length[k]: edge from vertex k to k + 1
  double perimeter = 0.;
  for(std::size_t k = 0; k < n; ++k)
  {
    length[k] = std::sqrt(m.squared_length(m.halfedge_edge[std::size_t(loop[k])]));
    perimeter += length[k];
  }
  std::vector<double> share(n);
  for(std::size_t k = 0; k < n; ++k)
    share[k] = 0.5 * (length[(k + n - 1) % n] + length[k]) / perimeter;
  if(centre == no_index)
    measure = share;
  else
  {
    std::vector<double> source(m.number_of_vertices, 0.), u;
    source[std::size_t(centre)] = 1.;
    if(!laplacian.poisson_with_zero_boundary(source, u))
      return false;
    std::vector<double> flux(m.number_of_vertices, 0.);
    for(std::size_t e = 0; e < m.number_of_edges; ++e)
    {
      const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
      flux[std::size_t(a)] += weights[e] * u[std::size_t(b)];
      flux[std::size_t(b)] += weights[e] * u[std::size_t(a)];
    }
    double total = 0.;
    for(std::size_t k = 0; k < n; ++k)
    {
      measure[k] = std::max(flux[std::size_t(m.source(loop[k]))], 0.) + 1e-6 * share[k];
      if(!std::isfinite(measure[k]))
        return false;
      total += measure[k];
    }
    for(double& x : measure)
      x /= total;
  }
  const double two_pi = 2. * 3.14159265358979323846;
  std::vector<double> angle(n);
  double before = 0.; // measure of the boundary before the dual arc of vertex k
  for(std::size_t k = 0; k < n; ++k)
  {
    const double previous = length[(k + n - 1) % n];
    angle[k] = two_pi * (before + measure[k] * previous / (previous + length[k]));
    before += measure[k];
  }
  // Gaps of at least 1e-6 radians: three consecutive boundary vertices
  // closer on the circle would make a face between them (one without
  // interior vertex) flatter than double precision can represent (its height
  // is the square of the gaps over 8). Each gap g becomes g (1 - n d / 2 pi) + d,
  // which keeps the sum and the order.
  const double least_gap = std::min(1e-6, 0.5 * two_pi / double(n));
  const double keep = 1. - double(n) * least_gap / two_pi;
  double position = angle[0];
  for(std::size_t k = 0; k < n; ++k)
  {
    z[std::size_t(m.source(loop[k]))] = Complex(std::cos(position), std::sin(position));
    const double gap = k + 1 < n ? angle[k + 1] - angle[k] : angle[0] + two_pi - angle[k];
    position += gap * keep + least_gap;
  }
  return true;
}

// The disk automorphism w -> (w - a) / (1 - conj(a) w) with a the image of
// the centre, which sends it to 0, kept if every face still turns the right
// way; the boundary points are put back on the circle against round-off.
inline void centre_disk(const Indexed_mesh& m, const std::vector<char>& on_border, int centre,
                        std::vector<Point_array>& x, Genus_zero_map_result& result)
{
  result.centre_image = centre == no_index ? Complex(0.) : Complex(x[std::size_t(centre)][0], x[std::size_t(centre)][1]);
  const Complex a = result.centre_image;
  if(a == Complex(0.) || !(std::abs(a) < 1.))
    return;
  std::vector<Point_array> moved(x.size());
  for(std::size_t v = 0; v < x.size(); ++v)
  {
    const Complex w(x[v][0], x[v][1]);
    Complex image = (w - a) / (1. - std::conj(a) * w);
    if(on_border[v])
      image /= std::abs(image);
    moved[v] = Point_array{{image.real(), image.imag(), 0.}};
  }
  moved[std::size_t(centre)] = Point_array{{0., 0., 0.}};
  if(count_image_orientations(m, Image_surface::PLANE, moved).all_positive())
  {
    x.swap(moved);
    result.centre_image = 0.;
  }
}

template <class SolverTraits>
void map_to_disk(const Indexed_mesh& m, int centre, SolverTraits& solver, const Genus_zero_map_options& options,
                 Genus_zero_map_result& result, std::vector<Point_array>& x)
{
  const std::vector<int> loop = boundary_loops(m).front();
  const std::vector<char> on_border = border_vertices(m);
  const std::vector<double> cotangent = hodge_star_1(m);
  bool valid = false;
  for(bool positive : {false, true})
  {
    const std::vector<double> weights = positive ? positive_weights(cotangent) : cotangent;
    Dirichlet_laplacian<SolverTraits> laplacian(m, weights, on_border, solver);
    std::vector<Complex> z(m.number_of_vertices, 0.);
    if(!laplacian.factored() || !boundary_on_circle(m, loop, weights, laplacian, centre, z) ||
       !laplacian.harmonic_extension(z))
      continue;
    x = plane_points(z);
    result.method = positive ? Genus_zero_method::POSITIVE_WEIGHTS : Genus_zero_method::LINEAR_CONFORMAL;
    centre_disk(m, on_border, centre, x, result);
    valid = count_image_orientations(m, Image_surface::PLANE, x).all_positive();
    if(!valid && !positive)
    {
      result.method = Genus_zero_method::UNTANGLED;
      valid = optimize_map(m, Image_surface::PLANE, on_border, true, solver, options, result, x);
    }
    if(valid)
      break;
  }
  if(!valid)
  {
    result.code = x.empty() ? Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM : Error_code::ERROR_MAP_NOT_BIJECTIVE;
    result.message = x.empty() ? "the factorization of the positive-weight Laplacian failed"
                               : "neither the linear conformal map, untangled, nor the positive-weight map (one-to-one "
                                 "in exact arithmetic) are one-to-one in double precision";
    if(x.empty())
      x = plane_points(std::vector<Complex>(m.number_of_vertices, 0.));
    return;
  }
  result.conformal_energy_before = mean_conformal_distortion(m, Image_surface::PLANE, x);
  if(result.method != Genus_zero_method::LINEAR_CONFORMAL || options.angle_optimization == Angle_optimization::ALWAYS)
  {
    optimize_map(m, Image_surface::PLANE, on_border, false, solver, options, result, x);
    centre_disk(m, on_border, centre, x, result);
  }
  result.conformal_energy = mean_conformal_distortion(m, Image_surface::PLANE, x);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(on_border[v])
      result.normalization_residual =
        std::max(result.normalization_residual, std::abs(std::sqrt(dot(x[v], x[v])) - 1.));
  report_collapsed_faces(m, x, result);
}

} // namespace internal
/// \endcond

/// \cond SKIP_IN_MANUAL
namespace internal {
// Refuses options out of their documented range, naming the member.
inline bool check_genus_zero_options(const Genus_zero_map_options& options, Genus_zero_map_result& result)
{
  if(options.max_optimization_steps >= 0 && options.optimization_tolerance >= 0. &&
     std::isfinite(options.optimization_tolerance))
    return true;
  result.code = Error_code::ERROR_WRONG_PARAMETER;
  result.message = options.max_optimization_steps < 0 ? "Genus_zero_map_options::max_optimization_steps is negative"
                                                      : "Genus_zero_map_options::optimization_tolerance must be a "
                                                        "finite number >= 0";
  return false;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// One-to-one conformal map of a closed genus-0 mesh onto the unit sphere.
///
/// First the linear conformal map (Haker et al., IEEE TVCG 2000): a Laplace
/// problem with a dipole in a face, whose solution maps the mesh to the plane
/// with that face at infinity, computed for two distant faces with one
/// factorization and merged where each is accurate, then the inverse
/// stereographic projection and the Moebius transformation that centres the
/// surface's area at the origin (which fixes the map up to a rotation).
/// Negative cotangent weights (obtuse triangles) can make it fold. If any
/// chord triangle turns the wrong way (exact predicates) or the sphere is not
/// covered once, the faces turned over are first untangled (Garanzha et
/// al. 2021); if that fails, the map is replaced by one that is one-to-one by
/// construction: the mesh without its largest face, mapped into the
/// inversion of that face with the cotangent weights raised to be positive (a
/// convex combination map, Floater 2003), projected and centred. Either way
/// its conformal distortion is then minimized by Newton steps that keep every
/// face oriented along the way (see the manual). `options` says when to
/// minimize.
/// \param tm the mesh (closed, genus 0); not modified.
/// \param sphere_map a writable property map from vertices to a 3D point type, filled with points of the unit sphere
///        (also when the result is `Error_code::ERROR_MAP_NOT_BIJECTIVE`, for inspection).
/// \param options when and how long to minimize the angle distortion.
/// \param np optional named parameters: `vertex_point_map`, `geom_traits`, `sparse_linear_solver`.
/// \return the code (`Error_code::OK` only for a one-to-one map), the distortion, how the map was made, and the centring residual.
template <class TriangleMesh, class VertexPointMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_sphere(const TriangleMesh& tm, VertexPointMap sphere_map,
                                              const Genus_zero_map_options& options,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  Genus_zero_map_result result;
  if(!internal::check_genus_zero_options(options, result))
    return result;
  Surface_topology<TriangleMesh> topology(tm, Topology_options(), np);
  if(!topology.is_valid() || !topology.is_closed() || topology.genus() != 0)
  {
    result.code = !topology.is_valid() ? topology.error_code() : Error_code::ERROR_WRONG_PARAMETER;
    result.message = !topology.is_valid() ? topology.error_message()
                                          : "the sphere map needs a closed mesh of genus 0";
    return result;
  }
  const internal::Indexed_mesh& m = topology.data().mesh;
  auto solver = internal::Solver_from_parameters<NamedParameters>::get(np);
  std::vector<internal::Point_array> points;
  internal::map_to_sphere(m, solver, options, result, points);
  const auto& d = topology.descriptors();
  for(std::size_t v = 0; v < points.size(); ++v)
    put(sphere_map, d.vertices[v], Point_3(points[v][0], points[v][1], points[v][2]));
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// `conformal_map_to_sphere()` with its options as named parameters (see
/// `parameters`): `angle_optimization`, `max_optimization_steps` and
/// `optimization_tolerance` (the fields of `Genus_zero_map_options`), beside
/// `vertex_point_map`, `geom_traits` and `sparse_linear_solver`.
template <class TriangleMesh, class VertexPointMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_sphere(const TriangleMesh& tm, VertexPointMap sphere_map,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  return conformal_map_to_sphere(tm, sphere_map, internal::genus_zero_map_options(np), np);
}

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// One-to-one conformal map of a topological disk onto the unit disk sending
/// `centre` to 0 (a discrete Riemann map), with every boundary vertex on the
/// unit circle.
///
/// The boundary goes where the Riemann map sends it: the harmonic measure of
/// each boundary arc seen from the centre (the flux of the centre's Green's
/// function, with cotangent weights) is its image's share of the circle. The
/// interior is the harmonic extension of these boundary values. If a face
/// turns the wrong way (exact predicates), the map is replaced by the same
/// construction with the cotangent weights raised to be positive, one-to-one
/// by construction (a convex combination map onto a convex polygon,
/// Floater 2003), whose conformal distortion is then minimized by Newton
/// steps that keep every face oriented, the boundary held fixed (see the
/// manual). `options` says when to minimize.
/// \param tm the mesh (genus 0, one boundary loop); not modified.
/// \param centre an interior vertex of `tm`, or `boost::graph_traits<TriangleMesh>::null_vertex()`
///        to take the interior vertex farthest from the boundary (along edges). A disk without interior
///        vertex has no centre: its boundary is then spaced by arc length.
/// \param uv_map a writable property map from halfedges to a 2D point type: the image of
///        the corner at `target(h)` in `face(h)` (all corners of a vertex get the same point).
/// \param options when and how long to minimize the angle distortion.
/// \param np optional named parameters: `vertex_point_map`, `geom_traits`, `sparse_linear_solver`.
/// \return the code (`Error_code::OK` only for a one-to-one map), the distortion, how the map was made, and the largest
///         distance of a boundary image to the unit circle.
template <class TriangleMesh, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_disk(const TriangleMesh& tm,
                                            typename boost::graph_traits<TriangleMesh>::vertex_descriptor centre,
                                            HalfedgeUVMap uv_map, const Genus_zero_map_options& options,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename boost::property_traits<HalfedgeUVMap>::value_type Point_2;
  Genus_zero_map_result result;
  if(!internal::check_genus_zero_options(options, result))
    return result;
  Surface_topology<TriangleMesh> topology(tm, Topology_options(), np);
  if(!topology.is_valid() || topology.genus() != 0 || topology.number_of_boundary_loops() != 1)
  {
    result.code = !topology.is_valid() ? topology.error_code() : Error_code::ERROR_WRONG_PARAMETER;
    result.message = !topology.is_valid() ? topology.error_message()
                                          : "the disk map needs a topological disk (genus 0, one boundary loop)";
    return result;
  }
  const internal::Indexed_mesh& m = topology.data().mesh;
  const auto& d = topology.descriptors();
  const std::vector<char> on_border = internal::border_vertices(m);
  int c = internal::no_index;
  if(centre == boost::graph_traits<TriangleMesh>::null_vertex())
    c = internal::deepest_interior_vertex(m, on_border);
  else
  {
    for(std::size_t v = 0; v < d.vertices.size(); ++v)
      if(d.vertices[v] == centre)
        c = int(v);
    if(c == internal::no_index || on_border[std::size_t(c)])
    {
      result.code = Error_code::ERROR_WRONG_PARAMETER;
      result.message = "the centre must be an interior vertex of the mesh (or null_vertex(), to let the function "
                       "choose)";
      return result;
    }
  }
  auto solver = internal::Solver_from_parameters<NamedParameters>::get(np);
  std::vector<internal::Point_array> x;
  internal::map_to_disk(m, c, solver, options, result, x);
  std::vector<std::complex<double> > corners(3 * m.number_of_faces);
  for(std::size_t h = 0; h < corners.size(); ++h)
    corners[h] = std::complex<double>(x[std::size_t(m.face_vertex[h])][0], x[std::size_t(m.face_vertex[h])][1]);
  result.distortion = internal::measure_distortion(m, corners);
  result.distortion.flipped_faces = internal::count_image_orientations(m, internal::Image_surface::PLANE, x).negative;
  for(std::size_t h = 0; h < corners.size(); ++h)
  {
    const std::complex<double>& p = corners[std::size_t(internal::Indexed_mesh::next(int(h)))];
    put(uv_map, d.halfedges[h], Point_2(p.real(), p.imag()));
  }
  return result;
}

/// \ingroup PkgGlobalConformalParameterizationGenusZero
/// `conformal_map_to_disk()` with its options as named parameters, as for
/// `conformal_map_to_sphere()`.
template <class TriangleMesh, class HalfedgeUVMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Genus_zero_map_result conformal_map_to_disk(const TriangleMesh& tm,
                                            typename boost::graph_traits<TriangleMesh>::vertex_descriptor centre,
                                            HalfedgeUVMap uv_map,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  return conformal_map_to_disk(tm, centre, uv_map, internal::genus_zero_map_options(np), np);
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_GENUS_ZERO_MAPS_H
