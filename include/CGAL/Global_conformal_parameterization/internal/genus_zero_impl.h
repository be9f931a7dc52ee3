// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in genus_zero.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/genus_zero.h>

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/image_orientation.h>
#include <CGAL/Global_conformal_parameterization/internal/injective_conformal_optimization.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>
#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::vector<double> positive_weights(std::vector<double> weights)
{
  for(double& w : weights)
    if(!(w >= smallest_positive_weight)) // NaN included
      w = smallest_positive_weight;
  return weights;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> plane_points(const std::vector<Complex>& z)
{
  std::vector<Point_array> x(z.size());
  for(std::size_t v = 0; v < z.size(); ++v)
    x[v] = Point_array{{z[v].real(), z[v].imag(), 0.}};
  return x;
}

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> inverse_stereographic(const Complex& z)
{
  const double r2 = std::norm(z);
  if(!std::isfinite(r2))
    return {{0., 0., 1.}}; // infinity is the north pole
  return {{2. * z.real() / (1. + r2), 2. * z.imag() / (1. + r2), (r2 - 1.) / (1. + r2)}};
}

CGAL_GCP_INLINE_FUNCTION
std::vector<double> vertex_areas(const Indexed_mesh& m)
{
  std::vector<double> area(m.number_of_vertices, 0.);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const double a = face_area(m, int(f)) / 3.;
    for(int i = 0; i < 3; ++i) area[std::size_t(m.face_vertex[3 * f + std::size_t(i)])] += a;
  }
  return area;
}

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> weighted_centre(const std::vector<std::array<double, 3> >& x,
                                      const std::vector<double>& weight)
{
  double total = 0.;
  for(double w : weight)
    total += w;
  std::array<double, 3> c{{0., 0., 0.}};
  for(std::size_t i = 0; i < x.size(); ++i)
    for(int k = 0; k < 3; ++k)
      c[std::size_t(k)] += weight[i] * x[i][std::size_t(k)] / total;
  return c;
}

CGAL_GCP_INLINE_FUNCTION
Map_distortion spherical_distortion(const Indexed_mesh& m, const std::vector<std::array<double, 3> >& image)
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
      const std::size_t a = std::size_t(v[(c + 1) % 3]), b = std::size_t(v[(c + 2) % 3]), o = std::size_t(v[c]);
      const double surface = angle(difference(m.points[a], m.points[o]), difference(m.points[b], m.points[o]));
      const double sphere = angle(difference(image[a], image[o]), difference(image[b], image[o]));
      const double error = std::abs(sphere - surface) * degrees;
      sum += error;
      d.angle_max_deg = std::max(d.angle_max_deg, error);
    }
    const std::array<double, 3> n = cross(difference(image[std::size_t(v[1])], image[std::size_t(v[0])]),
                                          difference(image[std::size_t(v[2])], image[std::size_t(v[0])]));
    if(face_image_orientation(m, Image_surface::UNIT_SPHERE, image, f) < 0)
      ++d.flipped_faces;
    // The conformal factor of the chord triangle.
    const std::array<double, 3> s = cross(difference(m.points[std::size_t(v[1])], m.points[std::size_t(v[0])]),
                                          difference(m.points[std::size_t(v[2])], m.points[std::size_t(v[0])]));
    const double surface_area = 0.5 * std::sqrt(dot(s, s));
    scales.add(surface_area, 0.5 * std::sqrt(dot(n, n)) / surface_area);
  }
  d.angle_mean_deg = sum / (3. * double(m.number_of_faces));
  scales.write(d);
  return d;
}

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> face_centroid(const Indexed_mesh& m, int f)
{
  std::array<double, 3> c{{0., 0., 0.}};
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < 3; ++k)
      c[std::size_t(k)] += m.points[std::size_t(m.face_vertex[3 * std::size_t(f) + std::size_t(i)])][std::size_t(k)] / 3.;
  return c;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> project_to_sphere(const Indexed_mesh& m, const std::vector<Complex>& z)
{
  std::vector<Point_array> points(z.size());
  for(std::size_t v = 0; v < z.size(); ++v)
    points[v] = inverse_stereographic(z[v]);
  if(count_image_orientations(m, Image_surface::UNIT_SPHERE, points).negative * 2 > m.number_of_faces)
    for(std::size_t v = 0; v < z.size(); ++v)
      points[v] = inverse_stereographic(std::conj(z[v]));
  return points;
}

CGAL_GCP_INLINE_FUNCTION
bool is_bijective_sphere_map(const Indexed_mesh& m, const std::vector<Point_array>& points)
{
  return count_image_orientations(m, Image_surface::UNIT_SPHERE, points).all_positive() &&
         sphere_covering_degree(m, points) == 1;
}

CGAL_GCP_INLINE_FUNCTION
int largest_face(const Indexed_mesh& m)
{
  int best = 0;
  double largest = -1.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    if(face_area(m, int(f)) > largest)
    {
      largest = face_area(m, int(f));
      best = int(f);
    }
  return best;
}

CGAL_GCP_INLINE_FUNCTION
Eigen::Vector4cd fit_moebius(const std::vector<Complex>& z1, const std::vector<Complex>& z2,
                             const std::vector<char>& selected)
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

CGAL_GCP_INLINE_FUNCTION
Indexed_mesh without_face(const Indexed_mesh& m, int f)
{
  Indexed_mesh disk;
  disk.number_of_vertices = m.number_of_vertices;
  disk.number_of_faces = m.number_of_faces - 1;
  disk.points = m.points;
  const int removed = 3 * f;
  auto renumbered = [removed](int h) { return h < removed ? h : h - 3; };
  disk.face_vertex.reserve(3 * disk.number_of_faces);
  disk.twin.reserve(3 * disk.number_of_faces);
  for(int h = 0; h < int(3 * m.number_of_faces); ++h)
  {
    if(Indexed_mesh::face_of(h) == f)
      continue;
    disk.face_vertex.push_back(m.face_vertex[std::size_t(h)]);
    const int t = m.twin[std::size_t(h)];
    disk.twin.push_back(t == no_index || Indexed_mesh::face_of(t) == f ? no_index : renumbered(t));
  }
  index_edges(disk);
  return disk;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> project_from_interior_point(const std::vector<Point_array>& plane,
                                                     const std::array<int, 3>& pole_corners)
{
  const double c = 0.5, pole_height = 0.25;
  double nearest = std::numeric_limits<double>::infinity();
  for(int corner : pole_corners)
    nearest = std::min(nearest, std::hypot(plane[std::size_t(corner)][0], plane[std::size_t(corner)][1]));
  const double scale = (1. + c) * std::sqrt(1. - pole_height * pole_height) / ((c - pole_height) * nearest);
  std::vector<Point_array> points(plane.size());
  for(std::size_t v = 0; v < plane.size(); ++v)
  {
    // p = C + t d, d = q - C, |p| = 1, t > 0.
    const std::array<double, 3> d{{scale * plane[v][0], -scale * plane[v][1], -1. - c}};
    const double cd = c * d[2], dd = dot(d, d);
    const double t = (-cd + std::sqrt(cd * cd - dd * (c * c - 1.))) / dd;
    Point_array& p = points[v];
    p = Point_array{{t * d[0], t * d[1], c + t * d[2]}};
    const double norm = std::sqrt(dot(p, p)); // on the sphere to the last bit
    for(double& x : p)
      x /= norm;
  }
  return points;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_IMPL_H
