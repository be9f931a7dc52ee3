// The conformal atlas of a closed surface of genus g >= 2, and a geometry
// image of each of its charts.
//
//   atlas_geometry_image [INPUT [PREFIX]]   (default: the bundled double-torus.obj, double_torus)
//
// The atlas cuts the surface along g - 1 handle separators into g charts,
// one handle each, and maps each chart onto a parallelogram that it covers
// once (Gu & Yau, section 5). Each chart is then resampled on a 64 x 64 grid
// of its parallelogram: positions and normals (PREFIX_chartK_*.pfm) and the
// regular mesh they make (PREFIX_chartK.off).

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/geometry_image.h>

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
  const std::string input = argc > 1 ? argv[1] : std::string(GCP_DATA_DIR) + "/double-torus.obj";
  const std::string prefix = argc > 2 ? argv[2] : "double_torus";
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
  const GCP::Conformal_atlas<Mesh> atlas = forms.conformal_atlas(forms.most_uniform_form());
  if(atlas.code != GCP::Error_code::OK)
  {
    std::cerr << GCP::get_error_message(atlas.code) << ": " << atlas.message << "\n";
    return 1;
  }
  std::cout << "genus " << forms.genus() << ": " << atlas.charts.size() << " charts, " << atlas.separators.size()
            << " separators, transitions off translations by " << atlas.transition_residual << "\n";

  // The atlas's triangles as a mesh, with each corner's UV in its chart and each face's chart.
  Mesh refined;
  auto uv = refined.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  auto chart = refined.add_property_map<Mesh::Face_index, int>("f:chart", 0).first;
  if(GCP::branched_map_to_mesh(atlas.map, refined, uv, CGAL::parameters::face_patch_map(chart)) != GCP::Error_code::OK)
    return 1;

  for(std::size_t k = 0; k < atlas.charts.size(); ++k)
  {
    const GCP::Atlas_chart& c = atlas.charts[k];
    const GCP::Geometry_image image = GCP::sample_geometry_image(refined, uv, chart, int(k), c.domain, 64);
    Mesh grid;
    const std::string name = prefix + "_chart" + std::to_string(k);
    if(image.code != GCP::Error_code::OK || GCP::geometry_image_to_mesh(image, grid) != GCP::Error_code::OK ||
       !GCP::write_pfm(name + "_positions.pfm", image, GCP::Geometry_image_channel::POSITIONS) ||
       !GCP::write_pfm(name + "_normals.pfm", image, GCP::Geometry_image_channel::NORMALS) ||
       !CGAL::IO::write_polygon_mesh(name + ".off", grid, CGAL::parameters::stream_precision(17)))
    {
      std::cerr << "chart " << k << ": no geometry image written (" << image.message << ")\n";
      return 1;
    }
    std::cout << "chart " << k << ": " << c.faces << " faces, " << c.flipped_faces << " flipped, covers its "
              << "parallelogram " << c.covering << " times; " << image.number_of_valid_pixels << " of 64 x 64 pixels, "
              << name << ".off\n";
  }
  return 0;
}
