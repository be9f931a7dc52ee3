// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Conformal maps of a closed genus-0 mesh to the plane, each with a simple
// pole in one of the faces `poles` (Haker et al., IEEE TVCG 2000): u + iv with
// L u = d_x, L v = -d_y, the weak forms of the derivatives of a Dirac mass at a
// point of the pole face along an orthonormal frame (e_x, e_y) of its plane:
// (L u)_w = grad(phi_w) . e_x for the three vertices w of that face, 0
// elsewhere. One factorization, two back-solves per pole; one vertex outside
// the pole faces is pinned.
template <class SolverTraits>
Error_code dipole_maps(const Indexed_mesh& m, SolverTraits& solver, const std::vector<int>& poles,
                       std::vector<std::vector<std::complex<double> > >& maps, std::string& message)
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;
  const int nv = int(m.number_of_vertices);
  auto in_a_pole = [&](int v) {
    for(int pole : poles)
      for(int i = 0; i < 3; ++i)
        if(m.face_vertex[3 * pole + i] == v)
          return true;
    return false;
  };
  int pinned = 0;
  while(in_a_pole(pinned))
    ++pinned;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };

  const Matrix laplacian = make_pinned_laplacian<Matrix>(m, hodge_star_1(m), pinned);
  NT denominator = 1;
  if(!solver.factor(laplacian, denominator))
  {
    message = "the factorization of the cotangent Laplacian failed";
    return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }

  maps.assign(poles.size(), std::vector<std::complex<double> >(nv, 0.));
  Vector rhs_u(nv - 1), rhs_v(nv - 1), u(nv - 1), v(nv - 1);
  for(std::size_t p = 0; p < poles.size(); ++p)
  {
    // Frame of the pole face and gradients of its hat functions.
    const int* corner = &m.face_vertex[3 * poles[p]];
    const std::array<double, 3> ab = difference(m.points[corner[1]], m.points[corner[0]]);
    std::array<double, 3> normal = cross(ab, difference(m.points[corner[2]], m.points[corner[0]]));
    const double twice_area = std::sqrt(dot(normal, normal));
    for(double& c : normal) c /= twice_area;
    std::array<double, 3> ex = ab;
    const double length = std::sqrt(dot(ab, ab));
    for(double& c : ex) c /= length;
    const std::array<double, 3> ey = cross(normal, ex);
    for(int i = 0; i < nv - 1; ++i) rhs_u[i] = rhs_v[i] = 0.;
    for(int i = 0; i < 3; ++i)
    {
      // grad phi_i = normal x (opposite edge, along the face) / (2 area).
      std::array<double, 3> gradient =
        cross(normal, difference(m.points[corner[(i + 2) % 3]], m.points[corner[(i + 1) % 3]]));
      for(double& c : gradient) c /= twice_area;
      rhs_u[reduced(corner[i])] = dot(gradient, ex);
      rhs_v[reduced(corner[i])] = -dot(gradient, ey);
    }
    if(!solver.linear_solver(rhs_u, u) || !solver.linear_solver(rhs_v, v))
    {
      message = "a back-solve with the cotangent Laplacian failed";
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    }
    for(int w = 0; w < nv; ++w)
      if(w != pinned)
        maps[p][w] = std::complex<double>(double(u[reduced(w)] / denominator), double(v[reduced(w)] / denominator));
  }
  return OK;
}

inline std::array<double, 3> inverse_stereographic(const std::complex<double>& z)
{
  const double r2 = std::norm(z);
  return {{2. * z.real() / (1. + r2), 2. * z.imag() / (1. + r2), (r2 - 1.) / (1. + r2)}};
}

// Vertex areas (a third of the incident face areas).
inline std::vector<double> vertex_areas(const Indexed_mesh& m)
{
  std::vector<double> area(m.number_of_vertices, 0.);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const double a = face_area(m, int(f)) / 3.;
    for(int i = 0; i < 3; ++i) area[m.face_vertex[3 * f + i]] += a;
  }
  return area;
}

// Moves points of the unit sphere by Moebius transformations until the
// weighted centre of mass is the origin: at each step the hyperbolic isometry
// of the ball that sends the current centre c to 0,
// x -> ((1 - |c|^2)(x - c) - |x - c|^2 c) / (1 - 2<x, c> + |c|^2), restricted
// to the sphere. Returns the final distance of the centre to the origin.
inline double center_by_moebius(std::vector<std::array<double, 3> >& x, const std::vector<double>& weight,
                                int max_iterations, int& iterations)
{
  double total = 0.;
  for(double w : weight) total += w;
  double residual = 1.;
  for(iterations = 0; iterations < max_iterations; ++iterations)
  {
    std::array<double, 3> c{{0., 0., 0.}};
    for(std::size_t i = 0; i < x.size(); ++i)
      for(int k = 0; k < 3; ++k) c[k] += weight[i] * x[i][k] / total;
    residual = std::sqrt(dot(c, c));
    if(residual < 1e-12)
      break;
    // Damped near the sphere, where one full step can overshoot.
    const double step = residual > 0.5 ? 0.5 / residual : 1.;
    for(double& ck : c) ck *= step;
    const double c2 = dot(c, c);
    for(std::array<double, 3>& p : x)
    {
      const std::array<double, 3> d = difference(p, c);
      const double denominator = 1. - 2. * dot(p, c) + c2;
      for(int k = 0; k < 3; ++k) p[k] = ((1. - c2) * d[k] - dot(d, d) * c[k]) / denominator;
      const double norm = std::sqrt(dot(p, p)); // back onto the sphere against round-off
      for(double& pk : p) pk /= norm;
    }
  }
  return residual;
}

// Angle error and orientation of a map of the faces to triangles in space
// (chords of the sphere), against the mesh.
inline Map_distortion spherical_distortion(const Indexed_mesh& m, const std::vector<std::array<double, 3> >& image)
{
  const double degrees = 180. / 3.14159265358979323846;
  Map_distortion d;
  Area_scale_statistics scales;
  double sum = 0.;
  auto angle = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    const std::array<double, 3> n = cross(a, b);
    return std::atan2(std::sqrt(dot(n, n)), dot(a, b));
  };
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const int* v = &m.face_vertex[3 * f];
    for(int c = 0; c < 3; ++c)
    {
      const int a = v[(c + 1) % 3], b = v[(c + 2) % 3], o = v[c];
      const double surface = angle(difference(m.points[a], m.points[o]), difference(m.points[b], m.points[o]));
      const double sphere = angle(difference(image[a], image[o]), difference(image[b], image[o]));
      const double error = std::abs(sphere - surface) * degrees;
      sum += error;
      d.angle_max_deg = std::max(d.angle_max_deg, error);
    }
    const std::array<double, 3> n = cross(difference(image[v[1]], image[v[0]]), difference(image[v[2]], image[v[0]]));
    if(dot(n, image[v[0]]) < 0.)
      ++d.flipped_faces;
    // The conformal factor of the chord triangle.
    const std::array<double, 3> s = cross(difference(m.points[v[1]], m.points[v[0]]),
                                          difference(m.points[v[2]], m.points[v[0]]));
    const double surface_area = 0.5 * std::sqrt(dot(s, s));
    scales.add(surface_area, 0.5 * std::sqrt(dot(n, n)) / surface_area);
  }
  d.angle_mean_deg = sum / (3. * double(m.number_of_faces));
  scales.write(d);
  return d;
}

inline std::array<double, 3> face_centroid(const Indexed_mesh& m, int f)
{
  std::array<double, 3> c{{0., 0., 0.}};
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 3; ++k)
      c[k] += m.points[m.face_vertex[3 * f + i]][k] / 3.;
  return c;
}

// The Moebius transformation z2 = (a z1 + b) / (c z1 + d) closest, in the
// least-squares sense of |a z1 + b - c z1 z2 - d z2| with |(a, b, c, d)| = 1,
// to the correspondences of the selected vertices; returned as (a, b, c, d).
inline Eigen::Vector4cd fit_moebius(const std::vector<std::complex<double> >& z1,
                                    const std::vector<std::complex<double> >& z2, const std::vector<char>& selected)
{
  Eigen::Matrix4cd normal = Eigen::Matrix4cd::Zero();
  for(std::size_t v = 0; v < z1.size(); ++v)
    if(selected[v])
    {
      Eigen::Vector4cd row(z1[v], 1., -z1[v] * z2[v], -z2[v]);
      normal += row.conjugate() * row.transpose();
    }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4cd> eigen(normal);
  return eigen.eigenvectors().col(0);
}

// Closed genus 0: conformal map to the unit sphere, centred by a Moebius
// transformation so that the surface's area is centred at the origin. The
// discrete dipole is accurate away from its face only, so two maps are made,
// with poles in two distant faces; each vertex takes its image from the map
// whose pole is farther, the second map carried into the first by the Moebius
// transformation fitted where both are accurate (vertices at comparable
// distances from both poles).
template <class SolverTraits>
Error_code sphere_map(const Indexed_mesh& m, SolverTraits& solver,
                      std::vector<std::array<double, 3> >& points, double& center_residual,
                      int& moebius_iterations, std::string& message)
{
  const std::size_t nv = m.number_of_vertices;
  const std::array<double, 3> first = face_centroid(m, 0);
  int second = 0;
  double farthest = -1.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::array<double, 3> d = difference(face_centroid(m, int(f)), first);
    if(dot(d, d) > farthest) { farthest = dot(d, d); second = int(f); }
  }
  std::vector<std::vector<std::complex<double> > > maps;
  const Error_code code = dipole_maps(m, solver, std::vector<int>{0, second}, maps, message);
  if(code != OK)
    return code;

  const std::array<double, 3> other = face_centroid(m, second);
  std::vector<double> ratio(nv); // distance to the first pole / distance to the second
  for(std::size_t v = 0; v < nv; ++v)
  {
    const std::array<double, 3> a = difference(m.points[v], first), b = difference(m.points[v], other);
    ratio[v] = std::sqrt(dot(a, a) / std::max(dot(b, b), 1e-300));
  }
  std::vector<char> middle(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
    middle[v] = ratio[v] > 0.7 && ratio[v] < 1.4;
  const Eigen::Vector4cd moebius = fit_moebius(maps[0], maps[1], middle);
  std::vector<std::complex<double> > z(nv);
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(ratio[v] >= 1.)
      z[v] = maps[0][v]; // farther from the first pole
    else // invert z2 = (a z1 + b) / (c z1 + d): z1 = (d z2 - b) / (a - c z2)
      z[v] = (moebius[3] * maps[1][v] - moebius[1]) / (moebius[0] - moebius[2] * maps[1][v]);
  }

  points.resize(nv);
  for(std::size_t v = 0; v < nv; ++v)
    points[v] = inverse_stereographic(z[v]);
  // Orientation: the projection may reverse it; then use the conjugate.
  if(spherical_distortion(m, points).flipped_faces * 2 > m.number_of_faces)
    for(std::size_t v = 0; v < nv; ++v)
      points[v] = inverse_stereographic(std::conj(z[v]));
  center_residual = center_by_moebius(points, vertex_areas(m), 200, moebius_iterations);
  return OK;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H
