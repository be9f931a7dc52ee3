// The period matrix of a Polyhedron_3 whose points come from a property map.
//
//   custom_point_map [INPUT]   (default: the bundled genus-2 double-torus.obj)
//
// The mesh is read into a CGAL::Polyhedron_3, and the one-forms are computed
// for other positions of its vertices, held in a map beside the mesh (here
// the points scaled by 1000 and moved): the mesh itself is never changed.
// A conformal invariant, the period matrix does not change either.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/double-torus.obj";
  Polyhedron mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }

  // Other positions of the vertices, in a map keyed by vertex.
  std::map<vertex_descriptor, Kernel::Point_3> moved;
  for(vertex_descriptor v : vertices(mesh))
  {
    const Kernel::Point_3& p = v->point();
    moved[v] = Kernel::Point_3(1000. * p.x() + 5., 1000. * p.y() - 2., 1000. * p.z());
  }
  boost::associative_property_map<std::map<vertex_descriptor, Kernel::Point_3> > moved_points(moved);

  GCP::Holomorphic_one_forms<Polyhedron> original(mesh);
  GCP::Holomorphic_one_forms<Polyhedron> scaled(mesh, CGAL::parameters::vertex_point_map(moved_points));
  if(!original.is_valid() || !scaled.is_valid())
  {
    const auto& failed = original.is_valid() ? scaled : original;
    std::cerr << GCP::get_error_message(failed.error_code()) << ": " << failed.error_message() << "\n";
    return 1;
  }
  const double difference = (scaled.period_matrix() - original.period_matrix()).norm() / original.period_matrix().norm();
  std::cout << "genus " << original.genus() << ", period matrix:\n" << original.period_matrix()
            << "\nrelative change for the scaled and moved points: " << difference << "\n";
  return difference < 1e-9 ? 0 : 1;
}
