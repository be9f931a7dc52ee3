// What the package says about bad input and wrong calls.
//
//   error_handling [INPUT]   (default: the bundled fan3.obj, three triangles on one edge)
//
// Nothing here asserts or throws: every function that can fail on its input
// returns an Error_code, with a message naming the offending element. A file
// is read as a polygon soup and validated before any halfedge mesh is built,
// since a halfedge mesh cannot even hold some defects (an edge of three faces).

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/IO/read_polygon_soup_file.h>
#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  // 1. A file: read, then validated. Each defect has its own code.
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/fan3.obj";
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  const GCP::File_read_report read = GCP::read_polygon_soup_file(input, points, polygons);
  if(!read.is_valid())
    std::cout << "reading: " << GCP::get_error_message(read.code) << ": " << read.message << "\n";
  else
  {
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    std::cout << "validation: " << GCP::get_error_message(report.code)
              << (report.is_valid() ? "" : ": " + report.message) << "\n";
  }

  // 2. A valid mesh of the wrong topology: a sphere has no holomorphic form.
  Mesh sphere, torus;
  if(!CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/sphere.obj", sphere) ||
     !CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/torus.obj", torus))
    return 1;
  GCP::Holomorphic_one_forms<Mesh> none(sphere);
  std::cout << "sphere: " << GCP::get_error_message(none.error_code()) << ": " << none.error_message() << "\n";
  // Queries on an invalid object return its error code and write nothing.
  auto uv = sphere.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  std::cout << "integrate() on it: " << GCP::get_error_message(none.integrate(Eigen::VectorXcd::Ones(1), uv)) << "\n";

  // 3. A wrong call on a valid object: a torus has one form, not two.
  GCP::Holomorphic_one_forms<Mesh> one(torus);
  auto torus_uv = torus.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const GCP::Error_code wrong = one.integrate(Eigen::VectorXcd::Ones(2), torus_uv);
  std::cout << "two coefficients on a torus: " << GCP::get_error_message(wrong) << "\n";
  return none.error_code() == GCP::Error_code::ERROR_NO_HOLOMORPHIC_FORMS && wrong == GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS ? 0 : 1;
}
