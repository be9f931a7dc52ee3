// Conformal geometry images (coverage of a periodic chart, samples on the
// surface, the rebuilt closed mesh, errors falling with the image size, the
// PFM files, a planar chart with a mask, bad input), maps branched at the
// zeros of their form, and the conformal atlas (one chart per handle, handle
// separators).

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/internal/flat_triangulation.h>
#include <CGAL/Global_conformal_parameterization/internal/lattice.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/geometry_image.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>
#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/locate.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Point_2> UV_map;
typedef Surface_mesh::Property_map<Surface_mesh::Face_index, int> Chart_map;
typedef std::array<double, 3> Vec;
using Catch::Matchers::WithinRel;

namespace {

const double pi = 3.14159265358979323846;

// A mesh with one chart (id 0, all faces) and its UVs.
struct Chart
{
  Surface_mesh mesh;
  UV_map uv;
  Chart_map chart;
  GCP::Chart_domain domain;

  Chart() = default;
  Chart(const Chart&) = delete; // the maps belong to `mesh`
  // Once the mesh is filled (the generators clear it, which drops property maps).
  void add_maps()
  {
    uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    chart = mesh.add_property_map<Surface_mesh::Face_index, int>("f:chart", 0).first;
  }
  GCP::Geometry_image sample(std::size_t n) const { return GCP::sample_geometry_image(mesh, uv, chart, 0, domain, n); }
  GCP::Geometry_image_errors errors(const GCP::Geometry_image& image) const
  {
    return GCP::geometry_image_errors(mesh, chart, 0, image);
  }
};

// The periodic chart of a genus-1 mesh: the integrated basis form, whose
// periods are 1 and tau.
void make_periodic_chart(Chart& c)
{
  c.add_maps();
  GCP::Holomorphic_one_forms<Surface_mesh> forms(c.mesh);
  REQUIRE(forms.is_valid());
  REQUIRE(forms.genus() == 1);
  REQUIRE(forms.integrate(Eigen::VectorXcd::Ones(1), c.uv) == GCP::Error_code::OK);
  c.domain.first_side = 1.;
  c.domain.second_side = forms.period_matrix()(0, 0);
  c.domain.periodic = true;
}

double vec_norm(const Vec& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double angle_degrees(const Vec& a, const Vec& b)
{
  const Vec c = {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  return 180. / pi * std::atan2(vec_norm(c), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

double longest_edge(const Surface_mesh& sm)
{
  double longest = 0.;
  for(auto e : edges(sm))
    longest = std::max(longest, std::sqrt(CGAL::squared_distance(sm.point(source(halfedge(e, sm), sm)),
                                                                  sm.point(target(halfedge(e, sm), sm)))));
  return longest;
}

// The rebuilt mesh of a periodic chart covered everywhere: valid, closed,
// genus 1, one vertex per pixel.
void check_rebuilt_torus(const GCP::Geometry_image& image)
{
  Surface_mesh rebuilt;
  REQUIRE(GCP::geometry_image_to_mesh(image, rebuilt) == GCP::Error_code::OK);
  CHECK(GCP::validate_triangle_mesh(rebuilt).is_valid());
  GCP::Surface_topology<Surface_mesh> topology(rebuilt);
  REQUIRE(topology.is_valid());
  CHECK(topology.is_closed());
  CHECK(topology.genus() == 1);
  CHECK(rebuilt.number_of_vertices() == image.size * image.size);
  CHECK(rebuilt.number_of_faces() == 2 * image.size * image.size);
}

// A PFM file read back: header fields and the raw floats, in file order.
struct Pfm
{
  std::string magic;
  std::size_t width = 0, height = 0;
  double scale = 0.;
  std::vector<float> values;
};

Pfm read_pfm(const std::string& filename)
{
  Pfm pfm;
  std::ifstream in(filename, std::ios::binary);
  REQUIRE(in);
  in >> pfm.magic >> pfm.width >> pfm.height >> pfm.scale;
  in.get(); // the single newline before the data
  const std::size_t channels = pfm.magic == "PF" ? 3 : 1;
  pfm.values.resize(channels * pfm.width * pfm.height);
  for(float& v : pfm.values)
  {
    unsigned char b[4];
    in.read(reinterpret_cast<char*>(b), 4);
    const std::uint32_t bits = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                               std::uint32_t(b[3]) << 24;
    std::memcpy(&v, &bits, 4);
  }
  REQUIRE(in);
  in.get();
  CHECK(in.eof()); // nothing after the pixels
  return pfm;
}

} // namespace

TEST_CASE("Torus of revolution: coverage, samples on the surface, closed rebuilt mesh, falling errors",
          "[geometry_image]")
{
  const double R = 2., r = 1.;
  Chart c;
  REQUIRE(GCP::make_torus_of_revolution(R, r, 96, 48, c.mesh));
  make_periodic_chart(c);
  // A sagitta bound: a triangle with edges <= h inscribed in a surface of
  // principal curvatures <= 1/r stays within h^2 / (8 r) of it (up to higher order).
  const double h = longest_edge(c.mesh);
  const double sagitta = h * h / (8. * r);

  double previous_hausdorff = std::numeric_limits<double>::infinity();
  double previous_normal = std::numeric_limits<double>::infinity();
  for(std::size_t n : {16, 32, 64})
  {
    INFO("N = " << n);
    const GCP::Geometry_image image = c.sample(n);
    REQUIRE(image.code == GCP::Error_code::OK);
    REQUIRE(image.size == n);
    CHECK(image.number_of_valid_pixels == n * n);
    CHECK_FALSE(image.reversed_orientation);
    double off_surface = 0., normal_angle = 0.;
    for(std::size_t p = 0; p < n * n; ++p)
    {
      REQUIRE(image.valid[p] == 1);
      REQUIRE(image.faces[p] < c.mesh.number_of_faces());
      const Vec& x = image.positions[p];
      const double rho = std::hypot(x[0], x[1]);
      off_surface = std::max(off_surface, std::abs(std::hypot(rho - R, x[2]) - r));
      const Vec exact_normal = {{(rho - R) * x[0] / rho, (rho - R) * x[1] / rho, x[2]}};
      CHECK_THAT(vec_norm(image.normals[p]), WithinRel(1., 1e-12));
      normal_angle = std::max(normal_angle, angle_degrees(image.normals[p], exact_normal));
    }
    INFO("largest distance to the torus " << off_surface << ", sagitta bound " << sagitta << ", edge " << h);
    CHECK(off_surface <= sagitta);
    // Interpolated vertex normals of a 96 x 48 torus are within half a degree of the exact normal.
    INFO("largest angle to the exact normal " << normal_angle);
    CHECK(normal_angle < 0.5);

    check_rebuilt_torus(image);
    const GCP::Geometry_image_errors e = c.errors(image);
    REQUIRE(e.code == GCP::Error_code::OK);
    INFO("Hausdorff " << e.hausdorff << " mean normal angle " << e.mean_normal_angle);
    CHECK(e.valid_pixels == n * n);
    CHECK(e.rebuilt_vertices == n * n);
    CHECK(e.rebuilt_faces == 2 * n * n);
    CHECK(e.hausdorff == std::max(e.image_to_input, e.input_to_image));
    CHECK(e.mean_normal_angle <= e.max_normal_angle);
    CHECK(e.hausdorff < previous_hausdorff);
    CHECK(e.mean_normal_angle < previous_normal);
    previous_hausdorff = e.hausdorff;
    previous_normal = e.mean_normal_angle;
  }
}

TEST_CASE("Swapped domain sides: clockwise chart, same rebuilt surface", "[geometry_image]")
{
  Chart c;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 96, 48, c.mesh));
  make_periodic_chart(c);
  const GCP::Geometry_image image = c.sample(32);
  const GCP::Geometry_image_errors e = c.errors(image);
  std::swap(c.domain.first_side, c.domain.second_side);
  const GCP::Geometry_image swapped = c.sample(32);
  REQUIRE(swapped.code == GCP::Error_code::OK);
  CHECK(swapped.reversed_orientation);
  // The swapped image is the transpose of the other one.
  for(std::size_t j = 0; j < 32; ++j)
    for(std::size_t i = 0; i < 32; ++i)
      REQUIRE(swapped.positions[swapped.index(i, j)] == image.positions[image.index(j, i)]);
  check_rebuilt_torus(swapped);
  const GCP::Geometry_image_errors s = c.errors(swapped);
  REQUIRE(s.code == GCP::Error_code::OK);
  // Reversed triangles would have normals at 180 degrees.
  CHECK_THAT(s.mean_normal_angle, WithinRel(e.mean_normal_angle, 1e-9));
  CHECK_THAT(s.hausdorff, WithinRel(e.hausdorff, 1e-9));
}

TEST_CASE("Non-rectangular lattices: twisted elliptic torus and the kitten", "[geometry_image]")
{
  Chart twisted;
  REQUIRE(GCP::make_twisted_elliptic_torus(2., 0.9, 0.5, 1, 96, 48, twisted.mesh));
  make_periodic_chart(twisted);
  const std::complex<double> tau = twisted.domain.second_side;
  INFO("tau " << tau);
  CHECK(std::abs(tau.real()) > 0.05); // the parallelogram is not a rectangle
  double previous = std::numeric_limits<double>::infinity();
  for(std::size_t n : {16, 32})
  {
    const GCP::Geometry_image image = twisted.sample(n);
    REQUIRE(image.code == GCP::Error_code::OK);
    CHECK(image.number_of_valid_pixels == n * n);
    check_rebuilt_torus(image);
    const GCP::Geometry_image_errors e = twisted.errors(image);
    REQUIRE(e.code == GCP::Error_code::OK);
    CHECK(e.hausdorff < previous);
    previous = e.hausdorff;
  }

  Chart kitten;
  REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/kitten.off", kitten.mesh));
  make_periodic_chart(kitten);
  const GCP::Geometry_image image = kitten.sample(32);
  REQUIRE(image.code == GCP::Error_code::OK);
  CHECK(image.number_of_valid_pixels == 32 * 32);
  check_rebuilt_torus(image);
}

TEST_CASE("PFM files read back identically, bottom row first", "[geometry_image]")
{
  Chart c;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 48, 24, c.mesh));
  make_periodic_chart(c);
  const std::size_t n = 16;
  GCP::Geometry_image image = c.sample(n);
  REQUIRE(image.code == GCP::Error_code::OK);
  image.valid[image.index(3, 5)] = 0; // to see it in the mask
  const std::string base = (std::filesystem::temp_directory_path() / "gcp_geometry_image_").string();
  for(GCP::Geometry_image_channel channel :
      {GCP::Geometry_image_channel::POSITIONS, GCP::Geometry_image_channel::NORMALS, GCP::Geometry_image_channel::MASK})
  {
    const std::string filename = base + std::to_string(int(channel)) + ".pfm";
    REQUIRE(GCP::write_pfm(filename, image, channel));
    const Pfm pfm = read_pfm(filename);
    std::remove(filename.c_str());
    const bool grey = channel == GCP::Geometry_image_channel::MASK;
    CHECK(pfm.magic == (grey ? "Pf" : "PF"));
    CHECK(pfm.width == n);
    CHECK(pfm.height == n);
    CHECK(pfm.scale == -1.);
    const auto& values = channel == GCP::Geometry_image_channel::NORMALS ? image.normals : image.positions;
    // File row k is image row j = k (PFM rows run bottom to top).
    for(std::size_t p = 0; p < n * n; ++p)
    {
      if(grey)
        REQUIRE(pfm.values[p] == (image.valid[p] ? 1.f : 0.f));
      else if(!image.valid[p])
        REQUIRE((pfm.values[3 * p] == 0.f && pfm.values[3 * p + 1] == 0.f && pfm.values[3 * p + 2] == 0.f));
      else
        for(int k = 0; k < 3; ++k)
          REQUIRE(pfm.values[3 * p + k] == float(values[p][k]));
    }
  }
}

TEST_CASE("Planar annulus on a bounding box: mask, exact samples, bordered rebuilt mesh", "[geometry_image]")
{
  const double r1 = 0.5, r2 = 1.;
  const std::size_t n_angular = 64, n = 40;
  Chart c;
  REQUIRE(GCP::make_planar_annulus(r1, r2, 8, n_angular, c.mesh));
  c.add_maps();
  for(auto h : halfedges(c.mesh))
    if(!is_border(h, c.mesh))
      put(c.uv, h, Point_2(c.mesh.point(target(h, c.mesh)).x(), c.mesh.point(target(h, c.mesh)).y()));
  c.domain.origin = {-1., -1.};
  c.domain.first_side = 2.;
  c.domain.second_side = {0., 2.};
  c.domain.periodic = false;
  const GCP::Geometry_image image = c.sample(n);
  REQUIRE(image.code == GCP::Error_code::OK);
  // The mesh is the annulus between two inscribed polygons of n_angular sides.
  const double inner_apothem = r1 * std::cos(pi / double(n_angular)), outer_apothem = r2 * std::cos(pi / double(n_angular));
  std::size_t valid = 0;
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t p = image.index(i, j);
      const std::complex<double> z = c.domain.point((i + 0.5) / double(n), (j + 0.5) / double(n));
      const double radius = std::abs(z);
      INFO("pixel " << i << ", " << j << " at radius " << radius);
      if(radius < inner_apothem - 1e-6 || radius > r2 + 1e-6)
        REQUIRE(image.valid[p] == 0);
      if(radius > r1 + 1e-6 && radius < outer_apothem - 1e-6)
        REQUIRE(image.valid[p] == 1);
      if(image.valid[p])
      {
        ++valid;
        // The chart is the identity of the plane: each sample is its pixel centre.
        CHECK(std::abs(image.positions[p][0] - z.real()) < 1e-12);
        CHECK(std::abs(image.positions[p][1] - z.imag()) < 1e-12);
        CHECK(image.positions[p][2] == 0.);
        CHECK(image.normals[p][2] == 1.);
      }
    }
  CHECK(image.number_of_valid_pixels == valid);

  Surface_mesh rebuilt;
  REQUIRE(GCP::geometry_image_to_mesh(image, rebuilt) == GCP::Error_code::OK);
  GCP::Surface_topology<Surface_mesh> topology(rebuilt);
  REQUIRE(topology.is_valid());
  CHECK(topology.genus() == 0);
  CHECK(topology.number_of_boundary_loops() == 2);
  const GCP::Geometry_image_errors e = c.errors(image);
  REQUIRE(e.code == GCP::Error_code::OK);
  CHECK(e.max_normal_angle < 1e-9);          // planar
  CHECK(e.image_to_input < 1e-12);           // the rebuilt mesh lies on the annulus...
  CHECK(e.input_to_image > 0.5 / double(n)); // ...but misses the partly covered border quads
  CHECK(e.valid_pixels == valid);
}

TEST_CASE("Geometry images: bad input gives an error code", "[geometry_image]")
{
  Chart c;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 24, 12, c.mesh));
  make_periodic_chart(c);
  for(std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(2), GCP::Geometry_image::max_size + 1})
  {
    INFO("N = " << n);
    const GCP::Geometry_image image = c.sample(n);
    CHECK(image.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
    CHECK_FALSE(image.message.empty());
    // A failed image is refused downstream.
    Surface_mesh out;
    CHECK(GCP::geometry_image_to_mesh(image, out) == GCP::Error_code::ERROR_WRONG_PARAMETER);
    CHECK(c.errors(image).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
    CHECK_FALSE(GCP::write_pfm("unused.pfm", image, GCP::Geometry_image_channel::POSITIONS));
  }
  CHECK(GCP::sample_geometry_image(c.mesh, c.uv, c.chart, 7, c.domain, 16).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(c.errors(c.sample(16)).code == GCP::Error_code::OK);
  CHECK(GCP::geometry_image_errors(c.mesh, c.chart, 7, c.sample(16)).code == GCP::Error_code::ERROR_WRONG_PARAMETER);

  const auto sample_with = [&c](const GCP::Chart_domain& domain) {
    return GCP::sample_geometry_image(c.mesh, c.uv, c.chart, 0, domain, 16).code;
  };
  GCP::Chart_domain degenerate = c.domain;
  degenerate.second_side = 2. * c.domain.first_side; // parallel sides
  CHECK(sample_with(degenerate) == GCP::Error_code::ERROR_WRONG_PARAMETER);
  degenerate.second_side = {std::nan(""), 1.};
  CHECK(sample_with(degenerate) == GCP::Error_code::ERROR_WRONG_PARAMETER);
  GCP::Chart_domain small_periods = c.domain; // periods far smaller than the faces
  small_periods.first_side *= 1e-3;
  small_periods.second_side *= 1e-3;
  CHECK(sample_with(small_periods) == GCP::Error_code::ERROR_WRONG_PARAMETER);

  put(c.uv, halfedge(*faces(c.mesh).begin(), c.mesh), Point_2(std::nan(""), 0.));
  CHECK(c.sample(16).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
}

// ---------------------------------------------------------------------------
// Maps branched at the zeros, and the conformal atlas.

namespace {

typedef GCP::Branched_map<Surface_mesh> Branched;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;

std::complex<double> to_complex(const Point_2& p) { return std::complex<double>(p.x(), p.y()); }

template <class Mesh>
bool read_mesh(const std::string& path, Mesh& mesh)
{
  return CGAL::IO::read_polygon_mesh(path, mesh) && !is_empty(mesh);
}

// Meshes of ../shared/data/meshes, when the folder is there.
std::string shared_mesh(const std::string& name)
{
  const std::string path = std::string(GCP_SHARED_DATA_DIR) + "/meshes/" + name;
  return std::filesystem::exists(path) ? path : std::string();
}

// The exact orientation of a triangle's image.
CGAL::Orientation orientation_of(const std::array<std::complex<double>, 3>& z)
{
  return CGAL::orientation(Point_2(z[0].real(), z[0].imag()), Point_2(z[1].real(), z[1].imag()),
                           Point_2(z[2].real(), z[2].imag()));
}

double area_3(const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r)
{
  const Vec a = {{q[0] - p[0], q[1] - p[1], q[2] - p[2]}}, b = {{r[0] - p[0], r[1] - p[1], r[2] - p[2]}};
  const Vec c = {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  return 0.5 * vec_norm(c);
}

// The triangles of a branched map as a Surface_mesh (vertex i and face t are
// those of the map), with the corner images and the charts.
struct Refined_mesh
{
  Surface_mesh mesh;
  UV_map uv;
  Chart_map chart;
  explicit Refined_mesh(const Branched& map)
  {
    uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    chart = mesh.add_property_map<Surface_mesh::Face_index, int>("f:chart", 0).first;
    REQUIRE(GCP::branched_map_to_mesh(map, mesh, uv, CGAL::parameters::face_patch_map(chart)) == GCP::Error_code::OK);
    REQUIRE(num_vertices(mesh) == map.number_of_vertices());
    REQUIRE(num_faces(mesh) == map.number_of_triangles());
  }
};

// What any branched map of a form on `input` must be: every triangle
// positive (exactly, as written), a valid refinement of the input (same
// topology, each input face the union of its triangles, the new vertices
// where their locations say), and zeros of total multiplicity 2g - 2 on a
// closed mesh.
void check_branched_map(const Surface_mesh& input, const Branched& map, bool closed, int genus)
{
  INFO(map.message);
  REQUIRE(map.code == GCP::Error_code::OK);
  REQUIRE(map.input_vertices.size() == input.number_of_vertices());
  REQUIRE(map.points.size() == map.input_vertices.size() + map.new_vertices.size());
  std::size_t flipped = 0;
  for(const auto& z : map.corner_uv)
    flipped += orientation_of(z) == CGAL::POSITIVE ? 0 : 1;
  CHECK(flipped == 0);
  CHECK(map.distortion.flipped_faces == 0);
  // A valid triangulation of the same surface.
  Refined_mesh refined(map);
  CHECK(GCP::validate_triangle_mesh(refined.mesh).is_valid());
  GCP::Surface_topology<Surface_mesh> topology(refined.mesh);
  REQUIRE(topology.is_valid());
  CHECK(topology.genus() == genus);
  CHECK(topology.is_closed() == closed);
  // New vertices are where their locations say; triangles tile their input faces.
  for(std::size_t i = 0; i < map.new_vertices.size(); ++i)
  {
    const auto& location = map.new_vertices[i];
    const Point_3 p = CGAL::Polygon_mesh_processing::construct_point(location, input);
    const std::array<double, 3>& q = map.points[map.input_vertices.size() + i];
    REQUIRE(std::abs(p.x() - q[0]) + std::abs(p.y() - q[1]) + std::abs(p.z() - q[2]) < 1e-9);
  }
  std::map<Surface_mesh::Face_index, double> covered;
  for(std::size_t t = 0; t < map.triangles.size(); ++t)
  {
    const auto& c = map.triangles[t];
    covered[map.triangle_faces[t]] += area_3(map.points[c[0]], map.points[c[1]], map.points[c[2]]);
  }
  for(auto f : faces(input))
  {
    const auto h = halfedge(f, input);
    auto p = [&](Surface_mesh::Vertex_index v) {
      const Point_3& x = input.point(v);
      return std::array<double, 3>{{x.x(), x.y(), x.z()}};
    };
    const double a = area_3(p(source(h, input)), p(target(h, input)), p(target(next(h, input), input)));
    REQUIRE_THAT(covered[f], WithinRel(a, 1e-9));
  }
  if(closed)
  {
    int total = 0;
    for(const auto& b : map.branch_points)
      total += b.multiplicity;
    CHECK(total == 2 * genus - 2);
  }
}

// Everything a user can check of an atlas from its outputs alone: g charts,
// each connected and a handle covering its parallelogram once, every face
// inside its chart's parallelogram, the charts meeting along the separators
// only and there by translations, each separator a closed edge path through
// its zeros, which are simple zeros of the map.
void check_atlas(const Surface_mesh& input, const GCP::Conformal_atlas<Surface_mesh>& atlas, int genus)
{
  INFO(atlas.message);
  REQUIRE(atlas.code == GCP::Error_code::OK);
  REQUIRE(int(atlas.charts.size()) == genus);
  CHECK(int(atlas.separators.size()) == genus - 1);
  CHECK(atlas.transition_residual < 1e-9);
  // The triangulation where the saddle connections are listed has the
  // 2g - 2 zeros and the flat vertices left as its vertices (Euler).
  if(genus > 1)
    CHECK(atlas.search.flat_triangles == std::size_t(8 * genus - 8) + 2 * atlas.search.flat_vertices_left);
  check_branched_map(input, atlas.map, true, genus);
  const Branched& map = atlas.map;
  REQUIRE(map.triangle_charts.size() == map.triangles.size());

  std::size_t total_faces = 0;
  for(std::size_t k = 0; k < atlas.charts.size(); ++k)
  {
    const GCP::Atlas_chart& c = atlas.charts[k];
    INFO("chart " << k);
    CHECK(std::abs(c.intersection_number) == 1);
    CHECK(c.domain.periodic);
    CHECK(c.domain.signed_area() > 0.);
    CHECK(std::abs(c.covering - 1.) < 1e-9); // the separators are cut exactly
    CHECK(c.flipped_faces == 0);
    CHECK(c.closure_residual < 1e-9);
    total_faces += c.faces;
  }
  CHECK(total_faces == map.triangles.size());

  Refined_mesh refined(map);
  const Surface_mesh& sm = refined.mesh;
  std::vector<std::size_t> counted(atlas.charts.size(), 0), reached(atlas.charts.size(), 0);
  std::vector<char> seen(sm.number_of_faces(), 0);
  for(auto f : faces(sm))
  {
    const int k = get(refined.chart, f);
    REQUIRE(k >= 0);
    REQUIRE(k < int(atlas.charts.size()));
    ++counted[std::size_t(k)];
    std::complex<double> centroid(0., 0.);
    for(auto h : halfedges_around_face(halfedge(f, sm), sm))
      centroid += to_complex(get(refined.uv, h)) / 3.;
    double s = 0., t = 0.;
    atlas.charts[std::size_t(k)].domain.coordinates(centroid, s, t);
    CHECK((s >= -1e-9 && s < 1. + 1e-9 && t >= -1e-9 && t < 1. + 1e-9));
    if(seen[std::size_t(f)])
      continue;
    std::vector<Surface_mesh::Face_index> stack(1, f);
    seen[std::size_t(f)] = 1;
    while(!stack.empty())
    {
      const auto g = stack.back();
      stack.pop_back();
      ++reached[std::size_t(k)];
      for(auto h : halfedges_around_face(halfedge(g, sm), sm))
      {
        const auto n = face(opposite(h, sm), sm);
        if(get(refined.chart, n) == k && !seen[std::size_t(n)])
        {
          seen[std::size_t(n)] = 1;
          stack.push_back(n);
        }
      }
    }
  }
  for(std::size_t k = 0; k < atlas.charts.size(); ++k)
  {
    CHECK(counted[k] == atlas.charts[k].faces);
    CHECK(reached[k] == atlas.charts[k].faces); // one flood fill reached all: connected
  }

  // Edges between charts are exactly the separator edges, and across each the
  // two charts' coordinates differ by one translation at both ends.
  std::set<std::pair<std::size_t, std::size_t> > separator_edges;
  std::map<std::size_t, int> zeros;
  for(const auto& b : map.branch_points)
    zeros[b.vertex] = b.multiplicity;
  for(const auto& s : atlas.separators)
  {
    REQUIRE(s.vertices.size() >= 2);
    CHECK(s.vertices.front() == s.first_zero);
    CHECK(std::find(s.vertices.begin(), s.vertices.end(), s.second_zero) != s.vertices.end());
    CHECK(zeros[s.first_zero] == 1);
    CHECK(zeros[s.second_zero] == 1);
    for(std::size_t i = 0; i < s.vertices.size(); ++i)
    {
      const std::size_t a = s.vertices[i], b = s.vertices[(i + 1) % s.vertices.size()];
      CHECK(halfedge(Surface_mesh::Vertex_index(Surface_mesh::size_type(a)),
                     Surface_mesh::Vertex_index(Surface_mesh::size_type(b)), sm).second);
      separator_edges.insert(std::make_pair(std::min(a, b), std::max(a, b)));
    }
  }
  std::size_t between_charts = 0;
  double largest_jump = 0.;
  for(auto h : halfedges(sm))
  {
    const auto t = opposite(h, sm);
    if(get(refined.chart, face(h, sm)) == get(refined.chart, face(t, sm)) || h > t)
      continue;
    ++between_charts;
    const std::size_t a = source(h, sm), b = target(h, sm);
    CHECK(separator_edges.count(std::make_pair(std::min(a, b), std::max(a, b))) == 1);
    const std::complex<double> at_a = to_complex(get(refined.uv, t)) - to_complex(get(refined.uv, prev(h, sm)));
    const std::complex<double> at_b = to_complex(get(refined.uv, prev(t, sm))) - to_complex(get(refined.uv, h));
    largest_jump = std::max(largest_jump, std::abs(at_a - at_b));
  }
  CHECK(between_charts == separator_edges.size());
  CHECK(largest_jump < 1e-9);
}

// The same atlas, bit for bit, from two computations on one input.
template <class Atlas, class Other_atlas>
void check_same_atlas(const Atlas& a, const Other_atlas& b)
{
  REQUIRE(a.code == GCP::Error_code::OK);
  REQUIRE(b.code == GCP::Error_code::OK);
  CHECK(a.map.triangles == b.map.triangles);
  CHECK(a.map.corner_uv == b.map.corner_uv);
  REQUIRE(a.separators.size() == b.separators.size());
  for(std::size_t k = 0; k < a.separators.size(); ++k)
    CHECK(a.separators[k].legs == b.separators[k].legs);
}

// The closed meshes of genus 2 to 12 of data/ and ../shared/data/meshes.
std::vector<std::string> closed_higher_genus_meshes()
{
  std::vector<std::string> paths{std::string(GCP_DATA_DIR) + "/eight.off", std::string(GCP_DATA_DIR) + "/double-torus.obj",
                                 std::string(GCP_DATA_DIR) + "/boot.obj"};
  for(const std::string name : {"3holes.off", "fertility.off", "botijo.obj"})
    if(!shared_mesh(name).empty())
      paths.push_back(shared_mesh(name));
  return paths;
}

// The first basis form (gcparam's default).
Eigen::VectorXcd first_basis_form(std::size_t n)
{
  Eigen::VectorXcd first = Eigen::VectorXcd::Zero(Eigen::Index(n));
  first[0] = 1.;
  return first;
}

} // namespace

TEST_CASE("Branched maps: no fold on any closed or bordered mesh of data/, zeros of total order 2g - 2", "[branched]")
{
  std::vector<std::string> paths;
  for(const std::string name : {"torus.obj", "kitten.off", "eight.off", "double-torus.obj", "chipped-torus.obj",
                                "half-torus.obj", "eight-hole.off", "boot.obj"})
    paths.push_back(std::string(GCP_DATA_DIR) + "/" + name);
  for(const std::string name : {"3holes.off", "fertility.off", "botijo.obj", "soccerball.obj", "bunny-holes.off"})
    if(!shared_mesh(name).empty())
      paths.push_back(shared_mesh(name));
  std::size_t folded = 0;
  for(const std::string& path : paths)
  {
    INFO(path);
    Surface_mesh sm;
    REQUIRE(read_mesh(path, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    // The first basis form and the most uniform one (real coefficients on a
    // bordered mesh, whose border then maps to horizontal segments).
    const std::vector<Eigen::VectorXcd> tried{first_basis_form(forms.number_of_forms()), forms.most_uniform_form()};
    if(forms.is_bordered())
      CHECK(tried[1].imag().isZero(0.));
    for(const Eigen::VectorXcd& c : tried)
    {
      const Branched map = forms.branched_map(c);
      check_branched_map(sm, map, !forms.is_bordered(), forms.genus());
      folded += map.folded_faces;
      // Where no face is split the map is that of integrate(), face for
      // face; with folds (or a vertex where the map turns three times), the
      // zeros inside faces are new vertices. The most uniform form of
      // boot.obj folds where no disk of its faces can be mapped again: its
      // map is solved again on the mesh with each face split into four.
      CHECK(map.refinements == (path.find("boot.obj") != std::string::npos && c == tried[1] ? 1u : 0u));
      UV_map plain = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:plain").first;
      GCP::Map_distortion d;
      REQUIRE(forms.integrate(c, plain, d) == GCP::Error_code::OK);
      CHECK(map.folded_faces >= d.flipped_faces);
      if(map.folded_faces > 0)
        CHECK(map.split_faces > 0);
      if(map.split_faces == 0)
      {
        REQUIRE(map.triangles.size() == sm.number_of_faces());
        for(std::size_t t = 0; t < map.triangles.size(); ++t)
        {
          const auto f = map.triangle_faces[t];
          for(auto h : halfedges_around_face(halfedge(f, sm), sm))
            for(int k = 0; k < 3; ++k)
              if(std::size_t(target(h, sm)) == map.triangles[t][std::size_t(k)])
                REQUIRE(std::abs(to_complex(get(plain, h)) - map.corner_uv[t][std::size_t(k)]) == 0.);
        }
      }
      sm.remove_property_map(plain);
    }
  }
  CHECK(folded > 0); // the meshes do have folds to repair
}

TEST_CASE("Genus 1: one chart covers the period parallelogram once", "[atlas]")
{
  Surface_mesh sm;
  GCP::Grid_triangulation irregular;
  irregular.jitter = 0.2;
  irregular.random_diagonals = true;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 48, 24, sm, irregular));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  const auto atlas = forms.conformal_atlas(Eigen::VectorXcd::Ones(1));
  check_atlas(sm, atlas, 1);
  const GCP::Atlas_chart& c = atlas.charts[0];
  CHECK(c.boundary_loops == 0);
  // The sides span the period lattice {1, tau}: same reduced modulus.
  const std::complex<double> tau = GCP::internal::reduce_modulus(forms.period_matrix()(0, 0));
  const std::complex<double> ratio = GCP::internal::reduce_modulus(c.domain.second_side / c.domain.first_side);
  CHECK(std::abs(ratio - tau) < 1e-9);
  CHECK(std::abs(std::abs(c.domain.first_side) - 1.) < 1e-9); // the shortest period of the basis form is its a-period
}

namespace {

// A mesh of the atlas tests: a file, or a pretzel of `genus` handles and
// `segments` segments around each.
struct Higher_genus_input
{
  std::string path;
  int genus = 0;
  std::size_t segments = 0;

  std::string name() const
  {
    return path.empty() ? "pretzel of genus " + std::to_string(genus) + ", " + std::to_string(segments) + " segments"
                        : path;
  }

  template <class Mesh>
  bool make(Mesh& mesh) const
  {
    return path.empty() ? GCP::make_pretzel(genus, segments, segments / 2, mesh) : read_mesh(path, mesh);
  }
};

} // namespace

TEST_CASE("The atlas of every closed mesh of genus 2 to 12 and of pretzels of genus 2 to 8, the same on Polyhedron_3",
          "[atlas]")
{
  std::vector<Higher_genus_input> inputs;
  for(const std::string& path : closed_higher_genus_meshes())
    inputs.push_back(Higher_genus_input{path});
  for(int g = 2; g <= 8; ++g)
    for(std::size_t n : {std::size_t(8), std::size_t(16)})
      inputs.push_back(Higher_genus_input{std::string(), g, n});
  for(const Higher_genus_input& input : inputs)
  {
    INFO(input.name());
    Surface_mesh sm;
    REQUIRE(input.make(sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    const Eigen::VectorXcd c = forms.most_uniform_form();
    // As gcparam does: the branched map, then the atlas. The most uniform
    // form of boot.obj folds on the input and is solved again on its
    // refinement; the object keeps that map for the atlas of the same form.
    const std::size_t refinements = forms.branched_map(c).refinements;
    CHECK(refinements == (input.path.find("boot.obj") != std::string::npos ? 1u : 0u));
    const auto atlas = forms.conformal_atlas(c);
    check_atlas(sm, atlas, forms.genus());
    if(atlas.coefficients == c)
      CHECK(atlas.map.refinements == refinements);
    else // the attempts after the given form's near steps ran two at a time: the same bits one at a time
    {
      const GCP::Sequential_scope alone;
      check_same_atlas(forms.conformal_atlas(c), atlas);
    }
    // A chart bounded by k separators is a torus with k slits.
    int slits = 0;
    double area = 0.;
    for(const auto& chart : atlas.charts)
    {
      slits += chart.boundary_loops;
      area += chart.flat_area;
    }
    CHECK(slits == 2 * (forms.genus() - 1));
    // The charts' flat areas add up to the area of the map of the form of the atlas.
    UV_map global = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:global_uv").first;
    REQUIRE(forms.integrate(atlas.coefficients, global) == GCP::Error_code::OK);
    double global_area = 0.;
    for(auto f : faces(sm))
    {
      const auto h = halfedge(f, sm);
      global_area += 0.5 * std::imag(std::conj(to_complex(get(global, h)) - to_complex(get(global, prev(h, sm)))) *
                                     (to_complex(get(global, next(h, sm))) - to_complex(get(global, prev(h, sm)))));
    }
    CHECK(std::abs(area - global_area) < 1e-9 * global_area);
    sm.remove_property_map(global);
    // The same bits on Polyhedron_3, whose atlas is asked for without the
    // branched map before it (so with no kept map to reuse).
    Polyhedron poly;
    REQUIRE(input.make(poly));
    GCP::Holomorphic_one_forms<Polyhedron> other(poly);
    REQUIRE((other.most_uniform_form() - c).norm() == 0.);
    check_same_atlas(other.conformal_atlas(c), atlas);
  }
}

// The separators belong to the surface, not to its mesh: fertility.off
// Loop-subdivided once (four times the faces, a slightly smoother surface)
// has its atlas with the same separator lengths, in units of the square
// root of the flat area, within 5% (measured: within 1.7%).
TEST_CASE("The atlas of a Loop-subdivided mesh: the same separators", "[atlas]")
{
  if(shared_mesh("fertility.off").empty())
    return;
  std::vector<double> lengths[2];
  for(int level = 0; level < 2; ++level)
  {
    INFO("Loop subdivision steps: " << level);
    Surface_mesh sm;
    REQUIRE(read_mesh(shared_mesh("fertility.off"), sm));
    if(level > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(level));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    const auto atlas = forms.conformal_atlas(forms.most_uniform_form());
    check_atlas(sm, atlas, forms.genus());
    double area = 0.;
    for(const auto& chart : atlas.charts)
      area += chart.flat_area;
    for(const auto& s : atlas.separators)
      lengths[level].push_back(std::abs(s.segment) / std::sqrt(area));
    std::sort(lengths[level].begin(), lengths[level].end());
  }
  REQUIRE(lengths[0].size() == lengths[1].size());
  for(std::size_t k = 0; k < lengths[0].size(); ++k)
    CHECK(std::abs(lengths[1][k] - lengths[0][k]) < 0.05 * lengths[0][k]);
}

TEST_CASE("Branched maps of a mirror-symmetric pretzel, whose zeros lie on its mirror", "[branched]")
{
  // make_pretzel(2, 80, 40), 102400 faces: the zeros of the first form are
  // on the rim, where the two sheets meet, and the branch point falls on
  // an edge of the disk's embedding up to the last digits; splitting the
  // face there instead of the edge made flat triangles, with either solver.
  Surface_mesh sm;
  REQUIRE(GCP::make_pretzel(2, 80, 40, sm));
  const GCP::Holomorphic_one_forms<Surface_mesh> cholesky(sm);
  const GCP::Holomorphic_one_forms<Surface_mesh, GCP::LDLT_solver_traits> ldlt(sm);
  REQUIRE(cholesky.is_valid());
  REQUIRE(ldlt.is_valid());
  for(const Branched& map : {cholesky.branched_map(first_basis_form(2)), ldlt.branched_map(first_basis_form(2))})
  {
    check_branched_map(sm, map, true, 2);
    CHECK(map.folded_faces > 0);
  }
}

// boot.obj (genus 12) has an atlas on the 41st form that
// `gcparam data/boot.obj --atlas --atlas-forms 60` tries near its most
// uniform one (5 of its 11 separators straight, 6 bent): its coefficients,
// as gcparam's report gives them, make the input here. Read by CGAL's OBJ
// reader instead of gcparam's polygon soup, the cut once failed there: the
// bends of one separator split faces that an earlier one had been traced
// through.
TEST_CASE("The atlas of boot.obj (genus 12) on a form near its most uniform one, with bent separators, the same on "
          "Polyhedron_3",
          "[atlas]")
{
  Surface_mesh sm;
  REQUIRE(read_mesh(std::string(GCP_DATA_DIR) + "/boot.obj", sm));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  const std::vector<std::complex<double> > coefficients{
      {-0.3458000628556619, -0.10949065098011186},
      {-0.304545973560225, 0.11384167187189423},
      {0.1536662664241247, 0.06950763686747037},
      {0.0890236724456281, 0.32365864305161807},
      {-0.006215387172895115, 0.13039268864378323},
      {0.08772444587457509, -0.03771093121110671},
      {-0.1455291308572178, -0.08207910940973563},
      {0.13028624909985242, -0.04383637344760099},
      {-0.31155000815425177, 0.17480408796493854},
      {-0.3151913409307473, 0.1315800525556535},
      {0.26674824247641854, -0.3155652517351028},
      {0.24631480850552512, -0.27008322306552907}};
  REQUIRE(coefficients.size() == forms.number_of_forms());
  Eigen::VectorXcd form(Eigen::Index(coefficients.size()));
  for(std::size_t k = 0; k < coefficients.size(); ++k)
    form[Eigen::Index(k)] = coefficients[k];
  GCP::Atlas_options one_form;
  one_form.forms_to_try = 1;
  const auto atlas = forms.conformal_atlas(form, one_form);
  check_atlas(sm, atlas, 12);
  std::size_t bent = 0;
  for(const auto& s : atlas.separators)
    bent += s.legs.size() > 1 ? 1 : 0;
  CHECK(bent > 0);
  Polyhedron poly;
  REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/boot.obj", poly));
  GCP::Holomorphic_one_forms<Polyhedron> other(poly);
  check_same_atlas(other.conformal_atlas(form, one_form), atlas);
}

// The last resort of the branched map: every face split into four at its
// edges' midpoints, the homology carried over. The refined mesh is the same
// surface, its carried cocycles are closed and have the input's exact
// intersection form, its cut leaves a disk, and its period matrix converges
// to the input's (the same forms, finer).
TEST_CASE("Midpoint refinement: the same surface, the same homology, the same forms", "[branched]")
{
  Surface_mesh sm;
  REQUIRE(read_mesh(std::string(GCP_DATA_DIR) + "/eight.off", sm));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  GCP::Surface_topology<Surface_mesh> topology(sm);
  REQUIRE(topology.is_valid());
  const GCP::internal::Topology_data& input = topology.data();
  GCP::internal::Midpoint_refinement level[2];
  REQUIRE(GCP::internal::refine_at_midpoints(input, {}, {}, level[0]));
  REQUIRE(GCP::internal::refine_at_midpoints(level[0].topology, level[0].input_face, level[0].corners, level[1]));
  Eigen::MatrixXcd previous = forms.period_matrix();
  double previous_change = std::numeric_limits<double>::infinity();
  for(const GCP::internal::Midpoint_refinement& r : level)
  {
    const GCP::internal::Indexed_mesh& m = r.topology.mesh;
    CHECK((long long)(m.number_of_vertices) - (long long)(m.number_of_edges) + (long long)(m.number_of_faces) ==
          input.euler_characteristic);
    // Every refined face lies in its input face, where its corners say.
    for(std::size_t f = 0; f < m.number_of_faces; ++f)
      for(int k = 0; k < 3; ++k)
      {
        const std::array<double, 3>& p = m.points[std::size_t(m.face_vertex[3 * f + std::size_t(k)])];
        std::array<double, 3> q{{0., 0., 0.}};
        for(int i = 0; i < 3; ++i)
          for(int j = 0; j < 3; ++j)
            q[std::size_t(j)] += r.corners[f][std::size_t(k)][std::size_t(i)] *
                                 input.mesh.points[std::size_t(input.mesh.face_vertex[3 * std::size_t(r.input_face[f]) + std::size_t(i)])][std::size_t(j)];
        REQUIRE(std::abs(p[0] - q[0]) + std::abs(p[1] - q[1]) + std::abs(p[2] - q[2]) < 1e-12);
      }
    // Closed cocycles with the input's intersection form.
    for(const std::vector<signed char>& z : r.topology.cocycles)
      for(std::size_t f = 0; f < m.number_of_faces; ++f)
      {
        int sum = 0;
        for(std::size_t h = 3 * f; h < 3 * f + 3; ++h)
          sum += int(m.halfedge_sign[h]) * int(z[std::size_t(m.halfedge_edge[h])]);
        REQUIRE(sum == 0);
      }
    const GCP::internal::Integer_matrix_type six_k =
      GCP::internal::six_times_wedge_matrix(m, r.topology.cocycles, r.topology.cocycle_supports);
    CHECK(six_k == 6 * input.intersection_form);
    // The forms solved on the refinement: the same period matrix up to the
    // discretization error, which falls with each refinement.
    GCP::internal::Holomorphic_basis basis;
    GCP::Default_solver_traits solver;
    std::string message;
    REQUIRE(GCP::internal::compute_holomorphic_basis(r.topology, solver, 0, false, [] { return true; }, false, basis,
                                                     message) == GCP::Error_code::OK);
    const double change = (basis.period_matrix - previous).norm();
    INFO("period matrix change " << change);
    CHECK(change < 0.05 * forms.period_matrix().norm());
    CHECK(change < previous_change);
    previous_change = change;
    previous = basis.period_matrix;
    // The cut leaves a disk: the integrated form closes on every edge but the cut.
    const Eigen::VectorXcd values = GCP::internal::combine_harmonic_forms(basis, r.topology, basis.normalization.col(0));
    const std::vector<std::complex<double> > uv =
      GCP::internal::integrate_over_fundamental_domain(m, r.topology.cut, values);
    for(std::size_t h = 0; h < 3 * m.number_of_faces; ++h)
    {
      const int t = m.twin[h];
      if(r.topology.cut[std::size_t(m.halfedge_edge[h])] || t == GCP::internal::no_index)
        continue;
      REQUIRE(std::abs(uv[h] - uv[std::size_t(GCP::internal::Indexed_mesh::next(t))]) < 1e-12);
    }
  }
}

TEST_CASE("The same atlas on Surface_mesh and Polyhedron_3, with or without the second thread", "[atlas]")
{
  std::vector<std::string> paths{std::string(GCP_DATA_DIR) + "/eight.off"};
  if(!shared_mesh("fertility.off").empty())
    paths.push_back(shared_mesh("fertility.off"));
  for(const std::string& path : paths)
  {
    INFO(path);
    Surface_mesh sm;
    Polyhedron poly;
    REQUIRE(read_mesh(path, sm));
    REQUIRE(CGAL::IO::read_polygon_mesh(path, poly));
    GCP::Holomorphic_options serial;
    serial.concurrent_topology = false;
    GCP::Holomorphic_one_forms<Surface_mesh> a(sm);
    GCP::Holomorphic_one_forms<Surface_mesh> b(sm, serial);
    GCP::Holomorphic_one_forms<Polyhedron> c(poly);
    const Eigen::VectorXcd form = a.most_uniform_form();
    REQUIRE((form - b.most_uniform_form()).norm() == 0.);
    REQUIRE((form - c.most_uniform_form()).norm() == 0.);
    const auto x = a.conformal_atlas(form);
    const auto y = b.conformal_atlas(form);
    const auto z = c.conformal_atlas(form);
    REQUIRE(x.code == GCP::Error_code::OK);
    REQUIRE(y.code == GCP::Error_code::OK);
    REQUIRE(z.code == GCP::Error_code::OK);
    CHECK(x.map.triangles == y.map.triangles);
    CHECK(x.map.triangles == z.map.triangles);
    CHECK(x.map.corner_uv == y.map.corner_uv);
    CHECK(x.map.corner_uv == z.map.corner_uv);
    CHECK(x.map.triangle_charts == z.map.triangle_charts);
    CHECK(x.map.points == z.map.points);
    REQUIRE(x.separators.size() == z.separators.size());
    for(std::size_t k = 0; k < x.separators.size(); ++k)
    {
      CHECK(x.separators[k].vertices == z.separators[k].vertices);
      CHECK(x.separators[k].segment == z.separators[k].segment);
    }
    for(std::size_t k = 0; k < x.charts.size(); ++k)
      CHECK(x.charts[k].covering == z.charts[k].covering);
  }
}

TEST_CASE("A chart of a genus-2 atlas resamples into a geometry image", "[atlas][geometry_image]")
{
  Surface_mesh sm;
  REQUIRE(read_mesh(std::string(GCP_DATA_DIR) + "/eight.off", sm));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  const auto atlas = forms.conformal_atlas(forms.most_uniform_form());
  REQUIRE(atlas.code == GCP::Error_code::OK);
  Refined_mesh refined(atlas.map);
  for(int k = 0; k < 2; ++k)
  {
    const GCP::Geometry_image image = GCP::sample_geometry_image(refined.mesh, refined.uv, refined.chart, k,
                                                                 atlas.charts[std::size_t(k)].domain, 32);
    REQUIRE(image.code == GCP::Error_code::OK);
    // The charts cover their parallelograms: every pixel is valid.
    CHECK(image.number_of_valid_pixels == 32 * 32);
  }
}

TEST_CASE("Saddle connections listed farther step by step are those listed at once, within a budget", "[atlas]")
{
  // A flat torus, an n x n grid on the lattice of 1 and e2 n, with three
  // vertices kept: every other one is taken out of the triangulation.
  namespace I = GCP::internal;
  const int n = 12;
  auto vertex = [n](int i, int j) { return (i % n) * n + j % n; };
  auto torus = [&](std::complex<double> e2) {
    const std::complex<double> e1(1. / n, 0.);
    I::Indexed_mesh m;
    m.number_of_vertices = std::size_t(n * n);
    m.number_of_faces = std::size_t(2 * n * n);
    std::vector<std::complex<double> > uv;
    for(int i = 0; i < n; ++i)
      for(int j = 0; j < n; ++j)
        for(const std::array<std::array<int, 2>, 3>& face :
            {std::array<std::array<int, 2>, 3>{{{{i, j}}, {{i + 1, j}}, {{i + 1, j + 1}}}},
             std::array<std::array<int, 2>, 3>{{{{i, j}}, {{i + 1, j + 1}}, {{i, j + 1}}}}})
          for(const std::array<int, 2>& corner : face)
          {
            m.face_vertex.push_back(vertex(corner[0], corner[1]));
            uv.push_back(double(corner[0]) * e1 + double(corner[1]) * e2);
          }
    std::map<std::pair<int, int>, int> halfedge;
    for(int h = 0; h < int(m.face_vertex.size()); ++h)
      halfedge[std::make_pair(m.source(h), m.target(h))] = h;
    for(int h = 0; h < int(m.face_vertex.size()); ++h)
      m.twin.push_back(halfedge.at(std::make_pair(m.target(h), m.source(h))));
    return I::Refined_map(m, uv);
  };
  std::vector<char> keep(std::size_t(n * n), 0);
  const int from = vertex(0, 0);
  keep[std::size_t(from)] = keep[std::size_t(vertex(4, 3))] = keep[std::size_t(vertex(7, 9))] = 1;
  const I::Refined_map map = torus(std::complex<double>(0.31 / n, 0.87 / n));
  const I::Flat_triangulation flat(map, keep);
  REQUIRE(flat.closed());
  CHECK(flat.number_of_faces() == 2 * (3 + flat.flat_vertices_left())); // Euler: F = 2V on a torus
  auto list = [&](const std::vector<double>& reaches) {
    I::Flat_triangulation::Listing listing;
    listing.from = from;
    std::vector<std::tuple<int, double, double> > found;
    double shorter = 0.;
    for(double reach : reaches)
    {
      flat.saddle_connections(listing, reach, [&](const I::Flat_triangulation::Connection& c) {
        CHECK(c.from == from);
        CHECK(keep[std::size_t(c.to)] == 1);
        CHECK(std::abs(c.holonomy) > shorter * (1. - 1e-12));
        CHECK(std::abs(c.holonomy) <= reach * (1. + 1e-12));
        found.emplace_back(c.to, c.holonomy.real(), c.holonomy.imag());
      });
      shorter = reach;
    }
    CHECK_FALSE(listing.over_budget);
    std::sort(found.begin(), found.end());
    return found;
  };
  const std::vector<std::tuple<int, double, double> > at_once = list({3.}), in_steps = list({0.75, 1.5, 3.});
  CHECK(at_once.size() > 30);
  CHECK(std::adjacent_find(at_once.begin(), at_once.end()) == at_once.end());
  CHECK(in_steps == at_once);

  // A thin torus (area 1e-3): millions of connections within 30 of
  // `from`, where the listing stops at its budget, and lists nothing farther.
  const I::Refined_map thin_map = torus(std::complex<double>(0.31 / n, 1e-3 / n));
  const I::Flat_triangulation thin(thin_map, keep);
  REQUIRE(thin.closed());
  I::Flat_triangulation::Listing listing;
  listing.from = from;
  std::size_t count = 0;
  thin.saddle_connections(listing, 30., [&](const I::Flat_triangulation::Connection&) { ++count; });
  CHECK(listing.over_budget);
  CHECK(listing.vertices_seen <= I::Flat_triangulation::max_vertices_seen + 1);
  CHECK(listing.crossings <= I::Flat_triangulation::max_crossings + 1);
  CHECK(count <= listing.vertices_seen + 3 * thin.number_of_faces()); // the spokes of `from` besides
  CHECK(listing.frontier.empty());
  thin.saddle_connections(listing, 60., [&](const I::Flat_triangulation::Connection&) { ++count; });
  CHECK(count <= listing.vertices_seen + 3 * thin.number_of_faces());
}

TEST_CASE("The atlas reports what it cannot do, and what it tried", "[atlas]")
{
  Surface_mesh bordered;
  REQUIRE(read_mesh(std::string(GCP_DATA_DIR) + "/chipped-torus.obj", bordered));
  GCP::Holomorphic_one_forms<Surface_mesh> forms(bordered);
  REQUIRE(forms.is_valid());
  const auto atlas = forms.conformal_atlas(Eigen::VectorXcd::Ones(Eigen::Index(forms.number_of_forms())));
  CHECK(atlas.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(!atlas.message.empty());

  Surface_mesh torus;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 16, 8, torus));
  GCP::Holomorphic_one_forms<Surface_mesh> torus_forms(torus);
  CHECK(torus_forms.conformal_atlas(Eigen::VectorXcd::Ones(2)).code == GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS);
  CHECK(torus_forms.branched_map(Eigen::VectorXcd::Ones(2)).code == GCP::Error_code::ERROR_WRONG_NUMBER_OF_COEFFICIENTS);
  GCP::Atlas_options no_search;
  no_search.search_doublings = -1;
  CHECK(torus_forms.conformal_atlas(Eigen::VectorXcd::Ones(1), no_search).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  GCP::Atlas_options no_forms;
  no_forms.forms_to_try = 0;
  CHECK(torus_forms.conformal_atlas(Eigen::VectorXcd::Ones(1), no_forms).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  Eigen::VectorXcd not_finite = Eigen::VectorXcd::Ones(1);
  not_finite[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(torus_forms.conformal_atlas(not_finite).code == GCP::Error_code::ERROR_INVALID_COEFFICIENTS);
  CHECK(torus_forms.conformal_atlas(Eigen::VectorXcd::Zero(1)).code == GCP::Error_code::ERROR_INVALID_COEFFICIENTS);

  // A search too short to meet a second zero: the message says what was tried.
  Surface_mesh eight;
  REQUIRE(read_mesh(std::string(GCP_DATA_DIR) + "/eight.off", eight));
  GCP::Holomorphic_one_forms<Surface_mesh> eight_forms(eight);
  GCP::Atlas_options short_search;
  short_search.search_length = 1e-6;
  short_search.forms_to_try = 3;
  const auto failed = eight_forms.conformal_atlas(eight_forms.most_uniform_form(), short_search);
  CHECK(failed.code == GCP::Error_code::ERROR_ATLAS_FAILED);
  CHECK(failed.search.forms_tried == 3);
  CHECK(failed.map.triangles.empty());
  INFO(failed.message);
  CHECK(failed.message.find("nor the 2 forms tried near it") != std::string::npos);
  CHECK(failed.message.find("null-homologous pairs (0 of them bent") != std::string::npos);
  // Only the given form gets the far steps (straight pairs 4 and 8 times as
  // far), after the near steps of the second form and before those of the third.
  const std::string far_label = "; the given form farther: ";
  const std::size_t near_second = failed.message.find("; form 2: "), near_third = failed.message.find("; form 3: "),
                    far_given = failed.message.find(far_label);
  CHECK(near_second != std::string::npos);
  CHECK(far_given != std::string::npos);
  CHECK(near_third != std::string::npos);
  CHECK(near_second < far_given);
  CHECK(far_given < near_third);
  CHECK(failed.message.find("farther", far_given + far_label.size()) == std::string::npos);
  {
    // The attempts after the given form's near steps, two at a time or one
    // at a time, tell the same story.
    const GCP::Sequential_scope alone;
    const auto again = eight_forms.conformal_atlas(eight_forms.most_uniform_form(), short_search);
    CHECK(again.message == failed.message);
    CHECK(again.search.saddle_connections == failed.search.saddle_connections);
    CHECK(again.search.separator_pairs == failed.search.separator_pairs);
  }
  GCP::Atlas_options no_shape;
  no_shape.separator_shapes = GCP::Separator_shapes(7);
  CHECK(eight_forms.conformal_atlas(eight_forms.most_uniform_form(), no_shape).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
}

// Bent separators (two arcs with the same polygonal image) are what the
// search adds where straight ones fail; on these meshes the straight ones
// suffice, so the bent ones are tested alone. On botijo.obj they give the
// atlas of the most uniform form itself, where the straight search needs
// a second form.
TEST_CASE("Bent separators alone: the atlas of genus 2, 3 and 5, the same on Polyhedron_3 and on one thread", "[atlas]")
{
  std::vector<std::string> paths{std::string(GCP_DATA_DIR) + "/eight.off", std::string(GCP_DATA_DIR) + "/double-torus.obj"};
  for(const std::string name : {"3holes.off", "botijo.obj"})
    if(!shared_mesh(name).empty())
      paths.push_back(shared_mesh(name));
  GCP::Atlas_options bent;
  bent.separator_shapes = GCP::Separator_shapes::BENT_ONLY;
  bent.forms_to_try = 1;
  for(const std::string& path : paths)
  {
    INFO(path);
    Surface_mesh sm;
    REQUIRE(read_mesh(path, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    const Eigen::VectorXcd form = forms.most_uniform_form();
    const auto atlas = forms.conformal_atlas(form, bent);
    check_atlas(sm, atlas, forms.genus());
    CHECK(atlas.search.bent_pairs == atlas.search.separator_pairs);
    std::size_t bends = 0;
    for(const auto& s : atlas.separators)
    {
      REQUIRE(s.legs.size() >= 2);
      bends += s.legs.size() - 1;
      std::complex<double> sum(0., 0.);
      for(const auto& leg : s.legs)
        sum += leg;
      CHECK(std::abs(sum - s.segment) <= 1e-12 * std::abs(s.segment));
    }
    // Each bend of a half is a vertex of the map, beside the crossings.
    CHECK(bends > 0);
    if(path.find("3holes") == std::string::npos)
      continue;
    Polyhedron poly;
    REQUIRE(CGAL::IO::read_polygon_mesh(path, poly));
    GCP::Holomorphic_one_forms<Polyhedron> other(poly);
    check_same_atlas(other.conformal_atlas(form, GCP::parameters::separator_shapes(GCP::Separator_shapes::BENT_ONLY)
                                                   .forms_to_try(std::size_t(1))),
                     atlas);
    // The candidates of half of the zeros are listed on a second thread:
    // on the calling thread alone, the same atlas.
    const GCP::Sequential_scope alone;
    check_same_atlas(forms.conformal_atlas(form, bent), atlas);
  }
}
