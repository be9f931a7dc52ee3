// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in uniformity.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/uniformity.h>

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

CGAL_GCP_INLINE_FUNCTION
Eigen::VectorXcd most_uniform_combination(const Uniformity_measure& measure, int n, int evaluations,
                                          bool real_only)
{
  typedef Eigen::VectorXd Vector;
  auto to_complex = [n](const Vector& x) {
    Eigen::VectorXcd c(n);
    for(int k = 0; k < n; ++k)
      c[k] = std::complex<double>(x[2 * k], x[2 * k + 1]);
    return c;
  };
  auto to_real = [n](const Eigen::VectorXcd& c) {
    Vector x(2 * n);
    for(int k = 0; k < n; ++k)
    {
      x[2 * k] = c[k].real();
      x[2 * k + 1] = c[k].imag();
    }
    return x;
  };
  auto evaluate = [&](const Vector& x, Vector& g) {
    Eigen::VectorXcd gc;
    const double value = measure.evaluate(to_complex(x), &gc);
    g = to_real(gc);
    if(real_only)
      for(int k = 0; k < n; ++k)
        g[2 * k + 1] = 0.;
    return value;
  };
  Vector best_basis = Vector::Zero(2 * n), all = Vector::Zero(2 * n);
  double best_value = std::numeric_limits<double>::infinity();
  for(int k = 0; k < n; ++k)
  {
    Vector e = Vector::Zero(2 * n);
    e[2 * k] = 1.;
    all[2 * k] = 1. / std::sqrt(double(n));
    const double value = measure(to_complex(e));
    if(value < best_value)
    {
      best_value = value;
      best_basis = e;
    }
  }
  std::vector<Vector> starts(1, best_basis);
  if(n > 1)
    starts.push_back(all);
  Vector best = best_basis;
  for(const Vector& start : starts)
  {
    Vector x = start / start.norm(), g, x_new, g_new;
    double value = evaluate(x, g);
    int used = 1;
    Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2 * n, 2 * n); // inverse Hessian estimate
    while(used < evaluations && g.norm() > 1e-12)
    {
      Vector p = -H * g;
      if(p.dot(g) >= 0.)
      {
        H.setIdentity();
        p = -g;
      }
      // Steps of at most a quarter of the unit sphere's radius.
      double step = std::min(1., 0.25 / p.norm()), new_value = value;
      bool moved = false;
      while(used < evaluations && step * p.norm() > 1e-14)
      {
        x_new = x + step * p;
        x_new /= x_new.norm();
        new_value = evaluate(x_new, g_new);
        ++used;
        if(new_value <= value + 1e-4 * step * p.dot(g))
        {
          moved = true;
          break;
        }
        step *= 0.5;
      }
      if(!moved)
        break;
      const Vector s = x_new - x, y = g_new - g;
      const double decrease = value - new_value;
      x = x_new;
      g = g_new;
      value = new_value;
      const double sy = s.dot(y);
      if(sy > 1e-300)
      {
        const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(2 * n, 2 * n);
        H = (I - s * y.transpose() / sy) * H * (I - y * s.transpose() / sy) + s * s.transpose() / sy;
      }
      if(decrease <= 1e-12 * std::abs(value))
        break;
    }
    if(measure(to_complex(x)) < measure(to_complex(best)))
      best = x;
  }
  const Eigen::VectorXcd c = to_complex(best);
  return c / c.norm();
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_IMPL_H
