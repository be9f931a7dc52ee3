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
#include <array>
#include <memory>
#include <utility>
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
/// The multigrid settings of a `Hypre_amg_solver_traits` that matter on
/// surface Laplacians. The rest is fixed: HMIS coarsening, extended+i
/// interpolation, one forward Gauss-Seidel sweep before each coarse
/// correction and one backward sweep after it (hybrid between ranks, in the
/// rows' order), so that the V-cycle is symmetric, as conjugate gradients
/// need, and Gaussian elimination on the coarsest level. The defaults were
/// chosen by measuring tori and the double torus of 1M to 10M faces
/// (benchmark/RESULTS.md, "The AMG settings"): against hypre's settings for
/// three-dimensional problems (strength 0.5, symmetric sweeps both ways),
/// the solves take 1.6 to 2.0 times less time, and their iterations no
/// longer grow with the mesh.
struct Hypre_amg_settings
{
  /// The strength threshold of the coarsening (hypre's `StrongThreshold`,
  /// in (0, 1)): a connection is strong when its weight is at least this
  /// fraction of the row's largest. 0.25, the value for two-dimensional
  /// problems, which a surface Laplacian is; with symmetric sweeps, 0.5 took
  /// 40% more iterations on a double torus of 1.6M faces (56 against 40).
  double strong_threshold = 0.25;
  /// The most entries of a row of the interpolation (hypre's `PMaxElmts`,
  /// 0: no limit); more entries cost memory and setup time for few
  /// iterations saved.
  int interpolation_max_elements = 4;
};

/// \ingroup PkgGlobalConformalParameterizationForms
///
/// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG
/// (HMIS coarsening, extended+i interpolation, Gauss-Seidel smoothing: see
/// `Hypre_amg_settings`), a model of `SparseLinearAlgebraWithFactorTraits_d`.
/// `factor()` renumbers the rows breadth-first (neighbours in the mesh stay
/// near in memory whatever the mesh's own numbering), builds hypre's copy of
/// the matrix and the multigrid hierarchy once; every `linear_solver()` call
/// then reuses it, so the 2g right-hand sides of `Holomorphic_one_forms`
/// share one setup. Each solve stops when the residual falls below
/// `relative_tolerance()` times the right-hand side's norm; a solve that
/// does not within `max_iterations()` fails (`linear_solver()` returns
/// false), so no unconverged potential reaches a result.
///
/// The default tolerance, 1e-12, gives period matrices equal to CHOLMOD's to
/// about 1e-10 on the data meshes (tested to 1e-8). The hypre objects run on
/// the calling thread, on `MPI_COMM_SELF` by default: MPI must be running (see
/// `Mpi_environment`), else `factor()` returns false. Copies of a traits
/// object share its hypre objects and its statistics, so the object given to
/// `Holomorphic_one_forms` reports, after the construction, what the copy
/// inside did (`statistics()`).
///
/// On a communicator of several ranks (a program started with `mpirun -np N`
/// and a traits object on `MPI_COMM_WORLD`), rank 0 runs the whole pipeline
/// and calls `factor()` and `linear_solver()` as on one rank, while every
/// other rank calls `serve()`, which takes part in each setup and solve that
/// rank 0 starts until rank 0 calls `stop_serving()`. The rows are split by
/// a graph partition of the matrix (the breadth-first order, from a
/// pseudo-peripheral row, cut into N strips of consecutive levels, so that
/// each rank's rows are a band of the mesh with short borders). Through
/// `factor_pinned_laplacian()`, which `Holomorphic_one_forms` calls, rank 0
/// sends each rank the edges and weights that touch its rows and each rank
/// assembles its own rows; through `factor()`, rank 0 sends each rank its
/// rows of the assembled matrix. hypre's matrix, its multigrid hierarchy and
/// its vectors are distributed, and rank 0 gathers the solutions.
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
    : Hypre_amg_solver_traits(MPI_COMM_SELF, relative_tolerance, max_iterations)
  {
  }

  /// A solver distributed over the ranks of `communicator` (see above); on
  /// `MPI_COMM_SELF`, the solver above.
  /// \param communicator the ranks that share the solves (used as given, not duplicated).
  /// \param relative_tolerance the residual over the right-hand side at which a solve stops (> 0).
  /// \param max_iterations the iterations after which a solve fails.
  explicit Hypre_amg_solver_traits(MPI_Comm communicator, double relative_tolerance = 1e-12, int max_iterations = 1000)
    : state_(std::make_shared<State>()), tolerance_(relative_tolerance), max_iterations_(max_iterations)
  {
    state_->communicator = communicator;
  }

  /// The relative residual tolerance.
  double relative_tolerance() const { return tolerance_; }
  /// The multigrid settings of the next `factor()` (or `serve()`).
  const Hypre_amg_settings& settings() const { return settings_; }
  /// Sets the multigrid settings of the next `factor()`; on several ranks,
  /// give every rank's object the same settings.
  void set_settings(const Hypre_amg_settings& settings) { settings_ = settings; }
  /// The iteration budget of one solve.
  int max_iterations() const { return max_iterations_; }
  /// The ranks of the communicator the solves are distributed over (1 if MPI does not run).
  int number_of_ranks() const
  {
    int ranks = 1;
    if(Mpi_environment::is_running())
      MPI_Comm_size(state_->communicator, &ranks);
    return ranks;
  }
  /// What the solves since the last `factor()` did.
  const Hypre_amg_statistics& statistics() const { return state_->statistics; }

  /// Copies `A` (symmetric positive definite) into hypre and sets up the
  /// multigrid hierarchy; on several ranks, rank 0 calls it and the others
  /// take part from `serve()`. `D` is set to 1.
  /// \param A the matrix.
  /// \param D the denominator of the solutions.
  /// \return false if MPI does not run, the tolerance is not positive, the
  ///         strength threshold is not in (0, 1) or the interpolation bound
  ///         is negative, this is not rank 0 of the communicator, or hypre
  ///         fails (on any rank).
  bool factor(const Matrix& A, NT& D)
  {
    D = 1.;
    State& s = *state_;
    s.statistics = Hypre_amg_statistics();
    if(!Mpi_environment::is_running() || !s.find_rank() || s.rank != 0)
      return false;
    const Eigen::SparseMatrix<double>& m = A.eigen_object();
    if(!(m.rows() > 0 && m.rows() == m.cols() && valid_parameters()))
      return false;
    if(s.ranks > 1 && !s.command(Command::factor))
      return false;
    // Eigen's column-major storage of a symmetric matrix is its row storage.
    const HYPRE_Int n = HYPRE_Int(m.rows());
    s.order_rows(std::size_t(n), m.outerIndexPtr(), m.innerIndexPtr());
    std::vector<HYPRE_Int> row_sizes(static_cast<std::size_t>(n));
    std::vector<HYPRE_Int> columns;
    std::vector<double> values;
    columns.reserve(std::size_t(m.nonZeros()));
    values.reserve(std::size_t(m.nonZeros()));
    for(HYPRE_Int i = 0; i < n; ++i)
    {
      const HYPRE_Int old_row = s.old_index[std::size_t(i)];
      const auto begin = m.outerIndexPtr()[old_row], end = m.outerIndexPtr()[old_row + 1];
      row_sizes[std::size_t(i)] = HYPRE_Int(end - begin);
      for(auto k = begin; k < end; ++k)
      {
        columns.push_back(s.new_index[std::size_t(m.innerIndexPtr()[k])]);
        values.push_back(m.valuePtr()[k]);
      }
    }
    return s.set_up(n, row_sizes, columns, values, tolerance_, max_iterations_, settings_);
  }

  /// Sets up the solver for the Laplacian of a graph with one vertex taken
  /// out, \f$\sum_e w_e (\delta_a - \delta_b)(\delta_a - \delta_b)^T\f$
  /// over its edges \f$e = (a, b)\f$ without the row and column of
  /// `pinned`, the rows of the other vertices in increasing order (the
  /// matrix `Holomorphic_one_forms` would give `factor()`, which calls this
  /// instead). Each rank assembles its own rows: rank 0 orders the rows and
  /// sends each rank the edges and weights that touch its rows, no assembled
  /// matrix. On several ranks, rank 0 calls it and the others take part from
  /// `serve()`. `D` is set to 1.
  /// \param number_of_vertices the vertices of the graph (rows: one fewer).
  /// \param edges the ends of each edge, vertex indices below `number_of_vertices`.
  /// \param weights the weight of each edge (any sign; the matrix must be positive definite).
  /// \param pinned the vertex whose row and column are taken out.
  /// \param D the denominator of the solutions.
  /// \return false as `factor()`, and if the sizes or indices do not match.
  bool factor_pinned_laplacian(std::size_t number_of_vertices, const std::vector<std::array<int, 2> >& edges,
                               const std::vector<double>& weights, int pinned, NT& D)
  {
    D = 1.;
    State& s = *state_;
    s.statistics = Hypre_amg_statistics();
    if(!Mpi_environment::is_running() || !s.find_rank() || s.rank != 0)
      return false;
    const long long vertices = (long long)(number_of_vertices);
    auto inside = [vertices](int v) { return v >= 0 && (long long)(v) < vertices; };
    if(!(number_of_vertices >= 2 && edges.size() == weights.size() && inside(pinned) && valid_parameters()) ||
       !std::all_of(edges.begin(), edges.end(), [&](const std::array<int, 2>& e) { return inside(e[0]) && inside(e[1]); }))
      return false;
    if(s.ranks > 1 && !s.command(Command::factor_pinned_laplacian))
      return false;
    const HYPRE_Int n = HYPRE_Int(number_of_vertices - 1);
    auto row = [pinned](int v) { return v == pinned ? -1 : (v < pinned ? v : v - 1); };
    {
      // The graph of the rows, for their order.
      std::vector<int> starts(std::size_t(n) + 1, 0), neighbours;
      for(const std::array<int, 2>& e : edges)
        if(row(e[0]) >= 0 && row(e[1]) >= 0 && e[0] != e[1])
        {
          ++starts[std::size_t(row(e[0])) + 1];
          ++starts[std::size_t(row(e[1])) + 1];
        }
      for(std::size_t i = 0; i < std::size_t(n); ++i)
        starts[i + 1] += starts[i];
      neighbours.resize(std::size_t(starts.back()));
      std::vector<int> next(starts.begin(), starts.end() - 1);
      for(const std::array<int, 2>& e : edges)
        if(row(e[0]) >= 0 && row(e[1]) >= 0 && e[0] != e[1])
        {
          neighbours[std::size_t(next[std::size_t(row(e[0]))]++)] = row(e[1]);
          neighbours[std::size_t(next[std::size_t(row(e[1]))]++)] = row(e[0]);
        }
      s.order_rows(std::size_t(n), starts.data(), neighbours.data());
    }
    // Each rank's edges, rank by rank: the new rows of both ends (-1 for the
    // pinned vertex), sent to the owner of each end.
    auto owner = [&s](HYPRE_Int r) {
      return int(std::upper_bound(s.offsets.begin(), s.offsets.end(), int(r)) - s.offsets.begin()) - 1;
    };
    std::vector<int> edge_counts(std::size_t(s.ranks), 0);
    auto for_each_copy = [&](auto&& take) {
      for(std::size_t e = 0; e < edges.size(); ++e)
      {
        const int a = row(edges[e][0]), b = row(edges[e][1]);
        const HYPRE_Int ra = a < 0 ? -1 : s.new_index[std::size_t(a)], rb = b < 0 ? -1 : s.new_index[std::size_t(b)];
        const int oa = ra < 0 ? -1 : owner(ra), ob = rb < 0 ? -1 : owner(rb);
        if(oa >= 0)
          take(oa, ra, rb, weights[e]);
        if(ob >= 0 && ob != oa)
          take(ob, ra, rb, weights[e]);
      }
    };
    for_each_copy([&](int r, HYPRE_Int, HYPRE_Int, double) { ++edge_counts[std::size_t(r)]; });
    std::vector<int> edge_offsets(std::size_t(s.ranks), 0);
    for(int r = 1; r < s.ranks; ++r)
      edge_offsets[std::size_t(r)] = edge_offsets[std::size_t(r - 1)] + edge_counts[std::size_t(r - 1)];
    std::vector<HYPRE_Int> ends(2 * std::size_t(edge_offsets.back() + edge_counts.back()));
    std::vector<double> edge_weights(ends.size() / 2);
    {
      std::vector<int> at(edge_offsets);
      for_each_copy([&](int r, HYPRE_Int ra, HYPRE_Int rb, double w) {
        const std::size_t k = std::size_t(at[std::size_t(r)]++);
        ends[2 * k] = ra;
        ends[2 * k + 1] = rb;
        edge_weights[k] = w;
      });
    }
    return s.set_up_from_edges(n, ends, edge_weights, edge_counts, tolerance_, max_iterations_, settings_);
  }

  /// Solves `A X = B` with the matrix of the last `factor()` (on rank 0).
  /// \param B the right-hand side.
  /// \param X the solution (resized).
  /// \return false without a successful `factor()` (or after `release_factorization()`), or if the solve did not converge.
  bool linear_solver(const Vector& B, Vector& X)
  {
    State& s = *state_;
    if(!s.statistics.set_up || !s.has_krylov || HYPRE_Int(B.size()) != s.size || s.rank != 0)
      return false;
    if(s.ranks > 1 && !s.command(Command::solve))
      return false;
    std::vector<double> b(static_cast<std::size_t>(s.size)), x(static_cast<std::size_t>(s.size));
    for(HYPRE_Int i = 0; i < s.size; ++i)
      b[std::size_t(i)] = B.eigen_object()[s.old_index[std::size_t(i)]];
    HYPRE_Int iterations = 0;
    double residual = 0.;
    const bool solved = s.solve(b.data(), x.data(), iterations, residual);
    X.resize(B.size());
    for(HYPRE_Int i = 0; i < s.size; ++i)
      X.eigen_object()[s.old_index[std::size_t(i)]] = x[std::size_t(i)];
    Hypre_amg_statistics& stats = s.statistics;
    ++stats.solves;
    stats.max_iterations = std::max(stats.max_iterations, int(iterations));
    stats.total_iterations += iterations;
    stats.max_relative_residual = std::max(stats.max_relative_residual, residual);
    const bool converged = solved && residual <= tolerance_;
    stats.converged = stats.converged && converged;
    return converged;
  }

  /// On a rank other than 0: takes part in every setup and solve rank 0
  /// starts, until it calls `stop_serving()`.
  /// \return false if MPI does not run, this is rank 0, or a setup failed here.
  bool serve()
  {
    State& s = *state_;
    if(!Mpi_environment::is_running() || !s.find_rank() || s.rank == 0)
      return false;
    bool ok = true;
    for(;;)
    {
      int command = int(Command::stop);
      if(MPI_Bcast(&command, 1, MPI_INT, 0, s.communicator) != MPI_SUCCESS || command == int(Command::stop))
        break;
      if(command == int(Command::release))
        s.release();
      else if(command == int(Command::factor))
      {
        std::vector<HYPRE_Int> row_sizes, columns;
        std::vector<double> values;
        ok = s.set_up(0, row_sizes, columns, values, tolerance_, max_iterations_, settings_) && ok;
      }
      else if(command == int(Command::factor_pinned_laplacian))
      {
        std::vector<HYPRE_Int> ends;
        std::vector<double> weights;
        std::vector<int> counts;
        ok = s.set_up_from_edges(0, ends, weights, counts, tolerance_, max_iterations_, settings_) && ok;
      }
      else
      {
        HYPRE_Int iterations = 0;
        double residual = 0.;
        s.solve(nullptr, nullptr, iterations, residual);
      }
    }
    s.release();
    return ok;
  }

  /// Frees hypre's matrix, hierarchy and vectors, on every rank (its
  /// `statistics()` stay): `Holomorphic_one_forms` calls it once its forms
  /// are solved. On several ranks, call it on rank 0.
  void release_factorization()
  {
    State& s = *state_;
    if(!Mpi_environment::is_running() || !s.find_rank() || s.rank != 0)
      return;
    if(s.ranks > 1)
      s.command(Command::release);
    s.release();
  }

  /// On rank 0: ends `serve()` on the other ranks (nothing on one rank).
  /// Call it before MPI is finalized, once the solves are done.
  void stop_serving()
  {
    State& s = *state_;
    if(Mpi_environment::is_running() && s.find_rank() && s.rank == 0 && s.ranks > 1)
      s.command(Command::stop);
  }

private:
  enum class Command : int { stop = 0, factor = 1, solve = 2, release = 3, factor_pinned_laplacian = 4 };

  bool valid_parameters() const
  {
    return tolerance_ > 0. && max_iterations_ >= 1 && settings_.strong_threshold > 0. &&
           settings_.strong_threshold < 1. && settings_.interpolation_max_elements >= 0;
  }

  // The hypre objects, shared by the copies of a traits object, and the
  // split of the rows over the ranks. Rows are renumbered (`new_index`) so
  // that each rank owns a contiguous range, as hypre's IJ interface wants.
  struct State
  {
    MPI_Comm communicator = MPI_COMM_SELF;
    int rank = 0, ranks = 1;
    HYPRE_IJMatrix matrix = nullptr;
    HYPRE_ParCSRMatrix parcsr = nullptr;
    HYPRE_IJVector b = nullptr, x = nullptr;
    HYPRE_ParVector parcsr_b = nullptr, parcsr_x = nullptr;
    HYPRE_Solver multigrid = nullptr, krylov = nullptr;
    bool has_matrix = false, has_b = false, has_x = false, has_multigrid = false, has_krylov = false;
    HYPRE_Int size = 0;                 // rows in all
    HYPRE_Int first = 0, last = -1;     // this rank's rows (new numbering)
    std::vector<HYPRE_Int> new_index, old_index; // rank 0: the renumbering and its inverse
    std::vector<int> counts, offsets;   // rank 0: rows per rank and where they start
    std::vector<HYPRE_Int> local_rows;  // first .. last, for each solve
    std::vector<double> zeros;          // the initial guess of each solve
    Hypre_amg_statistics statistics;

    bool find_rank()
    {
      return MPI_Comm_rank(communicator, &rank) == MPI_SUCCESS && MPI_Comm_size(communicator, &ranks) == MPI_SUCCESS;
    }

    bool command(Command c)
    {
      int code = int(c);
      return MPI_Bcast(&code, 1, MPI_INT, 0, communicator) == MPI_SUCCESS;
    }

    // The renumbering: a breadth-first order of the matrix graph from a
    // pseudo-peripheral row (the last one reached from row 0), component by
    // component, cut into `ranks` strips. On one rank too: it keeps rows that
    // are neighbours in the mesh near in memory, which hypre's setup and
    // V-cycles need (on a mesh numbered out of order they took 2.1 and 1.4
    // times as long without it; benchmark/RESULTS.md, "The AMG settings").
    void order_rows(std::size_t n, const int* starts, const int* neighbours)
    {
      old_index.resize(n);
      std::vector<char> seen(n, 0);
      auto breadth_first = [&](HYPRE_Int root, std::size_t at) {
        std::size_t head = at;
        old_index[at++] = root;
        seen[std::size_t(root)] = 1;
        for(; head < at; ++head)
        {
          const HYPRE_Int row = old_index[head];
          for(int k = starts[row]; k < starts[row + 1]; ++k)
          {
            const HYPRE_Int j = HYPRE_Int(neighbours[k]);
            if(!seen[std::size_t(j)])
            {
              seen[std::size_t(j)] = 1;
              old_index[at++] = j;
            }
          }
        }
        return at;
      };
      std::size_t placed = 0;
      for(std::size_t start = 0; start < n; ++start)
      {
        if(seen[start])
          continue;
        const std::size_t component = placed;
        const std::size_t end = breadth_first(HYPRE_Int(start), placed);
        const HYPRE_Int far = old_index[end - 1];
        for(std::size_t i = component; i < end; ++i)
          seen[std::size_t(old_index[i])] = 0;
        placed = breadth_first(far, component);
      }
      new_index.resize(n);
      for(std::size_t i = 0; i < n; ++i)
        new_index[std::size_t(old_index[i])] = HYPRE_Int(i);
      counts.assign(std::size_t(ranks), 0);
      offsets.assign(std::size_t(ranks), 0);
      for(int r = 0; r < ranks; ++r)
      {
        offsets[std::size_t(r)] = int(n * std::size_t(r) / std::size_t(ranks));
        counts[std::size_t(r)] = int(n * std::size_t(r + 1) / std::size_t(ranks)) - offsets[std::size_t(r)];
      }
    }

    // Collective: rank 0 gives the rows (renumbered) of the whole matrix,
    // the others empty arrays, or, with `rows_are_local`, each rank its own
    // rows after share_ranges(); each rank builds its part of hypre's matrix,
    // vectors and solver. True only if every rank succeeded.
    bool set_up(HYPRE_Int n, std::vector<HYPRE_Int>& row_sizes, std::vector<HYPRE_Int>& columns,
                std::vector<double>& values, double tolerance, int max_iterations, const Hypre_amg_settings& settings,
                bool rows_are_local = false)
    {
      release();
      statistics = Hypre_amg_statistics();
      bool ok = true;
      if(ranks > 1 && !rows_are_local)
        ok = scatter_rows(n, row_sizes, columns, values);
      if(ok)
      {
        size = n;
        first = ranks > 1 ? first : 0;
        last = ranks > 1 ? last : n - 1;
      }
      const HYPRE_Int local = last - first + 1;
      local_rows.resize(std::size_t(std::max<HYPRE_Int>(local, 0)));
      for(HYPRE_Int i = 0; i < local; ++i)
        local_rows[std::size_t(i)] = first + i;
      zeros.assign(local_rows.size(), 0.);
      ok = ok && local > 0 && HYPRE_IJMatrixCreate(communicator, first, last, first, last, &matrix) == 0;
      has_matrix = ok;
      ok = ok && HYPRE_IJMatrixSetObjectType(matrix, HYPRE_PARCSR) == 0 &&
           HYPRE_IJMatrixSetRowSizes(matrix, row_sizes.data()) == 0 && HYPRE_IJMatrixInitialize(matrix) == 0 &&
           HYPRE_IJMatrixSetValues(matrix, local, row_sizes.data(), local_rows.data(), columns.data(), values.data()) == 0 &&
           HYPRE_IJMatrixAssemble(matrix) == 0 && HYPRE_IJMatrixGetObject(matrix, reinterpret_cast<void**>(&parcsr)) == 0;
      // hypre holds its copy: the rows' memory goes before the hierarchy's.
      std::vector<HYPRE_Int>().swap(row_sizes);
      std::vector<HYPRE_Int>().swap(columns);
      std::vector<double>().swap(values);
      ok = ok && create_vectors();
      if(ok)
      {
        HYPRE_BoomerAMGCreate(&multigrid);
        has_multigrid = true;
        HYPRE_BoomerAMGSetCoarsenType(multigrid, 10);    // HMIS
        HYPRE_BoomerAMGSetInterpType(multigrid, 6);      // extended+i
        HYPRE_BoomerAMGSetPMaxElmts(multigrid, settings.interpolation_max_elements);
        HYPRE_BoomerAMGSetStrongThreshold(multigrid, settings.strong_threshold);
        // Forward Gauss-Seidel down, backward up: a symmetric cycle, as CG
        // needs, with half the sweeps of symmetric Gauss-Seidel both ways.
        // The rows' own order: C/F ordering cost 30-40% more per iteration.
        HYPRE_BoomerAMGSetCycleRelaxType(multigrid, 3, 1);
        HYPRE_BoomerAMGSetCycleRelaxType(multigrid, 4, 2);
        HYPRE_BoomerAMGSetCycleRelaxType(multigrid, 9, 3); // Gaussian elimination on the coarsest level
        HYPRE_BoomerAMGSetRelaxOrder(multigrid, 0);
        HYPRE_BoomerAMGSetNumSweeps(multigrid, 1);
        HYPRE_BoomerAMGSetMaxIter(multigrid, 1);         // one V-cycle per preconditioning
        HYPRE_BoomerAMGSetTol(multigrid, 0.);
        HYPRE_BoomerAMGSetPrintLevel(multigrid, 0);
        HYPRE_ParCSRPCGCreate(communicator, &krylov);
        has_krylov = true;
        HYPRE_PCGSetTol(krylov, tolerance);
        HYPRE_PCGSetMaxIter(krylov, max_iterations);
        HYPRE_PCGSetTwoNorm(krylov, 1);
        HYPRE_PCGSetPrintLevel(krylov, 0);
        HYPRE_PCGSetLogging(krylov, 1);
        HYPRE_PCGSetPrecond(krylov, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                            reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), multigrid);
      }
      // The setup is collective: every rank that got this far calls it.
      int here = ok ? 1 : 0, everywhere = 0;
      if(ranks > 1)
      {
        MPI_Allreduce(&here, &everywhere, 1, MPI_INT, MPI_MIN, communicator);
        ok = everywhere == 1;
      }
      ok = ok && HYPRE_ParCSRPCGSetup(krylov, parcsr, parcsr_b, parcsr_x) == 0;
      if(ranks > 1)
      {
        here = ok ? 1 : 0;
        MPI_Allreduce(&here, &everywhere, 1, MPI_INT, MPI_MIN, communicator);
        ok = everywhere == 1;
      }
      if(!ok)
      {
        HYPRE_ClearAllErrors();
        release();
        return false;
      }
      statistics.set_up = true;
      return true;
    }

    // Collective: rank 0 tells every rank the number of rows, `n`, and the
    // range of its own (first .. last).
    bool share_ranges(HYPRE_Int& n)
    {
      long long rows = n;
      bool ok = MPI_Bcast(&rows, 1, MPI_LONG_LONG, 0, communicator) == MPI_SUCCESS;
      n = HYPRE_Int(rows);
      int range[2] = {0, 0};
      std::vector<int> ranges;
      if(rank == 0)
        for(int r = 0; r < ranks; ++r)
        {
          ranges.push_back(offsets[std::size_t(r)]);
          ranges.push_back(offsets[std::size_t(r)] + counts[std::size_t(r)] - 1);
        }
      ok = ok && MPI_Scatter(ranges.data(), 2, MPI_INT, range, 2, MPI_INT, 0, communicator) == MPI_SUCCESS;
      first = range[0];
      last = range[1];
      return ok;
    }

    // Collective: rank 0 sends each rank its `counts[r]` items of `items`
    // (`width` values each, rank by rank); every rank gets its own in `items`.
    template <class T>
    bool scatter_items(std::vector<T>& items, const std::vector<int>& item_counts, int width, MPI_Datatype type)
    {
      int mine = 0;
      std::vector<int> sizes, starts;
      if(rank == 0)
        for(int r = 0; r < ranks; ++r)
        {
          starts.push_back(r == 0 ? 0 : starts.back() + sizes.back());
          sizes.push_back(width * item_counts[std::size_t(r)]);
        }
      bool ok = MPI_Scatter(sizes.data(), 1, MPI_INT, &mine, 1, MPI_INT, 0, communicator) == MPI_SUCCESS;
      std::vector<T> my_items(static_cast<std::size_t>(mine));
      ok = ok && MPI_Scatterv(items.data(), sizes.data(), starts.data(), type, my_items.data(), mine, type, 0,
                              communicator) == MPI_SUCCESS;
      items.swap(my_items);
      return ok;
    }

    // Rank 0 sends each rank its rows; every rank learns its range and gets its rows.
    bool scatter_rows(HYPRE_Int& n, std::vector<HYPRE_Int>& row_sizes, std::vector<HYPRE_Int>& columns,
                      std::vector<double>& values)
    {
      const MPI_Datatype index_type = sizeof(HYPRE_Int) == 8 ? MPI_LONG_LONG : MPI_INT;
      bool ok = share_ranges(n);
      std::vector<int> entry_counts;
      if(rank == 0)
        for(int r = 0; r < ranks; ++r)
        {
          entry_counts.push_back(0);
          for(int i = offsets[std::size_t(r)]; i < offsets[std::size_t(r)] + counts[std::size_t(r)]; ++i)
            entry_counts.back() += int(row_sizes[std::size_t(i)]);
        }
      return ok && scatter_items(row_sizes, counts, 1, index_type) &&
             scatter_items(columns, entry_counts, 1, index_type) && scatter_items(values, entry_counts, 1, MPI_DOUBLE);
    }

    // Collective: rank 0 gives the edges of every rank, rank by rank
    // (`edge_counts`; the rows of both ends, -1 for the pinned vertex, in
    // `ends`), the others empty arrays; each rank assembles its own rows
    // from its edges, then set_up().
    bool set_up_from_edges(HYPRE_Int n, std::vector<HYPRE_Int>& ends, std::vector<double>& weights,
                           const std::vector<int>& edge_counts, double tolerance, int max_iterations,
                           const Hypre_amg_settings& settings)
    {
      const MPI_Datatype index_type = sizeof(HYPRE_Int) == 8 ? MPI_LONG_LONG : MPI_INT;
      bool ok = true;
      if(ranks > 1)
        ok = share_ranges(n) && scatter_items(ends, edge_counts, 2, index_type) &&
             scatter_items(weights, edge_counts, 1, MPI_DOUBLE);
      else
      {
        first = 0;
        last = n - 1;
      }
      // This rank's rows: the diagonal first, then the other columns in
      // increasing order, two edges joining the same rows summed.
      const std::size_t local = std::size_t(std::max<HYPRE_Int>(last - first + 1, 0));
      auto is_local = [this](HYPRE_Int r) { return r >= first && r <= last; };
      std::vector<HYPRE_Int> row_sizes(local, 1), starts(local + 1, 0);
      for(std::size_t k = 0; k < weights.size(); ++k)
        for(int side = 0; side < 2; ++side)
          if(is_local(ends[2 * k + side]) && ends[2 * k + 1 - side] >= 0)
            ++starts[std::size_t(ends[2 * k + side] - first) + 1];
      for(std::size_t i = 0; i < local; ++i)
        starts[i + 1] += starts[i] + 1;
      std::vector<HYPRE_Int> columns(std::size_t(starts.back()));
      std::vector<double> values(columns.size(), 0.);
      std::vector<HYPRE_Int> next(local);
      for(std::size_t i = 0; i < local; ++i)
      {
        columns[std::size_t(starts[i])] = first + HYPRE_Int(i);
        next[i] = starts[i] + 1;
      }
      for(std::size_t k = 0; k < weights.size(); ++k)
        for(int side = 0; side < 2; ++side)
        {
          const HYPRE_Int r = ends[2 * k + side], c = ends[2 * k + 1 - side];
          if(!is_local(r))
            continue;
          const std::size_t i = std::size_t(r - first);
          values[std::size_t(starts[i])] += weights[k];
          if(c >= 0)
          {
            columns[std::size_t(next[i])] = c;
            values[std::size_t(next[i]++)] = -weights[k];
          }
        }
      std::vector<HYPRE_Int>().swap(ends); // the edges are summed: their memory goes before hypre's copy
      std::vector<double>().swap(weights);
      // Each row's other columns sorted and merged in place: the merged
      // entries are written at or before the ones still to be read.
      std::size_t written = 0;
      std::vector<std::pair<HYPRE_Int, double> > entries;
      for(std::size_t i = 0; i < local; ++i)
      {
        columns[written] = columns[std::size_t(starts[i])];
        values[written++] = values[std::size_t(starts[i])];
        entries.clear();
        for(HYPRE_Int k = starts[i] + 1; k < starts[i + 1]; ++k)
          entries.emplace_back(columns[std::size_t(k)], values[std::size_t(k)]);
        std::sort(entries.begin(), entries.end(),
                  [](const std::pair<HYPRE_Int, double>& a, const std::pair<HYPRE_Int, double>& b) { return a.first < b.first; });
        for(std::size_t k = 0; k < entries.size(); ++k)
        {
          if(k > 0 && entries[k].first == entries[k - 1].first)
            values[written - 1] += entries[k].second;
          else
          {
            columns[written] = entries[k].first;
            values[written++] = entries[k].second;
            ++row_sizes[i];
          }
        }
      }
      columns.resize(written);
      values.resize(written);
      std::vector<HYPRE_Int>().swap(starts);
      std::vector<HYPRE_Int>().swap(next);
      return set_up(n, row_sizes, columns, values, tolerance, max_iterations, settings, true) && ok;
    }

    // Collective: rank 0 gives the whole right-hand side b (new numbering)
    // and receives the solution x; the other ranks pass null.
    bool solve(const double* b_all, double* x_all, HYPRE_Int& iterations, double& residual)
    {
      const HYPRE_Int local = HYPRE_Int(local_rows.size());
      std::vector<double> my_b(local_rows.size()), my_x(local_rows.size());
      bool ok = true;
      if(ranks > 1)
        ok = MPI_Scatterv(b_all, counts.data(), offsets.data(), MPI_DOUBLE, my_b.data(), int(local), MPI_DOUBLE, 0,
                          communicator) == MPI_SUCCESS && ok;
      else if(b_all)
        std::copy(b_all, b_all + local, my_b.begin());
      ok = ok && HYPRE_IJVectorSetValues(b, local, local_rows.data(), my_b.data()) == 0 &&
           HYPRE_IJVectorSetValues(x, local, local_rows.data(), zeros.data()) == 0;
      if(!has_krylov)
        return false; // no setup: rank 0 does not solve then, so no rank does
      const HYPRE_Int failed = HYPRE_ParCSRPCGSolve(krylov, parcsr, parcsr_b, parcsr_x);
      HYPRE_PCGGetNumIterations(krylov, &iterations);
      HYPRE_PCGGetFinalRelativeResidualNorm(krylov, &residual);
      HYPRE_ClearAllErrors(); // a convergence failure is reported by the caller, not left for the next call
      ok = ok && failed == 0 && HYPRE_IJVectorGetValues(x, local, local_rows.data(), my_x.data()) == 0;
      if(ranks > 1)
        ok = MPI_Gatherv(my_x.data(), int(local), MPI_DOUBLE, x_all, counts.data(), offsets.data(), MPI_DOUBLE, 0,
                         communicator) == MPI_SUCCESS && ok;
      else if(x_all)
        std::copy(my_x.begin(), my_x.end(), x_all);
      return ok;
    }

    bool create_vectors()
    {
      has_b = HYPRE_IJVectorCreate(communicator, first, last, &b) == 0;
      has_x = HYPRE_IJVectorCreate(communicator, first, last, &x) == 0;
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
    }

    ~State() { release(); }
  };

  std::shared_ptr<State> state_;
  double tolerance_;
  int max_iterations_;
  Hypre_amg_settings settings_;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_HYPRE_AMG_SOLVER_TRAITS_H
