// Period matrix and conformal map of a closed surface with the stateful class.
//
//   period_matrix [INPUT]      (default: the bundled genus-2 double torus)

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/double-torus.obj";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }

  // Validation, topology, one factorization, 2g back-solves, conjugates, periods.
  GCP::Holomorphic_one_forms<Mesh> forms(mesh);
  if(!forms.is_valid())
  {
    std::cerr << GCP::get_error_message(forms.error_code()) << ": " << forms.error_message() << "\n";
    return 1;
  }
  std::cout << "genus " << forms.genus() << "\nperiod matrix:\n" << forms.period_matrix() << "\n";
  std::cout << "|Lambda^2 + I| / |I| = " << forms.residuals().conjugate
            << ", |Omega - Omega^T| / |Omega| = " << forms.residuals().period_symmetry << "\n";

  // The map of the first normalized form, one UV point per corner.
  auto uv = mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
  first[0] = 1.;
  GCP::Map_distortion distortion;
  if(forms.integrate(first, uv, distortion) != GCP::Error_code::OK)
    return 1;
  std::cout << "mean angle error " << distortion.angle_mean_deg << " degrees\n";
  return 0;
}
