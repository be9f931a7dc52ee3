// A minimal program for benchmark/compile_cost/measure.sh: the period matrix
// of a mesh, through the class's own header or, with THROUGH_UMBRELLA,
// through the umbrella header.
#if defined(THROUGH_UMBRELLA)
#include <CGAL/global_conformal_parameterization.h>
#else
#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#endif
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <iostream>
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
int main(int argc, char** argv)
{
  Mesh mesh;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) return 1;
  CGAL::Global_conformal_parameterization::Holomorphic_one_forms<Mesh> forms(mesh);
  std::cout << forms.period_matrix() << "\n";
  return forms.is_valid() ? 0 : 1;
}
