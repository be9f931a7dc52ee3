// CGAL's Surface_mesh_parameterization on the fundamental domain of a closed
// surface: the mesh cut along its cut graph into one topological disk.
//
//   seam_mesh_parameterization [INPUT]   (default: the bundled genus-2 eight.off)
//
// Surface_topology computes the cut graph (2g loops through one vertex,
// from the tree-cotree homology basis); add_cut_graph_seams() makes it the
// seams of a CGAL::Seam_mesh, on which any SMP parameterizer runs. Here
// Tutte's barycentric embedding onto a circle, which is one-to-one; its map
// is not conformal, unlike those of Holomorphic_one_forms.

#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/seam_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <iostream>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef Mesh::Property_map<Mesh::Edge_index, bool> Seam_edges;
typedef Mesh::Property_map<Mesh::Vertex_index, bool> Seam_vertices;
typedef CGAL::Seam_mesh<Mesh, Seam_edges, Seam_vertices> Seam_mesh;
typedef boost::graph_traits<Seam_mesh>::halfedge_descriptor seam_halfedge;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/eight.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }
  GCP::Surface_topology<Mesh> topology(mesh);
  if(!topology.is_valid())
  {
    std::cerr << GCP::get_error_message(topology.error_code()) << ": " << topology.error_message() << "\n";
    return 1;
  }

  // The seam maps are properties of the mesh; add_cut_graph_seams() fills both.
  Seam_edges seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  Seam_mesh seam_mesh(mesh, seam_edges, seam_vertices);
  std::size_t cut_edges = 0;
  if(GCP::add_cut_graph_seams(topology, seam_mesh, cut_edges) != GCP::Error_code::OK)
    return 1;
  std::cout << "genus " << topology.genus() << ": " << cut_edges << " edges cut; the seam mesh has "
            << num_vertices(seam_mesh) << " vertices and Euler characteristic "
            << (long long)(num_vertices(seam_mesh)) - (long long)(num_edges(seam_mesh)) + (long long)(num_faces(seam_mesh))
            << " (a disk: 1)\n";

  // SMP writes one UV per seam mesh vertex, that is per halfedge of the mesh.
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const seam_halfedge border = CGAL::Polygon_mesh_processing::longest_border(seam_mesh).first;
  typedef SMP::Circular_border_uniform_parameterizer_3<Seam_mesh> Circle;
  typedef SMP::Barycentric_mapping_parameterizer_3<Seam_mesh, Circle> Tutte;
  const SMP::Error_code status = SMP::parameterize(seam_mesh, Tutte(), border, uv);
  std::cout << "Surface_mesh_parameterization: " << SMP::get_error_message(status) << "\n";
  return status == SMP::OK ? 0 : 1;
}
