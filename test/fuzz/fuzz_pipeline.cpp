// libFuzzer target: gcparam's path from bytes to a map. The first byte picks
// the file format (and whether the soup is repaired), the others are the
// file; the file is read, prepared, validated, and when it is a closed or
// bordered surface of genus at least 1 its holomorphic one-forms are computed
// and the first one integrated. Built on demand by scripts/fuzz.sh (clang,
// -fsanitize=fuzzer,address,undefined), not by CMake.
//
// A finding is a sanitizer report, a crash, or a result reported valid that
// holds a NaN or an infinity (the target aborts then).

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/IO/read_polygon_soup_file.h>
#include <CGAL/Global_conformal_parameterization/prepare_polygon_soup.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;

namespace {

// Larger meshes only slow the search down: the reader and the validation see
// them whole, the solves do not.
constexpr std::size_t max_faces_solved = 3000;

void require(bool condition, const char* what)
{
  if(!condition)
  {
    std::fprintf(stderr, "fuzz_pipeline: %s\n", what);
    std::abort();
  }
}

// The file the reader reads, one per process (libFuzzer's -jobs run several).
const std::string& scratch_stem()
{
  static const std::string stem = [] {
    const char* directory = std::getenv("TMPDIR");
    return std::string(directory != nullptr ? directory : "/tmp") + "/gcp_fuzz_" + std::to_string(getpid());
  }();
  return stem;
}

void map_mesh(Mesh& mesh)
{
  GCP::Holomorphic_one_forms<Mesh, GCP::LDLT_solver_traits> forms(mesh);
  if(!forms.is_valid() || forms.number_of_forms() == 0)
    return;
  require(forms.period_matrix().allFinite(), "a valid result with a non-finite period matrix");
  Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
  first[0] = 1.;
  auto uv = mesh.add_property_map<halfedge_descriptor, Kernel::Point_2>("h:uv").first;
  forms.integrate(first, uv);
  for(halfedge_descriptor h : halfedges(mesh))
    if(!is_border(h, mesh))
      require(std::isfinite(uv[h].x()) && std::isfinite(uv[h].y()), "a UV coordinate is not finite");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1)
    return 0;
  static const char* const extensions[] = {".off", ".obj", ".ply", ".stl", ".ts"};
  const std::string path = scratch_stem() + extensions[data[0] % 5];
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  std::vector<Kernel::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  const GCP::File_read_report read = GCP::read_polygon_soup_file(path, points, polygons);
  std::remove(path.c_str());
  if(!read.is_valid())
    return 0;

  GCP::Soup_preparation_options options;
  options.repair = (data[0] & 8) != 0;
  options.components = GCP::Component_selection::LARGEST;
  std::vector<GCP::Prepared_soup<Kernel::Point_3> > soups;
  const GCP::Soup_preparation_report prepared = GCP::prepare_polygon_soup(points, polygons, soups, options);
  if(!prepared.is_valid())
    return 0;
  for(const GCP::Prepared_soup<Kernel::Point_3>& soup : soups)
  {
    if(soup.triangles.size() > max_faces_solved)
      continue;
    Mesh mesh;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soup.points, soup.triangles, mesh);
    map_mesh(mesh);
  }
  return 0;
}
