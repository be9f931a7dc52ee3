// The AMG solver against the direct one (CHOLMOD where built, else Eigen's
// LDLT), run by ctest as 'amg_agrees_with_direct_solver' on one rank and,
// under mpiexec, as 'amg_on_two_ranks_agrees_with_direct_solver': on each
// mesh given, the period matrices must agree entry by entry to 1e-8 of their
// largest entry, every conjugate-gradient solve must converge, and the Gram
// matrices too. Rank 0 computes everything, the solver distributed over
// MPI_COMM_WORLD; the other ranks serve its solves. Prints one line per mesh:
// genus, largest difference, iterations, largest final residual. Exits 1 at
// the first disagreement.
//
//   [mpiexec -n N] gcp_amg_agreement [--strong-threshold T] [--torus N M] MESH...
//
// --torus N M adds a torus of revolution on an N x M grid (2 N M faces);
// --strong-threshold T sets Hypre_amg_settings::strong_threshold (first).
// Before the meshes, settings out of range must make factor() fail, and the
// rows assembled by each rank from the edges must give the solutions of the
// matrix assembled on rank 0.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/Hypre_amg_solver_traits.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

namespace {

// Rank 0: every mesh, the direct solver against `amg`.
int compare(const std::vector<std::pair<std::string, Mesh> >& meshes, GCP::Hypre_amg_solver_traits& amg, int ranks)
{
  for(const auto& entry : meshes)
  {
    const char* name = entry.first.c_str();
    const Mesh& mesh = entry.second;
    const GCP::Holomorphic_one_forms<Mesh> direct(mesh);
    const GCP::Holomorphic_one_forms<Mesh, GCP::Hypre_amg_solver_traits> iterative(
      mesh, GCP::parameters::sparse_linear_solver(amg));
    if(!direct.is_valid() || !iterative.is_valid())
    {
      std::printf("%s: %s\n", name, (direct.is_valid() ? iterative.error_message() : direct.error_message()).c_str());
      return 1;
    }
    const double scale = std::max(1., direct.period_matrix().cwiseAbs().maxCoeff());
    const double difference = (iterative.period_matrix() - direct.period_matrix()).cwiseAbs().maxCoeff() / scale;
    const double gram = (iterative.harmonic_gram() - direct.harmonic_gram()).cwiseAbs().maxCoeff() /
                        std::max(1., direct.harmonic_gram().cwiseAbs().maxCoeff());
    const GCP::Hypre_amg_statistics& s = amg.statistics();
    std::printf("%s (%zu faces, %d ranks): genus %d, %zu solves, at most %d iterations (%lld in all), largest "
                "residual %.2e, period matrix off by %.2e, Gram matrix by %.2e\n",
                name, std::size_t(num_faces(mesh)), ranks, direct.period_genus(), s.solves, s.max_iterations,
                s.total_iterations, s.max_relative_residual, difference, gram);
    if(!s.converged || !(difference <= 1e-8) || !(gram <= 1e-8))
      return 1;
  }
  std::printf("the AMG solver agrees with the direct solver\n");
  return 0;
}

// factor_pinned_laplacian(), where each rank assembles its own rows from the
// edges, against factor() on the same matrix assembled here: an n x m grid
// on a torus with weights 1 + (i mod 7) / 10, one edge doubled, vertex 5
// pinned; the two solutions of one right-hand side must agree to 1e-10.
bool edge_assembly_matches_matrix(GCP::Hypre_amg_solver_traits& amg)
{
  const int n = 40, m = 30, vertices = n * m, pinned = 5;
  std::vector<std::array<int, 2> > edges;
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j)
    {
      edges.push_back({i * m + j, ((i + 1) % n) * m + j});
      edges.push_back({i * m + j, i * m + (j + 1) % m});
    }
  edges.push_back(edges[17]);
  std::vector<double> weights;
  for(std::size_t e = 0; e < edges.size(); ++e)
    weights.push_back(1. + double(e % 7) / 10.);
  auto row = [](int v) { return v < pinned ? v : v - 1; };
  std::vector<Eigen::Triplet<double> > entries;
  for(std::size_t e = 0; e < edges.size(); ++e)
    for(int side = 0; side < 2; ++side)
    {
      const int a = edges[e][side], b = edges[e][1 - side];
      if(a == pinned)
        continue;
      entries.emplace_back(row(a), row(a), weights[e]);
      if(b != pinned)
        entries.emplace_back(row(a), row(b), -weights[e]);
    }
  Eigen::SparseMatrix<double> laplacian(vertices - 1, vertices - 1);
  laplacian.setFromTriplets(entries.begin(), entries.end());
  GCP::Hypre_amg_solver_traits::Vector b(vertices - 1), from_matrix, from_edges;
  for(int i = 0; i < vertices - 1; ++i)
    b.set(i, std::sin(0.1 * i));
  double denominator = 0.;
  const bool solved = amg.factor(GCP::Hypre_amg_solver_traits::Matrix(laplacian), denominator) &&
                      amg.linear_solver(b, from_matrix) &&
                      amg.factor_pinned_laplacian(std::size_t(vertices), edges, weights, pinned, denominator) &&
                      amg.linear_solver(b, from_edges);
  const double difference = solved ? (from_matrix.eigen_object() - from_edges.eigen_object()).cwiseAbs().maxCoeff() /
                                       from_matrix.eigen_object().cwiseAbs().maxCoeff()
                                   : 1.;
  std::printf("rows assembled by the ranks from the edges: %s, solutions off by %.2e\n",
              solved ? "solved" : "failed", difference);
  return solved && difference <= 1e-10;
}

// factor() refuses a strength threshold outside (0, 1) or a negative
// interpolation bound, on one rank, before hypre sees them.
bool refuses_settings_out_of_range()
{
  Mesh mesh;
  GCP::make_torus_of_revolution(3., 1., 8, 4, mesh);
  GCP::Hypre_amg_settings wrong[3];
  wrong[0].strong_threshold = 0.;
  wrong[1].strong_threshold = 1.;
  wrong[2].interpolation_max_elements = -1;
  for(const GCP::Hypre_amg_settings& settings : wrong)
  {
    GCP::Hypre_amg_solver_traits single;
    single.set_settings(settings);
    const GCP::Holomorphic_one_forms<Mesh, GCP::Hypre_amg_solver_traits> forms(
      mesh, GCP::parameters::sparse_linear_solver(single));
    if(forms.is_valid() || forms.error_code() != GCP::Error_code::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM)
    {
      std::printf("settings out of range were not refused\n");
      return false;
    }
  }
  std::printf("settings out of range refused\n");
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  const GCP::Mpi_environment mpi;
  if(argc < 2 || !GCP::Mpi_environment::is_running())
    return 1;
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  GCP::Hypre_amg_solver_traits amg(MPI_COMM_WORLD, 1e-12);
  int first_mesh = 1;
  if(argc > 3 && std::string(argv[1]) == "--strong-threshold")
  {
    GCP::Hypre_amg_settings settings;
    settings.strong_threshold = std::strtod(argv[2], nullptr);
    amg.set_settings(settings);
    first_mesh = 3;
  }
  if(rank != 0)
    return amg.serve() ? 0 : 1;
  int status = refuses_settings_out_of_range() && edge_assembly_matches_matrix(amg) ? 0 : 1;
  std::vector<std::pair<std::string, Mesh> > meshes;
  for(int i = first_mesh; i < argc && status == 0; ++i)
  {
    Mesh mesh;
    std::string name = argv[i];
    if(name == "--torus" && i + 2 < argc)
    {
      const std::size_t n = std::strtoul(argv[i + 1], nullptr, 10), m = std::strtoul(argv[i + 2], nullptr, 10);
      name = "torus " + std::to_string(n) + " x " + std::to_string(m);
      i += 2;
      if(!GCP::make_torus_of_revolution(3., 1., n, m, mesh))
        status = 1;
    }
    else if(!CGAL::IO::read_polygon_mesh(name, mesh))
      status = 1;
    if(status != 0)
      std::printf("%s: cannot read or make\n", name.c_str());
    meshes.emplace_back(name, std::move(mesh));
  }
  if(status == 0)
    status = compare(meshes, amg, ranks);
  amg.stop_serving();
  return status;
}
