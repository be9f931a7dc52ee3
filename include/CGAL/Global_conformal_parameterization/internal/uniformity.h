// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H

#include <CGAL/Global_conformal_parameterization/internal/zeros.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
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
// the factor, not its scale. The face gradients of the
// real and imaginary parts of every basis form are computed once; an
// evaluation then costs O(F n).
class Uniformity_measure
{
public:
  Uniformity_measure(const Indexed_mesh& m, const Eigen::MatrixXcd& forms)
    : n_(int(forms.cols())), area_(m.number_of_faces), re_(m.number_of_faces), im_(m.number_of_faces)
  {
    std::array<double, 3> normal;
    for(std::size_t f = 0; f < m.number_of_faces; ++f)
    {
      area_[f] = face_area(m, int(f));
      re_[f].resize(n_);
      im_[f].resize(n_);
      for(int k = 0; k < n_; ++k)
      {
        const int h = int(3 * f);
        const std::complex<double> a0 = double(m.halfedge_sign[h]) * forms(m.halfedge_edge[h], k);
        const std::complex<double> a1 = double(m.halfedge_sign[h + 1]) * forms(m.halfedge_edge[h + 1], k);
        re_[f][k] = face_gradient(m, int(f), a0.real(), a1.real(), normal);
        im_[f][k] = face_gradient(m, int(f), a0.imag(), a1.imag(), normal);
      }
    }
  }

  // Re(c phi) = sum_k Re(c_k) Re(phi_k) - Im(c_k) Im(phi_k),
  // Im(c phi) = sum_k Re(c_k) Im(phi_k) + Im(c_k) Re(phi_k).
  double operator()(const Eigen::VectorXcd& c) const
  {
    double sum = 0., square_sum = 0., total = 0.;
    for(std::size_t f = 0; f < area_.size(); ++f)
    {
      std::array<double, 3> gu{{0., 0., 0.}}, gv{{0., 0., 0.}};
      for(int k = 0; k < n_; ++k)
        for(int i = 0; i < 3; ++i)
        {
          gu[i] += c[k].real() * re_[f][k][i] - c[k].imag() * im_[f][k][i];
          gv[i] += c[k].real() * im_[f][k][i] + c[k].imag() * re_[f][k][i];
        }
      const double factor = 0.5 * (dot(gu, gu) + dot(gv, gv));
      if(!(factor > 0.))
        continue; // a face where the form vanishes exactly carries no factor
      const double x = std::log(factor);
      sum += area_[f] * x;
      square_sum += area_[f] * x * x;
      total += area_[f];
    }
    if(total == 0.)
      return std::numeric_limits<double>::infinity();
    const double mean = sum / total;
    return std::sqrt(std::max(square_sum / total - mean * mean, 0.));
  }

private:
  int n_;
  std::vector<double> area_;
  std::vector<std::vector<std::array<double, 3> > > re_, im_;
};

// Nelder-Mead minimisation of f over R^d from x0 (initial steps `step`),
// at most `evaluations` calls; returns the best point found (never worse than x0).
inline Eigen::VectorXd nelder_mead(const std::function<double(const Eigen::VectorXd&)>& f, Eigen::VectorXd x0,
                                   double step, int evaluations)
{
  const int d = int(x0.size());
  std::vector<Eigen::VectorXd> x(d + 1, x0);
  std::vector<double> y(d + 1);
  for(int i = 0; i < d; ++i) x[i + 1][i] += step;
  for(int i = 0; i <= d; ++i) y[i] = f(x[i]);
  int used = d + 1;
  std::vector<int> order(d + 1);
  while(used < evaluations)
  {
    for(int i = 0; i <= d; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return y[a] < y[b]; });
    const int best = order[0], worst = order[d], second = order[d - 1];
    if(std::abs(y[worst] - y[best]) <= 1e-10 * (std::abs(y[best]) + 1e-300))
      break;
    Eigen::VectorXd centroid = Eigen::VectorXd::Zero(d);
    for(int i = 0; i < d; ++i) centroid += x[order[i]] / double(d);
    const Eigen::VectorXd reflected = centroid + (centroid - x[worst]);
    const double yr = f(reflected);
    ++used;
    if(yr < y[best])
    {
      const Eigen::VectorXd expanded = centroid + 2. * (centroid - x[worst]);
      const double ye = f(expanded);
      ++used;
      if(ye < yr) { x[worst] = expanded; y[worst] = ye; }
      else { x[worst] = reflected; y[worst] = yr; }
    }
    else if(yr < y[second]) { x[worst] = reflected; y[worst] = yr; }
    else
    {
      const Eigen::VectorXd contracted = centroid + 0.5 * (x[worst] - centroid);
      const double yc = f(contracted);
      ++used;
      if(yc < y[worst]) { x[worst] = contracted; y[worst] = yc; }
      else
        for(int i = 1; i <= d; ++i)
        {
          x[order[i]] = x[best] + 0.5 * (x[order[i]] - x[best]);
          y[order[i]] = f(x[order[i]]);
          ++used;
        }
    }
  }
  return x[std::min_element(y.begin(), y.end()) - y.begin()];
}

// The combination of basis forms with the most uniform conformal factor:
// Nelder-Mead over the 2n real coordinates of c, from the best basis form and
// from the sum of the basis forms; the result is no worse than any basis form.
inline Eigen::VectorXcd most_uniform_combination(const Uniformity_measure& measure, int n, int evaluations)
{
  auto to_complex = [n](const Eigen::VectorXd& x) {
    Eigen::VectorXcd c(n);
    for(int k = 0; k < n; ++k) c[k] = std::complex<double>(x[2 * k], x[2 * k + 1]);
    const double norm = c.norm();
    return norm > 0. ? Eigen::VectorXcd(c / norm) : c;
  };
  const std::function<double(const Eigen::VectorXd&)> objective = [&](const Eigen::VectorXd& x) {
    return measure(to_complex(x));
  };
  std::vector<Eigen::VectorXd> starts;
  Eigen::VectorXd best_basis = Eigen::VectorXd::Zero(2 * n), all = Eigen::VectorXd::Zero(2 * n);
  double best_value = std::numeric_limits<double>::infinity();
  for(int k = 0; k < n; ++k)
  {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(2 * n);
    e[2 * k] = 1.;
    all[2 * k] = 1. / std::sqrt(double(n));
    const double value = objective(e);
    if(value < best_value) { best_value = value; best_basis = e; }
  }
  starts.push_back(best_basis);
  if(n > 1)
    starts.push_back(all);
  Eigen::VectorXd best = best_basis;
  for(const Eigen::VectorXd& start : starts)
  {
    const Eigen::VectorXd x = nelder_mead(objective, start, 0.3, evaluations);
    if(objective(x) < objective(best))
      best = x;
  }
  return to_complex(best);
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_UNIFORMITY_H
