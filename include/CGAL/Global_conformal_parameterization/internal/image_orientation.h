// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Where the vertex images of a genus-0 map live. Points are stored with three
// coordinates in both cases; in the plane the third one is 0 and ignored.
enum class Image_surface { PLANE, UNIT_SPHERE };

typedef std::array<double, 3> Point_array;

// The orientation of the image of a triangle (a, b, c), decided exactly for
// the doubles stored (CGAL's filtered predicates): in the plane, the
// orientation of the three points; on the sphere, that of the tetrahedron
// (O, a, b, c), i.e. the sign of det(a, b, c), positive when the chord
// triangle turns counterclockwise seen from outside the sphere.
inline int image_orientation(Image_surface surface, const Point_array& a, const Point_array& b, const Point_array& c)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  if(surface == Image_surface::PLANE)
    return int(CGAL::orientation(K::Point_2(a[0], a[1]), K::Point_2(b[0], b[1]), K::Point_2(c[0], c[1])));
  return int(CGAL::orientation(K::Point_3(0., 0., 0.), K::Point_3(a[0], a[1], a[2]), K::Point_3(b[0], b[1], b[2]),
                               K::Point_3(c[0], c[1], c[2])));
}

inline int face_image_orientation(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x,
                                  std::size_t f)
{
  return image_orientation(surface, x[std::size_t(m.face_vertex[3 * f])], x[std::size_t(m.face_vertex[3 * f + 1])],
                           x[std::size_t(m.face_vertex[3 * f + 2])]);
}

// How many face images turn the wrong way or are flat, exactly.
struct Orientation_counts
{
  std::size_t negative = 0;
  std::size_t flat = 0;
  bool all_positive() const { return negative == 0 && flat == 0; }
};

inline Orientation_counts count_image_orientations(const Indexed_mesh& m, Image_surface surface,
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

// The solid angle of the geodesic triangle of three unit vectors, signed by
// det(a, b, c) (Van Oosterom and Strackee, IEEE TBME 1983):
// tan(Omega / 2) = det(a, b, c) / (1 + a.b + b.c + c.a).
inline double solid_angle(const Point_array& a, const Point_array& b, const Point_array& c)
{
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0]);
  const double denominator = 1. + (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) + (b[0] * c[0] + b[1] * c[1] + b[2] * c[2]) +
                             (c[0] * a[0] + c[1] * a[1] + c[2] * a[2]);
  return 2. * std::atan2(det, denominator);
}

// The number of times the face images of a closed mesh cover the unit sphere:
// their solid angles add up to 4 pi times it. Faces that all turn the right
// way and cover the sphere once make a bijection; covering it twice they would
// make a branched double cover, which no orientation test sees.
inline long sphere_covering_degree(const Indexed_mesh& m, const std::vector<Point_array>& x)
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

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H
