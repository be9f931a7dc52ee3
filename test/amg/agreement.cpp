// The AMG solver against the direct one (CHOLMOD where built, else Eigen's
// LDLT), run by ctest as 'amg_agrees_with_direct_solver': on each mesh given,
// the period matrices must agree entry by entry to 1e-8 of their largest
// entry, every conjugate-gradient solve must converge, and the Gram matrices
// too. Prints one line per mesh: genus, largest difference, iterations,
// largest final residual. Exits 1 at the first disagreement.
//
//   gcp_amg_agreement MESH...

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/Hypre_amg_solver_traits.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cstdio>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  const GCP::Mpi_environment mpi;
  if(argc < 2 || !GCP::Mpi_environment::is_running())
    return 1;
  for(int i = 1; i < argc; ++i)
  {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(argv[i], mesh))
    {
      std::printf("%s: cannot read\n", argv[i]);
      return 1;
    }
    const GCP::Holomorphic_one_forms<Mesh> direct(mesh);
    GCP::Hypre_amg_solver_traits amg;
    const GCP::Holomorphic_one_forms<Mesh, GCP::Hypre_amg_solver_traits> iterative(
      mesh, GCP::parameters::sparse_linear_solver(amg));
    if(!direct.is_valid() || !iterative.is_valid())
    {
      std::printf("%s: %s\n", argv[i],
                  (direct.is_valid() ? iterative.error_message() : direct.error_message()).c_str());
      return 1;
    }
    const double scale = std::max(1., direct.period_matrix().cwiseAbs().maxCoeff());
    const double difference = (iterative.period_matrix() - direct.period_matrix()).cwiseAbs().maxCoeff() / scale;
    const double gram = (iterative.harmonic_gram() - direct.harmonic_gram()).cwiseAbs().maxCoeff() /
                        std::max(1., direct.harmonic_gram().cwiseAbs().maxCoeff());
    const GCP::Hypre_amg_statistics& s = amg.statistics();
    std::printf("%s: genus %d, %zu solves, at most %d iterations (%lld in all), largest residual %.2e, "
                "period matrix off by %.2e, Gram matrix by %.2e\n",
                argv[i], direct.period_genus(), s.solves, s.max_iterations, s.total_iterations,
                s.max_relative_residual, difference, gram);
    if(!s.converged || !(difference <= 1e-8) || !(gram <= 1e-8))
      return 1;
  }
  std::printf("the AMG solver agrees with the direct solver\n");
  return 0;
}
