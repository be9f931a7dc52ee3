// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HYPRE_AMG_SOLVER_TRAITS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HYPRE_AMG_SOLVER_TRAITS_H

/// \file Hypre_amg_solver_traits.h
/// Conjugate gradients preconditioned by hypre's algebraic multigrid
/// (BoomerAMG), as a model of `SparseLinearAlgebraWithFactorTraits_d`. Not in
/// the umbrella header: include it, and link the CMake target
/// `Global_conformal_parameterization::HYPRE` (hypre and MPI, from Debian's
/// `libhypre-dev`), which defines `CGAL_GCP_HAS_HYPRE`.

#include <CGAL/Eigen_matrix.h>
#include <CGAL/Eigen_vector.h>

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <memory>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// Starts MPI for the life of this object, which hypre needs, where the
/// program has not started it (with `MPI_Init_thread`, serialized calls), and
/// finalizes it at the end only then. MPI can be started once per process:
/// create one object near the top of `main()`, or call `MPI_Init` yourself
/// (under `mpirun`, as MPI programs do). The package never starts MPI itself.
class Mpi_environment
{
public:
  /// Starts MPI unless it runs already.
  Mpi_environment()
  {
    int running = 0;
    MPI_Initialized(&running);
    if(running)
      return;
    int provided = 0;
    owned_ = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) == MPI_SUCCESS;
  }
  /// Finalizes MPI if this object started it.
  ~Mpi_environment()
  {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if(owned_ && !finalized)
      MPI_Finalize();
  }
  /// Not copyable: one start, one end.
  Mpi_environment(const Mpi_environment&) = delete;
  /// Not copyable.
  Mpi_environment& operator=(const Mpi_environment&) = delete;

  /// True where MPI runs (started here or before), so hypre may be called.
  static bool is_running()
  {
    int running = 0, finalized = 0;
    MPI_Initialized(&running);
    MPI_Finalized(&finalized);
    return running && !finalized;
  }

private:
  bool owned_ = false;
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// What a `Hypre_amg_solver_traits` did, over all the solves since its last `factor()`.
struct Hypre_amg_statistics
{
  bool set_up = false;                 ///< Whether the last `factor()` succeeded.
  std::size_t solves = 0;              ///< Right-hand sides solved.
  int max_iterations = 0;              ///< The most conjugate-gradient iterations of one solve.
  long long total_iterations = 0;      ///< Iterations of all solves.
  double max_relative_residual = 0.;   ///< The largest final residual, relative to the right-hand side (2-norm).
  bool converged = true;               ///< Whether every solve reached the tolerance.
};

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG
/// (HMIS coarsening, extended+i interpolation truncated to 4 entries per row,
/// symmetric hybrid Gauss-Seidel smoothing: the settings hypre recommends for
/// 3D-like problems, which hold for surface Laplacians too), a model of
/// `SparseLinearAlgebraWithFactorTraits_d`. `factor()` builds hypre's copy
/// of the matrix and the multigrid hierarchy once; every `linear_solver()`
/// call then reuses it, so the 2g right-hand sides of `Holomorphic_one_forms`
/// share one setup. Each solve stops when the residual falls below
/// `relative_tolerance()` times the right-hand side's norm; a solve that
/// does not within `max_iterations()` fails (`linear_solver()` returns
/// false), so no unconverged potential reaches a result.
///
/// The default tolerance, 1e-12, gives period matrices equal to CHOLMOD's to
/// about 1e-10 on the data meshes (tested to 1e-8). The hypre objects run on
/// `MPI_COMM_SELF`, on the calling thread: MPI must be running (see
/// `Mpi_environment`), else `factor()` returns false. Copies of a traits
/// object share its hypre objects and its statistics, so the object given to
/// `Holomorphic_one_forms` reports, after the construction, what the copy
/// inside did (`statistics()`).
class Hypre_amg_solver_traits
{
public:
  /// The matrix type, CGAL's wrapper of `Eigen::SparseMatrix<double>`.
  typedef CGAL::Eigen_sparse_matrix<double> Matrix;
  /// The vector type.
  typedef CGAL::Eigen_vector<double> Vector;
  /// The number type.
  typedef double NT;

  /// A solver with the given relative residual tolerance and iteration budget.
  /// \param relative_tolerance the residual over the right-hand side at which a solve stops (> 0).
  /// \param max_iterations the iterations after which a solve fails.
  explicit Hypre_amg_solver_traits(double relative_tolerance = 1e-12, int max_iterations = 1000)
    : state_(std::make_shared<State>()), tolerance_(relative_tolerance), max_iterations_(max_iterations)
  {
  }

  /// The relative residual tolerance.
  double relative_tolerance() const { return tolerance_; }
  /// The iteration budget of one solve.
  int max_iterations() const { return max_iterations_; }
  /// What the solves since the last `factor()` did.
  const Hypre_amg_statistics& statistics() const { return state_->statistics; }

  /// Copies `A` (symmetric positive definite) into hypre and sets up the
  /// multigrid hierarchy. `D` is set to 1.
  /// \param A the matrix.
  /// \param D the denominator of the solutions.
  /// \return false if MPI does not run, the tolerance is not positive, or hypre fails.
  bool factor(const Matrix& A, NT& D)
  {
    D = 1.;
    State& s = *state_;
    s.release();
    s.statistics = Hypre_amg_statistics();
    if(!Mpi_environment::is_running() || !(tolerance_ > 0.) || max_iterations_ < 1)
      return false;
    const Eigen::SparseMatrix<double>& m = A.eigen_object();
    const HYPRE_Int n = HYPRE_Int(m.rows());
    if(n == 0 || m.rows() != m.cols())
      return false;
    // Eigen's column-major storage of a symmetric matrix is its row storage.
    std::vector<HYPRE_Int> columns_per_row(static_cast<std::size_t>(n));
    s.rows.resize(static_cast<std::size_t>(n));
    s.zeros.assign(static_cast<std::size_t>(n), 0.);
    for(HYPRE_Int i = 0; i < n; ++i)
    {
      s.rows[std::size_t(i)] = i;
      columns_per_row[std::size_t(i)] = HYPRE_Int(m.outerIndexPtr()[i + 1] - m.outerIndexPtr()[i]);
    }
    std::vector<HYPRE_Int> columns(m.innerIndexPtr(), m.innerIndexPtr() + m.nonZeros());
    bool ok = HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &s.matrix) == 0;
    s.has_matrix = ok;
    ok = ok && HYPRE_IJMatrixSetObjectType(s.matrix, HYPRE_PARCSR) == 0 &&
         HYPRE_IJMatrixSetRowSizes(s.matrix, columns_per_row.data()) == 0 &&
         HYPRE_IJMatrixInitialize(s.matrix) == 0 &&
         HYPRE_IJMatrixSetValues(s.matrix, n, columns_per_row.data(), s.rows.data(), columns.data(),
                                 m.valuePtr()) == 0 &&
         HYPRE_IJMatrixAssemble(s.matrix) == 0 &&
         HYPRE_IJMatrixGetObject(s.matrix, reinterpret_cast<void**>(&s.parcsr)) == 0;
    ok = ok && s.create_vectors(n);
    if(ok)
    {
      HYPRE_BoomerAMGCreate(&s.multigrid);
      s.has_multigrid = true;
      HYPRE_BoomerAMGSetCoarsenType(s.multigrid, 10);    // HMIS
      HYPRE_BoomerAMGSetInterpType(s.multigrid, 6);      // extended+i
      HYPRE_BoomerAMGSetPMaxElmts(s.multigrid, 4);
      HYPRE_BoomerAMGSetStrongThreshold(s.multigrid, 0.5);
      HYPRE_BoomerAMGSetRelaxType(s.multigrid, 6);       // symmetric hybrid Gauss-Seidel: CG needs a symmetric cycle
      HYPRE_BoomerAMGSetNumSweeps(s.multigrid, 1);
      HYPRE_BoomerAMGSetMaxIter(s.multigrid, 1);         // one V-cycle per preconditioning
      HYPRE_BoomerAMGSetTol(s.multigrid, 0.);
      HYPRE_BoomerAMGSetPrintLevel(s.multigrid, 0);
      HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &s.krylov);
      s.has_krylov = true;
      HYPRE_PCGSetTol(s.krylov, tolerance_);
      HYPRE_PCGSetMaxIter(s.krylov, max_iterations_);
      HYPRE_PCGSetTwoNorm(s.krylov, 1);
      HYPRE_PCGSetPrintLevel(s.krylov, 0);
      HYPRE_PCGSetLogging(s.krylov, 1);
      HYPRE_PCGSetPrecond(s.krylov, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                          reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), s.multigrid);
      ok = HYPRE_ParCSRPCGSetup(s.krylov, s.parcsr, s.parcsr_b, s.parcsr_x) == 0;
    }
    if(!ok)
    {
      HYPRE_ClearAllErrors();
      s.release();
      return false;
    }
    s.size = n;
    s.statistics.set_up = true;
    return true;
  }

  /// Solves `A X = B` with the matrix of the last `factor()`.
  /// \param B the right-hand side.
  /// \param X the solution (resized).
  /// \return false without a successful `factor()`, or if the solve did not converge.
  bool linear_solver(const Vector& B, Vector& X)
  {
    State& s = *state_;
    if(!s.statistics.set_up || HYPRE_Int(B.size()) != s.size)
      return false;
    X.resize(B.size());
    bool ok = HYPRE_IJVectorSetValues(s.b, s.size, s.rows.data(), B.eigen_object().data()) == 0 &&
              HYPRE_IJVectorSetValues(s.x, s.size, s.rows.data(), s.zeros.data()) == 0;
    const HYPRE_Int failed = ok ? HYPRE_ParCSRPCGSolve(s.krylov, s.parcsr, s.parcsr_b, s.parcsr_x) : 1;
    HYPRE_Int iterations = 0;
    double residual = 0.;
    HYPRE_PCGGetNumIterations(s.krylov, &iterations);
    HYPRE_PCGGetFinalRelativeResidualNorm(s.krylov, &residual);
    HYPRE_ClearAllErrors(); // a convergence failure is reported below, not left for the next call
    ok = ok && HYPRE_IJVectorGetValues(s.x, s.size, s.rows.data(), X.eigen_object().data()) == 0;
    Hypre_amg_statistics& stats = s.statistics;
    ++stats.solves;
    stats.max_iterations = std::max(stats.max_iterations, int(iterations));
    stats.total_iterations += iterations;
    stats.max_relative_residual = std::max(stats.max_relative_residual, residual);
    const bool converged = failed == 0 && residual <= tolerance_;
    stats.converged = stats.converged && converged;
    return ok && converged;
  }

private:
  // The hypre objects, shared by the copies of a traits object.
  struct State
  {
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_ParCSRMatrix parcsr = nullptr;
    HYPRE_IJVector b = nullptr, x = nullptr;
    HYPRE_ParVector parcsr_b = nullptr, parcsr_x = nullptr;
    HYPRE_Solver multigrid = nullptr, krylov = nullptr;
    bool has_matrix = false, has_b = false, has_x = false, has_multigrid = false, has_krylov = false;
    HYPRE_Int size = 0;
    std::vector<HYPRE_Int> rows; // 0 .. size - 1, the indices of every row, for each solve
    std::vector<double> zeros;   // the initial guess of each solve
    Hypre_amg_statistics statistics;

    bool create_vectors(HYPRE_Int n)
    {
      has_b = HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &b) == 0;
      has_x = HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &x) == 0;
      bool ok = has_b && has_x;
      for(HYPRE_IJVector* v : {&b, &x})
        ok = ok && HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR) == 0 && HYPRE_IJVectorInitialize(*v) == 0 &&
             HYPRE_IJVectorAssemble(*v) == 0;
      return ok && HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&parcsr_b)) == 0 &&
             HYPRE_IJVectorGetObject(x, reinterpret_cast<void**>(&parcsr_x)) == 0;
    }

    void release()
    {
      if(!Mpi_environment::is_running())
        return; // MPI already finalized: hypre's memory goes with the process
      if(has_krylov)
        HYPRE_ParCSRPCGDestroy(krylov);
      if(has_multigrid)
        HYPRE_BoomerAMGDestroy(multigrid);
      if(has_b)
        HYPRE_IJVectorDestroy(b);
      if(has_x)
        HYPRE_IJVectorDestroy(x);
      if(has_matrix)
        HYPRE_IJMatrixDestroy(matrix);
      has_krylov = has_multigrid = has_b = has_x = has_matrix = false;
      statistics.set_up = false;
    }

    ~State() { release(); }
  };

  std::shared_ptr<State> state_;
  double tolerance_;
  int max_iterations_;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HYPRE_AMG_SOLVER_TRAITS_H
