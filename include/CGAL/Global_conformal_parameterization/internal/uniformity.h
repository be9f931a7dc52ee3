// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Non-uniformity of the conformal factor of combinations of basis forms
// (Gu & Yau section 3.3; Jin, Wang, Yau & Gu 2004): the area-weighted
// standard deviation over the faces of the log of the conformal factor
// (|grad Re phi|^2 + |grad Im phi|^2) / 2 of the map, which is its area scale
// where the map is conformal. It is invariant under phi -> lambda phi (a
// rotation mixes Re and Im but keeps the sum), so it measures the shape of
// the factor, not its scale.
//
// On a face, in an orthonormal frame of its plane, the map of basis form k
// has the complex partial derivatives d_x F_k and d_y F_k; the factor of
// sum_k c_k F_k is (|sum c_k d_x F_k|^2 + |sum c_k d_y F_k|^2) / 2. These
// 2n numbers per face are computed once; an evaluation then costs two
// complex dot products and a log per face, and its gradient as much again.
class Uniformity_measure
{
public:
  Uniformity_measure(const Indexed_mesh& m, const Eigen::MatrixXcd& forms)
    : n_(int(forms.cols())), area_(m.number_of_faces)
  {
    const std::size_t nf = m.number_of_faces;
    assign_large(dx_, nf * std::size_t(n_));
    assign_large(dy_, nf * std::size_t(n_));
    for(std::size_t f = 0; f < nf; ++f)
    {
      area_[f] = face_area(m, int(f));
      // The face in its plane: p0 = (0, 0), p1 = (l1, 0), p2 = (x2, y2).
      const std::array<double, 3>& p0 = m.points[std::size_t(m.face_vertex[3 * f])];
      const std::array<double, 3> e1 = difference(m.points[std::size_t(m.face_vertex[3 * f + 1])], p0);
      const std::array<double, 3> e2 = difference(m.points[std::size_t(m.face_vertex[3 * f + 2])], p0);
      const double l1 = std::sqrt(dot(e1, e1)), x2 = dot(e1, e2) / l1;
      const std::array<double, 3> normal = cross(e1, e2);
      const double y2 = std::sqrt(dot(normal, normal)) / l1;
      const int h0 = int(3 * f), h1 = h0 + 1;
      for(int k = 0; k < n_; ++k)
      {
        // F(p1) - F(p0) = l1 F_x, F(p2) - F(p0) = x2 F_x + y2 F_y.
        const std::complex<double> a0 = double(m.halfedge_sign[std::size_t(h0)]) * forms(m.halfedge_edge[std::size_t(h0)], k);
        const std::complex<double> a1 = double(m.halfedge_sign[std::size_t(h1)]) * forms(m.halfedge_edge[std::size_t(h1)], k);
        const std::complex<double> fx = a0 / l1;
        dx_[f * std::size_t(n_) + std::size_t(k)] = fx;
        dy_[f * std::size_t(n_) + std::size_t(k)] = (a0 + a1 - x2 * fx) / y2;
      }
    }
  }

  int number_of_forms() const { return n_; }

  double operator()(const Eigen::VectorXcd& c) const { return evaluate(c, nullptr); }

  // The value and, if `gradient` is given, the gradient with respect to the
  // real and imaginary parts of c (gradient[k] = dS/dRe c_k + i dS/dIm c_k).
  double evaluate(const Eigen::VectorXcd& c, Eigen::VectorXcd* gradient) const
  {
    const std::size_t nf = area_.size(), n = std::size_t(n_);
    double sum = 0., square_sum = 0., total = 0.;
    std::vector<double> log_factor(gradient ? nf : 0);
    for(std::size_t f = 0; f < nf; ++f)
    {
      std::complex<double> a(0., 0.), b(0., 0.);
      for(std::size_t k = 0; k < n; ++k)
      {
        a += c[Eigen::Index(k)] * dx_[f * n + k];
        b += c[Eigen::Index(k)] * dy_[f * n + k];
      }
      const double factor = 0.5 * (std::norm(a) + std::norm(b));
      if(!(factor > 0.))
      {
        if(gradient)
          log_factor[f] = std::numeric_limits<double>::quiet_NaN();
        continue; // a face where the form vanishes exactly carries no factor
      }
      const double x = std::log(factor);
      if(gradient)
        log_factor[f] = x;
      sum += area_[f] * x;
      square_sum += area_[f] * x * x;
      total += area_[f];
    }
    if(total == 0.)
      return std::numeric_limits<double>::infinity();
    const double mean = sum / total;
    const double deviation = std::sqrt(std::max(square_sum / total - mean * mean, 0.));
    if(gradient)
    {
      // dS = (1 / (S total)) sum_f area (x_f - mean) d factor_f / factor_f,
      // d factor = Re(conj(a) da + conj(b) db), da = sum_k dc_k d_x F_k.
      gradient->setZero(Eigen::Index(n));
      if(deviation > 0.)
        for(std::size_t f = 0; f < nf; ++f)
        {
          if(std::isnan(log_factor[f]))
            continue;
          std::complex<double> a(0., 0.), b(0., 0.);
          for(std::size_t k = 0; k < n; ++k)
          {
            a += c[Eigen::Index(k)] * dx_[f * n + k];
            b += c[Eigen::Index(k)] * dy_[f * n + k];
          }
          const double factor = 0.5 * (std::norm(a) + std::norm(b));
          const double w = area_[f] * (log_factor[f] - mean) / (factor * deviation * total);
          // d factor / d Re c_k + i d factor / d Im c_k = conj(conj(a) dxF_k + conj(b) dyF_k).
          for(std::size_t k = 0; k < n; ++k)
            (*gradient)[Eigen::Index(k)] += w * std::conj(std::conj(a) * dx_[f * n + k] + std::conj(b) * dy_[f * n + k]);
        }
    }
    return deviation;
  }

private:
  int n_;
  std::vector<double> area_;
  std::vector<std::complex<double> > dx_, dy_; // per face, per form
};

// The combination of basis forms with the most uniform conformal factor: a
// quasi-Newton descent (BFGS, backtracking line search) over the 2n real
// coordinates of c, with c kept at unit norm (the measure does not depend on
// it), from the best basis form and from the sum of the basis forms, at most
// `evaluations` evaluations each; the result is no worse than any basis form.
// With `real_only`, over the n real parts alone (the imaginary parts of the
// gradient are dropped, so the descent stays real from its real starts).
CGAL_GCP_INLINE_FUNCTION
Eigen::VectorXcd most_uniform_combination(const Uniformity_measure& measure, int n, int evaluations,
                                          bool real_only);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/uniformity_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H
