// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in lattice.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/lattice.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::complex<double> reduce_modulus(std::complex<double> tau)
{
  for(int iteration = 0; iteration < 1000; ++iteration)
  {
    tau -= std::round(tau.real());
    if(std::norm(tau) >= 1. - 1e-15)
      break;
    tau = -1. / tau;
  }
  return tau;
}

CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd lll_reduced_gram(Eigen::MatrixXd gram)
{
  const int n = int(gram.rows());
  auto gram_schmidt = [&](Eigen::MatrixXd& mu, Eigen::VectorXd& b) {
    mu.setZero(n, n);
    b.setZero(n);
    for(int i = 0; i < n; ++i)
    {
      for(int j = 0; j < i; ++j)
      {
        double s = gram(i, j);
        for(int l = 0; l < j; ++l) s -= mu(j, l) * mu(i, l) * b[l];
        mu(i, j) = s / b[j];
      }
      double s = gram(i, i);
      for(int j = 0; j < i; ++j) s -= mu(i, j) * mu(i, j) * b[j];
      b[i] = s;
    }
  };
  // Basis vector k -= q * basis vector j, as a congruence on the Gram matrix.
  auto subtract = [&](int k, int j, double q) {
    gram.col(k) -= q * gram.col(j);
    gram.row(k) -= q * gram.row(j);
  };
  Eigen::MatrixXd mu;
  Eigen::VectorXd b;
  int k = 1, steps = 0;
  while(k < n && steps++ < 100000)
  {
    for(int j = k - 1; j >= 0; --j)
    {
      gram_schmidt(mu, b);
      const double q = std::round(mu(k, j));
      if(q != 0.) subtract(k, j, q);
    }
    gram_schmidt(mu, b);
    if(b[k] >= (0.99 - mu(k, k - 1) * mu(k, k - 1)) * b[k - 1])
      ++k;
    else
    {
      gram.col(k).swap(gram.col(k - 1));
      gram.row(k).swap(gram.row(k - 1));
      k = std::max(k - 1, 1);
    }
  }
  return gram;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<double> lattice_minima(const Eigen::MatrixXd& gram, std::size_t count)
{
  const int n = int(gram.rows());
  if(n == 0)
    return std::vector<double>();
  const Eigen::MatrixXd reduced = lll_reduced_gram(gram);

  // Radius: the count-th value among vectors with entries in {-2..2} on at most two coordinates.
  std::vector<double> candidates;
  for(int i = 0; i < n; ++i)
    for(int j = i; j < n; ++j)
      for(int a = 1; a <= 2; ++a)
        for(int c = -2; c <= 2; ++c)
        {
          if((i == j) != (c == 0)) continue; // distinct vectors only
          Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
          x[i] += a;
          if(j != i) x[j] += c;
          candidates.push_back(x.dot(reduced * x));
        }
  std::sort(candidates.begin(), candidates.end());
  const double radius = candidates[std::min(count, candidates.size()) - 1] * (1. + 1e-9);

  // q(x) = sum_i d_i (x_i + sum_{j>i} u_ij x_j)^2 from the Cholesky factor.
  const Eigen::MatrixXd R = reduced.llt().matrixU();
  Eigen::VectorXd d(n);
  Eigen::MatrixXd u = Eigen::MatrixXd::Zero(n, n);
  for(int i = 0; i < n; ++i)
  {
    d[i] = R(i, i) * R(i, i);
    for(int j = i + 1; j < n; ++j) u(i, j) = R(i, j) / R(i, i);
  }
  std::vector<double> values;
  std::vector<long long> x(n, 0);
  std::function<void(int, double)> enumerate = [&](int i, double budget) {
    double center = 0.;
    for(int j = i + 1; j < n; ++j) center -= u(i, j) * double(x[j]);
    const double half_width = std::sqrt(std::max(budget, 0.) / d[i]);
    for(long long xi = (long long)(std::ceil(center - half_width)); xi <= (long long)(std::floor(center + half_width)); ++xi)
    {
      x[i] = xi;
      const double used = d[i] * (double(xi) - center) * (double(xi) - center);
      if(i > 0)
        enumerate(i - 1, budget - used);
      else
      {
        // Keep one of n, -n: the first non-zero coordinate from the top is positive.
        int top = n - 1;
        while(top >= 0 && x[top] == 0) --top;
        if(top >= 0 && x[top] > 0)
        {
          Eigen::VectorXd v(n);
          for(int j = 0; j < n; ++j) v[j] = double(x[j]);
          values.push_back(v.dot(reduced * v));
        }
      }
    }
    x[i] = 0;
  };
  enumerate(n - 1, radius);
  std::sort(values.begin(), values.end());
  if(values.size() > count)
    values.resize(count);
  return values;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_IMPL_H
