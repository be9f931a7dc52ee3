// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SPARSE_SOLVERS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_SPARSE_SOLVERS_H

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

// The configuration macros of versions before 0.14, still read for one
// version: GCP_HAS_CHOLMOD and GCP_HAS_OPENMP_RUNTIME.
#if defined(GCP_HAS_CHOLMOD) && !defined(CGAL_GCP_HAS_CHOLMOD)
#define CGAL_GCP_HAS_CHOLMOD 1
#endif
#if defined(GCP_HAS_OPENMP_RUNTIME) && !defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
#define CGAL_GCP_HAS_OPENMP_RUNTIME 1
#endif

#include <Eigen/Dense>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#if defined(CGAL_GCP_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
#include <omp.h>
#endif
#if defined(__unix__) || defined(__APPLE__)
#include <dlfcn.h>
#endif

#include <CGAL/Global_conformal_parameterization/Sequential_scope.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>
#include <CGAL/Global_conformal_parameterization/internal/second_thread.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <type_traits>
#include <utility>
#include <vector>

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

#if defined(CGAL_GCP_HAS_CHOLMOD) || defined(DOXYGEN_RUNNING)
/// \cond SKIP_IN_MANUAL
namespace internal {
// SuiteSparse allocates through the function pointers of its global
// `SuiteSparse_config`. The factor of a 1M-face Laplacian is a few hundred MB
// of fresh memory, and the analysis allocates dozens of n-sized arrays, all
// paid for 4 KiB page by page when first written (see large_arrays.h). Blocks
// of at least `huge_aligned_bytes` are therefore allocated on whole 2 MiB
// pages advised for transparent huge pages: one fault per 2 MiB. The
// threshold is 1 MiB, not the 4 MiB of large_arrays.h, so that the analysis's
// mid-sized arrays get huge pages too (benchmark/RESULTS.md). The
// blocks come from `std::aligned_alloc` or `std::malloc`, so `free` (and
// `realloc`) still take them; the rounding costs at most 1 MiB per block.
constexpr std::size_t huge_aligned_bytes = std::size_t(1) << 20;

inline void* advised_malloc(std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(bytes >= huge_aligned_bytes && bytes <= std::size_t(-1) - huge_page_bytes)
  {
    const std::size_t rounded = (bytes + huge_page_bytes - 1) & ~(huge_page_bytes - 1);
    void* block = std::aligned_alloc(huge_page_bytes, rounded);
    if(block != nullptr)
      (void)madvise(block, rounded, MADV_HUGEPAGE); // advice only: failure is harmless
    return block;
  }
#endif
  return std::malloc(bytes);
}

inline void* advised_calloc(std::size_t count, std::size_t size)
{
  // An overflowing count * size gets nullptr here, as calloc's contract says,
  // rather than from calloc itself: AddressSanitizer aborts such a call.
  if(size != 0 && count > std::size_t(-1) / size)
    return nullptr;
  if(count * size >= huge_aligned_bytes)
  {
    void* block = advised_malloc(count * size);
    if(block != nullptr)
      std::memset(block, 0, count * size);
    return block;
  }
  return std::calloc(count, size);
}

// SuiteSparse's allocation functions (a struct member before SuiteSparse 7,
// accessors since).
inline bool suitesparse_allocations_advised()
{
#if SUITESPARSE_MAIN_VERSION >= 7
  return SuiteSparse_config_malloc_func_get() == &advised_malloc &&
         SuiteSparse_config_calloc_func_get() == &advised_calloc;
#else
  return SuiteSparse_config.malloc_func == &advised_malloc && SuiteSparse_config.calloc_func == &advised_calloc;
#endif
}

// Installs the wrappers once, only over the C library's own functions (an
// allocator the application installed is left alone); only when the
// application allows it (Process_wide_settings::suitesparse_allocator).
inline void advise_suitesparse_allocations()
{
  static std::once_flag once;
  std::call_once(once, [] {
#if SUITESPARSE_MAIN_VERSION >= 7
    if(SuiteSparse_config_malloc_func_get() == &std::malloc)
      SuiteSparse_config_malloc_func_set(&advised_malloc);
    if(SuiteSparse_config_calloc_func_get() == &std::calloc)
      SuiteSparse_config_calloc_func_set(&advised_calloc);
#else
    if(SuiteSparse_config.malloc_func == &std::malloc)
      SuiteSparse_config.malloc_func = &advised_malloc;
    if(SuiteSparse_config.calloc_func == &std::calloc)
      SuiteSparse_config.calloc_func = &advised_calloc;
#endif
  });
}

// Holds a process-wide integer setting at one value while at least one scope
// lives: the first scope in saves the current value and sets its own, the
// last one out restores the saved value (concurrent scopes are counted under
// a mutex). Only for settings that are process-wide indeed (OpenBLAS's
// thread count): a per-thread one would be restored on the wrong thread.
// `Setting` gives `static bool available()`, `static int get()` and
// `static void set(int)`; where it is not available, or when constructed not
// `engaged`, a scope does nothing.
template <class Setting>
class Process_setting_scope
{
public:
  Process_setting_scope(int value, bool engaged)
  {
    if(!engaged || !Setting::available())
      return;
    std::lock_guard<std::mutex> lock(state().mutex);
    if(state().depth++ == 0)
    {
      state().saved = Setting::get();
      Setting::set(value);
    }
    active_ = true;
  }
  ~Process_setting_scope()
  {
    if(!active_)
      return;
    std::lock_guard<std::mutex> lock(state().mutex);
    if(--state().depth == 0)
      Setting::set(state().saved);
  }
  Process_setting_scope(const Process_setting_scope&) = delete;
  Process_setting_scope& operator=(const Process_setting_scope&) = delete;

private:
  struct State
  {
    std::mutex mutex;
    int depth = 0;
    int saved = 0;
  };
  static State& state()
  {
    static State shared;
    return shared;
  }
  bool active_ = false;
};

// CHOLMOD 3 (SuiteSparse 5, Debian 12) clears, fills and assembles every large
// supernode of the numeric factorization in OpenMP loops with a team size
// fixed at compile time (4), whatever the number of cores, while its BLAS runs
// threads of its own: on a machine with fewer than 4 cores those teams
// oversubscribe them, so the loops are run serially and BLAS keeps its
// threads (benchmark/RESULTS.md, Decisions of the pipeline).
// While a scope lives, the calling thread's max-active-levels is 0, so that
// the parallel regions it starts run on it alone; the scope restores the
// thread's own value. Since OpenMP 5.1 the setting belongs to the data
// environment (libgomp, GCC 12: to each thread; checked: a thread started
// meanwhile sees 1, and a value set on another thread does not reach this
// one), so no other thread is affected. CGAL_GCP_HAS_OPENMP_RUNTIME: its API links.
class Serial_openmp_scope
{
public:
  explicit Serial_openmp_scope(bool engaged = true)
  {
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
    if(!engaged)
      return;
    saved_ = omp_get_max_active_levels();
    omp_set_max_active_levels(0);
    active_ = true;
#else
    (void)engaged;
#endif
  }
  ~Serial_openmp_scope()
  {
#if defined(CGAL_GCP_HAS_OPENMP_RUNTIME)
    if(active_)
      omp_set_max_active_levels(saved_);
#endif
  }
  Serial_openmp_scope(const Serial_openmp_scope&) = delete;
  Serial_openmp_scope& operator=(const Serial_openmp_scope&) = delete;

private:
  int saved_ = 0;
  bool active_ = false;
};

// OpenBLAS's number of threads, found at run time among the loaded libraries
// (the BLAS behind CHOLMOD is chosen by the system, e.g. Debian's
// alternatives for libblas.so.3); not available with any other BLAS.
struct Openblas_threads
{
  struct Functions
  {
    void (*set)(int) = nullptr;
    int (*get)() = nullptr;
  };
  static const Functions& functions()
  {
    static const Functions f = [] {
      Functions found;
#if defined(__unix__) || defined(__APPLE__)
      found.set = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
      found.get = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
#endif
      return found;
    }();
    return f;
  }
  static bool available() { return functions().set != nullptr && functions().get != nullptr; }
  static int get() { return functions().get(); }
  static void set(int threads) { functions().set(threads); }
};

// While a scope lives, OpenBLAS runs every call on the calling thread. After
// a threaded call its idle workers spin (sched_yield) for about 0.1 s
// (OPENBLAS_THREAD_TIMEOUT, read from the environment only), taking a core
// from the stages that follow the solves.
class Single_blas_thread_scope : public Process_setting_scope<Openblas_threads>
{
public:
  explicit Single_blas_thread_scope(bool engaged = true) : Process_setting_scope<Openblas_threads>(1, engaged) {}
};

// A column-major dense block seen by CHOLMOD, without a copy.
inline cholmod_dense cholmod_view(double* data, Eigen::Index rows, Eigen::Index cols)
{
  cholmod_dense view;
  view.nrow = std::size_t(rows);
  view.ncol = std::size_t(cols);
  view.nzmax = std::size_t(rows) * std::size_t(cols);
  view.d = std::size_t(rows);
  view.x = data;
  view.z = nullptr;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  return view;
}
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationForms
/// The process-wide settings that `Cholmod_supernodal_llt` changes when, and
/// only when, the application allows it
/// (`Cholmod_supernodal_llt::set_process_wide_settings()`): a library is a guest
/// in its user's process. Both are off by default; gcparam and the benchmarks,
/// which own their process, turn both on. Nothing else process-wide is changed
/// by the package (CHOLMOD's OpenMP switch is the calling thread's own, see
/// `Cholmod_supernodal_llt`).
struct Process_wide_settings
{
  /// SuiteSparse's allocation functions (its global `SuiteSparse_config`, used
  /// by every CHOLMOD call of the process): replaced, once and for the rest of
  /// the process, by functions that put the blocks of at least 1 MiB on whole
  /// 2 MiB pages advised for transparent huge pages (Linux; elsewhere plain
  /// `std::malloc` / `std::calloc`), unless the application has installed its own
  /// allocator. Every block comes from `std::aligned_alloc`, `std::malloc` or
  /// `std::calloc`, so `std::free` and `std::realloc` still take it. Each
  /// fault then maps 2 MiB instead of 4 KiB of the factor's fresh memory.
  bool suitesparse_allocator = false;
  /// OpenBLAS's number of threads (`openblas_set_num_threads()`, process-wide):
  /// 1 for the duration of a factorization or solve whose factorization counts
  /// fewer than `Cholmod_supernodal_llt::single_blas_thread_below_flops()`
  /// operations, and of the two-thread solves, then the previous count. Other
  /// threads calling OpenBLAS meanwhile run on one thread too.
  bool openblas_threads = false;
  /// Every setting allowed: for an application that owns its process (the
  /// package's executables), to run CHOLMOD as fast as it can.
  static Process_wide_settings all()
  {
    Process_wide_settings settings;
    settings.suitesparse_allocator = settings.openblas_threads = true;
    return settings;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
struct Default_process_wide_settings
{
  std::atomic<bool> suitesparse_allocator{false}, openblas_threads{false};
  static Default_process_wide_settings& get()
  {
    static Default_process_wide_settings shared;
    return shared;
  }
};
} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationForms
/// The process-wide settings that every `Cholmod_supernodal_llt` constructed
/// from now on may change, including those the package's functions construct
/// themselves: the application's choice, once, typically in `main()` (gcparam
/// and the benchmarks allow both). Default: none.
inline void set_default_process_wide_settings(const Process_wide_settings& settings)
{
  internal::Default_process_wide_settings& d = internal::Default_process_wide_settings::get();
  d.suitesparse_allocator = settings.suitesparse_allocator;
  d.openblas_threads = settings.openblas_threads;
}

/// \ingroup PkgGlobalConformalParameterizationForms
/// The settings of the last `set_default_process_wide_settings()` (none before).
inline Process_wide_settings default_process_wide_settings()
{
  const internal::Default_process_wide_settings& d = internal::Default_process_wide_settings::get();
  Process_wide_settings settings;
  settings.suitesparse_allocator = d.suitesparse_allocator;
  settings.openblas_threads = d.openblas_threads;
  return settings;
}

/// \ingroup PkgGlobalConformalParameterizationForms
/// CHOLMOD's supernodal \f$LL^T\f$ with the AMD ordering and solves written
/// in place: `solve_in_place(B, X)` solves into the caller's storage (no
/// solution matrix allocated and copied per call, as `solve()` does) and
/// keeps CHOLMOD's solve workspace from one call to the next.
///
/// The fill-reducing ordering is AMD alone: CHOLMOD's default also tries
/// METIS on large matrices, which on the cotangent Laplacians of large
/// meshes costs about as much as the numeric factorization and never made
/// the whole faster (benchmark/RESULTS.md).
///
/// It changes no process-wide setting unless the application allows it
/// (`set_process_wide_settings()`, `Process_wide_settings`): SuiteSparse's
/// allocator for huge pages and OpenBLAS's thread count are off by default.
///
/// CHOLMOD's own OpenMP loops (clearing, filling and assembling supernodes)
/// run serially during `factorize()` and `compute()` by default, while its
/// BLAS keeps its threads: CHOLMOD 3 gives those loops a fixed team of 4
/// threads, which on a machine with fewer than 4 cores compete with BLAS for them.
/// The switch is the OpenMP runtime's max-active-levels of the
/// calling thread, set to 0 for the duration of the call and then restored
/// on that thread: since OpenMP 5.1 it belongs to the thread's data
/// environment (GCC 12's libgomp: to each thread), so other threads are not
/// affected. `set_serial_openmp_loops(false)` keeps CHOLMOD's teams. The
/// results are the same either way. Without the OpenMP runtime's API at build
/// time (macro `CGAL_GCP_HAS_OPENMP_RUNTIME`, set by the CMake package when it links)
/// the setting has no effect.
///
/// With `Process_wide_settings::openblas_threads` allowed, when the symbolic
/// analysis counts fewer than `single_blas_thread_below_flops()`
/// floating-point operations for the factorization (default \f$5 \cdot 10^9\f$,
/// chosen on the benchmark's meshes: benchmark/RESULTS.md),
/// `factorize()`, `compute()` and `solve_in_place()` run OpenBLAS on the calling thread
/// (`openblas_set_num_threads(1)` for the duration of the call, then the
/// previous count). After a threaded
/// call OpenBLAS's idle workers spin for about 0.1 s, which on a small
/// problem is as long as the stages that follow the solves, and keeps a core
/// from them, while the factorization gains little or nothing from the
/// threads: the count of operations, known once the analysis is done, tells
/// the two apart better than the size of the matrix. Only OpenBLAS is
/// recognized (its functions are looked up among the loaded libraries); any
/// other BLAS keeps its threads. OpenBLAS built on OpenMP also passes the
/// count to `omp_set_num_threads()` (so does the restore, with OpenBLAS's
/// previous count). The results agree to round-off, not bitwise
/// (OpenBLAS's threaded kernels sum in another order).
///
/// `solve_in_place()` of at least `two_thread_solve_columns()` columns
/// (default 16) solves the first half of them on the calling thread and the
/// second half on a second thread at the same time, each with its own
/// CHOLMOD workspace and `cholmod_common`, with OpenBLAS on one thread: where
/// OpenBLAS is loaded, only with `Process_wide_settings::openblas_threads`
/// allowed (two threaded solves at once would oversubscribe the cores). The
/// factor is read once per half, but
/// both cores work through the whole solve, where OpenBLAS's threads only
/// share the kernels of the larger supernodes. The solutions agree with
/// those of one solve of all the columns to round-off (OpenBLAS's kernels
/// block narrower right-hand sides differently). The default is 16 because
/// with fewer columns the halves are too narrow to gain from the second core
/// (benchmark/RESULTS.md).
/// `set_two_thread_solve_columns(0)` keeps every solve on the calling thread.
///
/// Under a `Sequential_scope` every call runs on the calling thread: CHOLMOD's
/// OpenMP loops serially whatever `serial_openmp_loops()` says, and the two
/// halves of a solve one after the other, so that the solutions have the
/// same bits as with the second thread (on a genus-9 mesh, solving the 18
/// columns at once instead moved a zero of the most uniform form to another
/// vertex); OpenBLAS keeps its threads unless `openblas_threads` is allowed.
class Cholmod_supernodal_llt : public Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> >
{
  typedef Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double> > Base;

public:
  /// Creates the solver with the AMD ordering.
  /// The solver may change the process-wide settings of
  /// `default_process_wide_settings()` (none unless the application said so).
  Cholmod_supernodal_llt()
  {
    set_process_wide_settings(default_process_wide_settings());
    cholmod().nmethods = 1;
    cholmod().method[0].ordering = CHOLMOD_AMD;
    cholmod_start(&second_common_);
  }
  /// Not copyable: CHOLMOD's factor and workspace are owned once.
  Cholmod_supernodal_llt(const Cholmod_supernodal_llt&) = delete;
  /// Not copyable.
  Cholmod_supernodal_llt& operator=(const Cholmod_supernodal_llt&) = delete;
  /// Frees the solve workspaces and the second thread's `cholmod_common`
  /// (the base class frees the factor).
  ~Cholmod_supernodal_llt()
  {
    first_half_.free_workspaces();
    second_half_.free_workspaces();
    cholmod_finish(&second_common_);
  }

  /// Frees the factor and the solve workspaces (the solver must then be
  /// analysed and factorized again before it solves): `Holomorphic_one_forms`
  /// calls it once its forms are solved, so that the factor's memory is free
  /// before the maps are made.
  void release_factor()
  {
    if(m_cholmodFactor != nullptr)
      cholmod_free_factor(&m_cholmodFactor, &cholmod());
    first_half_.free_workspaces();
    second_half_.free_workspaces();
    m_isInitialized = false;
    m_analysisIsOk = false;
    m_factorizationIsOk = false;
  }

  /// The process-wide settings this solver may change (default: none).
  const Process_wide_settings& process_wide_settings() const { return process_wide_settings_; }
  /// Allows this solver to change the process-wide settings of `settings`;
  /// SuiteSparse's allocator, when allowed, is installed now.
  void set_process_wide_settings(const Process_wide_settings& settings)
  {
    process_wide_settings_ = settings;
    if(settings.suitesparse_allocator)
      internal::advise_suitesparse_allocations();
  }

  /// Whether `factorize()` and `compute()` run CHOLMOD's OpenMP loops serially (default `true`).
  bool serial_openmp_loops() const { return serial_openmp_loops_; }
  /// Sets whether `factorize()` and `compute()` run CHOLMOD's OpenMP loops serially.
  void set_serial_openmp_loops(bool serial) { serial_openmp_loops_ = serial; }

  /// The operation count of the factorization (CHOLMOD's estimate after the
  /// symbolic analysis) below which `factorize()`, `compute()` and
  /// `solve_in_place()` run OpenBLAS on one thread (default \f$5 \cdot 10^9\f$),
  /// if `Process_wide_settings::openblas_threads` is allowed.
  double single_blas_thread_below_flops() const { return single_blas_thread_below_flops_; }
  /// Sets the operation count below which BLAS runs on one thread (0: never).
  void set_single_blas_thread_below_flops(double flops) { single_blas_thread_below_flops_ = flops; }
  /// CHOLMOD's operation count for the factorization, from the last symbolic analysis (0 before).
  double analysis_flops() const { return analysis_flops_; }

  /// The symbolic analysis of `matrix`, whose operation count it records.
  void analyzePattern(const MatrixType& matrix)
  {
    Base::analyzePattern(matrix);
    analysis_flops_ = cholmod().fl;
  }

  /// The number of columns from which `solve_in_place()` solves the two
  /// halves of its right-hand sides on two threads (default 16).
  std::size_t two_thread_solve_columns() const { return two_thread_solve_columns_; }
  /// Sets the number of columns from which solves run on two threads (0: never).
  void set_two_thread_solve_columns(std::size_t columns) { two_thread_solve_columns_ = columns; }

  /// The numeric factorization of `matrix`, after `analyzePattern()` of a
  /// matrix with its pattern.
  void factorize(const MatrixType& matrix)
  {
    const internal::Serial_openmp_scope serial(serial_openmp_loops_ || Sequential_scope::is_active());
    const internal::Single_blas_thread_scope single_blas(process_wide_settings_.openblas_threads &&
                                                         analysis_flops_ < single_blas_thread_below_flops_);
    Base::factorize(matrix);
  }

  /// The symbolic analysis from the pattern of a lower triangle alone: the
  /// n x n matrix in compressed columns `column_starts` (n + 1 offsets) and
  /// `rows` (sorted in each column), no values, which CHOLMOD's analysis
  /// never reads. `factorize()` then takes a symmetric matrix whose lower
  /// triangle has this pattern; `info()` tells whether the analysis succeeded.
  /// The factor is the one `analyzePattern()` of that matrix would give.
  void analyze_lower_pattern(Eigen::Index n, const int* column_starts, const int* rows)
  {
    if(m_cholmodFactor != nullptr)
      cholmod_free_factor(&m_cholmodFactor, &cholmod());
    cholmod_sparse pattern;
    pattern.nrow = pattern.ncol = std::size_t(n);
    pattern.nzmax = std::size_t(column_starts[n]);
    pattern.p = const_cast<int*>(column_starts);
    pattern.i = const_cast<int*>(rows);
    pattern.nz = nullptr;
    pattern.x = pattern.z = nullptr;
    pattern.stype = -1; // the lower triangle, as Eigen's view of a full matrix
    pattern.itype = CHOLMOD_INT;
    pattern.xtype = CHOLMOD_PATTERN;
    pattern.dtype = CHOLMOD_DOUBLE;
    pattern.sorted = 1;
    pattern.packed = 1;
    m_cholmodFactor = cholmod_analyze(&pattern, &cholmod());
    analysis_flops_ = cholmod().fl;
    m_isInitialized = true;
    m_analysisIsOk = m_cholmodFactor != nullptr;
    m_factorizationIsOk = false;
    m_info = m_analysisIsOk ? Eigen::Success : Eigen::NumericalIssue;
  }

  /// The symbolic analysis and the numeric factorization of `matrix`.
  Cholmod_supernodal_llt& compute(const MatrixType& matrix)
  {
    analyzePattern(matrix);
    factorize(matrix);
    return *this;
  }

  /// Solves \f$A X = B\f$ with the factored matrix, writing into `X`; the
  /// two halves of the columns on two threads from
  /// `two_thread_solve_columns()` columns on. Returns `false` if the solve
  /// failed (or nothing is factored).
  /// \pre `X` has the size of `B`.
  bool solve_in_place(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X)
  {
    CGAL_precondition(X.rows() == B.rows() && X.cols() == B.cols());
    if(m_cholmodFactor == nullptr || !m_factorizationIsOk || Eigen::Index(m_cholmodFactor->n) != B.rows())
      return false;
    const Eigen::Index columns = B.cols();
    const bool contiguous = B.outerStride() == B.rows() && X.outerStride() == X.rows(); // column-major blocks
    const bool blas_threads_allowed = process_wide_settings_.openblas_threads;
    const bool two_halves = contiguous && two_thread_solve_columns_ > 0 &&
                            std::size_t(columns) >= two_thread_solve_columns_ &&
                            (blas_threads_allowed || !internal::Openblas_threads::available());
    const internal::Single_blas_thread_scope single_blas(
      blas_threads_allowed && (two_halves || analysis_flops_ < single_blas_thread_below_flops_));
    if(!contiguous)
    {
      X = solve(B);
      return info() == Eigen::Success;
    }
    if(!two_halves)
      return solve_block(B.data(), X.data(), B.rows(), columns, first_half_);
    const Eigen::Index half = columns / 2;
    std::future<bool> second = internal::start_beside([&]() {
      return solve_block(B.col(half).data(), X.col(half).data(), B.rows(), columns - half, second_half_);
    });
    const bool first_ok = solve_block(B.data(), X.data(), B.rows(), half, first_half_);
    const bool second_ok = second.get();
    return first_ok && second_ok;
  }

private:
  // What one thread's cholmod_solve2 needs besides the factor: a
  // cholmod_common (CHOLMOD writes its status and allocation counts there)
  // and the workspaces kept from one call to the next.
  struct Solve_context
  {
    cholmod_common* common = nullptr;
    cholmod_dense* solve_workspace = nullptr;     // Y of cholmod_solve2, n x (number of columns)
    cholmod_dense* supernode_workspace = nullptr; // E of cholmod_solve2
    void free_workspaces()
    {
      cholmod_free_dense(&solve_workspace, common);
      cholmod_free_dense(&supernode_workspace, common);
    }
  };

  // Solves the n x `columns` column-major block at `b` into the one at `x`.
  bool solve_block(const double* b_data, double* x_data, Eigen::Index n, Eigen::Index columns, Solve_context& context)
  {
    cholmod_dense b = internal::cholmod_view(const_cast<double*>(b_data), n, columns);
    cholmod_dense x = internal::cholmod_view(x_data, n, columns);
    // CHOLMOD reuses a solution of the right size; should it ever allocate
    // its own instead, the result is copied and that block freed.
    cholmod_dense* solution = &x;
    // cholmod_solve2 reallocates a workspace whose shape differs from the one
    // it needs (a narrower last block, say): reshaping it in place when it is
    // large enough saves the fresh pages.
    reshape_workspace(context.solve_workspace, std::size_t(n), std::size_t(columns));
    reshape_workspace(context.supernode_workspace, std::size_t(columns), m_cholmodFactor->maxesize);
    const int ok = cholmod_solve2(CHOLMOD_A, m_cholmodFactor, &b, nullptr, &solution, nullptr,
                                  &context.solve_workspace, &context.supernode_workspace, context.common);
    if(solution != &x)
    {
      if(ok && solution != nullptr)
        std::copy_n(static_cast<const double*>(solution->x), std::size_t(n) * std::size_t(columns), x_data);
      cholmod_free_dense(&solution, context.common);
    }
    return ok && context.common->status == CHOLMOD_OK;
  }

  // A column-major workspace of `rows x cols` on the storage it already has.
  static void reshape_workspace(cholmod_dense* workspace, std::size_t rows, std::size_t cols)
  {
    if(workspace != nullptr && workspace->nzmax >= rows * cols)
    {
      workspace->nrow = rows;
      workspace->ncol = cols;
      workspace->d = rows;
    }
  }

  Process_wide_settings process_wide_settings_;
  bool serial_openmp_loops_ = true;
  double single_blas_thread_below_flops_ = 5e9;
  double analysis_flops_ = 0.;
  std::size_t two_thread_solve_columns_ = 16;
  cholmod_common second_common_;
  Solve_context first_half_{&cholmod()};
  Solve_context second_half_{&second_common_};
};

/// \ingroup PkgGlobalConformalParameterizationForms
/// SuiteSparse CHOLMOD supernodal Cholesky (`Cholmod_supernodal_llt`, AMD
/// ordering); defined when the macro `CGAL_GCP_HAS_CHOLMOD` is (the CMake package
/// does it when CHOLMOD is found).
typedef CGAL::Eigen_solver_traits<Cholmod_supernodal_llt> Cholmod_solver_traits;

/// \ingroup PkgGlobalConformalParameterizationForms
/// The fastest solver available at build time: CHOLMOD when present, else LDLT.
///
/// Any model of `SparseLinearAlgebraWithFactorTraits_d` can replace it. The
/// Laplacian is factored once by `factor(A, D)`; when the traits class has a
/// member `solver()` returning an Eigen sparse solver (every
/// `CGAL::Eigen_solver_traits`, so all the traits of this file), the 2g
/// right-hand sides are then solved together in blocks of 32 columns (CHOLMOD's
/// supernodal solve reads its factor once per block), in place when the solver
/// has `solve_in_place(B, X)` like `Cholmod_supernodal_llt` (which solves the
/// two halves of a block of 16 columns or more on two threads); any other model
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

// Frees the factorization held by a solver traits once the forms are solved:
// traits with release_factorization() (hypre's), traits whose solver() has
// release_factor() (CHOLMOD's); the others keep theirs. The traits' copies
// share it (CGAL's Eigen_solver_traits hold their solver in a shared_ptr).
template <class Traits>
auto release_factorization_of(Traits& traits, int) -> decltype(traits.release_factorization(), void())
{
  traits.release_factorization();
}
template <class Traits>
auto release_factorization_of(Traits& traits, long) -> decltype(traits.solver().release_factor(), void())
{
  traits.solver().release_factor();
}
template <class Traits>
void release_factorization_of(Traits&, ...)
{
}
template <class Traits>
void release_factorization(Traits& traits)
{
  release_factorization_of(traits, 0);
}

// True when `solver.solver()` is an Eigen sparse solver, whose solve() takes a
// matrix of right-hand sides.
template <class SolverTraits, class = void>
struct Has_eigen_solver : std::false_type {};
template <class SolverTraits>
struct Has_eigen_solver<SolverTraits, std::void_t<decltype(std::declval<SolverTraits&>().solver().solve(
                                          std::declval<const Eigen::MatrixXd&>()))> > : std::true_type {};

// True when `solver.solver()` is an Eigen sparse solver whose symbolic
// analysis can run apart from its numeric factorization (analyzePattern(),
// then factorize(), on the matrix given to `factor()`).
template <class SolverTraits, class = void>
struct Has_pattern_analysis : std::false_type {};
template <class SolverTraits>
struct Has_pattern_analysis<SolverTraits, std::void_t<
    decltype(std::declval<SolverTraits&>().solver().analyzePattern(std::declval<typename SolverTraits::Matrix&>().eigen_object())),
    decltype(std::declval<SolverTraits&>().solver().factorize(std::declval<typename SolverTraits::Matrix&>().eigen_object())),
    decltype(std::declval<SolverTraits&>().solver().info())> > : std::true_type {};

// True when `solver.solver()` also analyses the pattern of a lower triangle
// given alone (`Cholmod_supernodal_llt::analyze_lower_pattern()`).
template <class SolverTraits, class = void>
struct Has_lower_pattern_analysis : std::false_type {};
template <class SolverTraits>
struct Has_lower_pattern_analysis<SolverTraits, std::void_t<
    decltype(std::declval<SolverTraits&>().solver().analyze_lower_pattern(
      Eigen::Index(), std::declval<const int*>(), std::declval<const int*>()))> >
  : Has_pattern_analysis<SolverTraits> {};

// True when the solver traits assemble the pinned Laplacian themselves from
// the edges and their weights (`Hypre_amg_solver_traits`, each MPI rank its
// own rows): the pipeline then builds no matrix.
template <class SolverTraits, class = void>
struct Has_pinned_laplacian_assembly : std::false_type {};
template <class SolverTraits>
struct Has_pinned_laplacian_assembly<SolverTraits, std::void_t<decltype(std::declval<SolverTraits&>().factor_pinned_laplacian(
    std::size_t(), std::declval<const std::vector<std::array<int, 2> >&>(), std::declval<const std::vector<double>&>(),
    int(), std::declval<typename SolverTraits::NT&>()))> > : std::true_type {};

// True when `solver.solver()` solves in place (`Cholmod_supernodal_llt`).
template <class SolverTraits, class = void>
struct Has_in_place_solve : std::false_type {};
template <class SolverTraits>
struct Has_in_place_solve<SolverTraits, std::void_t<decltype(std::declval<SolverTraits&>().solver().solve_in_place(
                                            std::declval<const Eigen::MatrixXd&>(), std::declval<Eigen::Ref<Eigen::MatrixXd> >()))> >
  : std::true_type {};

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
  if constexpr(Has_in_place_solve<SolverTraits>::value)
  {
    (void)denominator; // always 1 for Eigen
    return solver.solver().solve_in_place(B, X);
  }
  else if constexpr(Has_eigen_solver<SolverTraits>::value)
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
