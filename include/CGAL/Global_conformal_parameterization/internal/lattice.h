// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// Moves a modulus tau (Im tau > 0) into the fundamental domain of SL(2, Z):
// |Re tau| <= 1/2, |tau| >= 1.
CGAL_GCP_INLINE_FUNCTION
std::complex<double> reduce_modulus(std::complex<double> tau);

// LLL reduction (delta = 0.99) of the lattice with Gram matrix `gram`:
// returns the Gram matrix of the reduced basis. Gram-Schmidt data are
// recomputed at every step, which is cheap at the sizes used here (<= 12).
CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd lll_reduced_gram(Eigen::MatrixXd gram);

// The `count` smallest values of n^T G n over non-zero integer vectors n,
// n and -n counted once, in increasing order (equal values repeated):
// Fincke-Pohst enumeration in an LLL-reduced basis, within the radius of the
// `count`-th smallest among short combinations of the reduced basis vectors.
CGAL_GCP_INLINE_FUNCTION
std::vector<double> lattice_minima(const Eigen::MatrixXd& gram, std::size_t count);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/lattice_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_LATTICE_H
