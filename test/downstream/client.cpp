// A user's program against the installed package, run by the
// 'downstream_install' test: client MESH OUTPUT_DIRECTORY, MESH of genus 2.
// Each step prints one line and the program exits 1 at the first surprise:
// named parameters (options, the solver, a base vertex descriptor), Eigen's
// SparseLU as the solver, the calling thread only, wrong calls that must
// return their error code, a seam mesh from the cut graph, and the textured
// OBJ of the branched map.

#include <CGAL/global_conformal_parameterization.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <Eigen/SparseLU>

#include <cstdio>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen::SparseMatrix<double> > > LU_traits;
typedef GCP::Holomorphic_one_forms<Mesh, LU_traits> Forms;

namespace {

bool check(bool ok, const char* what)
{
  std::printf("%s: %s\n", what, ok ? "yes" : "NO");
  return ok;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 3)
    return 1;
  Mesh mesh;
  if(!check(CGAL::IO::read_polygon_mesh(argv[1], mesh), "the mesh is read"))
    return 1;
  const Mesh::Vertex_index base = *std::next(vertices(mesh).begin(), 10);

  // Options, the solver object and a base vertex as named parameters, on the
  // calling thread only, against the same options as a structure.
  Eigen::MatrixXcd sequential;
  {
    GCP::Sequential_scope calling_thread_only;
    const Forms forms(mesh, GCP::parameters::vertex_point_map(get(CGAL::vertex_point, mesh))
                              .sparse_linear_solver(LU_traits())
                              .exact_complex_structure(true)
                              .base_vertex(base));
    if(!check(forms.is_valid() && forms.genus() == 2, "genus 2 with named parameters and SparseLU"))
      return 1;
    if(!check(!forms.timings().concurrent_topology, "no second thread in a Sequential_scope"))
      return 1;
    sequential = forms.period_matrix();
  }
  GCP::Holomorphic_options options;
  options.exact_complex_structure = true;
  options.topology.base_vertex = 10;
  const Forms forms(mesh, options);
  if(!check(forms.is_valid() && forms.period_matrix() == sequential,
            "the same period matrix with the options structure and threads"))
    return 1;

  // Wrong calls return their code and write nothing.
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv", Kernel::Point_2(7, 7)).first;
  const bool refused = forms.integrate(Eigen::VectorXcd::Ones(1), uv) == GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS &&
                       uv[*halfedges(mesh).begin()] == Kernel::Point_2(7, 7);
  const Forms foreign(mesh, GCP::parameters::base_vertex(Mesh::Vertex_index(num_vertices(mesh) + 1)));
  if(!check(refused && foreign.error_code() == GCP::Error_code::ERROR_WRONG_PARAMETER &&
              foreign.integrate(Eigen::VectorXcd::Ones(2), uv) == GCP::Error_code::ERROR_WRONG_PARAMETER,
            "wrong coefficients and a foreign base vertex are refused"))
    return 1;

  // A seam mesh of the cut graph: a topological disk.
  typedef Mesh::Property_map<Mesh::Edge_index, bool> Seam_edges;
  typedef Mesh::Property_map<Mesh::Vertex_index, bool> Seam_vertices;
  Seam_edges seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  CGAL::Seam_mesh<Mesh, Seam_edges, Seam_vertices> seam_mesh(mesh, seam_edges, seam_vertices);
  std::size_t cut = 0;
  const bool seams = GCP::add_cut_graph_seams(forms.topology(), seam_mesh, cut) == GCP::Error_code::OK;
  const long long euler = (long long)(num_vertices(seam_mesh)) - (long long)(num_edges(seam_mesh)) +
                          (long long)(num_faces(seam_mesh));
  if(!check(seams && cut > 0 && euler == 1, "the seam mesh is a disk"))
    return 1;

  // The branched map of the most uniform form, as a textured OBJ file.
  const GCP::Branched_map<Mesh> map = forms.branched_map(forms.most_uniform_form());
  Mesh refined;
  auto refined_uv = refined.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const std::string output = std::string(argv[2]) + "/client_uv.obj";
  const bool written = map.code == GCP::Error_code::OK &&
                       GCP::branched_map_to_mesh(map, refined, refined_uv) == GCP::Error_code::OK &&
                       GCP::write_textured_obj(output, refined, refined_uv);
  if(!check(written, "the branched map is written as a textured OBJ file"))
    return 1;
  std::printf("client: all checks passed\n");
  return 0;
}
