// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <Eigen/Core>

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
CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology);

// sum_k w_k omega_k = sum_k w_k zeta_k - d0 (sum_k w_k f_k): one product of
// the potentials, the cocycles along their supports, one pass over the edges.
CGAL_GCP_INLINE_FUNCTION
Eigen::VectorXcd combine_harmonic_forms(const Holomorphic_basis& basis, const Topology_data& topology,
                                        const Eigen::VectorXcd& weights);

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
// without a separate analysis gets one factor() call, and a solver that
// assembles the Laplacian itself the edges and `star` instead of `laplacian`.
// Times the symbolic part and the whole into `timings`.
template <class SolverTraits, class ValuesReady>
Laplacian_factorization<typename SolverTraits::NT>
factor_laplacian(const Indexed_mesh& m, int pinned, bool from_pattern, ValuesReady values_ready,
                 SolverTraits& solver, typename SolverTraits::Matrix& laplacian, const std::vector<double>& star,
                 Stage_timings& timings)
{
  const auto clock = std::chrono::steady_clock::now();
  Laplacian_factorization<typename SolverTraits::NT> result;
  if constexpr(Has_pinned_laplacian_assembly<SolverTraits>::value)
  {
    (void)from_pattern;
    (void)laplacian;
    values_ready();
    result.factored = solver.factor_pinned_laplacian(m.number_of_vertices, m.edge_vertices, star, pinned,
                                                     result.denominator);
  }
  else if constexpr(Has_pattern_analysis<SolverTraits>::value)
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
CGAL_GCP_INLINE_FUNCTION
void cocycle_right_hand_sides(const Topology_data& topology, const std::vector<double>& star, int pinned,
                              std::size_t first, std::size_t count, Eigen::MatrixXd& rhs);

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
CGAL_GCP_INLINE_FUNCTION
void potential_rows(const Holomorphic_basis& basis, Eigen::Index first, std::size_t width,
                    const std::vector<int>& vertices, double* rows);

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
CGAL_GCP_INLINE_FUNCTION
void gram_and_wedge(const Topology_data& topology, Holomorphic_basis& basis);

// Replaces the Galerkin conjugate Lambda by the nearest exact complex
// structure Lambda (-Lambda^2)^(-1/2) (it squares to -I exactly). Lambda is
// skew-adjoint for the inner product G, so the square root is taken in the
// G-orthonormal frame where it becomes a symmetric eigenproblem.
CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd exact_complex_structure(const Eigen::MatrixXd& lambda, const Eigen::MatrixXd& gram);

// The symmetric part of the Gram matrix G' of gram_and_wedge(), in place;
// returns the relative asymmetry of G', which measures how far the forms are
// from co-closed.
CGAL_GCP_INLINE_FUNCTION
double symmetrize_gram(Eigen::MatrixXd& gram);

// The dense 2g x 2g stage from the Gram matrix of the forms: the conjugates
// *omega_i = sum_j Lambda_ji omega_j, solving K Lambda = G (K the exact
// intersection form), or with `exact_structure` the nearest exact complex
// structure; then, in the symplectic basis omega'_m = sum_k P_km omega_k
// (periods delta on the cycles (a, b)), the period matrix and the
// normalization of the holomorphic forms. Sets the gram_symmetry residual.
CGAL_GCP_INLINE_FUNCTION
void conjugates_and_periods(const Topology_data& topology, bool exact_structure, Holomorphic_basis& basis);

// ---- 5. The residuals ----

// The larger of two values. Unlike nested std::max, which returns references,
// GCC at -O2 keeps it in registers without branches.
inline double larger(double x, double y) { return x > y ? x : y; }

// Largest |d omega| over faces, relative to the largest |omega| on an edge of
// the face; `form` holds one value per edge.
CGAL_GCP_INLINE_FUNCTION
double closedness_residual(const Indexed_mesh& m, const double* form);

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
CGAL_GCP_INLINE_FUNCTION
double coclosedness_residual(const Indexed_mesh& m, const std::vector<double>& star, const signed char* zeta,
                             const double* f, double* form, std::vector<Vertex_flux>& fluxes);

// The closedness and co-closedness residuals of the harmonic forms
// first..last - 1, merged into `r` (the largest of each). Each form is
// evaluated into one reused buffer (no E x 2g array) by the pass over the
// edges of the co-closedness, then read by the closedness.
CGAL_GCP_INLINE_FUNCTION
void add_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Eigen::Index first,
                        Eigen::Index last, Form_residuals& r);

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
CGAL_GCP_INLINE_FUNCTION
void add_all_form_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r);

// The residuals of the dense results into `r`: max |W - K| (W depends on the
// cohomology classes alone: round-off), |Lambda^2 + I| (0 for an exact
// complex structure), the asymmetry of the period matrix Omega and the least
// eigenvalue of its imaginary part (positive for a Riemann matrix).
CGAL_GCP_INLINE_FUNCTION
void add_dense_residuals(const Topology_data& topology, const Holomorphic_basis& basis, Form_residuals& r);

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
  if constexpr(Has_pinned_laplacian_assembly<SolverTraits>::value)
  {
    // The solver assembles its rows from the edges: only the star here.
    if(basis.star.size() != m.number_of_edges)
      basis.star = hodge_star_1(m);
  }
  else if(!timings.concurrent_assembly)
    assemble();

  // Stage 2, the analysis from the pattern while the second thread assembles.
  const Laplacian_factorization<typename SolverTraits::NT> factorization = factor_laplacian(
    m, pinned, timings.concurrent_assembly,
    [&]() {
      if(timings.concurrent_assembly)
        assembly_done.get();
    },
    solver, laplacian, basis.star, timings);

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

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/holomorphic_basis_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_HOLOMORPHIC_BASIS_H
