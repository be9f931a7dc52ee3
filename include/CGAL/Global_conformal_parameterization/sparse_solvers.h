// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SPARSE_SOLVERS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SPARSE_SOLVERS_H

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#if defined(GCP_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

#include <type_traits>
#include <utility>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
/// Sparse direct solver: Eigen's simplicial \f$LDL^T\f$ (always available).
/// A model of `SparseLinearAlgebraWithFactorTraits_d`.
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > > LDLT_solver_traits;

/// \ingroup PkgGlobalConformalParameterizationForms
/// Iterative solver: Eigen's conjugate gradients (lower triangle stored).
/// Set its tolerance through `solver().setTolerance()`; 1e-12 gives periods
/// that agree with the direct solvers to about 1e-10.
typedef CGAL::Eigen_solver_traits<Eigen::ConjugateGradient<Eigen::SparseMatrix<double> > > CG_solver_traits;

#if defined(GCP_HAS_CHOLMOD) || defined(DOXYGEN_RUNNING)
/// \ingroup PkgGlobalConformalParameterizationForms
/// SuiteSparse CHOLMOD supernodal Cholesky through Eigen; defined when the
/// macro `GCP_HAS_CHOLMOD` is (the CMake package does it when CHOLMOD is found).
/// The fill-reducing ordering is AMD alone: CHOLMOD's default also tries
/// METIS on large matrices, which on the cotangent Laplacians of 1M-face
/// meshes cost as much as the numeric factorization and never won
/// (`bash scripts/benchmark.sh`: 5.8 s against 3.8 s for the factorization at 1M faces).
class Cholmod_solver_traits
  : public CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> > >
{
public:
  /// Creates the solver with the AMD ordering.
  Cholmod_solver_traits()
  {
    solver().cholmod().nmethods = 1;
    solver().cholmod().method[0].ordering = CHOLMOD_AMD;
  }
};
/// \ingroup PkgGlobalConformalParameterizationForms
/// The fastest solver available at build time: CHOLMOD when present, else LDLT.
///
/// Any model of `SparseLinearAlgebraWithFactorTraits_d` can replace it. The
/// Laplacian is factored once by `factor(A, D)`; when the traits class has a
/// member `solver()` returning an Eigen sparse solver (every
/// `CGAL::Eigen_solver_traits`, so all the traits of this file), the 2g
/// right-hand sides are then solved together as one n x 2g matrix (CHOLMOD's
/// supernodal solve reads its factor once for all of them); any other model
/// gets one `linear_solver(B, X)` call per right-hand side.
typedef Cholmod_solver_traits Default_solver_traits;
/// \ingroup PkgGlobalConformalParameterizationForms
/// Name of `Default_solver_traits`, for reports.
inline const char* default_solver_name() { return "cholmod"; }
#else
typedef LDLT_solver_traits Default_solver_traits;
inline const char* default_solver_name() { return "ldlt"; }
#endif

/// \cond SKIP_IN_MANUAL
namespace internal {
// The solver of the named parameter `sparse_linear_solver`, default `Default_solver_traits`.
template <class NamedParameters>
struct Solver_from_parameters
{
  typedef typename GetSolver<NamedParameters, Default_solver_traits>::type type;
  static type get(const NamedParameters& np)
  {
    return parameters::choose_parameter<type>(parameters::get_parameter(np, internal_np::sparse_linear_solver));
  }
};

// True when `solver.solver()` is an Eigen sparse solver, whose solve() takes a
// matrix of right-hand sides.
template <class SolverTraits, class = void>
struct Has_eigen_solver : std::false_type {};
template <class SolverTraits>
struct Has_eigen_solver<SolverTraits, std::void_t<decltype(std::declval<SolverTraits&>().solver().solve(
                                          std::declval<const Eigen::MatrixXd&>()))> > : std::true_type {};

// Solves A X = B for all the columns of B, A being the matrix given to
// `solver.factor(A, denominator)`; X is divided by the denominator. One blocked
// solve when the solver allows it (2g single solves would read CHOLMOD's
// factor 2g times), else one `linear_solver()` call per column. X has the
// size of B and is written in place (it may be a block of a wider matrix).
template <class SolverTraits>
bool solve_columns(SolverTraits& solver, typename SolverTraits::NT denominator, const Eigen::MatrixXd& B,
                   Eigen::Ref<Eigen::MatrixXd> X)
{
  CGAL_precondition(X.rows() == B.rows() && X.cols() == B.cols());
  if constexpr(Has_eigen_solver<SolverTraits>::value)
  {
    (void)denominator; // always 1 for Eigen
    X = solver.solver().solve(B);
    return solver.solver().info() == Eigen::Success;
  }
  else
  {
    const Eigen::Index n = B.rows();
    typename SolverTraits::Vector b(n), x(n);
    for(Eigen::Index k = 0; k < B.cols(); ++k)
    {
      for(Eigen::Index i = 0; i < n; ++i)
        b[i] = B(i, k);
      if(!solver.linear_solver(b, x))
        return false;
      for(Eigen::Index i = 0; i < n; ++i)
        X(i, k) = double(x[i] / denominator);
    }
    return true;
  }
}
} // namespace internal
/// \endcond

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SPARSE_SOLVERS_H
