// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <exception>
#include <future>
#include <utility>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The harmonic and holomorphic one-forms of a closed mesh of genus g >= 1
// (Gu & Yau, SGP 2003, section 3), in the order of the paper:
//   1. the Hodge star *1 and the Laplacian L = d0^T *1 d0, one vertex pinned;
//   2. the factorization of L, once;
//   3. the 2g back-solves L f_k = d0^T *1 zeta_k, which make the harmonic
//      forms omega_k = zeta_k - d0 f_k of the integer cocycles zeta_k;
//   4. their Gram and wedge matrices, the conjugates Lambda (K Lambda = G),
//      the period matrix and the normalized holomorphic forms;
//   5. the residuals that say how well the discrete equations hold.
// compute_holomorphic_basis(), at the end, runs them and decides what runs
// beside what: the homology, which the back-solves need, on a second thread
// during stages 1 and 2.

// The result: the harmonic and holomorphic forms of a closed mesh of genus g >= 1.
struct Holomorphic_basis
{
  std::vector<double> star;        // *1 per edge: the cotangent star, unless set before compute_holomorphic_basis()
  // omega_k = zeta_k - d0 f_k, omega_k(gamma_j) = delta_kj: column k holds the
  // potential f_k at every vertex but `pinned`, where it is 0. The E x 2g
  // forms are not stored: they are evaluated from the cocycles and these.
  int pinned = 0;
  Eigen::MatrixXd potentials;      // (V - 1) x 2g
  Eigen::MatrixXd gram;            // G_kl = <omega_k, omega_l>_*1
  Eigen::MatrixXd wedge;           // W_ij = ∫ omega_i ∧ omega_j
  Eigen::MatrixXd conjugate;       // Lambda: *omega_i = sum_j Lambda_ji omega_j, K Lambda = G
  Eigen::MatrixXd symplectic_conjugate; // P^-1 Lambda P, the same in the symplectic basis
  Eigen::MatrixXcd period_matrix;  // g x g
  Eigen::MatrixXcd normalization;  // 2g x g: harmonic * normalization are the forms with a-periods delta_ij
  Form_residuals residuals;
  Stage_timings timings;           // the assembly, factorization, solves and periods stages
};

// ---- Reading the basis ----

// f_k(v), the potential of harmonic form k at vertex v.
inline double potential(const Holomorphic_basis& basis, Eigen::Index k, int v)
{
  return v == basis.pinned ? 0. : basis.potentials(pinned_row(v, basis.pinned), k);
}

// omega_k(e) = zeta_k(e) - (f_k(b) - f_k(a)) for edge e = a -> b.
inline double harmonic_value(const Holomorphic_basis& basis, const Topology_data& topology, Eigen::Index k,
                             std::size_t e)
{
  const std::array<int, 2>& ab = topology.mesh.edge_vertices[e];
  return topology.cocycles[std::size_t(k)][e] - (potential(basis, k, ab[1]) - potential(basis, k, ab[0]));
}

// All the harmonic forms, E x 2g.
inline Eigen::MatrixXd harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology)
{
  Eigen::MatrixXd forms(Eigen::Index(topology.mesh.number_of_edges), basis.potentials.cols());
  for(Eigen::Index k = 0; k < forms.cols(); ++k)
    for(std::size_t e = 0; e < topology.mesh.number_of_edges; ++e)
      forms(Eigen::Index(e), k) = harmonic_value(basis, topology, k, e);
  return forms;
}

// sum_k w_k omega_k = sum_k w_k zeta_k - d0 (sum_k w_k f_k): one product of
// the potentials, the cocycles along their supports, one pass over the edges.
inline Eigen::VectorXcd combine_harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology,
                                               const Eigen::VectorXcd& weights)
{
  const Indexed_mesh& m = topology.mesh;
  const Eigen::VectorXd re = basis.potentials * weights.real(), im = basis.potentials * weights.imag();
  auto f = [&](int v) {
    if(v == basis.pinned)
      return std::complex<double>(0.);
    const int i = pinned_row(v, basis.pinned);
    return std::complex<double>(re[i], im[i]);
  };
  Eigen::VectorXcd values(Eigen::Index(m.number_of_edges));
  advise_huge_pages(values.data(), std::size_t(values.size()) * sizeof(std::complex<double>));
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
    values[Eigen::Index(e)] = f(m.edge_vertices[e][0]) - f(m.edge_vertices[e][1]);
  for(Eigen::Index k = 0; k < weights.size(); ++k)
    for(int e : topology.cocycle_supports[std::size_t(k)])
      values[e] += weights[k] * double(topology.cocycles[std::size_t(k)][std::size_t(e)]);
  return values;
}

// ---- 1. The Hodge star and the Laplacian ----

// The Hodge star `star`, kept if given (one value per edge, e.g. the intrinsic
// Delaunay triangulation's), else the cotangent star of the mesh; then the
// Laplacian d0^T *1 d0 without the row and column of `pinned` (which removes
// its constant kernel exactly, with no regularisation), written into
// `laplacian`, an empty_laplacian() of the solver's type.
template <class Matrix>
void assemble_laplacian(const Indexed_mesh& m, int pinned, std::vector<double>& star, Matrix& laplacian)
{
  if(star.size() != m.number_of_edges)
    star = hodge_star_1(m);
  fill_pinned_laplacian(m, star, pinned, laplacian);
}

// ---- 2. The factorization ----

// True when the solver's symbolic analysis can read the Laplacian's pattern
// from the edges alone (CHOLMOD), before the Hodge star and the values exist:
// the assembly can then run on another thread during the analysis.
template <class SolverTraits>
constexpr bool analyses_pattern_alone =
  Has_lower_pattern_analysis<SolverTraits>::value && Wraps_eigen_matrix<typename SolverTraits::Matrix>::value;

// The factored Laplacian: whether the factorization succeeded, and the
// solver traits' denominator of the solutions (1 for Eigen's solvers).
template <class NT>
struct Laplacian_factorization
{
  bool factored = false;
  NT denominator = 1;
};

// The symbolic analysis of the pinned Laplacian: with `from_pattern` (only
// where analyses_pattern_alone holds) from the pattern of the edges, without
// reading `laplacian`, which may still be assembled elsewhere; else from the
// assembled `laplacian`. False if the analysis failed; only
// analyze_lower_pattern() says so through info(): Eigen's solvers report a
// failure from factorize(), and SparseLU's info() is not even set before it.
template <class SolverTraits>
bool analyse_laplacian(const Indexed_mesh& m, int pinned, bool from_pattern, SolverTraits& solver,
                       typename SolverTraits::Matrix& laplacian)
{
  if constexpr(analyses_pattern_alone<SolverTraits>)
  {
    if(from_pattern)
    {
      const Lower_pattern pattern = pinned_laplacian_lower_pattern(m, pinned);
      solver.solver().analyze_lower_pattern(int(m.number_of_vertices) - 1, pattern.column_starts.data(),
                                            pattern.rows.data());
      return solver.solver().info() == Eigen::Success;
    }
  }
  solver.solver().analyzePattern(laplacian.eigen_object());
  return true;
}

// Factors the pinned Laplacian: its symbolic analysis (see
// analyse_laplacian()), then `values_ready()`, which returns once the values
// of `laplacian` are assembled, then the numeric factorization; a solver
// without a separate analysis gets one factor() call. Times the symbolic part
// and the whole into `timings`.
template <class SolverTraits, class ValuesReady>
Laplacian_factorization<typename SolverTraits::NT>
factor_laplacian(const Indexed_mesh& m, int pinned, bool from_pattern, ValuesReady values_ready,
                 SolverTraits& solver, typename SolverTraits::Matrix& laplacian, Stage_timings& timings)
{
  const auto clock = std::chrono::steady_clock::now();
  Laplacian_factorization<typename SolverTraits::NT> result;
  if constexpr(Has_pattern_analysis<SolverTraits>::value)
  {
    const bool analysed = analyse_laplacian(m, pinned, from_pattern, solver, laplacian);
    timings.symbolic_factorization_ms = elapsed_ms(clock);
    values_ready();
    if(analysed)
    {
      solver.solver().factorize(laplacian.eigen_object());
      result.factored = solver.solver().info() == Eigen::Success;
    }
  }
  else
  {
    values_ready();
    result.factored = solver.factor(laplacian, result.denominator);
  }
  timings.factorization_ms = elapsed_ms(clock);
  return result;
}

// ---- 3. The back-solves ----

// The right-hand sides d0^T *1 zeta_k of the harmonic projections of the
// cocycles zeta_k, k = first .. first + count - 1, one column each, without
// the row of the pinned vertex.
inline void cocycle_right_hand_sides(const Topology_data& topology, const std::vector<double>& star, int pinned,
                                     std::size_t first, std::size_t count, Eigen::MatrixXd& rhs)
{
  const Indexed_mesh& m = topology.mesh;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };
  rhs.resize(Eigen::Index(m.number_of_vertices) - 1, Eigen::Index(count));
  advise_huge_pages(rhs.data(), std::size_t(rhs.size()) * sizeof(double));
  rhs.setZero();
  for(std::size_t k = 0; k < count; ++k)
  {
    const std::vector<signed char>& zeta = topology.cocycles[first + k];
    double* column = rhs.col(Eigen::Index(k)).data();
    for(int e : topology.cocycle_supports[first + k])
    {
      if(zeta[std::size_t(e)] == 0)
        continue;
      const double flux = star[e] * zeta[e];
      const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
      if(b != pinned) column[reduced(b)] += flux;
      if(a != pinned) column[reduced(a)] -= flux;
    }
  }
}

// Right-hand sides per blocked solve: the factor is read once per chunk (by
// each of the two threads of Cholmod_supernodal_llt's solve of 16 columns or
// more), and the n x chunk buffers (ours and the solver's) are reused from one
// chunk to the next instead of being fresh pages, which can cost more than the
// solve itself. 32 rather than 16, so that each of the two threads gets 16
// columns and reads the factor once for all of them.
constexpr std::size_t solve_chunk = 32;

// The potentials f_k of the harmonic forms omega_k = zeta_k - d0 f_k, the
// harmonic representatives of the cocycles: L f_k = d0^T *1 zeta_k, f_k = 0 at
// the pinned vertex. `potentials` is (V - 1) x 2g, advised for huge pages and
// written in place by blocked solves. False if a solve failed.
template <class SolverTraits>
bool solve_potentials(const Topology_data& topology, const std::vector<double>& star, int pinned,
                      SolverTraits& solver, typename SolverTraits::NT denominator, Eigen::MatrixXd& potentials)
{
  const int rank = int(topology.cocycles.size());
  potentials.resize(Eigen::Index(topology.mesh.number_of_vertices) - 1, rank);
  advise_huge_pages(potentials.data(), std::size_t(potentials.size()) * sizeof(double));
  Eigen::MatrixXd rhs;
  for(std::size_t k0 = 0; k0 < std::size_t(rank); k0 += solve_chunk)
  {
    const std::size_t count = std::min(solve_chunk, std::size_t(rank) - k0);
    cocycle_right_hand_sides(topology, star, pinned, k0, count, rhs);
    if(!solve_columns(solver, denominator, rhs, potentials.middleCols(Eigen::Index(k0), Eigen::Index(count))))
      return false;
  }
  return true;
}

// ---- 4. The periods ----

// Forms evaluated together by gram_and_wedge(): a pass over the terms reads
// the potentials of a block of up to `form_block` forms as one contiguous
// row per vertex instead of one value from each of as many columns, and
// looks up a term's edge and vertices once per block instead of once per
// form.
constexpr std::size_t form_block = 8;

// The potentials of forms first .. first + width - 1 (width <= form_block)
// at `vertices`, as rows: those at vertices[i] in rows[i * width ..] (0 at
// the pinned vertex).
inline void potential_rows(const Holomorphic_basis& basis, Eigen::Index first, std::size_t width,
                           const std::vector<int>& vertices, double* rows)
{
  std::array<const double*, form_block> columns;
  for(std::size_t j = 0; j < width; ++j)
    columns[j] = basis.potentials.col(first + Eigen::Index(j)).data();
  for(std::size_t i = 0; i < vertices.size(); ++i)
  {
    const int v = vertices[i];
    const std::size_t row = std::size_t(pinned_row(v, basis.pinned));
    for(std::size_t j = 0; j < width; ++j)
      rows[i * width + j] = v == basis.pinned ? 0. : columns[j][row];
  }
}

// The Gram and wedge matrices of the harmonic forms omega_l = zeta_l - d0 f_l,
// from the sparse cocycles zeta_k:
//   G'_kl = <zeta_k, omega_l>_*1   and   W_kl = ∫ zeta_k ∧ omega_l.
// G' is the Gram matrix <omega_k, omega_l> because the difference
// <d0 f_k, omega_l> = -f_k . (d0^T *1 omega_l) vanishes with the co-closedness
// of omega_l (f_k is 0 at the pinned vertex, the one vertex where
// d0^T *1 omega_l is not solved for): its asymmetry measures how far the
// forms are from co-closed. W is the wedge matrix because ∫ d0 f ∧ omega = 0
// for a closed omega on a closed surface (per face: wedge_coefficients()).
// The work is the cocycles' support times 2g, where
// H^T *1 H costs E (2g)^2.
inline void gram_and_wedge(const Topology_data& topology, Holomorphic_basis& basis)
{
  const Indexed_mesh& m = topology.mesh;
  const std::vector<std::vector<signed char> >& cocycles = topology.cocycles;
  const std::vector<std::vector<int> >& supports = topology.cocycle_supports;
  const Eigen::Index rank = basis.potentials.cols();
  basis.gram.setZero(rank, rank);
  basis.wedge.setZero(rank, rank);
  // Row k of G' (and of W) is sum_e c_e omega_l(e) over the few edges e of
  // zeta_k's support and of the faces beside it. Their coefficients are listed
  // as terms, sorted by edge (stably: an edge's terms add up in the order
  // listed) and merged, so that the work and the memory are those of the
  // support, not of the mesh (arrays per edge, zeroed, would be fresh pages
  // on every call: the C library maps each array above 32 MB anew). omega_l(e) is
  // evaluated as an O(1) value: merging the terms of the potentials on the
  // vertices instead would subtract potentials that grow with the size of
  // the mesh and lose digits.
  struct Term
  {
    int edge;
    double gram, wedge;
    std::size_t first_entry, last_entry; // the nonzero cocycle values on `edge`, in `entries`
    std::size_t row_a, row_b;            // the rows of the edge's vertices in `rows`
  };
  // The nonzero cocycle values zeta_l(e), sorted by edge, then by form.
  struct Entry { int edge, form; double value; };
  std::vector<Entry> entries;
  for(Eigen::Index l = 0; l < rank; ++l)
    for(int e : supports[std::size_t(l)])
      if(cocycles[std::size_t(l)][std::size_t(e)] != 0)
        entries.push_back(Entry{e, int(l), double(cocycles[std::size_t(l)][std::size_t(e)])});
  std::sort(entries.begin(), entries.end(),
            [](const Entry& x, const Entry& y) { return x.edge != y.edge ? x.edge < y.edge : x.form < y.form; });

  std::vector<Term> terms;
  std::vector<std::size_t> row_begin(1, 0); // the terms of row k are terms[row_begin[k] .. row_begin[k + 1])
  std::vector<Term> row;
  for(Eigen::Index k = 0; k < rank; ++k)
  {
    const std::vector<signed char>& zeta = cocycles[std::size_t(k)];
    row.clear();
    for(int e : supports[std::size_t(k)])
      if(zeta[std::size_t(e)] != 0)
        row.push_back(Term{e, basis.star[std::size_t(e)] * zeta[std::size_t(e)], 0., 0, 0, 0, 0});
    for(int f : faces_of_edges(m, supports[std::size_t(k)]))
    {
      const std::size_t h = 3 * std::size_t(f);
      std::array<int, 3> a;
      for(std::size_t i = 0; i < 3; ++i)
        a[i] = m.halfedge_sign[h + i] * zeta[std::size_t(m.halfedge_edge[h + i])];
      const std::array<int, 3> c = wedge_coefficients(a);
      for(std::size_t i = 0; i < 3; ++i)
        if(c[i] != 0)
          row.push_back(Term{m.halfedge_edge[h + i], 0., m.halfedge_sign[h + i] * c[i] / 6., 0, 0, 0, 0});
    }
    std::stable_sort(row.begin(), row.end(), [](const Term& x, const Term& y) { return x.edge < y.edge; });
    std::size_t entry = 0;
    for(const Term& t : row)
    {
      if(terms.size() > row_begin.back() && terms.back().edge == t.edge)
      {
        terms.back().gram += t.gram;
        terms.back().wedge += t.wedge;
        continue;
      }
      while(entry < entries.size() && entries[entry].edge < t.edge)
        ++entry;
      terms.push_back(t);
      terms.back().first_entry = entry;
      while(entry < entries.size() && entries[entry].edge == t.edge)
        ++entry;
      terms.back().last_entry = entry;
    }
    row_begin.push_back(terms.size());
  }

  // The potentials are copied as rows for the vertices of the terms only
  // (few on a large mesh of low genus).
  std::vector<int> vertices, row_of(m.number_of_vertices, -1);
  auto row_of_vertex = [&](int v) {
    if(row_of[std::size_t(v)] < 0)
    {
      row_of[std::size_t(v)] = int(vertices.size());
      vertices.push_back(v);
    }
    return std::size_t(row_of[std::size_t(v)]);
  };
  for(Term& t : terms)
  {
    t.row_a = row_of_vertex(m.edge_vertices[std::size_t(t.edge)][0]);
    t.row_b = row_of_vertex(m.edge_vertices[std::size_t(t.edge)][1]);
  }

  // omega_l(e) = zeta_l(e) - (f_l(b) - f_l(a)) for the forms l of a block,
  // summed over the terms in their order: the same values and sums as form
  // by form.
  const Eigen::Index block_width = Eigen::Index(form_block);
  std::vector<double> rows = large_vector<double>(vertices.size() * std::size_t(std::min(block_width, rank)));
  for(Eigen::Index first = 0; first < rank; first += block_width)
  {
    const Eigen::Index width = std::min(block_width, rank - first);
    const std::size_t w = std::size_t(width);
    potential_rows(basis, first, w, vertices, rows.data());
    for(Eigen::Index k = 0; k < rank; ++k)
    {
      std::array<double, form_block> g{}, wedge{}, omega;
      for(std::size_t i = row_begin[std::size_t(k)]; i < row_begin[std::size_t(k) + 1]; ++i)
      {
        const Term& t = terms[i];
        const double* fa = rows.data() + w * t.row_a;
        const double* fb = rows.data() + w * t.row_b;
        for(std::size_t j = 0; j < w; ++j)
          omega[j] = 0. - (fb[j] - fa[j]);
        for(std::size_t n = t.first_entry; n < t.last_entry; ++n)
        {
          const std::size_t j = std::size_t(entries[n].form - first);
          if(j < w)
            omega[j] = entries[n].value - (fb[j] - fa[j]);
        }
        for(std::size_t j = 0; j < w; ++j)
        {
          g[j] += t.gram * omega[j];
          wedge[j] += t.wedge * omega[j];
        }
      }
      for(std::size_t j = 0; j < w; ++j)
      {
        basis.gram(k, first + Eigen::Index(j)) = g[j];
        basis.wedge(k, first + Eigen::Index(j)) = wedge[j];
      }
    }
  }
}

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

// The symmetric part of the Gram matrix G' of gram_and_wedge(), in place;
// returns the relative asymmetry of G', which measures how far the forms are
// from co-closed.
inline double symmetrize_gram(Eigen::MatrixXd& gram)
{
  const double gram_norm = gram.norm();
  const double asymmetry = gram_norm > 0. ? (gram - gram.transpose()).norm() / gram_norm : 0.;
  gram = (0.5 * (gram + gram.transpose())).eval();
  return asymmetry;
}

// The dense 2g x 2g stage from the Gram matrix of the forms: the conjugates
// *omega_i = sum_j Lambda_ji omega_j, solving K Lambda = G (K the exact
// intersection form), or with `exact_structure` the nearest exact complex
// structure; then, in the symplectic basis omega'_m = sum_k P_km omega_k
// (periods delta on the cycles (a, b)), the period matrix and the
// normalization of the holomorphic forms. Sets the gram_symmetry residual.
inline void conjugates_and_periods(const Topology_data& topology, bool exact_structure, Holomorphic_basis& basis)
{
  basis.residuals.gram_symmetry = symmetrize_gram(basis.gram);
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  basis.conjugate = K.partialPivLu().solve(basis.gram);
  if(exact_structure)
    basis.conjugate = exact_complex_structure(basis.conjugate, basis.gram);

  const int g = int(topology.cocycles.size()) / 2;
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
}

// ---- 5. The residuals ----

// The larger of two values. Unlike nested std::max, which returns references,
// GCC at -O2 keeps it in registers without branches.
inline double larger(double x, double y) { return x > y ? x : y; }

// Largest |d omega| over faces, relative to the largest |omega| on an edge of
// the face; `form` holds one value per edge.
inline double closedness_residual(const Indexed_mesh& m, const double* form)
{
  double worst = 0.;
  for(std::size_t h = 0; h < 3 * m.number_of_faces; h += 3)
  {
    const double a = m.halfedge_sign[h] * form[m.halfedge_edge[h]];
    const double b = m.halfedge_sign[h + 1] * form[m.halfedge_edge[h + 1]];
    const double c = m.halfedge_sign[h + 2] * form[m.halfedge_edge[h + 2]];
    const double scale = larger(larger(std::abs(a), std::abs(b)), larger(std::abs(c), 1e-300));
    if(std::abs(a + b + c) > worst * scale) // divides only when the worst grows
      worst = std::abs(a + b + c) / scale;
  }
  return worst;
}

// The two sums of coclosedness_residual() at one vertex, side by side: each
// edge then updates one cache line per endpoint instead of two.
struct Vertex_flux
{
  double divergence; // d0^T *1 omega
  double total;      // the sum of the absolute values of its terms
};

// Largest |d0^T *1 omega| over vertices, relative to the sum of the absolute
// values of its terms, or to the mean of these sums over the vertices where
// it is smaller (so 1e-16 means round-off). The floor keeps a vertex where
// the form is small from turning round-off into a large ratio: at a zero of
// the form, or at the pinned vertex, whose divergence is minus the sum of
// the others'.
// omega = zeta - d0 f is given by the integer cochain `zeta` (per edge) and
// the potential `f` (per vertex, every vertex); its values are written into
// `form` (per edge), for closedness_residual(). `fluxes` is a per-vertex
// buffer, reused from one form to the next. The potential is read at every
// vertex, with no branch for the pinned one.
inline double coclosedness_residual(const Indexed_mesh& m, const std::vector<double>& star, const signed char* zeta,
                                    const double* f, double* form, std::vector<Vertex_flux>& fluxes)
{
  fluxes.assign(m.number_of_vertices, Vertex_flux{0., 0.});
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    const double value = double(zeta[e]) - (f[b] - f[a]);
    form[e] = value;
    const double flux = star[e] * value;
    fluxes[std::size_t(b)].divergence += flux;
    fluxes[std::size_t(a)].divergence -= flux;
    fluxes[std::size_t(a)].total += std::abs(flux);
    fluxes[std::size_t(b)].total += std::abs(flux);
  }
  double mean = 0.;
  for(const Vertex_flux& v : fluxes)
    mean += v.total;
  mean /= double(m.number_of_vertices);
  double worst = 0.;
  if(mean > 0.)
    for(const Vertex_flux& v : fluxes)
      worst = larger(worst, std::abs(v.divergence) / larger(v.total, mean));
  return worst;
}

// The closedness and co-closedness residuals of the harmonic forms
// first..last - 1, merged into `r` (the largest of each). Each form is
// evaluated into one reused buffer (no E x 2g array) by the pass over the
// edges of the co-closedness, then read by the closedness.
inline void add_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Eigen::Index first,
                               Eigen::Index last, Form_residuals& r)
{
  const Indexed_mesh& m = topology.mesh;
  std::vector<double> form = large_vector<double>(m.number_of_edges);
  std::vector<double> f = large_vector<double>(m.number_of_vertices);
  std::vector<Vertex_flux> fluxes = large_vector<Vertex_flux>(m.number_of_vertices);
  const std::size_t pinned = std::size_t(basis.pinned);
  for(Eigen::Index k = first; k < last; ++k)
  {
    // f_k at every vertex, 0 at the pinned one.
    const double* column = basis.potentials.col(k).data();
    std::copy(column, column + pinned, f.begin());
    f[pinned] = 0.;
    std::copy(column + pinned, column + basis.potentials.rows(), f.begin() + std::ptrdiff_t(pinned) + 1);
    r.coclosedness = larger(r.coclosedness, coclosedness_residual(m, basis.star, topology.cocycles[std::size_t(k)].data(),
                                                                  f.data(), form.data(), fluxes));
    r.closedness = larger(r.closedness, closedness_residual(m, form.data()));
  }
}

// Edge values (edges x forms) from which the residuals use a second thread:
// a thread costs tens of microseconds to start, the residuals a few
// nanoseconds per edge and form. The second core may be shared with
// OpenBLAS's worker, which spins on sched_yield for about 0.1 s after
// CHOLMOD's last threaded BLAS call.
constexpr std::size_t edge_forms_per_residual_thread = 100000;

// The closedness and co-closedness residuals of all the forms, merged into
// `r`, the forms split between this thread and a second one on large enough
// problems (each form is independent, and the largest of the values is the
// same whatever the split).
inline void add_all_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r)
{
  const Eigen::Index rank = basis.potentials.cols();
  const Eigen::Index split =
    rank >= 2 && topology.mesh.number_of_edges * std::size_t(rank) >= edge_forms_per_residual_thread ? rank / 2
                                                                                                     : rank;
  Form_residuals second_half;
  std::future<void> other;
  if(split < rank)
    other = start_beside([&]() { add_form_residuals(topology, basis, split, rank, second_half); });
  add_form_residuals(topology, basis, 0, split, r);
  if(other.valid())
  {
    other.get();
    r.closedness = larger(r.closedness, second_half.closedness);
    r.coclosedness = larger(r.coclosedness, second_half.coclosedness);
  }
}

// The residuals of the dense results into `r`: max |W - K| (W depends on the
// cohomology classes alone: round-off), |Lambda^2 + I| (0 for an exact
// complex structure), the asymmetry of the period matrix Omega and the least
// eigenvalue of its imaginary part (positive for a Riemann matrix).
inline void add_dense_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r)
{
  const Eigen::Index rank = basis.conjugate.rows();
  const Eigen::MatrixXd K = topology.intersection_form.cast<double>();
  r.intersection_form = (basis.wedge - K).cwiseAbs().maxCoeff();
  // Relative to |I|_F = sqrt(2g), so that the figure does not grow with the genus.
  r.conjugate = (basis.conjugate * basis.conjugate + Eigen::MatrixXd::Identity(rank, rank)).norm() /
                std::sqrt(double(rank));
  const Eigen::MatrixXcd& omega = basis.period_matrix;
  r.period_symmetry = (omega - omega.transpose()).norm() / omega.norm();
  const Eigen::MatrixXd im = omega.imag();
  r.im_period_min_eigenvalue =
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (im + im.transpose())).eigenvalues().minCoeff();
}

// ---- The schedule ----

// Runs stages 1 to 5 for the closed mesh of `topology` into `basis`, `pinned`
// being the vertex whose potentials are 0 and `basis.star`, if set, the Hodge
// star (see assemble_laplacian()); decides what runs beside what.
// `homology()` completes `topology` (generators, cocycles, intersection form)
// and returns false if it failed (the caller reports why). With `concurrent`
// it runs on a second thread (if the system grants one; else after the
// factorization, and the timings say so) during stages 1 and 2, which need
// only `topology.mesh`, and is joined before the back-solves, which need its
// cocycles. (Joined before the numeric factorization, it would hold that
// back: on large meshes it outlasts the assembly and the symbolic analysis,
// and the factorization's BLAS leaves the second core mostly idle.) With a solver that
// analyses the pattern alone, the second thread also takes the assembly,
// before the homology, while this one builds the pattern and runs the
// symbolic analysis, the longest of the three. The measurements behind these
// choices are in benchmark/RESULTS.md (Decisions of the pipeline).
template <class SolverTraits, class Homology>
Error_code compute_holomorphic_basis(const Topology_data& topology, SolverTraits& solver, int pinned,
                                     bool exact_structure, Homology homology, bool concurrent,
                                     Holomorphic_basis& basis, std::string& message)
{
  typedef typename SolverTraits::Matrix Matrix;
  const Indexed_mesh& m = topology.mesh;
  Stage_timings& timings = basis.timings;

  // Stage 1 as a task, for this thread or the second one. Declared before the
  // second thread's future, whose destructor waits for the thread: they
  // outlive every use the thread makes of them.
  Matrix laplacian = empty_laplacian<Matrix>(int(m.number_of_vertices) - 1);
  auto assemble = [&]() {
    const auto clock = std::chrono::steady_clock::now();
    assemble_laplacian(m, pinned, basis.star, laplacian);
    timings.assembly_ms = elapsed_ms(clock);
  };
  std::promise<void> assembled;
  std::future<void> assembly_done = assembled.get_future();
  std::future<bool> homology_done;
  if(concurrent)
  {
    std::future<bool> beside;
    if constexpr(analyses_pattern_alone<SolverTraits>)
      beside = start_beside([&]() {
        try
        {
          assemble();
        }
        catch(...)
        {
          assembled.set_exception(std::current_exception());
          throw;
        }
        assembled.set_value();
        return homology();
      });
    else
      beside = start_beside(homology);
    // A task the system gave no thread is dropped unrun: all then runs here,
    // the homology after the factorization.
    concurrent = !is_deferred(beside);
    if(concurrent)
      homology_done = std::move(beside);
  }
  timings.concurrent_topology = concurrent;
  timings.concurrent_assembly = concurrent && analyses_pattern_alone<SolverTraits>;
  if(!timings.concurrent_assembly)
    assemble();

  // Stage 2, the analysis from the pattern while the second thread assembles.
  const Laplacian_factorization<typename SolverTraits::NT> factorization = factor_laplacian(
    m, pinned, timings.concurrent_assembly,
    [&]() {
      if(timings.concurrent_assembly)
        assembly_done.get();
    },
    solver, laplacian, timings);

  // The cocycles, for the right-hand sides.
  auto clock = std::chrono::steady_clock::now();
  const bool homology_ok = homology_done.valid() ? homology_done.get() : homology();
  if(concurrent)
    timings.homology_wait_ms = elapsed_ms(clock);
  if(!homology_ok)
    return Error_code::ERROR_TOPOLOGY_CHECK_FAILED;

  // Stage 3.
  clock = std::chrono::steady_clock::now();
  if(!factorization.factored)
  {
    message = "the factorization of the cotangent Laplacian failed";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  basis.pinned = pinned;
  if(!solve_potentials(topology, basis.star, pinned, solver, factorization.denominator, basis.potentials))
  {
    message = "a back-solve with the cotangent Laplacian failed";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  timings.solves_ms = elapsed_ms(clock);
  // A solver may succeed on a Laplacian whose weights overflowed or lost
  // their digits (faces far too small or too thin for double precision):
  // nothing non-finite is reported as a result.
  if(!basis.potentials.allFinite())
  {
    message = "the back-solves with the cotangent Laplacian gave a non-finite potential (faces too small or too "
              "thin for double precision)";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }

  // Stages 4 and 5, timed together as the periods, their dense 2g x 2g parts
  // apart as well.
  clock = std::chrono::steady_clock::now();
  basis.residuals = Form_residuals();
  gram_and_wedge(topology, basis);
  auto dense_clock = std::chrono::steady_clock::now();
  conjugates_and_periods(topology, exact_structure, basis);
  timings.dense_ms = elapsed_ms(dense_clock);
  if(!basis.period_matrix.allFinite() || !basis.normalization.allFinite())
  {
    message = "the period matrix is not finite: the Gram matrix of the harmonic forms is singular in double "
              "precision (faces too small or too thin)";
    return Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM;
  }
  add_all_form_residuals(topology, basis, basis.residuals);
  dense_clock = std::chrono::steady_clock::now();
  add_dense_residuals(topology, basis, basis.residuals);
  timings.dense_ms += elapsed_ms(dense_clock);
  timings.periods_ms = elapsed_ms(clock);
  return Error_code::OK;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
