// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The harmonic and holomorphic forms of a closed mesh of genus g >= 1.
struct Holomorphic_basis
{
  std::vector<double> star;        // *1 per edge
  Eigen::MatrixXd harmonic;        // E x 2g, column k is omega_k, omega_k(gamma_j) = delta_kj
  Eigen::MatrixXd gram;            // G = H^T *1 H
  Eigen::MatrixXd wedge;           // W_ij = ∫ omega_i ∧ omega_j
  Eigen::MatrixXd conjugate;       // Lambda: *omega_i = sum_j Lambda_ji omega_j, K Lambda = G
  Eigen::MatrixXd symplectic_conjugate; // P^-1 Lambda P, the same in the symplectic basis
  Eigen::MatrixXcd period_matrix;  // g x g
  Eigen::MatrixXcd normalized;     // E x g, holomorphic forms with a-periods delta_ij
  Form_residuals residuals;
  Stage_timings timings;           // the assembly, factorization, solves and periods stages
};

// Replaces the Galerkin conjugate Lambda by the nearest exact complex
// structure Lambda (-Lambda^2)^(-1/2) (it squares to -I exactly). Lambda is
// skew-adjoint for the inner product G, so the square root is taken in the
// G-orthonormal frame where it becomes a symmetric eigenproblem.
inline Eigen::MatrixXd exact_complex_structure(const Eigen::MatrixXd& lambda, const Eigen::MatrixXd& gram)
{
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> g_eigen(gram);
  const Eigen::MatrixXd root = g_eigen.operatorSqrt(), inverse_root = g_eigen.operatorInverseSqrt();
  Eigen::MatrixXd s = root * lambda * inverse_root;
  s = 0.5 * (s - s.transpose()).eval();   // skew in that frame, up to round-off
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> m_eigen(-(s * s));
  return inverse_root * s * m_eigen.operatorInverseSqrt() * root;
}

// G = H^T *1 H and W_ij = ∫ omega_i ∧ omega_j, by blocks of faces and edges so
// that the temporaries stay small: per face, 6 W = X^T M X with X the 3 x r
// values of the forms along the face's halfedges and M the antisymmetric
// matrix of the per-face wedge of Gu & Yau (eq. 10), 6 ∫_f a ∧ b = det [a; b; 1 1 1].
inline void gram_and_wedge(const Indexed_mesh& m, const std::vector<double>& star, const Eigen::MatrixXd& harmonic,
                           Eigen::MatrixXd& gram, Eigen::MatrixXd& wedge)
{
  const Eigen::Index rank = harmonic.cols(), block = 4096;
  gram = Eigen::MatrixXd::Zero(rank, rank);
  wedge = Eigen::MatrixXd::Zero(rank, rank);
  const Eigen::Index ne = harmonic.rows();
  Eigen::MatrixXd weighted(block, rank);
  for(Eigen::Index e0 = 0; e0 < ne; e0 += block)
  {
    const Eigen::Index n = std::min(block, ne - e0);
    weighted.topRows(n) = Eigen::Map<const Eigen::VectorXd>(star.data() + e0, n).asDiagonal() *
                          harmonic.middleRows(e0, n);
    gram.noalias() += harmonic.middleRows(e0, n).transpose() * weighted.topRows(n);
  }
  const Eigen::Index nf = Eigen::Index(m.number_of_faces);
  Eigen::MatrixXd x(3 * block, rank), y(3 * block, rank);
  for(Eigen::Index f0 = 0; f0 < nf; f0 += block)
  {
    const Eigen::Index n = std::min(block, nf - f0);
    for(Eigen::Index f = 0; f < n; ++f)
      for(int i = 0; i < 3; ++i)
      {
        const int h = int(3 * (f0 + f)) + i;
        x.row(3 * f + i) = double(m.halfedge_sign[h]) * harmonic.row(m.halfedge_edge[h]);
      }
    // (M x)_i = x_{i+1} - x_{i+2}: det [a; b; 1 1 1] = a^T M b.
    for(Eigen::Index f = 0; f < n; ++f)
      for(int i = 0; i < 3; ++i)
        y.row(3 * f + i) = x.row(3 * f + (i + 1) % 3) - x.row(3 * f + (i + 2) % 3);
    wedge.noalias() += x.topRows(3 * n).transpose() * y.topRows(3 * n);
  }
  wedge /= 6.;
}

// Solves for the harmonic basis with one factorization of the Laplacian and
// 2g back-solves, then the conjugates, the period matrix and the residuals.
// `pinned` is the vertex whose potential is fixed to 0 (removing the
// constant kernel exactly; no regularisation).
template <class SolverTraits>
Error_code compute_holomorphic_basis(const Topology_data& topology, SolverTraits& solver, int pinned,
                                     bool exact_structure, Holomorphic_basis& basis, std::string& message)
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;

  const Indexed_mesh& m = topology.mesh;
  const Eigen::Index ne = Eigen::Index(m.number_of_edges);
  const int n = int(m.number_of_vertices) - 1;
  const int rank = int(topology.cocycles.size());
  const int g = rank / 2;
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };

  auto clock = std::chrono::steady_clock::now();
  basis.star = hodge_star_1(m);
  const Matrix laplacian = make_pinned_laplacian<Matrix>(m, basis.star, pinned);
  basis.timings.assembly_ms = elapsed_ms(clock);
  clock = std::chrono::steady_clock::now();
  NT denominator = 1;
  const bool factored = solver.factor(laplacian, denominator);
  basis.timings.factorization_ms = elapsed_ms(clock);
  clock = std::chrono::steady_clock::now();
  if(!factored)
  {
    message = "the factorization of the cotangent Laplacian failed";
    return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }

  basis.harmonic.resize(ne, rank);
  Vector rhs(n), potential(n);
  Eigen::VectorXd flux(ne);
  for(int k = 0; k < rank; ++k)
  {
    for(Eigen::Index e = 0; e < ne; ++e)
      flux[e] = basis.star[e] * topology.cocycles[k][e];
    const Eigen::VectorXd divergence = codifferential_sum(m, flux);
    for(int v = 0; v <= n; ++v)
      if(v != pinned)
        rhs[reduced(v)] = divergence[v];
    if(!solver.linear_solver(rhs, potential))
    {
      message = "a back-solve with the cotangent Laplacian failed";
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    }
    auto f = [&](int v) { return v == pinned ? 0. : double(potential[reduced(v)] / denominator); };
    for(Eigen::Index e = 0; e < ne; ++e)
      basis.harmonic(e, k) = topology.cocycles[k][e] - (f(m.edge_vertices[e][1]) - f(m.edge_vertices[e][0]));
  }

  basis.timings.solves_ms = elapsed_ms(clock);
  clock = std::chrono::steady_clock::now();

  gram_and_wedge(m, basis.star, basis.harmonic, basis.gram, basis.wedge);
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  basis.conjugate = K.partialPivLu().solve(basis.gram);
  if(exact_structure)
    basis.conjugate = exact_complex_structure(basis.conjugate, basis.gram);

  // Symplectic basis: omega'_m = sum_k P_km omega_k has periods delta on (a, b).
  const Eigen::MatrixXd P = topology.symplectic.P.cast<double>();
  const Eigen::MatrixXd P_inv = topology.symplectic.P_inverse.cast<double>();
  basis.symplectic_conjugate = P_inv * basis.conjugate * P;
  const std::complex<double> I(0., 1.);
  const Eigen::MatrixXd& L = basis.symplectic_conjugate;
  // a- and b-periods of phi'_m = omega'_m + i *omega'_m, m = 1..g.
  const Eigen::MatrixXcd A = Eigen::MatrixXcd::Identity(g, g) + I * L.topLeftCorner(g, g).cast<std::complex<double> >();
  const Eigen::MatrixXcd B = I * L.bottomLeftCorner(g, g).cast<std::complex<double> >();
  const Eigen::MatrixXcd A_inv = A.inverse();
  basis.period_matrix = B * A_inv;

  // Phi = (H P_a + i H P L_a) A^-1 = H C with the small 2g x g matrix C, so
  // that no E-sized temporary is made but the result.
  const Eigen::MatrixXcd C = (P.leftCols(g).cast<std::complex<double> >() +
                              I * (P * L.leftCols(g)).cast<std::complex<double> >()) * A_inv;
  basis.normalized.resize(ne, g);
  basis.normalized.real() = basis.harmonic * C.real();
  basis.normalized.imag() = basis.harmonic * C.imag();

  // Residuals.
  Form_residuals& r = basis.residuals;
  r = Form_residuals();
  for(int k = 0; k < rank; ++k)
  {
    r.closedness = std::max(r.closedness, closedness_residual(m, basis.harmonic.col(k)));
    r.coclosedness = std::max(r.coclosedness, coclosedness_residual(m, basis.star, basis.harmonic.col(k)));
  }
  r.intersection_form = (basis.wedge - K).cwiseAbs().maxCoeff();
  // Relative to |I|_F = sqrt(2g), so that the figure does not grow with the genus.
  r.conjugate = (basis.conjugate * basis.conjugate + Eigen::MatrixXd::Identity(rank, rank)).norm() /
                std::sqrt(double(rank));
  const Eigen::MatrixXcd& omega = basis.period_matrix;
  r.period_symmetry = (omega - omega.transpose()).norm() / omega.norm();
  const Eigen::MatrixXd im = omega.imag();
  r.im_period_min_eigenvalue =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (im + im.transpose())).eigenvalues().minCoeff();
  basis.timings.periods_ms = elapsed_ms(clock);
  return OK;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
