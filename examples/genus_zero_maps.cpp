// Conformal maps of genus-0 surfaces: a closed one to the unit sphere, a
// topological disk to the unit disk.
//
//   genus_zero_maps [CLOSED [DISK]]   (default: the bundled spot.obj and face.obj)
//
// A surface of genus 0 has no holomorphic one-form: Holomorphic_one_forms
// answers ERROR_NO_HOLOMORPHIC_FORMS, and these two functions map it instead.
// Both return a map without a flipped face, or an error code saying why not.

#include <CGAL/Global_conformal_parameterization/genus_zero_maps.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

void print(const char* what, const GCP::Genus_zero_map_result& result)
{
  if(result.code != GCP::Error_code::OK)
  {
    std::cout << what << ": " << GCP::get_error_message(result.code) << ": " << result.message << "\n";
    return;
  }
  std::cout << what << " (" << GCP::genus_zero_method_name(result.method) << "): " << result.distortion.flipped_faces
            << " flipped faces, mean angle error " << result.distortion.angle_mean_deg << " degrees\n";
}

int main(int argc, char** argv)
{
  const std::string closed_input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/spot.obj";
  const std::string disk_input = argc > 2 ? argv[2] : std::string(GCP_DATA_DIR) + "/face.obj";
  Mesh closed, disk;
  if(!CGAL::IO::read_polygon_mesh(closed_input, closed) || !CGAL::IO::read_polygon_mesh(disk_input, disk))
  {
    std::cerr << "cannot read " << closed_input << " or " << disk_input << "\n";
    return 1;
  }

  // One point of the unit sphere per vertex, centred (its images average to 0).
  auto sphere = closed.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:sphere").first;
  const GCP::Genus_zero_map_result on_sphere = GCP::conformal_map_to_sphere(closed, sphere);
  print("sphere map", on_sphere);

  // One UV point per corner, the border on the unit circle; the null vertex
  // lets the function choose the vertex mapped to the centre.
  auto uv = disk.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const GCP::Genus_zero_map_result on_disk =
    GCP::conformal_map_to_disk(disk, boost::graph_traits<Mesh>::null_vertex(), uv);
  print("disk map", on_disk);
  return on_sphere.code == GCP::Error_code::OK && on_disk.code == GCP::Error_code::OK ? 0 : 1;
}
