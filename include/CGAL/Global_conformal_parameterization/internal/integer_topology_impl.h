// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in integer_topology.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/integer_topology.h>

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Exact_integer.h>
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
Integer_matrix_type six_times_wedge_matrix(const Indexed_mesh& m,
                                           const std::vector<std::vector<signed char> >& cochains,
                                           const std::vector<std::vector<int> >& supports)
{
  const int n = int(cochains.size());
  Integer_matrix_type six_k = Integer_matrix_type::Zero(n, n);
  // (face, cochain) for each face next to a cochain's support, sorted so that
  // the cochains meeting in a face are adjacent: the cost is that of the
  // supports, not of the mesh.
  std::vector<std::pair<int, int> > touching;
  for(int k = 0; k < n; ++k)
    for(int f : faces_of_edges(m, supports[std::size_t(k)]))
      touching.push_back(std::make_pair(f, k));
  std::sort(touching.begin(), touching.end());
  for(std::size_t first = 0, last = 0; first < touching.size(); first = last)
  {
    const std::size_t f = std::size_t(touching[first].first);
    while(last < touching.size() && std::size_t(touching[last].first) == f)
      ++last;
    for(std::size_t a = first; a < last; ++a)
      for(std::size_t b = a + 1; b < last; ++b)
      {
        const int ka = touching[a].second, kb = touching[b].second;
        std::array<long long, 3> x, y;
        for(int i = 0; i < 3; ++i)
        {
          const int h = int(3 * f) + i;
          x[i] = m.halfedge_sign[h] * cochains[std::size_t(ka)][m.halfedge_edge[h]];
          y[i] = m.halfedge_sign[h] * cochains[std::size_t(kb)][m.halfedge_edge[h]];
        }
        const std::array<long long, 3> c = wedge_coefficients(x);
        const long long det = c[0] * y[0] + c[1] * y[1] + c[2] * y[2];
        six_k(ka, kb) += det;
        six_k(kb, ka) -= det;
      }
  }
  return six_k;
}

CGAL_GCP_INLINE_FUNCTION
CGAL::Exact_integer exact_determinant(const Integer_matrix_type& a)
{
  typedef CGAL::Exact_integer NT;
  const int n = int(a.rows());
  if(n == 0)
    return NT(1);
  std::vector<std::vector<NT> > w(n, std::vector<NT>(n));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      w[i][j] = NT(static_cast<long>(a(i, j))); // mpz_class has no long long constructor
  NT previous(1), sign(1);
  for(int k = 0; k < n - 1; ++k)
  {
    if(w[k][k] == 0)
    {
      int p = k + 1;
      while(p < n && w[p][k] == 0) ++p;
      if(p == n)
        return NT(0);
      std::swap(w[k], w[p]);
      sign = -sign;
    }
    for(int i = k + 1; i < n; ++i)
      for(int j = k + 1; j < n; ++j)
        w[i][j] = (w[i][j] * w[k][k] - w[i][k] * w[k][j]) / previous;
    previous = w[k][k];
  }
  return sign * w[n - 1][n - 1];
}

CGAL_GCP_INLINE_FUNCTION
Symplectic_reduction symplectic_reduction(const Integer_matrix_type& K)
{
  Symplectic_reduction result;
  const int n = int(K.rows());
  if(K.cols() != n || n % 2 != 0 || K != -K.transpose())
    return result;
  Integer_matrix_type A = K;
  Integer_matrix_type P = Integer_matrix_type::Identity(n, n);
  Integer_matrix_type P_inv = Integer_matrix_type::Identity(n, n);
  bool ok = true;

  // Basis vector k += c * basis vector i: A <- E^T A E, P <- P E, P^-1 <- E^-1 P^-1.
  auto add_column = [&](int k, int i, long long c) {
    if(c == 0) return;
    for(int r = 0; r < n; ++r) ok = ok && add_multiple(A(r, k), c, A(r, i));
    for(int r = 0; r < n; ++r) ok = ok && add_multiple(A(k, r), c, A(i, r));
    for(int r = 0; r < n; ++r) ok = ok && add_multiple(P(r, k), c, P(r, i));
    for(int r = 0; r < n; ++r) ok = ok && add_multiple(P_inv(i, r), -c, P_inv(k, r));
  };
  auto swap_basis = [&](int i, int k) {
    if(i == k) return;
    A.col(i).swap(A.col(k));
    A.row(i).swap(A.row(k));
    P.col(i).swap(P.col(k));
    P_inv.row(i).swap(P_inv.row(k));
  };
  auto floor_div = [](long long a, long long b) {
    long long q = a / b;
    if((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
  };

  for(int p = 0; p < n && ok; p += 2)
  {
    for(;;)
    {
      // Smallest non-zero entry of the remaining block, moved to (p, p+1).
      int bi = -1, bj = -1;
      for(int i = p; i < n; ++i)
        for(int j = i + 1; j < n; ++j)
          if(A(i, j) != 0 && (bi < 0 || std::llabs(A(i, j)) < std::llabs(A(bi, bj))))
          { bi = i; bj = j; }
      if(bi < 0)
        return result; // the remaining block is zero: K is degenerate
      swap_basis(p, bi);
      swap_basis(p + 1, bj == p ? bi : bj);
      if(A(p, p + 1) < 0)
        swap_basis(p, p + 1);
      const long long d = A(p, p + 1);
      bool clean = true;
      for(int k = p + 2; k < n && ok; ++k)
      {
        add_column(k, p + 1, -floor_div(A(p, k), d));
        add_column(k, p, floor_div(A(p + 1, k), d));
        clean = clean && A(p, k) == 0 && A(p + 1, k) == 0;
      }
      if(!ok)
        return result;
      if(clean)
      {
        if(d != 1)
          return result; // not unimodular
        break;
      }
    }
  }
  if(!ok)
    return result;
  // Order the pairs (e1, f1, e2, f2, ...) as (e1..eg, f1..fg).
  const int g = n / 2;
  Integer_matrix_type Q(n, n), Q_inv(n, n);
  for(int i = 0; i < g; ++i)
  {
    Q.col(i) = P.col(2 * i);
    Q.col(g + i) = P.col(2 * i + 1);
    Q_inv.row(i) = P_inv.row(2 * i);
    Q_inv.row(g + i) = P_inv.row(2 * i + 1);
  }
  result.P = Q;
  result.P_inverse = Q_inv;
  result.success = true;
  return result;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_IMPL_H
