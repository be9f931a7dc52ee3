// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <future>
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
  Eigen::MatrixXcd normalization;  // 2g x g: harmonic * normalization are the forms with a-periods delta_ij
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

// G = H^T *1 H and W_ij = ∫ omega_i ∧ omega_j, by blocks of edges so that the
// temporaries stay small. Per face, 6 ∫_f a ∧ b = det [a; b; 1 1 1] = a^T M b
// (the per-face wedge of Gu & Yau, eq. 10) with (M b)_i = b_{i+1} - b_{i+2}
// along the face's halfedges; summed over the faces and grouped by edge,
// 6 W = H^T Z with Z_e = sum over the halfedges h of e of sign(h) (M b)_h.
// G is symmetric and W antisymmetric: only their lower triangles are computed.
inline void gram_and_wedge(const Indexed_mesh& m, const std::vector<double>& star, const Eigen::MatrixXd& harmonic,
                           Eigen::MatrixXd& gram, Eigen::MatrixXd& wedge)
{
  const Eigen::Index rank = harmonic.cols(), block = 4096, ne = harmonic.rows();
  Eigen::MatrixXd lower_gram = Eigen::MatrixXd::Zero(rank, rank), lower_wedge = Eigen::MatrixXd::Zero(rank, rank);
  Eigen::MatrixXd weighted(block, rank), z(block, rank);
  // Z_e = sum_j sign_j omega(edge_j) over the (up to) four other edges of the
  // faces of e, the same for every form: found once per block.
  const std::size_t slots = std::size_t(block);
  std::vector<std::array<int, 4> > other_edge(slots);
  std::vector<std::array<double, 4> > other_sign(slots);
  // The (one or two) halfedges of each edge, from halfedge_edge alone.
  std::vector<std::array<int, 2> > sides(std::size_t(ne), {{no_index, no_index}});
  for(std::size_t h = 0; h < 3 * m.number_of_faces; ++h)
  {
    std::array<int, 2>& side = sides[std::size_t(m.halfedge_edge[h])];
    side[side[0] == no_index ? 0 : 1] = int(h);
  }
  for(Eigen::Index e0 = 0; e0 < ne; e0 += block)
  {
    const Eigen::Index n = std::min(block, ne - e0);
    for(Eigen::Index i = 0; i < n; ++i)
    {
      const int e = int(e0 + i);
      for(int s = 0; s < 2; ++s)
      {
        const int h = sides[std::size_t(e)][std::size_t(s)];
        if(h == no_index) // a border edge has one face: a zero term
        {
          other_edge[i][2 * s] = other_edge[i][2 * s + 1] = e;
          other_sign[i][2 * s] = other_sign[i][2 * s + 1] = 0.;
          continue;
        }
        const int next = Indexed_mesh::next(h), prev = Indexed_mesh::prev(h);
        other_edge[i][2 * s] = m.halfedge_edge[next];
        other_edge[i][2 * s + 1] = m.halfedge_edge[prev];
        other_sign[i][2 * s] = double(m.halfedge_sign[h] * m.halfedge_sign[next]);
        other_sign[i][2 * s + 1] = -double(m.halfedge_sign[h] * m.halfedge_sign[prev]);
      }
    }
    // Column by column: the edges of neighbouring faces are close in a column,
    // where a row of the column-major `harmonic` spans 2g cache lines.
    for(Eigen::Index k = 0; k < rank; ++k)
    {
      const double* form = harmonic.col(k).data();
      for(Eigen::Index i = 0; i < n; ++i)
      {
        const std::array<int, 4>& o = other_edge[std::size_t(i)];
        const std::array<double, 4>& c = other_sign[std::size_t(i)];
        weighted(i, k) = star[std::size_t(e0 + i)] * form[e0 + i];
        z(i, k) = (c[0] * form[o[0]] + c[1] * form[o[1]]) + (c[2] * form[o[2]] + c[3] * form[o[3]]);
      }
    }
    const auto h_block = harmonic.middleRows(e0, n).transpose();
    lower_gram.triangularView<Eigen::Lower>() += h_block * weighted.topRows(n);
    lower_wedge.triangularView<Eigen::Lower>() += h_block * z.topRows(n);
  }
  gram = lower_gram.selfadjointView<Eigen::Lower>();
  const Eigen::MatrixXd strict = lower_wedge.triangularView<Eigen::StrictlyLower>();
  wedge = (strict - strict.transpose()) / 6.;
}

// The right-hand sides d0^T *1 zeta_k of the harmonic projections of the
// cocycles zeta_k, k = first .. first + count - 1, one column each, without
// the row of the pinned vertex.
inline void cocycle_right_hand_sides(const Topology_data& topology, const std::vector<double>& star, int pinned,
                                     std::size_t first, std::size_t count, Eigen::MatrixXd& rhs)
{
  const Indexed_mesh& m = topology.mesh;
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };
  rhs.resize(Eigen::Index(m.number_of_vertices) - 1, Eigen::Index(count));
  advise_huge_pages(rhs.data(), std::size_t(rhs.size()) * sizeof(double));
  rhs.setZero();
  for(std::size_t k = 0; k < count; ++k)
  {
    const std::vector<signed char>& zeta = topology.cocycles[first + k];
    double* column = rhs.col(Eigen::Index(k)).data();
    for(std::size_t e = 0; e < m.number_of_edges; ++e)
    {
      if(zeta[e] == 0)
        continue;
      const double flux = star[e] * zeta[e];
      const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
      if(b != pinned) column[reduced(b)] += flux;
      if(a != pinned) column[reduced(a)] -= flux;
    }
  }
}

// Right-hand sides per blocked solve: the factor is read once per chunk, and
// the n x chunk buffers (ours and the solver's) are small enough to be reused
// from one chunk to the next instead of being fresh pages, which on the
// machines we measured cost more than the solve itself.
constexpr std::size_t solve_chunk = 16;

// Solves for the harmonic basis with one factorization of the Laplacian and
// blocked solves of its 2g right-hand sides, then the conjugates, the
// period matrix and the residuals.
// `pinned` is the vertex whose potential is fixed to 0 (removing the
// constant kernel exactly; no regularisation).
// `homology()` completes `topology` (generators, cocycles, intersection form)
// and returns false if it failed (the caller reports why); with `concurrent`
// it runs on a second thread while the Laplacian, which needs only
// `topology.mesh`, is assembled and factored: on one core of two, CHOLMOD's
// symbolic phase and small supernodes leave the other idle.
template <class SolverTraits, class Homology>
Error_code compute_holomorphic_basis(const Topology_data& topology, SolverTraits& solver, int pinned,
                                     bool exact_structure, Homology homology, bool concurrent,
                                     Holomorphic_basis& basis, std::string& message)
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::NT NT;

  const Indexed_mesh& m = topology.mesh;
  const Eigen::Index ne = Eigen::Index(m.number_of_edges);
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };

  std::future<bool> homology_done;
  if(concurrent)
    homology_done = std::async(std::launch::async, homology);
  basis.timings.concurrent_topology = concurrent;
  auto clock = std::chrono::steady_clock::now();
  basis.star = hodge_star_1(m);
  const Matrix laplacian = make_pinned_laplacian<Matrix>(m, basis.star, pinned);
  basis.timings.assembly_ms = elapsed_ms(clock);
  clock = std::chrono::steady_clock::now();
  NT denominator = 1;
  const bool factored = solver.factor(laplacian, denominator);
  basis.timings.factorization_ms = elapsed_ms(clock);
  if(!(concurrent ? homology_done.get() : homology()))
    return ERROR_TOPOLOGY_CHECK_FAILED;
  clock = std::chrono::steady_clock::now();
  if(!factored)
  {
    message = "the factorization of the cotangent Laplacian failed";
    return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  const int rank = int(topology.cocycles.size());
  const int g = rank / 2;

  // omega_k = zeta_k - d0 f_k, with f_k = 0 at the pinned vertex.
  basis.harmonic.resize(ne, rank);
  advise_huge_pages(basis.harmonic.data(), std::size_t(basis.harmonic.size()) * sizeof(double));
  Eigen::MatrixXd rhs, potentials;
  for(std::size_t k0 = 0; k0 < std::size_t(rank); k0 += solve_chunk)
  {
    const std::size_t count = std::min(solve_chunk, std::size_t(rank) - k0);
    cocycle_right_hand_sides(topology, basis.star, pinned, k0, count, rhs);
    if(!solve_columns(solver, denominator, rhs, potentials))
    {
      message = "a back-solve with the cotangent Laplacian failed";
      return ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
    }
    for(std::size_t k = 0; k < count; ++k)
    {
      const std::vector<signed char>& zeta = topology.cocycles[k0 + k];
      const double* potential = potentials.col(Eigen::Index(k)).data();
      auto f = [&](int v) { return v == pinned ? 0. : potential[reduced(v)]; };
      double* form = basis.harmonic.col(Eigen::Index(k0 + k)).data();
      for(Eigen::Index e = 0; e < ne; ++e)
        form[e] = zeta[std::size_t(e)] - (f(m.edge_vertices[e][1]) - f(m.edge_vertices[e][0]));
    }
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

  // Phi = (H P_a + i H P L_a) A^-1 = H C with the small 2g x g matrix C (the
  // normalization): the E x g forms are never stored, a combination of them
  // costs one product H (C c).
  basis.normalization = (P.leftCols(g).cast<std::complex<double> >() +
                         I * (P * L.leftCols(g)).cast<std::complex<double> >()) * A_inv;

  // Residuals.
  Form_residuals& r = basis.residuals;
  r = Form_residuals();
  r.closedness = closedness_residual(m, basis.harmonic);
  r.coclosedness = coclosedness_residual(m, basis.star, basis.harmonic);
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
