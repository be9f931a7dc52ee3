// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in image_orientation.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/image_orientation.h>

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
int image_orientation(Image_surface surface, const Point_array& a, const Point_array& b, const Point_array& c)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  if(surface == Image_surface::PLANE)
    return int(CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])));
  return int(CGAL::orientation(K::Point_3(0., 0., 0.), K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]),
                               K::Point_3(c[0], c[1], c[2])));
}

CGAL_GCP_INLINE_FUNCTION
int face_image_orientation(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x,
                           std::size_t f)
{
  return image_orientation(surface, x[std::size_t(m.face_vertex[3 * f])], x[std::size_t(m.face_vertex[3 * f + 1])],
                           x[std::size_t(m.face_vertex[3 * f + 2])]);
}

CGAL_GCP_INLINE_FUNCTION
Orientation_counts count_image_orientations(const Indexed_mesh& m, Image_surface surface,
                                            const std::vector<Point_array>& x)
{
  Orientation_counts counts;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const int o = face_image_orientation(m, surface, x, f);
    counts.negative += o < 0;
    counts.flat += o == 0;
  }
  return counts;
}

CGAL_GCP_INLINE_FUNCTION
double solid_angle(const Point_array& a, const Point_array& b, const Point_array& c)
{
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double denominator = 1. + (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) + (b[0] * c[0] + b[1] * c[1] + b[2] * c[2]) +
                             (c[0] * a[0] + c[1] * a[1] + c[2] * a[2]);
  return 2. * std::atan2(det, denominator);
}

CGAL_GCP_INLINE_FUNCTION
long sphere_covering_degree(const Indexed_mesh& m, const std::vector<Point_array>& x)
{
  double total = 0.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    total += solid_angle(x[std::size_t(m.face_vertex[3 * f])], x[std::size_t(m.face_vertex[3 * f + 1])],
                         x[std::size_t(m.face_vertex[3 * f + 2])]);
  return std::lround(total / (4. * 3.14159265358979323846));
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_IMPL_H
