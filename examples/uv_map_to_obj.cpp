// The conformal map of a closed surface written as a textured OBJ file.
//
//   uv_map_to_obj [INPUT [OUTPUT]]   (default: the bundled genus-2 eight.off, eight_uv.obj)
//
// The most uniform holomorphic form is integrated into one UV point per
// corner. Its map branches at the 2g - 2 zeros of the form; branched_map()
// makes each zero a vertex, so that no triangle is flipped, and the refined
// triangles are written with their corners' UVs.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/IO/write_textured_obj.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/eight.off";
  const std::string output = argc > 2 ? argv[2] : "eight_uv.obj";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(input, mesh))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }
  GCP::Holomorphic_one_forms<Mesh> forms(mesh);
  if(!forms.is_valid())
  {
    std::cerr << GCP::get_error_message(forms.error_code()) << ": " << forms.error_message() << "\n";
    return 1;
  }

  // The form whose map stretches least unevenly, and its map branched at its zeros.
  const Eigen::VectorXcd form = forms.most_uniform_form();
  const GCP::Branched_map<Mesh> map = forms.branched_map(form);
  if(map.code != GCP::Error_code::OK)
  {
    std::cerr << GCP::get_error_message(map.code) << ": " << map.message << "\n";
    return 1;
  }
  std::cout << "genus " << forms.genus() << ": " << map.branch_points.size() << " zeros, " << map.split_faces
            << " input faces split, " << map.distortion.flipped_faces << " flipped faces, mean angle error "
            << map.distortion.angle_mean_deg << " degrees\n";

  // The refined triangles as a mesh with a UV per corner, then the OBJ file.
  Mesh refined;
  auto uv = refined.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  if(GCP::branched_map_to_mesh(map, refined, uv) != GCP::Error_code::OK || !GCP::write_textured_obj(output, refined, uv))
  {
    std::cerr << "cannot write " << output << "\n";
    return 1;
  }
  std::cout << refined.number_of_faces() << " triangles written to " << output << "\n";
  return 0;
}
