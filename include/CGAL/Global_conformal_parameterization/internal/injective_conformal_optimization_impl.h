// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in injective_conformal_optimization.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/injective_conformal_optimization.h>

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/image_orientation.h>
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::vector<Conformal_energy_face> conformal_energy_faces(const Indexed_mesh& m)
{
  std::vector<Conformal_energy_face> faces(m.number_of_faces);
  double total = 0.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::array<double, 3>& p0 = m.points[std::size_t(m.face_vertex[3 * f])];
    const std::array<double, 3> e1 = difference(m.points[std::size_t(m.face_vertex[3 * f + 1])], p0);
    const std::array<double, 3> e2 = difference(m.points[std::size_t(m.face_vertex[3 * f + 2])], p0);
    const std::array<double, 3> n = cross(e1, e2);
    const double twice_area = std::sqrt(dot(n, n));
    faces[f].a = dot(e1, e1);
    faces[f].b = dot(e1, e2);
    faces[f].d = dot(e2, e2);
    faces[f].inverse_twice_area = 1. / twice_area;
    faces[f].weight = twice_area;
    total += twice_area;
  }
  for(Conformal_energy_face& face : faces)
    face.weight /= total;
  return faces;
}

CGAL_GCP_INLINE_FUNCTION
bool add_distortion(double weight, double c, const Face_function& l, const Face_function& area,
                    double epsilon, bool derivatives, Face_function& f)
{
  const double cl = c * l.value;
  const double q = area.value / cl;
  double chi = q, chi1 = 1., chi2 = 0.;
  if(epsilon > 0.)
  {
    const double root = std::sqrt(epsilon * epsilon + q * q);
    chi = 0.5 * (q + root);
    chi1 = 0.5 * (1. + q / root);
    chi2 = 0.5 * epsilon * epsilon / (root * root * root);
  }
  if(!(chi > 0.) || !std::isfinite(chi))
    return false;
  f.value += weight / chi;
  if(!derivatives)
    return true;
  const double psi1 = -chi1 / (chi * chi), psi2 = 2. * chi1 * chi1 / (chi * chi * chi) - chi2 / (chi * chi);
  // q = A / M with M = c L.
  const Vector9 gm = c * l.gradient;
  const Vector9 gq = area.gradient / cl - area.value * gm / (cl * cl);
  const Matrix9 hq = area.hessian / cl - (area.gradient * gm.transpose() + gm * area.gradient.transpose()) / (cl * cl) -
                     area.value * c * l.hessian / (cl * cl) + 2. * area.value * gm * gm.transpose() / (cl * cl * cl);
  f.gradient += weight * psi1 * gq;
  f.hessian += weight * (psi2 * gq * gq.transpose() + psi1 * hq);
  return true;
}

CGAL_GCP_INLINE_FUNCTION
bool face_distortion(const Conformal_energy_face& r, const Distortion_measure& measure, const Point_array& x0,
                     const Point_array& x1, const Point_array& x2, bool derivatives, Face_function& f)
{
  const bool sphere = measure.surface == Image_surface::UNIT_SPHERE;
  const Eigen::Vector3d P0 = sphere ? Eigen::Vector3d(x0[0], x0[1], x0[2]) : Eigen::Vector3d(0., 0., 1.);
  const Eigen::Vector3d E1(x1[0] - x0[0], x1[1] - x0[1], x1[2] - x0[2]);
  const Eigen::Vector3d E2(x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]);
  const Eigen::Vector3d N = E1.cross(E2);
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  f = Face_function();

  Face_function l;
  l.value = r.d * E1.squaredNorm() - 2. * r.b * E1.dot(E2) + r.a * E2.squaredNorm();
  Face_function det; // det(p0, e1, e2)
  det.value = P0.dot(N);
  if(derivatives)
  {
    l.gradient.segment<3>(3) = 2. * r.d * E1 - 2. * r.b * E2;
    l.gradient.segment<3>(6) = 2. * r.a * E2 - 2. * r.b * E1;
    l.hessian.block<3, 3>(3, 3) = 2. * r.d * I;
    l.hessian.block<3, 3>(6, 6) = 2. * r.a * I;
    l.hessian.block<3, 3>(3, 6) = l.hessian.block<3, 3>(6, 3) = -2. * r.b * I;
    if(sphere)
      det.gradient.segment<3>(0) = N;
    det.gradient.segment<3>(3) = E2.cross(P0);
    det.gradient.segment<3>(6) = P0.cross(E1);
    det.hessian.block<3, 3>(3, 6) = -cross_matrix(P0);
    det.hessian.block<3, 3>(6, 3) = cross_matrix(P0);
    if(sphere)
    {
      det.hessian.block<3, 3>(0, 3) = -cross_matrix(E2);
      det.hessian.block<3, 3>(3, 0) = cross_matrix(E2);
      det.hessian.block<3, 3>(0, 6) = cross_matrix(E1);
      det.hessian.block<3, 3>(6, 0) = -cross_matrix(E1);
    }
  }
  const double c = r.inverse_twice_area;
  bool ok = true;
  if(!sphere || measure.untangling_epsilon > 0.)
    ok = add_distortion(r.weight, c, l, det, measure.untangling_epsilon, derivatives, f);
  else
  {
    // |e1 x e2|, and its derivatives with J = d n / d(e1, e2) = [-[e2]x, [e1]x].
    Face_function area;
    area.value = N.norm();
    if(derivatives && area.value > 0.)
    {
      const Eigen::Vector3d unit = N / area.value;
      Eigen::Matrix<double, 3, 9> jacobian = Eigen::Matrix<double, 3, 9>::Zero();
      jacobian.block<3, 3>(0, 3) = -cross_matrix(E2);
      jacobian.block<3, 3>(0, 6) = cross_matrix(E1);
      area.gradient = jacobian.transpose() * unit;
      area.hessian = (jacobian.transpose() * jacobian - area.gradient * area.gradient.transpose()) / area.value;
      area.hessian.block<3, 3>(3, 6) -= cross_matrix(unit);
      area.hessian.block<3, 3>(6, 3) += cross_matrix(unit);
    }
    const double share = measure.radial_share;
    ok = area.value > 0. && add_distortion((1. - share) * r.weight, c, l, area, 0., derivatives, f) &&
         (share == 0. || add_distortion(share * r.weight, c, l, det, 0., derivatives, f));
  }
  if(!ok)
    f.value = std::numeric_limits<double>::infinity();
  return ok;
}

CGAL_GCP_INLINE_FUNCTION
double conformal_energy(const Indexed_mesh& m, const std::vector<Conformal_energy_face>& faces,
                        const Distortion_measure& measure, const std::vector<Point_array>& x)
{
  double total = 0.;
  Face_function f;
  for(std::size_t fi = 0; fi < m.number_of_faces; ++fi)
  {
    face_distortion(faces[fi], measure, x[std::size_t(m.face_vertex[3 * fi])], x[std::size_t(m.face_vertex[3 * fi + 1])],
                    x[std::size_t(m.face_vertex[3 * fi + 2])], false, f);
    total += f.value;
  }
  return total;
}

CGAL_GCP_INLINE_FUNCTION
double smallest_normalized_area(const Indexed_mesh& m, const std::vector<Conformal_energy_face>& faces,
                                Image_surface surface, const std::vector<Point_array>& x)
{
  double least = std::numeric_limits<double>::infinity();
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const Point_array& x0 = x[std::size_t(m.face_vertex[3 * f])];
    const std::array<double, 3> e1 = difference(x[std::size_t(m.face_vertex[3 * f + 1])], x0);
    const std::array<double, 3> e2 = difference(x[std::size_t(m.face_vertex[3 * f + 2])], x0);
    const std::array<double, 3> p0 = surface == Image_surface::UNIT_SPHERE ? x0 : Point_array{{0., 0., 1.}};
    const Conformal_energy_face& r = faces[f];
    const double l = r.d * dot(e1, e1) - 2. * r.b * dot(e1, e2) + r.a * dot(e2, e2);
    least = std::min(least, dot(p0, cross(e1, e2)) / (r.inverse_twice_area * l));
  }
  return least;
}

CGAL_GCP_INLINE_FUNCTION
double mean_conformal_distortion(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x)
{
  Distortion_measure measure;
  measure.surface = surface;
  measure.radial_share = 0.;
  return conformal_energy(m, conformal_energy_faces(m), measure, x);
}

CGAL_GCP_INLINE_FUNCTION
double first_positive_root(double c0, double c1, double c2, double c3)
{
  auto value = [&](double t) { return c0 + t * (c1 + t * (c2 + t * c3)); };
  double ends[4];
  int count = 0;
  // Critical points: roots of c1 + 2 c2 t + 3 c3 t^2 in (0, 1).
  const double qa = 3. * c3, qb = 2. * c2, qc = c1;
  auto keep = [&](double t) {
    if(t > 0. && t < 1.)
      ends[count++] = t;
  };
  if(qa != 0.)
  {
    const double disc = qb * qb - 4. * qa * qc;
    if(disc >= 0.)
    {
      // The root of larger magnitude first, the other from the product.
      const double q = -0.5 * (qb + (qb >= 0. ? std::sqrt(disc) : -std::sqrt(disc)));
      if(q != 0.)
      {
        keep(q / qa);
        keep(qc / q);
      }
    }
  }
  else if(qb != 0.)
    keep(-qc / qb);
  std::sort(ends, ends + count);
  ends[count++] = 1.;
  double left = 0.;
  for(int i = 0; i < count; ++i)
  {
    const double right = ends[i];
    if(value(right) <= 0.)
    {
      double low = left, high = right;
      for(int k = 0; k < 60 && high - low > 1e-15 * high; ++k)
      {
        const double mid = 0.5 * (low + high);
        (value(mid) > 0. ? low : high) = mid;
      }
      return low;
    }
    left = right;
  }
  return std::numeric_limits<double>::infinity();
}

CGAL_GCP_INLINE_FUNCTION
double largest_safe_step(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x,
                         const std::vector<Point_array>& step)
{
  const std::array<double, 3> zero{{0., 0., 0.}};
  double t = std::numeric_limits<double>::infinity();
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::size_t v0 = std::size_t(m.face_vertex[3 * f]), v1 = std::size_t(m.face_vertex[3 * f + 1]),
                      v2 = std::size_t(m.face_vertex[3 * f + 2]);
    // det(p0 + t q0, u + t du, w + t dw) with u, w the edges from corner 0:
    // on the sphere p0 = x0; in the plane p0 = (0, 0, 1), which makes it the
    // planar orientation of the edges.
    const std::array<double, 3> u = difference(x[v1], x[v0]), w = difference(x[v2], x[v0]);
    const std::array<double, 3> du = difference(step[v1], step[v0]), dw = difference(step[v2], step[v0]);
    const bool sphere = surface == Image_surface::UNIT_SPHERE;
    if(du == zero && dw == zero && (!sphere || step[v0] == zero))
      continue;
    const std::array<double, 3> p0 = sphere ? x[v0] : std::array<double, 3>{{0., 0., 1.}};
    const std::array<double, 3> q0 = sphere ? step[v0] : zero;
    const double c0 = determinant(p0, u, w);
    const double c1 = determinant(q0, u, w) + determinant(p0, du, w) + determinant(p0, u, dw);
    const double c2 = determinant(q0, du, w) + determinant(q0, u, dw) + determinant(p0, du, dw);
    const double c3 = determinant(q0, du, dw);
    if(!(c0 > 0.))
      return 0.;
    t = std::min(t, first_positive_root(c0, c1, c2, c3));
  }
  return t;
}

CGAL_GCP_INLINE_FUNCTION
std::array<Point_array, 2> tangent_basis(Image_surface surface, const Point_array& x)
{
  if(surface == Image_surface::PLANE)
    return {{Point_array{{1., 0., 0.}}, Point_array{{0., 1., 0.}}}};
  // The coordinate axis least aligned with x, made orthogonal to it.
  int axis = 0;
  for(int k = 1; k < 3; ++k)
    if(std::abs(x[std::size_t(k)]) < std::abs(x[std::size_t(axis)]))
      axis = k;
  Point_array e{{0., 0., 0.}};
  e[std::size_t(axis)] = 1.;
  Point_array t1 = cross(x, e);
  const double length = std::sqrt(dot(t1, t1));
  for(double& c : t1)
    c /= length;
  return {{t1, cross(x, t1)}};
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INJECTIVE_CONFORMAL_OPTIMIZATION_IMPL_H
