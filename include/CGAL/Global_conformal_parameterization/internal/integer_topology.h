// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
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

typedef Eigen::Matrix<long long, Eigen::Dynamic, Eigen::Dynamic> Integer_matrix_type;

// 6 ∫_M a ∧ b for integer cochains with the per-face wedge of Gu & Yau
// (SGP 2003, eq. 10): on a face with oriented edges d0, d1, d2,
// 6 ∫_T a ∧ b = det [a(d); b(d); 1 1 1]. The sum is taken over the faces where
// some cochain is non-zero only, so the cost is the total support size times
// the number of cochains meeting in a face; `supports[k]` lists (at least)
// the edges where cochain k is non-zero.
CGAL_GCP_INLINE_FUNCTION
Integer_matrix_type six_times_wedge_matrix(const Indexed_mesh& m,
                                           const std::vector<std::vector<signed char> >& cochains,
                                           const std::vector<std::vector<int> >& supports);

// Exact determinant by fraction-free (Bareiss) elimination with GMP integers.
CGAL_GCP_INLINE_FUNCTION
CGAL::Exact_integer exact_determinant(const Integer_matrix_type& a);

// Result of the symplectic reduction of a skew integer matrix K.
struct Symplectic_reduction
{
  bool success = false;     // false when K is not skew-symmetric and unimodular, or on overflow
  Integer_matrix_type P;    // unimodular, P^T K P = J = [[0, I], [-I, 0]]
  Integer_matrix_type P_inverse;
};

// Checked 64-bit arithmetic: the reduction reports failure rather than wrap.
inline bool add_multiple(long long& target, long long factor, long long value)
{
  long long product;
  if(__builtin_mul_overflow(factor, value, &product))
    return false;
  return !__builtin_add_overflow(target, product, &target);
}

// Finds a unimodular integer P with P^T K P = J by congruent elementary
// operations (a Euclid-like reduction on pairs of rows and columns, as in the
// proof that every unimodular skew form has a symplectic basis).
CGAL_GCP_INLINE_FUNCTION
Symplectic_reduction symplectic_reduction(const Integer_matrix_type& K);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/integer_topology_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_INTEGER_TOPOLOGY_H
