// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// gcp_benchmark: times the whole pipeline of Holomorphic_one_forms (validation,
// topology, assembly, factorization, back-solves, periods) and the integration
// of one holomorphic form, on tori and on Loop-subdivided higher-genus meshes,
// against
//  - a floor: the fastest factorization we know of the same pinned cotangent
//    Laplacian (CHOLMOD supernodal when available) plus the 2g back-solves;
//  - CGAL's Discrete_conformal_map_parameterizer_3 and LSCM_parameterizer_3 on
//    a (slightly lifted) disk with the same number of faces.
// Every case runs in a forked child, so that its peak resident set size is its
// own. Prints a Markdown table (and writes it to --output FILE).
//
// With --laplacian-accuracy it instead measures the period matrices of the
// cotangent and the intrinsic Delaunay Laplacians against a reference on the
// same polyhedral surface refined (see laplacian_accuracy()).
//
// Usage: gcp_benchmark [--laplacian-accuracy] [--quick] [--max-faces N] [--only SUBSTRING] [--repeat N]
//                      [--settle-ms N] [--no-cgal] [--no-floor] [--no-atlas] [--no-fork] [--solvers]
//                      [--data DIR] [--shared-data DIR] [--output FILE.md]

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>
#include <CGAL/Global_conformal_parameterization/sparse_solvers.h>
#include <CGAL/Global_conformal_parameterization/validate.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/intrinsic_delaunay.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#if defined(CGAL_GCP_HAS_CHOLMOD)
#include <Eigen/CholmodSupport>
#endif

#include <malloc.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef std::chrono::steady_clock Clock;

namespace {

double ms_since(const Clock::time_point& start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// ---------------------------------------------------------------------------
// Memory: VmRSS / VmHWM of this process, and a reset of VmHWM (Linux >= 4.0:
// writing 5 to /proc/self/clear_refs resets the peak RSS to the current RSS).

long status_kb(const char* key)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(key);
  while(std::getline(in, line))
    if(line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::atol(line.c_str() + n + 1);
  return -1;
}

bool reset_peak_rss()
{
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
  out.flush();
  return bool(out);
}

long self_maxrss_kb()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// ---------------------------------------------------------------------------
// Cases.

enum class Source { TORUS, FILE };

struct Case
{
  std::string name;
  Source source = Source::TORUS;
  std::size_t n_major = 0, n_minor = 0;   // torus
  std::string file;                       // mesh file
  int loop_iterations = 0;                // Loop subdivision steps of the file
  std::size_t expected_faces = 0;
  int expected_genus = 0;
};

// What a child sends back to the parent: plain data only.
struct Case_result
{
  int ok = 0;
  char message[256] = {0};
  long faces = 0, vertices = 0, edges = 0;
  int genus = 0;
  double prepare_ms = 0.;     // reading + subdivision / generation (not counted)
  double validation_ms = 0., topology_ms = 0., homology_ms = 0., assembly_ms = 0., factorization_ms = 0., solves_ms = 0.,
         periods_ms = 0., integration_ms = 0., total_ms = 0.;  // best run (by total)
  double homology_wait_ms = 0.;  // the best run's wait for its concurrent homology
  double dense_ms = 0.;          // the best run's dense 2g x 2g part of the periods stage
  double total_ms_runs[8] = {0};
  int runs = 0;
  int concurrent_homology = 0;  // 1 when the homology ran beside the factorization
  int concurrent_assembly = 0;  // 1 when the assembly ran beside the symbolic analysis too
  double floor_factor_ms = 0., floor_solves_ms = 0., floor_ms = 0.;  // the fastest variant
  double floor_single_solves_ms = 0., floor_blocked_solves_ms = 0.;    // its 2g solves, both ways
  double floor_variant_ms[4] = {0., 0., 0., 0.};  // factorization + solves of each variant (best of the runs)
  int floor_variant = -1;                     // the fastest variant
  int floor_is_cholmod = 0;
  long mesh_rss_kb = 0;       // RSS before the pipeline (the mesh alone, after malloc_trim)
  long peak_rss_kb = 0;       // peak RSS during the pipeline (mesh included)
  long child_maxrss_kb = 0;   // peak RSS of the whole child (mesh preparation included)
  int peak_is_reset = 0;      // 1 when peak_rss_kb comes from a reset VmHWM
  double omega_re = 0., omega_im = 0.;  // Omega_11, for a sanity check
  double period_symmetry = 0.;
  int bordered = 0;           // 1 when the forms come from the double cover (and so does the floor)
  int period_genus = 0;       // genus of the surface whose forms are computed (the double cover's when bordered)
  // The conformal atlas of the most uniform form, in a pipeline run of its
  // own after the timed ones: uniform_ms is most_uniform_form(), atlas_ms
  // conformal_atlas(); atlas_code is its Error_code (-1: not run, as on a
  // bordered mesh, for which the atlas is not defined).
  double uniform_ms = 0., atlas_ms = 0.;
  int atlas_code = -1;
  int atlas_charts = 0;
  int atlas_forms = 0;        // forms tried
  long atlas_triangles = 0;   // triangles of the atlas (the input refined at the zeros and along the separators)
};

struct Disk_result
{
  int ok = 0;
  char message[256] = {0};
  long faces = 0;
  double dcm_ms = 0., lscm_ms = 0.;
};

struct Solver_result
{
  int ok = 0;
  char message[256] = {0};
  long faces = 0;
  int genus = 0;
  double total_ms = 0., factorization_ms = 0., solves_ms = 0.;
  double omega[2 * 16 * 16] = {0};   // Omega (g <= 16), row-major, re/im interleaved
};

void set_message(char* buffer, const std::string& text)
{
  std::snprintf(buffer, 256, "%s", text.c_str());
}

bool read_mesh(const std::string& file, Mesh& mesh, std::string& error)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(file, points, polygons))
  {
    error = "cannot read " + file;
    return false;
  }
  const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  if(!report.is_valid())
  {
    error = file + ": " + report.message;
    return false;
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return true;
}

bool prepare_mesh(const Case& c, Mesh& mesh, std::string& error)
{
  if(c.source == Source::TORUS)
  {
    GCP::Grid_triangulation grid;
    grid.jitter = 0.2;
    grid.random_diagonals = true;
    if(!GCP::make_torus_of_revolution(1., 0.5, c.n_major, c.n_minor, mesh, grid))
    {
      error = "make_torus_of_revolution failed";
      return false;
    }
    return true;
  }
  if(!read_mesh(c.file, mesh, error))
    return false;
  if(c.loop_iterations > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(c.loop_iterations));
  return true;
}

// ---------------------------------------------------------------------------
// The floor: the pinned cotangent Laplacian of the library (the same matrix and
// right-hand sides, built by the library's own functions from the same Hodge
// star and the same pinned vertex), factored by the fastest factorization we
// have, plus the 2g back-solves, done both one at a time and blocked like the
// library does; the faster counts. Only the factorization (symbolic + numeric) and
// the back-solves are timed. With CHOLMOD, four variants are tried (CHOLMOD's
// default ordering choice and AMD only, as the library runs them; AMD with
// OpenBLAS's threads at every size; AMD with CHOLMOD's own OpenMP teams) and
// the fastest is the floor; the factorization is the library's
// Cholmod_supernodal_llt (huge-page advice for CHOLMOD's allocations, serial
// OpenMP loops and one BLAS thread below 5e9 flops, allowed in main(), blocked
// solves in place), the fastest way we know. METIS alone, a variant of
// earlier tables, was never the fastest (twice AMD's time on every mesh);
// CHOLMOD's default still tries it on large matrices.

struct Floor_problem
{
  Eigen::SparseMatrix<double> laplacian;
  Eigen::MatrixXd rhs;   // n x 2g
};

Floor_problem floor_problem(const GCP::internal::Topology_data& topology)
{
  namespace I = GCP::internal;
  const std::vector<double> star = I::hodge_star_1(topology.mesh);
  Floor_problem problem;
  I::build_pinned_laplacian(topology.mesh, star, 0, problem.laplacian);
  I::cocycle_right_hand_sides(topology, star, 0, 0, topology.cocycles.size(), problem.rhs);
  return problem;
}

#if defined(CGAL_GCP_HAS_CHOLMOD)
// The library's CHOLMOD supernodal LLT: its huge-page advice and in-place
// solves are the fastest way we know to call CHOLMOD.
typedef GCP::Cholmod_supernodal_llt Floor_factorization;
constexpr bool floor_is_cholmod = true;
constexpr int number_of_floor_variants = 4;
const char* const floor_variant_names[number_of_floor_variants] = {"CHOLMOD default", "AMD",
                                                                   "AMD, OpenBLAS's threads",
                                                                   "AMD, CHOLMOD's OpenMP teams"};
void configure_floor(Floor_factorization& solver, int variant)
{
  if(variant == 0)
    solver.cholmod().nmethods = 0; // CHOLMOD's own choice (AMD, and METIS on large matrices)
  else
    solver.cholmod().method[0].ordering = CHOLMOD_AMD;
  if(variant == 2)
    solver.set_single_blas_thread_below_flops(0.);
  solver.set_serial_openmp_loops(variant != 3);
}
static_assert(number_of_floor_variants <= int(sizeof(Case_result::floor_variant_ms) / sizeof(double)),
              "room for every floor variant");
#else
typedef Eigen::SimplicialLDLT<Eigen::SparseMatrix<double> > Floor_factorization;
constexpr bool floor_is_cholmod = false;
constexpr int number_of_floor_variants = 1;
const char* const floor_variant_names[number_of_floor_variants] = {"Eigen SimplicialLDLT"};
void configure_floor(Floor_factorization&, int) {}
#endif

struct Floor_timing
{
  double factor_ms = 0., single_solves_ms = 0., blocked_solves_ms = 0.;
  double solves_ms() const { return std::min(single_solves_ms, blocked_solves_ms); }
};

// `configure(solver)` is called before the factorization (CHOLMOD options).
template <class Factorization, class Configure>
bool time_floor(const Floor_problem& problem, const Configure& configure, Floor_timing& timing, std::string& error)
{
  Factorization solver;
  configure(solver);
  auto clock = Clock::now();
  solver.compute(problem.laplacian);
  timing.factor_ms = ms_since(clock);
  if(solver.info() != Eigen::Success)
  {
    error = "floor factorization failed";
    return false;
  }
  clock = Clock::now();
  Eigen::VectorXd x(problem.laplacian.rows());
  double check = 0.;
  for(Eigen::Index k = 0; k < problem.rhs.cols(); ++k)
  {
    x = solver.solve(problem.rhs.col(k));
    check += x[0];
  }
  timing.single_solves_ms = ms_since(clock);
  // Blocked as in the library: by chunks of columns, each solved in place into
  // one n x 2g result advised for huge pages beforehand.
  clock = Clock::now();
  Eigen::MatrixXd X(problem.rhs.rows(), problem.rhs.cols());
  GCP::internal::advise_huge_pages(X.data(), std::size_t(X.size()) * sizeof(double));
  for(Eigen::Index k0 = 0; k0 < problem.rhs.cols(); k0 += Eigen::Index(GCP::internal::solve_chunk))
  {
    const Eigen::Index count = std::min(Eigen::Index(GCP::internal::solve_chunk), problem.rhs.cols() - k0);
    if constexpr(floor_is_cholmod)
    {
      if(!solver.solve_in_place(problem.rhs.middleCols(k0, count), X.middleCols(k0, count)))
      {
        error = "floor back-solve failed";
        return false;
      }
    }
    else
      X.middleCols(k0, count) = solver.solve(problem.rhs.middleCols(k0, count));
    check += X(0, k0);
  }
  timing.blocked_solves_ms = ms_since(clock);
  if(!std::isfinite(check))
  {
    error = "floor back-solve failed";
    return false;
  }
  return true;
}


// ---------------------------------------------------------------------------
// One run of the library's pipeline on `mesh`: the constructor of
// Holomorphic_one_forms, then integrate() of the first normalized form.

struct Pipeline_run
{
  GCP::Stage_timings stages;
  double constructor_ms = 0., integration_ms = 0., total_ms = 0.;
  bool bordered = false;  // the forms come from the double cover
  int period_genus = 0;
};

// The UV map of one corner per halfedge, the output of integrate().
typedef boost::property_map<Mesh, CGAL::dynamic_halfedge_property_t<Point_2> >::const_type Corner_uv_map;

// `uv` is the caller's, created before the runs of a case and reused by each,
// as CGAL's parameterizers below reuse theirs: the first write to a fresh map
// of a 1M-face mesh (96 MB) costs 130 ms of page faults on our VM, a cost of
// the caller's allocation rather than of the pipeline.
template <class Solver>
bool run_pipeline(const Mesh& mesh, const Solver& solver, Corner_uv_map uv, Pipeline_run& run,
                  Eigen::MatrixXcd* omega, std::string& error, int* genus = nullptr, double* symmetry = nullptr,
                  const std::function<void(const GCP::Holomorphic_one_forms<Mesh, Solver>&)>& after = {})
{
  const auto start = Clock::now();
  GCP::Holomorphic_one_forms<Mesh, Solver> forms(mesh, GCP::Holomorphic_options(), solver);
  run.constructor_ms = ms_since(start);
  if(!forms.is_valid())
  {
    error = forms.error_message();
    return false;
  }
  Eigen::VectorXcd coefficients = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
  coefficients[0] = 1.;
  const auto integration_start = Clock::now();
  GCP::Map_distortion distortion; // measured as part of the integration, as users get it
  const GCP::Error_code integrated = forms.integrate(coefficients, uv, distortion);
  run.integration_ms = ms_since(integration_start);
  if(integrated != GCP::Error_code::OK)
  {
    error = GCP::get_error_message(integrated);
    return false;
  }
  run.total_ms = ms_since(start);
  run.stages = forms.timings();
  run.bordered = forms.is_bordered();
  run.period_genus = forms.period_genus();
  if(omega != nullptr)
    *omega = forms.period_matrix();
  if(genus != nullptr)
    *genus = forms.genus();
  if(symmetry != nullptr)
    *symmetry = forms.residuals().period_symmetry;
  if(after)
    after(forms);
  return true;
}

// ---------------------------------------------------------------------------
// Runs `body` in a forked child that writes a `Result` into a pipe.

template <class Result>
bool run_forked(bool fork_enabled, const std::function<void(Result&)>& body, Result& result)
{
  static_assert(std::is_trivially_copyable<Result>::value, "results cross a pipe");
  if(!fork_enabled)
  {
    body(result);
    return true;
  }
  std::cout.flush();
  std::cerr.flush();
  int fds[2];
  if(pipe(fds) != 0)
    return false;
  const pid_t pid = fork();
  if(pid < 0)
    return false;
  if(pid == 0)
  {
    close(fds[0]);
    Result r;
    body(r);
    const char* p = reinterpret_cast<const char*>(&r);
    std::size_t left = sizeof(Result);
    while(left > 0)
    {
      const ssize_t w = write(fds[1], p, left);
      if(w <= 0)
        break;
      p += w;
      left -= std::size_t(w);
    }
    close(fds[1]);
    std::cout.flush();
    std::cerr.flush();
    _exit(0);
  }
  close(fds[1]);
  char* p = reinterpret_cast<char*>(&result);
  std::size_t got = 0;
  while(got < sizeof(Result))
  {
    const ssize_t r = read(fds[0], p + got, sizeof(Result) - got);
    if(r <= 0)
      break;
    got += std::size_t(r);
  }
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if(got != sizeof(Result))
  {
    result = Result();
    set_message(result.message, WIFSIGNALED(status) ? "child killed by signal " + std::to_string(WTERMSIG(status))
                                                    : "child exited without a result");
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// One case in the child.

struct Settings
{
  bool quick = false;
  std::size_t max_faces = std::numeric_limits<std::size_t>::max();
  std::size_t cgal_max_faces = std::numeric_limits<std::size_t>::max();
  std::vector<std::string> only;
  int repeat = 2;
  // Pause before each timed pipeline or floor run. After a threaded BLAS
  // call OpenBLAS's worker keeps spinning on sched_yield for about 0.1 s
  // (OPENBLAS_THREAD_TIMEOUT); back to back, a run would start with that
  // worker holding a core, as a user's first call does not.
  int settle_ms = 200;
  bool cgal = true;
  bool floor = true;
  bool fork = true;
  bool solvers = false;
  bool solvers_only = false;
  bool atlas = true;
  bool laplacian_accuracy = false;
  std::string data_dir;
  std::string shared_dir;
  std::string output;
};

void measure_case(const Case& c, const Settings& settings, Case_result& r)
{
  Mesh mesh;
  std::string error;
  const auto prepare_start = Clock::now();
  if(!prepare_mesh(c, mesh, error))
  {
    set_message(r.message, error);
    return;
  }
  r.prepare_ms = ms_since(prepare_start);
  r.faces = long(faces(mesh).size());
  r.vertices = long(vertices(mesh).size());
  r.edges = long(edges(mesh).size());

  malloc_trim(0);
  r.mesh_rss_kb = status_kb("VmRSS");
  r.peak_is_reset = reset_peak_rss() ? 1 : 0;
  const long maxrss_before = self_maxrss_kb();

  // Pipeline and floor runs alternate (pipeline, floor variants, pipeline, ...)
  // so that both are timed with the allocator equally warm: a first run in a
  // process pays for fresh pages, which on our VM cost up to half the time.
  // The peak RSS is read after the first pipeline run, before the floor exists.
  Pipeline_run best;
  best.total_ms = std::numeric_limits<double>::infinity();
  const Corner_uv_map uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), std::as_const(mesh));
  const auto settle = [&settings]() { std::this_thread::sleep_for(std::chrono::milliseconds(settings.settle_ms)); };
  const auto run_once = [&]() {
    settle();
    Pipeline_run run;
    Eigen::MatrixXcd omega;
    if(!run_pipeline(mesh, GCP::Default_solver_traits(), uv, run, &omega, error, &r.genus, &r.period_symmetry))
      return false;
    if(r.runs < 8)
      r.total_ms_runs[r.runs] = run.total_ms;
    ++r.runs;
    r.omega_re = omega(0, 0).real();
    r.omega_im = omega(0, 0).imag();
    if(run.total_ms < best.total_ms)
      best = run;
    return true;
  };
  if(!run_once())
  {
    set_message(r.message, error);
    return;
  }
  r.peak_rss_kb = r.peak_is_reset ? status_kb("VmHWM") : std::max(self_maxrss_kb(), maxrss_before);

  // The topology (indexed mesh and cocycles) for the floor's matrix and
  // right-hand sides; computed outside any timing.
  std::unique_ptr<GCP::Surface_topology<Mesh> > topology;
  Floor_problem problem;
  if(settings.floor)
  {
    topology.reset(new GCP::Surface_topology<Mesh>(mesh));
    if(topology->is_closed())
      problem = floor_problem(topology->data());
    else
    {
      // A bordered mesh's forms come from its double cover: the floor is the
      // factorization of that Laplacian, with its 2g' right-hand sides.
      GCP::internal::Topology_data cover;
      cover.mesh = GCP::internal::build_double_cover(topology->data().mesh).mesh;
      GCP::internal::compute_topology(cover, 0, true);
      problem = floor_problem(cover);
    }
    r.floor_is_cholmod = floor_is_cholmod ? 1 : 0;
    r.floor_ms = std::numeric_limits<double>::infinity();
    for(int variant = 0; variant < number_of_floor_variants; ++variant)
      r.floor_variant_ms[variant] = std::numeric_limits<double>::infinity();
  }
  // Small cases get more runs: they are cheap, and the best of two is often
  // still a run with a cold heap. A pipeline run follows every floor run, so
  // that both minima are taken over as many samples (the floor's over all its
  // variants, which on most meshes are the same AMD ordering).
  const int repeats = r.faces < 400000 ? std::max(settings.repeat, 5) : settings.repeat;
  const int floor_variants = settings.floor ? number_of_floor_variants : 1;
  for(int i = 0; i < repeats; ++i)
  {
    for(int variant = 0; variant < floor_variants; ++variant)
    {
      const bool last = i + 1 == repeats && variant + 1 == floor_variants;
      if(!settings.floor)
      {
        if(!last && !run_once())
        {
          set_message(r.message, error);
          return;
        }
        continue;
      }
      Floor_timing t;
      const auto configure = [variant](Floor_factorization& solver) { configure_floor(solver, variant); };
      settle();
      if(!time_floor<Floor_factorization>(problem, configure, t, error))
      {
        set_message(r.message, error);
        return;
      }
      const double total = t.factor_ms + t.solves_ms();
      r.floor_variant_ms[variant] = std::min(r.floor_variant_ms[variant], total);
      if(total < r.floor_ms)
      {
        r.floor_ms = total;
        r.floor_factor_ms = t.factor_ms;
        r.floor_solves_ms = t.solves_ms();
        r.floor_single_solves_ms = t.single_solves_ms;
        r.floor_blocked_solves_ms = t.blocked_solves_ms;
        r.floor_variant = variant;
      }
      if(!last && !run_once())
      {
        set_message(r.message, error);
        return;
      }
    }
  }
  r.validation_ms = best.stages.validation_ms;
  r.topology_ms = best.stages.topology_ms;
  r.homology_ms = best.stages.homology_ms;
  r.concurrent_homology = best.stages.concurrent_topology ? 1 : 0;
  r.assembly_ms = best.stages.assembly_ms;
  r.concurrent_assembly = best.stages.concurrent_assembly ? 1 : 0;
  r.factorization_ms = best.stages.factorization_ms;
  r.homology_wait_ms = best.stages.homology_wait_ms;
  r.solves_ms = best.stages.solves_ms;
  r.periods_ms = best.stages.periods_ms;
  r.dense_ms = best.stages.dense_ms;
  r.integration_ms = best.integration_ms;
  r.total_ms = best.total_ms;
  r.bordered = best.bordered ? 1 : 0;
  r.period_genus = best.period_genus;
  if(settings.atlas && !best.bordered)
  {
    const auto atlas = [&](const GCP::Holomorphic_one_forms<Mesh, GCP::Default_solver_traits>& forms) {
      auto start = Clock::now();
      const Eigen::VectorXcd c = forms.most_uniform_form();
      r.uniform_ms = ms_since(start);
      start = Clock::now();
      const GCP::Conformal_atlas<Mesh> result = forms.conformal_atlas(c);
      r.atlas_ms = ms_since(start);
      r.atlas_code = int(result.code);
      r.atlas_charts = int(result.charts.size());
      r.atlas_forms = int(result.search.forms_tried);
      r.atlas_triangles = long(result.map.triangles.size());
    };
    Pipeline_run untimed;
    settle();
    if(!run_pipeline<GCP::Default_solver_traits>(mesh, GCP::Default_solver_traits(), uv, untimed, nullptr, error,
                                                 nullptr, nullptr, atlas))
    {
      set_message(r.message, error);
      return;
    }
  }
  r.child_maxrss_kb = self_maxrss_kb();
  r.ok = 1;
}

// CGAL's DCM and LSCM on a disk of about `target_faces` faces, lifted to
// z = 0.1 (x^2 - y^2), parameterize() timed alone: the best of
// `cgal_runs(faces)` runs in one process, like the pipeline's best of several.
std::size_t disk_rings(std::size_t target_faces)
{
  return std::max<std::size_t>(1, std::size_t(std::lround(std::sqrt(double(target_faces) / 6.))));
}

void make_lifted_disk(std::size_t rings, Mesh& disk)
{
  GCP::make_planar_disk(1., rings, disk);
  for(vertex_descriptor v : vertices(disk))
  {
    const Point_3& p = disk.point(v);
    disk.point(v) = Point_3(p.x(), p.y(), 0.1 * (p.x() * p.x() - p.y() * p.y()));
  }
}

int cgal_runs(std::size_t faces) { return faces < 400000 ? 3 : 1; }

template <class Parameterizer>
void time_cgal_parameterizer(std::size_t rings, double& ms, long& faces_out, std::string& error)
{
  Mesh disk;
  make_lifted_disk(rings, disk);
  faces_out = long(faces(disk).size());
  const halfedge_descriptor bhd = CGAL::Polygon_mesh_processing::longest_border(disk).first;
  auto uv = disk.add_property_map<vertex_descriptor, Point_2>("v:uv").first;
  ms = std::numeric_limits<double>::infinity();
  for(int run = 0; run < cgal_runs(std::size_t(faces_out)); ++run)
  {
    const auto start = Clock::now();
    const SMP::Error_code code = SMP::parameterize(disk, Parameterizer(), bhd, uv);
    ms = std::min(ms, ms_since(start));
    if(code != SMP::OK)
    {
      error = SMP::get_error_message(code);
      return;
    }
  }
}

// ---------------------------------------------------------------------------
// Formatting.

std::string fixed(double x, int digits)
{
  if(!std::isfinite(x))
    return "n/a";
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << x;
  return out.str();
}

std::string grouped(long n)
{
  std::string s = std::to_string(n), out;
  int count = 0;
  for(auto it = s.rbegin(); it != s.rend(); ++it)
  {
    if(count > 0 && count % 3 == 0 && *it != '-')
      out.insert(out.begin(), ',');
    out.insert(out.begin(), *it);
    ++count;
  }
  return out;
}

// Least-squares slope of log(y) against log(x).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y)
{
  const std::size_t n = x.size();
  if(n < 2)
    return std::numeric_limits<double>::quiet_NaN();
  double mx = 0., my = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    mx += std::log(x[i]);
    my += std::log(y[i]);
  }
  mx /= double(n);
  my /= double(n);
  double sxy = 0., sxx = 0.;
  for(std::size_t i = 0; i < n; ++i)
  {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

std::string machine_description()
{
  std::string model = "unknown CPU";
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, 10, "model name") == 0)
    {
      model = line.substr(line.find(':') + 2);
      break;
    }
  utsname u;
  uname(&u);
  std::ostringstream out;
  out << model << ", " << sysconf(_SC_NPROCESSORS_ONLN) << " logical CPUs, "
      << fixed(double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGESIZE)) / (1024. * 1024. * 1024.), 1)
      << " GiB, Linux " << u.release;
  return out.str();
}

bool file_exists(const std::string& path)
{
  std::ifstream in(path);
  return bool(in);
}

// ---------------------------------------------------------------------------
// The solver comparison (--solvers).

template <class Solver>
void measure_solver(const Case& c, const Solver& solver, Solver_result& r)
{
  Mesh mesh;
  std::string error;
  if(!prepare_mesh(c, mesh, error))
  {
    set_message(r.message, error);
    return;
  }
  r.faces = long(faces(mesh).size());
  Pipeline_run run;
  Eigen::MatrixXcd omega;
  if(!run_pipeline(mesh, solver, get(CGAL::dynamic_halfedge_property_t<Point_2>(), std::as_const(mesh)), run, &omega,
                   error, &r.genus))
  {
    set_message(r.message, error);
    return;
  }
  r.total_ms = run.total_ms;
  r.factorization_ms = run.stages.factorization_ms;
  r.solves_ms = run.stages.solves_ms;
  const int g = int(omega.rows());
  if(g > 16)
  {
    set_message(r.message, "genus above 16");
    return;
  }
  for(int i = 0; i < g; ++i)
    for(int j = 0; j < g; ++j)
    {
      r.omega[2 * (i * g + j)] = omega(i, j).real();
      r.omega[2 * (i * g + j) + 1] = omega(i, j).imag();
    }
  r.ok = 1;
}

std::string solver_comparison(const std::vector<Case>& cases, const Settings& settings)
{
  std::ostringstream md;
  md << "### Solvers\n\n"
     << "Whole pipeline (constructor + integrate) with each solver; CG has tolerance 1e-12. "
     << "max |dOmega| is max_ij |Omega_ij(solver) - Omega_ij(LDLT)|.\n\n"
     << "| mesh | faces | genus | solver | total ms | factorization ms | solves ms | total / LDLT | max abs dOmega |\n"
     << "|---|---:|---:|---|---:|---:|---:|---:|---:|\n";
  for(const Case& c : cases)
  {
    std::vector<std::pair<std::string, Solver_result> > results;
    {
      Solver_result r;
      run_forked<Solver_result>(settings.fork, [&](Solver_result& out) {
        measure_solver(c, GCP::LDLT_solver_traits(), out); }, r);
      results.emplace_back("LDLT (Eigen SimplicialLDLT)", r);
    }
    {
      Solver_result r;
      run_forked<Solver_result>(settings.fork, [&](Solver_result& out) {
        GCP::CG_solver_traits cg;
        cg.solver().setTolerance(1e-12);
        measure_solver(c, cg, out); }, r);
      results.emplace_back("CG (Eigen, tol 1e-12)", r);
    }
#if defined(CGAL_GCP_HAS_CHOLMOD)
    {
      Solver_result r;
      run_forked<Solver_result>(settings.fork, [&](Solver_result& out) {
        measure_solver(c, GCP::Cholmod_solver_traits(), out); }, r);
      results.emplace_back("CHOLMOD supernodal", r);
    }
#endif
    const Solver_result& reference = results.front().second;
    for(const auto& entry : results)
    {
      const Solver_result& r = entry.second;
      std::cerr << "  solvers: " << c.name << " " << entry.first << ": "
                << (r.ok ? fixed(r.total_ms, 1) + " ms" : std::string("FAILED: ") + r.message) << "\n";
      if(!r.ok)
      {
        md << "| " << c.name << " | | | " << entry.first << " | failed: " << r.message << " | | | | |\n";
        continue;
      }
      double diff = std::numeric_limits<double>::quiet_NaN();
      if(reference.ok && reference.genus == r.genus)
      {
        diff = 0.;
        for(int i = 0; i < 2 * r.genus * r.genus; ++i)
          diff = std::max(diff, std::abs(r.omega[i] - reference.omega[i]));
      }
      std::ostringstream d;
      d << std::scientific << std::setprecision(1) << diff;
      md << "| " << c.name << " | " << grouped(r.faces) << " | " << r.genus << " | " << entry.first << " | "
         << fixed(r.total_ms, 0) << " | " << fixed(r.factorization_ms, 0) << " | " << fixed(r.solves_ms, 0)
         << " | " << (reference.ok ? fixed(r.total_ms / reference.total_ms, 2) : "n/a") << " | "
         << (std::isfinite(diff) ? d.str() : "n/a") << " |\n";
    }
  }
  md << "\n";
  return md.str();
}

// ---------------------------------------------------------------------------

// The midpoint refinement of `m` (each face split in four, the new vertices
// at the edges' midpoints, numbered after the old ones in edge order): the
// same polyhedral surface, so the same conformal structure. `to_coarse` maps
// each new vertex to the smaller end of its edge and keeps the old ones: a
// simplicial map onto `m` homotopic to the identity, through which cocycles
// pull back to the same classes.
GCP::internal::Indexed_mesh midpoint_refinement(const GCP::internal::Indexed_mesh& m, std::vector<int>& to_coarse)
{
  Mesh fine;
  std::vector<Mesh::Vertex_index> vertex;
  for(const std::array<double, 3>& p : m.points)
    vertex.push_back(fine.add_vertex(Point_3(p[0], p[1], p[2])));
  to_coarse.resize(m.number_of_vertices);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    to_coarse[v] = int(v);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const std::array<double, 3>& a = m.points[std::size_t(m.edge_vertices[e][0])];
    const std::array<double, 3>& b = m.points[std::size_t(m.edge_vertices[e][1])];
    vertex.push_back(fine.add_vertex(Point_3(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]))));
    to_coarse.push_back(m.edge_vertices[e][0]);
  }
  const std::size_t nv = m.number_of_vertices;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    std::array<Mesh::Vertex_index, 3> corner, middle;
    for(std::size_t i = 0; i < 3; ++i)
    {
      corner[i] = vertex[std::size_t(m.face_vertex[3 * f + i])];
      middle[i] = vertex[nv + std::size_t(m.halfedge_edge[3 * f + i])]; // of the edge from corner i to i + 1
    }
    fine.add_face(corner[0], middle[0], middle[2]);
    fine.add_face(middle[0], corner[1], middle[1]);
    fine.add_face(middle[2], middle[1], corner[2]);
    fine.add_face(middle[0], middle[1], middle[2]);
  }
  GCP::internal::Indexed_mesh refined;
  GCP::internal::Mesh_descriptors<Mesh> descriptors;
  GCP::internal::build_indexed_mesh(fine, get(CGAL::vertex_point, fine), refined, descriptors);
  return refined;
}

// The homology of `coarse` on `fine` (cocycles pulled back through
// `to_coarse`, the same intersection form and symplectic basis).
GCP::internal::Topology_data pulled_back_homology(const GCP::internal::Topology_data& coarse,
                                                  const GCP::internal::Indexed_mesh& fine,
                                                  const std::vector<int>& to_coarse)
{
  std::map<std::pair<int, int>, int> coarse_edge;
  for(std::size_t e = 0; e < coarse.mesh.number_of_edges; ++e)
    coarse_edge[{coarse.mesh.edge_vertices[e][0], coarse.mesh.edge_vertices[e][1]}] = int(e);
  GCP::internal::Topology_data t;
  t.mesh = fine;
  t.genus = coarse.genus;
  t.intersection_form = coarse.intersection_form;
  t.symplectic = coarse.symplectic;
  for(const std::vector<signed char>& zeta : coarse.cocycles)
  {
    t.cocycles.emplace_back(fine.number_of_edges, static_cast<signed char>(0));
    t.cocycle_supports.emplace_back();
    for(std::size_t e = 0; e < fine.number_of_edges; ++e)
    {
      const int u = to_coarse[std::size_t(fine.edge_vertices[e][0])], v = to_coarse[std::size_t(fine.edge_vertices[e][1])];
      if(u == v)
        continue;
      const int value = zeta[std::size_t(coarse_edge.at({std::min(u, v), std::max(u, v)}))] * (u < v ? 1 : -1);
      if(value != 0)
      {
        t.cocycles.back()[e] = static_cast<signed char>(value);
        t.cocycle_supports.back().push_back(int(e));
      }
    }
  }
  return t;
}

// The period matrix of the intrinsic Delaunay Laplacian of `t`'s mesh in
// `t`'s homology basis (empty if a solve fails).
Eigen::MatrixXcd intrinsic_delaunay_periods(const GCP::internal::Topology_data& t)
{
  const GCP::internal::Intrinsic_delaunay_triangulation delaunay(t.mesh);
  GCP::internal::Topology_data flipped;
  GCP::internal::Holomorphic_basis basis;
  basis.star = delaunay.cotangent_star();
  std::string message;
  GCP::Default_solver_traits solver;
  if(!GCP::internal::transport_homology(delaunay, t, flipped) ||
     GCP::internal::compute_holomorphic_basis(flipped, solver, 0, false, [] { return true; }, false, basis, message) !=
       GCP::Error_code::OK)
    return Eigen::MatrixXcd();
  return basis.period_matrix;
}

// The period matrices of the cotangent and of the intrinsic Delaunay
// Laplacians, each against the intrinsic Delaunay one of the same surface
// refined twice by midpoints (16 times the faces; the two Laplacians agree
// there to about 1e-5, and a refinement lowers the error about fourfold), in
// the mesh's own homology basis: relative Frobenius distances. Meshes of the
// data and generated tori of revolution (R = 2, r = 1), jittered by up to 0.3
// or 0.45 cells with random diagonals, some stretched (cells of aspect 1:8).
int laplacian_accuracy(const Settings& settings)
{
  struct Accuracy_case
  {
    std::string name, file;
    std::size_t n_major = 0, n_minor = 0;
    double jitter = 0.;
  };
  std::vector<Accuracy_case> cases = {
    {"torus 32x16, jitter 0.45", "", 32, 16, 0.45},   {"torus 128x32 (R = 3), jitter 0.45", "", 128, 32, 0.45},
    {"torus 16x64, jitter 0.3", "", 16, 64, 0.3},     {"torus 256x8, jitter 0.3", "", 256, 8, 0.3},
    {"torus.obj", settings.shared_dir + "/torus.obj"}, {"rocker-arm.obj", settings.shared_dir + "/rocker-arm.obj"},
    {"kitten.off", settings.shared_dir + "/kitten.off"}, {"eight.off", settings.shared_dir + "/eight.off"},
    {"double-torus.obj", settings.shared_dir + "/double-torus.obj"}, {"3holes.off", settings.shared_dir + "/3holes.off"},
    {"fertility.off", settings.shared_dir + "/fertility.off"}};
  std::ostringstream table;
  table << "| mesh | faces | genus | flips | cotangent forms (ms) | intrinsic Delaunay forms (ms) | error, cotangent "
           "| error, intrinsic Delaunay | ratio |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for(const Accuracy_case& c : cases)
  {
    if(!settings.only.empty() && std::none_of(settings.only.begin(), settings.only.end(),
                                              [&](const std::string& o) { return c.name.find(o) != std::string::npos; }))
      continue;
    Mesh mesh;
    std::string error;
    if(c.file.empty())
    {
      GCP::Grid_triangulation grid;
      grid.jitter = c.jitter;
      grid.random_diagonals = true;
      GCP::make_torus_of_revolution(c.n_major == 128 ? 3. : 2., 1., c.n_major, c.n_minor, mesh, grid);
    }
    else if(!file_exists(c.file) || !read_mesh(c.file, mesh, error))
    {
      std::cerr << "skipped " << c.name << ": " << (error.empty() ? "absent" : error) << "\n";
      continue;
    }
    GCP::Holomorphic_options options;
    options.concurrent_topology = false; // as the intrinsic Delaunay path runs
    auto clock = Clock::now();
    GCP::Holomorphic_one_forms<Mesh> cotangent(mesh, options);
    const double cotangent_ms = ms_since(clock);
    options.laplacian = GCP::Laplacian_discretization::INTRINSIC_DELAUNAY;
    clock = Clock::now();
    GCP::Holomorphic_one_forms<Mesh> delaunay(mesh, options);
    const double delaunay_ms = ms_since(clock);
    if(!cotangent.is_valid() || !delaunay.is_valid() || !cotangent.topology().is_closed())
    {
      std::cerr << "skipped " << c.name << ": not a closed mesh with holomorphic forms\n";
      continue;
    }
    const GCP::internal::Topology_data& coarse = cotangent.topology().data();
    GCP::internal::Indexed_mesh fine = coarse.mesh;
    std::vector<int> to_coarse(coarse.mesh.number_of_vertices);
    std::iota(to_coarse.begin(), to_coarse.end(), 0);
    for(int level = 0; level < 2; ++level)
    {
      std::vector<int> step;
      fine = midpoint_refinement(fine, step);
      for(int& v : step)
        v = to_coarse[std::size_t(v)];
      to_coarse.swap(step);
    }
    const Eigen::MatrixXcd reference = intrinsic_delaunay_periods(pulled_back_homology(coarse, fine, to_coarse));
    if(reference.size() == 0)
    {
      std::cerr << "skipped " << c.name << ": the reference failed\n";
      continue;
    }
    const double e_cot = (cotangent.period_matrix() - reference).norm() / reference.norm();
    const double e_idt = (delaunay.period_matrix() - reference).norm() / reference.norm();
    table << "| " << c.name << " | " << coarse.mesh.number_of_faces << " | " << coarse.genus << " | "
          << delaunay.intrinsic_delaunay_flips() << " | " << std::fixed << std::setprecision(1) << cotangent_ms << " | "
          << delaunay_ms << " | " << std::scientific << std::setprecision(2) << e_cot << " | " << e_idt << " | "
          << std::fixed << std::setprecision(2) << e_idt / e_cot << " |\n" << std::defaultfloat;
    std::cout << c.name << " done\n" << std::flush;
  }
  std::cout << table.str();
  if(!settings.output.empty())
    std::ofstream(settings.output) << table.str();
  return 0;
}

void usage()
{
  std::cout <<
    "gcp_benchmark [options]\n"
    "  --laplacian-accuracy  period matrices of the cotangent and intrinsic Delaunay Laplacians against\n"
    "                     a refined reference (uses --only, --shared-data, --output), instead of the timings\n"
    "  --quick            only the cases of at most 200k faces\n"
    "  --max-faces N      skip cases with more than N faces\n"
    "  --cgal-max-faces N run CGAL DCM / LSCM only up to N faces\n"
    "  --only A,B         only the cases whose name contains A or B\n"
    "  --repeat N         runs of each floor variant per case, each followed by a pipeline run, best kept\n"
    "                     (default 2; at least 5 below 400k faces)\n"
    "  --settle-ms N      pause before each timed pipeline or floor run, so that OpenBLAS's threads\n"
    "                     have stopped spinning (default 200)\n"
    "  --no-cgal          skip CGAL DCM / LSCM\n"
    "  --no-floor         skip the floor\n"
    "  --no-atlas         skip the conformal atlas of the most uniform form (timed in a run of its own)\n"
    "  --no-fork          run the cases in this process (for perf; RSS is then cumulative)\n"
    "  --solvers          also compare LDLT, CG and CHOLMOD on three meshes (--solver: the same)\n"
    "  --solvers-only     only the solver comparison\n"
    "  --data DIR         bundled meshes (default: the repository's data/)\n"
    "  --shared-data DIR  extra meshes (default: <repository>/../shared/data/meshes)\n"
    "  --output FILE.md   also write the tables to FILE.md\n";
}

std::vector<std::string> split_commas(const std::string& s)
{
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string item;
  while(std::getline(in, item, ','))
    if(!item.empty())
      parts.push_back(item);
  return parts;
}

} // namespace

int main(int argc, char** argv)
{
#if defined(CGAL_GCP_HAS_CHOLMOD)
  // The benchmark owns its process: CHOLMOD as gcparam runs it (huge pages,
  // OpenBLAS on one thread for small factorizations).
  GCP::set_default_process_wide_settings(GCP::Process_wide_settings::all());
#endif
  Settings settings;
#if defined(GCP_SOURCE_DIR)
  settings.data_dir = std::string(GCP_SOURCE_DIR) + "/data";
  settings.shared_dir = std::string(GCP_SOURCE_DIR) + "/../shared/data/meshes";
#else
  settings.data_dir = "data";
  settings.shared_dir = "../shared/data/meshes";
#endif
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc)
      {
        std::cerr << "gcp_benchmark: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if(a == "--quick") settings.quick = true;
    else if(a == "--laplacian-accuracy") settings.laplacian_accuracy = true;
    else if(a == "--max-faces") settings.max_faces = std::stoul(value());
    else if(a == "--cgal-max-faces") settings.cgal_max_faces = std::stoul(value());
    else if(a == "--only") settings.only = split_commas(value());
    else if(a == "--repeat") settings.repeat = std::max(1, std::stoi(value()));
    else if(a == "--settle-ms") settings.settle_ms = std::max(0, std::stoi(value()));
    else if(a == "--no-cgal") settings.cgal = false;
    else if(a == "--no-floor") settings.floor = false;
    else if(a == "--no-atlas") settings.atlas = false;
    else if(a == "--no-fork") settings.fork = false;
    else if(a == "--solvers" || a == "--solver") settings.solvers = true;
    else if(a == "--solvers-only") settings.solvers = settings.solvers_only = true;
    else if(a == "--data") settings.data_dir = value();
    else if(a == "--shared-data") settings.shared_dir = value();
    else if(a == "--output") settings.output = value();
    else if(a == "--help" || a == "-h") { usage(); return 0; }
    else
    {
      std::cerr << "gcp_benchmark: unknown option " << a << "\n";
      usage();
      return 2;
    }
  }

  if(settings.laplacian_accuracy)
    return laplacian_accuracy(settings);

  // The cases. Tori: F = 2 n_major n_minor, n_major = 2 n_minor (R = 1, r = 0.5,
  // jitter 0.2, random diagonals). Loop subdivision multiplies F by 4.
  std::vector<Case> all;
  std::vector<std::string> notes;
  auto torus = [&](const std::string& name, std::size_t n_minor) {
    Case c;
    c.name = name;
    c.source = Source::TORUS;
    c.n_minor = n_minor;
    c.n_major = 2 * n_minor;
    c.expected_faces = 2 * c.n_major * c.n_minor;
    c.expected_genus = 1;
    all.push_back(c);
  };
  auto from_file = [&](const std::string& name, const std::string& dir, const std::string& file,
                       std::size_t file_faces, int iterations, int genus) {
    Case c;
    c.name = name;
    c.source = Source::FILE;
    c.file = dir + "/" + file;
    c.loop_iterations = iterations;
    c.expected_faces = file_faces << (2 * iterations);
    c.expected_genus = genus;
    if(!file_exists(c.file))
    {
      notes.push_back("skipped " + name + ": " + c.file + " is absent");
      return;
    }
    all.push_back(c);
  };
  torus("torus 100k", 158);
  torus("torus 300k", 274);
  torus("torus 1M", 500);
  // The closed meshes of genus 2 to 12 as read, for the atlas (and fertility
  // and boot Loop-subdivided once).
  from_file("eight", settings.data_dir, "eight.off", 1536, 0, 2);
  from_file("double-torus", settings.data_dir, "double-torus.obj", 6144, 0, 2);
  from_file("3holes", settings.shared_dir, "3holes.off", 7200, 0, 3);
  from_file("fertility", settings.shared_dir, "fertility.off", 9000, 0, 4);
  from_file("fertility L1", settings.shared_dir, "fertility.off", 9000, 1, 4);
  from_file("boot", settings.data_dir, "boot.obj", 39906, 0, 12);
  for(int k = 3; k <= 5; ++k)
    from_file("eight L" + std::to_string(k), settings.data_dir, "eight.off", 1536, k, 2);
  for(int k = 2; k <= 4; ++k)
    from_file("double-torus L" + std::to_string(k), settings.data_dir, "double-torus.obj", 6144, k, 2);
  for(int k = 1; k <= 2; ++k)
    from_file("boot L" + std::to_string(k), settings.data_dir, "boot.obj", 39906, k, 12);
  // The two largest meshes of ../shared, as read and Loop-subdivided: the
  // genus-5 botijo at 82k, 329k and 1.3M faces (the sizes of the targets), the
  // genus-31 soccer ball at 58k and 230k.
  from_file("soccerball", settings.shared_dir, "soccerball.obj", 57600, 0, 31);
  from_file("soccerball L1", settings.shared_dir, "soccerball.obj", 57600, 1, 31);
  for(int k = 0; k <= 2; ++k)
    from_file(k == 0 ? std::string("botijo") : "botijo L" + std::to_string(k), settings.shared_dir, "botijo.obj", 82332,
              k, 5);
  // Bordered meshes, whose forms come from the double cover (twice the
  // faces): the half torus, an annulus (cover of genus 1), and the chipped
  // torus, a torus with a hole (cover of genus 2).
  from_file("half-torus L4", settings.data_dir, "half-torus.obj", 576, 4, 0);
  for(int k = 4; k <= 5; ++k)
    from_file("chipped-torus L" + std::to_string(k), settings.data_dir, "chipped-torus.obj", 1102, k, 1);

  std::vector<Case> cases;
  for(const Case& c : all)
  {
    if(settings.quick && c.expected_faces > 200000) continue;
    if(c.expected_faces > settings.max_faces) continue;
    if(!settings.only.empty())
    {
      bool match = false;
      for(const std::string& s : settings.only)
        match = match || c.name.find(s) != std::string::npos;
      if(!match) continue;
    }
    cases.push_back(c);
  }

  const std::string machine = machine_description();
  std::ostringstream md;
  md << "## gcp_benchmark\n\n"
     << "Machine: " << machine << ". Solver of the pipeline: `" << GCP::default_solver_name() << "`. "
     << "Floor: " << (floor_is_cholmod ? "the fastest of four CHOLMOD supernodal LLT factorizations "
                                         "(the library's `Cholmod_supernodal_llt`, whose CHOLMOD allocations are advised for huge pages: "
                                         "CHOLMOD's default ordering choice and AMD only, both as in the library (OpenBLAS on one "
                                         "thread below 5e9 flops of factorization, CHOLMOD's OpenMP loops run serially), AMD with OpenBLAS's "
                                         "threads at every size, and AMD with CHOLMOD's own OpenMP teams; symbolic + numeric)"
                                       : "Eigen SimplicialLDLT (CHOLMOD absent)")
     << " of the same pinned cotangent Laplacian, + 2g back-solves (the faster of one at a time and "
        "blocks of 32 solved in place, on two threads from 16 columns). "
     << "Pipeline and floor: best of " << settings.repeat << " runs (at least 5 below 400k faces) of each floor "
        "variant and as many pipeline runs in all, in the same child process, alternating "
        "(pipeline, floor, pipeline, ...) so that both run with the allocator equally warm, each after a pause of "
     << settings.settle_ms << " ms (OpenBLAS's threads spin for about 0.1 s after a threaded call; a run started "
        "back to back would share the machine with them); "
     << "CGAL DCM / LSCM: each in its own child process, best of 3 runs below 400k faces (else one), on a disk "
        "of about the same face count lifted to z = 0.1 (x^2 - y^2). "
     << "Total = Holomorphic_one_forms constructor (validation, topology, assembly, factorization, solves, periods; "
        "the homology runs on a second thread beside assembly and factorization, marked (beside), and the solves wait for it if it is not done; "
        "with CHOLMOD the assembly runs on that thread first, beside the symbolic analysis of the Laplacian's pattern, marked (beside) too, "
        "and the factorization includes any wait for it) "
     << "+ integrate() of Phi_1 into a UV map created once per case, wall clock; mesh reading / generation / "
        "subdivision not included. "
     << "Peak RSS: VmHWM of the case's own child process, reset after the mesh was built (the mesh is included).\n\n";
  for(const std::string& n : notes)
    md << "Note: " << n << ".\n\n";

  std::vector<Case_result> results(settings.solvers_only ? 0 : cases.size()); // the cases run
  std::map<std::size_t, Disk_result> disks;   // by number of rings
  std::vector<std::size_t> case_rings(cases.size(), 0);
  const auto bench_start = Clock::now();
  if(!settings.solvers_only)
  {
    for(std::size_t i = 0; i < cases.size(); ++i)
    {
      const Case& c = cases[i];
      std::cerr << "case " << c.name << " (~" << grouped(long(c.expected_faces)) << " faces) ..." << std::endl;
      run_forked<Case_result>(settings.fork, [&](Case_result& r) { measure_case(c, settings, r); }, results[i]);
      const Case_result& r = results[i];
      if(!r.ok)
      {
        std::cerr << "  FAILED: " << r.message << std::endl;
        continue;
      }
      std::cerr << "  prepared in " << fixed(r.prepare_ms, 0) << " ms; total " << fixed(r.total_ms, 1)
                << " ms (runs:";
      for(int k = 0; k < std::min(r.runs, 8); ++k)
        std::cerr << " " << fixed(r.total_ms_runs[k], 1);
      std::cerr << "), floor " << fixed(r.floor_ms, 1) << " ms, peak RSS "
                << fixed(double(r.peak_rss_kb) / 1024., 0) << " MB" << std::endl;

      if(settings.cgal && std::size_t(r.faces) <= settings.cgal_max_faces)
      {
        const std::size_t rings = disk_rings(std::size_t(r.faces));
        case_rings[i] = rings;
        if(disks.find(rings) == disks.end())
        {
          Disk_result d;
          d.ok = 1;
          // Each CGAL parameterizer in its own child process, timed into `ms`.
          auto time_disk = [&](auto parameterizer, double Disk_result::*ms) {
            Disk_result result;
            run_forked<Disk_result>(settings.fork, [&](Disk_result& out) {
              std::string e;
              time_cgal_parameterizer<decltype(parameterizer)>(rings, out.*ms, out.faces, e);
              out.ok = e.empty() ? 1 : 0;
              set_message(out.message, e);
            }, result);
            return result;
          };
          const Disk_result dcm = time_disk(SMP::Discrete_conformal_map_parameterizer_3<Mesh>(), &Disk_result::dcm_ms);
          const Disk_result lscm = time_disk(SMP::LSCM_parameterizer_3<Mesh>(), &Disk_result::lscm_ms);
          d.faces = dcm.faces;
          d.dcm_ms = dcm.ok ? dcm.dcm_ms : std::numeric_limits<double>::quiet_NaN();
          d.lscm_ms = lscm.ok ? lscm.lscm_ms : std::numeric_limits<double>::quiet_NaN();
          if(!dcm.ok || !lscm.ok)
            set_message(d.message, std::string(dcm.message) + " " + lscm.message);
          disks[rings] = d;
          std::cerr << "  CGAL on a disk of " << grouped(d.faces) << " faces: DCM " << fixed(d.dcm_ms, 0)
                    << " ms, LSCM " << fixed(d.lscm_ms, 0) << " ms" << (d.message[0] ? " " : "") << d.message
                    << std::endl;
        }
      }
    }

    md << "| mesh | faces | genus | validation+indexing ms | homology ms | assembly ms | factorization ms | solves ms | periods ms "
          "| integration ms | total ms | floor ms | total/floor | CGAL DCM ms | DCM/ours | CGAL LSCM ms | LSCM/ours "
          "| peak RSS MB | bytes/face |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for(std::size_t i = 0; i < cases.size(); ++i)
    {
      const Case_result& r = results[i];
      if(!r.ok)
      {
        md << "| " << cases[i].name << " | failed: " << r.message << " | | | | | | | | | | | | | | | | | |\n";
        continue;
      }
      const auto it = disks.find(case_rings[i]);
      const bool has_disk = case_rings[i] != 0 && it != disks.end();
      const double dcm = has_disk ? it->second.dcm_ms : std::numeric_limits<double>::quiet_NaN();
      const double lscm = has_disk ? it->second.lscm_ms : std::numeric_limits<double>::quiet_NaN();
      const double peak_bytes = double(r.peak_rss_kb) * 1024.;
      md << "| " << cases[i].name << " | " << grouped(r.faces) << " | " << r.genus
         << (r.bordered ? " (bordered; cover " + std::to_string(r.period_genus) + ")" : std::string()) << " | "
         << fixed(r.validation_ms + r.topology_ms - r.homology_ms, 0) << " | " << fixed(r.homology_ms, 0)
         << (r.concurrent_homology ? " (beside, waited " + fixed(r.homology_wait_ms, 0) + ")" : std::string())
         << " | " << fixed(r.assembly_ms, 0) << (r.concurrent_assembly ? " (beside)" : "") << " | "
         << fixed(r.factorization_ms, 0) << " | " << fixed(r.solves_ms, 0) << " | " << fixed(r.periods_ms, 0)
         << " | " << fixed(r.integration_ms, 0) << " | " << fixed(r.total_ms, 0) << " | "
         << (settings.floor ? fixed(r.floor_ms, 0) : "n/a") << " | "
         << (settings.floor ? fixed(r.total_ms / r.floor_ms, 2) : "n/a") << " | " << fixed(dcm, 0) << " | "
         << fixed(dcm / r.total_ms, 1) << " | " << fixed(lscm, 0) << " | " << fixed(lscm / r.total_ms, 1) << " | "
         << fixed(peak_bytes / (1024. * 1024.), 0) << " | " << fixed(peak_bytes / double(r.faces), 0) << " |\n";
    }
    md << "\n";

    // Details.
    md << "Details: disk face counts of the CGAL runs, the floor's split, memory, a sanity value, and the conformal "
          "atlas of the most uniform form (most_uniform_form() and conformal_atlas(), timed once in a pipeline run of its "
          "own, not in the total; closed meshes only; \"atlas / total\" is conformal_atlas() over the pipeline's total, "
          "the form search included, the most uniform form not). On a bordered mesh the forms and the floor are those of the "
          "double cover (twice the faces; V and E are the mesh's).\n\n"
       << "| mesh | V | E | disk faces | floor factor ms | floor solves ms (one by one / blocked) | floor:";
    for(int v = 0; v < number_of_floor_variants; ++v)
      md << (v ? " / " : " ") << floor_variant_names[v];
    md << " ms | fastest | periods: dense 2g x 2g ms | untimed overhead ms | mesh RSS MB "
          "| child peak RSS MB (incl. preparation) | Omega_11 | period symmetry | most uniform form ms "
          "| atlas ms (charts, forms tried, triangles) | atlas / total |\n"
       << "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n";
    for(std::size_t i = 0; i < cases.size(); ++i)
    {
      const Case_result& r = results[i];
      if(!r.ok)
        continue;
      const auto it = disks.find(case_rings[i]);
      // The stages on the critical path: a concurrent homology overlaps
      // assembly and factorization, and what it outlasts them by is the
      // wait; a concurrent assembly is waited for inside the factorization.
      const double stages = r.validation_ms + r.topology_ms - (r.concurrent_homology ? r.homology_ms : 0.) +
                            (r.concurrent_assembly ? 0. : r.assembly_ms) + r.factorization_ms + r.homology_wait_ms + r.solves_ms + r.periods_ms + r.integration_ms;
      std::ostringstream omega, sym;
      omega << std::setprecision(6) << r.omega_re << (r.omega_im < 0 ? " - " : " + ") << std::abs(r.omega_im) << "i";
      sym << std::scientific << std::setprecision(1) << r.period_symmetry;
      md << "| " << cases[i].name << " | " << grouped(r.vertices) << " | " << grouped(r.edges) << " | "
         << (case_rings[i] != 0 && it != disks.end() ? grouped(it->second.faces) : std::string("n/a")) << " | "
         << fixed(r.floor_factor_ms, 0) << " | " << fixed(r.floor_solves_ms, 0) << " ("
         << fixed(r.floor_single_solves_ms, 0) << " / " << fixed(r.floor_blocked_solves_ms, 0) << ") | ";
      for(int v = 0; v < number_of_floor_variants; ++v)
        md << (v ? " / " : "") << fixed(r.floor_variant_ms[v], 0);
      md << " | " << (r.floor_variant >= 0 ? floor_variant_names[r.floor_variant] : "n/a") << " | "
         << fixed(r.dense_ms, 1) << " | " << fixed(r.total_ms - stages, 1) << " | " << fixed(double(r.mesh_rss_kb) / 1024., 0) << " | "
         << fixed(double(r.child_maxrss_kb) / 1024., 0) << " | " << omega.str() << " | " << sym.str() << " | "
         << (r.atlas_code == -1 ? std::string("n/a") : fixed(r.uniform_ms, 0)) << " | "
         << (r.atlas_code == -1  ? std::string(r.bordered ? "n/a (bordered)" : "not run")
             : r.atlas_code == 0 ? fixed(r.atlas_ms, 0) + " (" + std::to_string(r.atlas_charts) + ", " +
                                     std::to_string(r.atlas_forms) + ", " + grouped(r.atlas_triangles) + ")"
                                 : "failed, code " + std::to_string(r.atlas_code) + " (" + fixed(r.atlas_ms, 0) + ", " +
                                     std::to_string(r.atlas_forms) + " forms)")
         << " | " << (r.atlas_code == -1 ? std::string("n/a") : fixed(r.atlas_ms / r.total_ms, 2)) << " |\n";
    }
    md << "\n";

    // Scaling on the genus-1 tori.
    std::vector<double> f, total, floor_t, rss;
    for(std::size_t i = 0; i < cases.size(); ++i)
      if(results[i].ok && cases[i].source == Source::TORUS)
      {
        f.push_back(double(results[i].faces));
        total.push_back(results[i].total_ms);
        floor_t.push_back(results[i].floor_ms);
        rss.push_back(double(results[i].peak_rss_kb) * 1024.);
      }
    if(f.size() >= 2)
    {
      md << "Scaling on the genus-1 tori (" << grouped(long(f.front())) << " to " << grouped(long(f.back()))
         << " faces): total time ~ F^" << fixed(log_log_slope(f, total), 3)
         << " (least squares over " << f.size() << " sizes; endpoints: F^"
         << fixed(std::log(total.back() / total.front()) / std::log(f.back() / f.front()), 3) << ")";
      if(settings.floor)
        md << ", floor ~ F^" << fixed(log_log_slope(f, floor_t), 3);
      md << ". Peak RSS per face:";
      for(std::size_t i = 0; i < f.size(); ++i)
        md << " " << fixed(rss[i] / f[i], 0) << " B (" << grouped(long(f[i])) << ")";
      md << "; marginal " << fixed((rss.back() - rss.front()) / (f.back() - f.front()), 0)
         << " B per added face.\n\n";
    }
    // Scaling on the other families.
    for(const std::string family : {"eight", "double-torus", "boot", "soccerball", "botijo"})
    {
      std::vector<double> ff, tt;
      for(std::size_t i = 0; i < cases.size(); ++i)
        if(results[i].ok &&
           (cases[i].name == family || cases[i].name.compare(0, family.size() + 1, family + " ") == 0))
        {
          ff.push_back(double(results[i].faces));
          tt.push_back(results[i].total_ms);
        }
      if(ff.size() >= 2)
        md << "Scaling, " << family << ": total time ~ F^" << fixed(log_log_slope(ff, tt), 3) << " ("
           << grouped(long(ff.front())) << " to " << grouped(long(ff.back())) << " faces).\n\n";
    }
  }

  if(settings.solvers)
  {
    std::vector<Case> solver_cases;
    for(const Case& c : all)
      if(c.name == "torus 100k" || c.name == "eight L3" || c.name == "boot L1")
        solver_cases.push_back(c);
    md << solver_comparison(solver_cases, settings);
  }
  md << "Benchmark wall time: " << fixed(ms_since(bench_start) / 1000., 0) << " s.\n";

  std::cout << md.str() << std::flush;
  if(!settings.output.empty())
  {
    std::ofstream out(settings.output);
    out << md.str();
    if(!out)
    {
      std::cerr << "gcp_benchmark: cannot write " << settings.output << "\n";
      return 1;
    }
    std::cerr << "written to " << settings.output << "\n";
  }
  for(const Case_result& r : results)
    if(!r.ok)
      return 1;
  return 0;
}
