// The same one-forms with different sparse solvers.
//
//   choose_solver [INPUT]   (default: the bundled genus-2 eight.off)
//
// The solver is the second template argument of Holomorphic_one_forms: any
// model of SparseLinearAlgebraWithFactorTraits_d, for instance Eigen's
// direct solvers through CGAL::Eigen_solver_traits, conjugate gradients with
// the tolerance set on the object passed to the constructor as the named
// parameter sparse_linear_solver, or CHOLMOD
// (Cholmod_solver_traits, the default where the CMake package found it).
// Each run prints its period matrix's difference from the first one.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/SparseLU>

#include <iostream>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen::SparseMatrix<double> > > LU_solver_traits;

// Computes the forms with `solver` and prints how far its period matrix is from `reference` (set if empty).
template <class SolverTraits>
bool run(const Mesh& mesh, const char* name, const SolverTraits& solver, Eigen::MatrixXcd& reference)
{
  GCP::Holomorphic_one_forms<Mesh, SolverTraits> forms(mesh, GCP::parameters::sparse_linear_solver(solver));
  if(!forms.is_valid())
  {
    std::cerr << name << ": " << GCP::get_error_message(forms.error_code()) << ": " << forms.error_message() << "\n";
    return false;
  }
  if(reference.size() == 0)
    reference = forms.period_matrix();
  const GCP::Stage_timings t = forms.timings();
  std::cout << name << ": factorization " << t.factorization_ms << " ms, solves " << t.solves_ms
            << " ms, period matrix off by " << (forms.period_matrix() - reference).norm() / reference.norm() << "\n";
  return true;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/eight.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }
  Eigen::MatrixXcd reference;
  bool ok = run(mesh, "Eigen SimplicialLDLT", GCP::LDLT_solver_traits(), reference);
  ok = run(mesh, "Eigen SparseLU", LU_solver_traits(), reference) && ok;
  GCP::CG_solver_traits cg;
  cg.solver().setTolerance(1e-12); // the periods are then right to about 1e-10
  ok = run(mesh, "Eigen conjugate gradients", cg, reference) && ok;
#if defined(CGAL_GCP_HAS_CHOLMOD)
  ok = run(mesh, "CHOLMOD supernodal", GCP::Cholmod_solver_traits(), reference) && ok;
#endif
  return ok ? 0 : 1;
}
