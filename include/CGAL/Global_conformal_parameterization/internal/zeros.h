// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Gradient, in the plane of face f, of the linear function that increases by
// `along_0` along halfedge 3f and by `along_1` along halfedge 3f + 1; also
// returns the unit normal of f.
CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> face_gradient(const Indexed_mesh& m, int f, double along_0, double along_1,
                                    std::array<double, 3>& unit_normal);

// The value of a complex form along halfedge h.
inline std::complex<double> along_halfedge(const Indexed_mesh& m, const Eigen::VectorXcd& form, int h)
{
  return double(m.halfedge_sign[h]) * form[m.halfedge_edge[h]];
}

// Angle of vector x in the plane of normal n, measured from direction t.
inline double angle_from(const std::array<double, 3>& t, const std::array<double, 3>& n,
                         const std::array<double, 3>& x)
{
  return std::atan2(dot(cross(t, x), n), dot(t, x));
}

// Discrete Poincare-Hopf index of the gradient field of Re(form) at every
// interior vertex (Gu & Yau section 5.1, with the discrete Levi-Civita
// connection): (sum over the edges around v of the turn of the field from one
// face to the next, each measured against the shared edge and taken in
// (-pi, pi], plus the angle defect of v) / 2 pi. It is an integer (the field
// is transported once around v), and on a closed mesh the indices sum to the
// Euler characteristic exactly: each edge's turn is counted once from each end,
// with opposite signs, and the angle defects sum to 2 pi chi. A zero of order
// k of a holomorphic form has index -k. Border vertices get 0.
CGAL_GCP_INLINE_FUNCTION
std::vector<int> vertex_indices(const Indexed_mesh& m, const Eigen::VectorXcd& form);

// The stretching factor of Gu & Yau (eq. 24) at each vertex:
// s(u) = (1 / valence) sum over edges uv of |form(uv)|^2 / |uv|^2.
CGAL_GCP_INLINE_FUNCTION
std::vector<double> stretching_factor(const Indexed_mesh& m, const Eigen::VectorXcd& form);

// Vertices where `value` is smaller than at every neighbour.
CGAL_GCP_INLINE_FUNCTION
std::vector<int> strict_local_minima(const Indexed_mesh& m, const std::vector<double>& value);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/zeros_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_H
