// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CHART_DOMAIN_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CHART_DOMAIN_H

#include <cmath>
#include <complex>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// The plane domain of one chart of a conformal atlas: the parallelogram
/// \f$\{o + s\,a + t\,b : 0 \le s, t < 1\}\f$ with corner `origin` (o) and sides
/// `first_side` (a) and `second_side` (b). For a handle (`periodic`), a and b
/// are the two periods of the handle and opposite sides are identified, so
/// the chart's UVs are meaningful modulo the lattice \f$\mathbb{Z}a + \mathbb{Z}b\f$;
/// otherwise (a disk or a planar chart) the parallelogram is a bounding box.
struct Chart_domain
{
  std::complex<double> origin{0., 0.};       ///< The corner o.
  std::complex<double> first_side{1., 0.};   ///< The side a (a period when `periodic`).
  std::complex<double> second_side{0., 1.};  ///< The side b (a period when `periodic`).
  bool periodic = true;                      ///< Whether opposite sides are identified.

  /// Signed area \f$\mathrm{Im}(\bar a\, b)\f$ (positive when a, b are counterclockwise).
  double signed_area() const { return std::imag(std::conj(first_side) * second_side); }

  /// The coordinates (s, t) of a point z: \f$z = o + s\,a + t\,b\f$.
  /// \param z a point of the plane.
  /// \param s the coordinate along `first_side`.
  /// \param t the coordinate along `second_side`.
  void coordinates(std::complex<double> z, double& s, double& t) const
  {
    const std::complex<double> d = z - origin;
    const double det = signed_area();
    s = std::imag(std::conj(d) * second_side) / det;
    t = std::imag(std::conj(first_side) * d) / det;
  }

  /// The point \f$o + s\,a + t\,b\f$.
  /// \param s the coordinate along `first_side`.
  /// \param t the coordinate along `second_side`.
  std::complex<double> point(double s, double t) const { return origin + s * first_side + t * second_side; }
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CHART_DOMAIN_H
