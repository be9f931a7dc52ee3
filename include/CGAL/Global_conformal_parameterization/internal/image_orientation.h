// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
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
CGAL_GCP_INLINE_FUNCTION
int image_orientation(Image_surface surface, const Point_array& a, const Point_array& b, const Point_array& c);

CGAL_GCP_INLINE_FUNCTION
int face_image_orientation(const Indexed_mesh& m, Image_surface surface, const std::vector<Point_array>& x,
                           std::size_t f);

// How many face images turn the wrong way or are flat, exactly.
struct Orientation_counts
{
  std::size_t negative = 0;
  std::size_t flat = 0;
  bool all_positive() const { return negative == 0 && flat == 0; }
};

CGAL_GCP_INLINE_FUNCTION
Orientation_counts count_image_orientations(const Indexed_mesh& m, Image_surface surface,
                                            const std::vector<Point_array>& x);

// The solid angle of the geodesic triangle of three unit vectors, signed by
// det(a, b, c) (Van Oosterom and Strackee, IEEE TBME 1983):
// tan(Omega / 2) = det(a, b, c) / (1 + a.b + b.c + c.a).
CGAL_GCP_INLINE_FUNCTION
double solid_angle(const Point_array& a, const Point_array& b, const Point_array& c);

// The number of times the face images of a closed mesh cover the unit sphere:
// their solid angles add up to 4 pi times it. Faces that all turn the right
// way and cover the sphere once make a bijection; covering it twice they would
// make a branched double cover, which no orientation test sees.
CGAL_GCP_INLINE_FUNCTION
long sphere_covering_degree(const Indexed_mesh& m, const std::vector<Point_array>& x);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/image_orientation_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_IMAGE_ORIENTATION_H
