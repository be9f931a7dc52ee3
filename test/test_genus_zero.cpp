// Spheres and disks: one-to-one maps onto the unit sphere and the unit disk,
// checked on the output property maps with exact predicates, on tiny,
// needle-heavy and long meshes and on every genus-0 mesh of the data
// folders; their angle errors under refinement; the optimizer's guarantee.

#include <CGAL/Global_conformal_parameterization/genus_zero_maps.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/convex_hull_3.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef std::complex<double> Complex;

namespace {

const double pi = 3.14159265358979323846;

Surface_mesh from_soup(const std::vector<Point_3>& points, const std::vector<std::vector<std::size_t> >& faces)
{
  Surface_mesh sm;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, faces, sm);
  return sm;
}

Surface_mesh tetrahedron()
{
  return from_soup({Point_3(1, 1, 1), Point_3(1, -1, -1), Point_3(-1, 1, -1), Point_3(-1, -1, 1)},
                   {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}});
}

Surface_mesh octahedron()
{
  return from_soup({Point_3(1, 0, 0), Point_3(-1, 0, 0), Point_3(0, 1, 0), Point_3(0, -1, 0), Point_3(0, 0, 1),
                    Point_3(0, 0, -1)},
                   {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

// Two tetrahedra glued along a face: 5 vertices, 6 faces.
Surface_mesh bipyramid()
{
  return from_soup({Point_3(1, 0, 0), Point_3(-0.5, 0.866, 0), Point_3(-0.5, -0.866, 0), Point_3(0, 0, 1),
                    Point_3(0, 0, -1)},
                   {{0, 1, 3}, {1, 2, 3}, {2, 0, 3}, {1, 0, 4}, {2, 1, 4}, {0, 2, 4}});
}

// The 8-vertex cube, each square split along a diagonal: right triangles,
// whose cotangent weights vanish on the diagonals.
Surface_mesh cube()
{
  std::vector<Point_3> p;
  for(int i = 0; i < 8; ++i)
    p.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  return from_soup(p, {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                       {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}});
}

Surface_mesh icosahedron()
{
  const double t = (1. + std::sqrt(5.)) / 2.;
  return from_soup({Point_3(-1, t, 0), Point_3(1, t, 0), Point_3(-1, -t, 0), Point_3(1, -t, 0), Point_3(0, -1, t),
                    Point_3(0, 1, t), Point_3(0, -1, -t), Point_3(0, 1, -t), Point_3(t, 0, -1), Point_3(t, 0, 1),
                    Point_3(-t, 0, -1), Point_3(-t, 0, 1)},
                   {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                    {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}});
}

// A closed cylinder of radius 1 and the given length, capped by fans: long
// and thin, with needle triangles in the caps when `around` is large.
Surface_mesh capped_cylinder(double length, std::size_t around, std::size_t along)
{
  std::vector<Point_3> p;
  std::vector<std::vector<std::size_t> > f;
  for(std::size_t j = 0; j <= along; ++j)
    for(std::size_t i = 0; i < around; ++i)
    {
      const double a = 2. * pi * double(i) / double(around);
      p.emplace_back(std::cos(a), std::sin(a), length * double(j) / double(along));
    }
  for(std::size_t j = 0; j < along; ++j)
    for(std::size_t i = 0; i < around; ++i)
    {
      const std::size_t a = j * around + i, b = j * around + (i + 1) % around;
      f.push_back({a, b, b + around});
      f.push_back({a, b + around, a + around});
    }
  const std::size_t bottom = p.size(), top = p.size() + 1;
  p.emplace_back(0, 0, 0);
  p.emplace_back(0, 0, length);
  for(std::size_t i = 0; i < around; ++i)
  {
    f.push_back({bottom, (i + 1) % around, i});
    f.push_back({top, along * around + i, along * around + (i + 1) % around});
  }
  return from_soup(p, f);
}

// The convex hull of random points of the unit sphere, some in tight
// clusters (needles and very obtuse triangles), stretched along x.
Surface_mesh random_hull(unsigned seed, std::size_t n, double stretch)
{
  std::mt19937 generator(seed);
  std::normal_distribution<double> normal;
  std::vector<Point_3> points;
  while(points.size() < n)
  {
    Kernel::Vector_3 v(normal(generator), normal(generator), normal(generator));
    v = v / std::sqrt(v.squared_length());
    points.push_back(CGAL::ORIGIN + v);
    if(points.size() % 10 == 0) // a near twin
    {
      const Kernel::Vector_3 w = v + 1e-3 * Kernel::Vector_3(normal(generator), normal(generator), normal(generator));
      points.push_back(CGAL::ORIGIN + w / std::sqrt(w.squared_length()));
    }
  }
  Surface_mesh sm;
  CGAL::convex_hull_3(points.begin(), points.end(), sm);
  for(auto v : vertices(sm))
    sm.point(v) = Point_3(stretch * sm.point(v).x(), sm.point(v).y(), sm.point(v).z());
  return sm;
}

// A disk made of a fan of `n` triangles around one interior vertex.
Surface_mesh fan_disk(std::size_t n)
{
  std::vector<Point_3> p{Point_3(0.1, 0.05, 0.)};
  std::vector<std::vector<std::size_t> > f;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double a = 2. * pi * double(i) / double(n);
    p.emplace_back((1. + 0.3 * double(i % 2)) * std::cos(a), std::sin(a), 0.2 * double(i % 3));
    f.push_back({0, 1 + i, 1 + (i + 1) % n});
  }
  return from_soup(p, f);
}

// What the output map holds, checked with exact predicates: every chord
// triangle turns counterclockwise seen from outside, the sphere is covered
// once, the points are on it.
template <class Mesh, class SphereMap>
void require_one_to_one_on_sphere(const Mesh& mesh, const SphereMap& sphere)
{
  std::size_t wrong = 0;
  double solid = 0.;
  for(auto f : faces(mesh))
  {
    auto h = halfedge(f, mesh);
    const Point_3 a = get(sphere, target(h, mesh)), b = get(sphere, target(next(h, mesh), mesh)),
                  c = get(sphere, target(next(next(h, mesh), mesh), mesh));
    wrong += CGAL::orientation(Point_3(CGAL::ORIGIN), a, b, c) != CGAL::POSITIVE;
    const Kernel::Vector_3 u = a - CGAL::ORIGIN, v = b - CGAL::ORIGIN, w = c - CGAL::ORIGIN;
    solid += 2. * std::atan2(CGAL::determinant(u, v, w), 1. + u * v + v * w + w * u);
  }
  double off_sphere = 0.;
  for(auto v : vertices(mesh))
    off_sphere = std::max(off_sphere, std::abs(std::sqrt((get(sphere, v) - CGAL::ORIGIN).squared_length()) - 1.));
  CHECK(wrong == 0);
  CHECK(std::abs(solid - 4. * pi) < 1e-6);
  CHECK(off_sphere < 1e-12);
}

// Every face turns counterclockwise (exactly), boundary corners are on the
// unit circle, the others inside.
template <class Mesh, class UVMap>
void require_one_to_one_on_disk(const Mesh& mesh, const UVMap& uv)
{
  std::size_t wrong = 0, outside = 0;
  double off_circle = 0.;
  for(auto f : faces(mesh))
  {
    auto h = halfedge(f, mesh);
    const Point_2 a = get(uv, h), b = get(uv, next(h, mesh)), c = get(uv, next(next(h, mesh), mesh));
    wrong += CGAL::orientation(a, b, c) != CGAL::POSITIVE;
    for(auto g : CGAL::halfedges_around_face(h, mesh))
    {
      const double r = std::sqrt(CGAL::squared_distance(get(uv, g), Point_2(0, 0)));
      if(is_border(target(g, mesh), mesh))
        off_circle = std::max(off_circle, std::abs(r - 1.));
      else
        outside += !(r < 1.);
    }
  }
  CHECK(wrong == 0);
  CHECK(outside == 0);
  CHECK(off_circle < 1e-12);
}

GCP::Genus_zero_map_result map_and_check_sphere(const Surface_mesh& sm,
                                                const GCP::Genus_zero_map_options& options = {})
{
  auto sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), sm);
  const GCP::Genus_zero_map_result r = GCP::conformal_map_to_sphere(sm, sphere, options);
  INFO(r.message);
  REQUIRE(r.code == GCP::Error_code::OK);
  CHECK(r.distortion.flipped_faces == 0);
  require_one_to_one_on_sphere(sm, sphere);
  return r;
}

GCP::Genus_zero_map_result map_and_check_disk(const Surface_mesh& sm,
                                              const GCP::Genus_zero_map_options& options = {})
{
  auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), sm);
  const GCP::Genus_zero_map_result r =
    GCP::conformal_map_to_disk(sm, boost::graph_traits<Surface_mesh>::null_vertex(), uv, options);
  INFO(r.message);
  REQUIRE(r.code == GCP::Error_code::OK);
  CHECK(r.distortion.flipped_faces == 0);
  require_one_to_one_on_disk(sm, uv);
  return r;
}

} // namespace

TEST_CASE("Misuse: genus-0 options and centres out of range", "[genus0][misuse]")
{
  const Surface_mesh octa = octahedron();
  auto sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), octa);
  GCP::Genus_zero_map_options negative;
  negative.max_optimization_steps = -1;
  CHECK(GCP::conformal_map_to_sphere(octa, sphere, negative).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  GCP::Genus_zero_map_options not_a_number;
  not_a_number.optimization_tolerance = std::numeric_limits<double>::quiet_NaN();
  CHECK(GCP::conformal_map_to_sphere(octa, sphere, not_a_number).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  Surface_mesh disk;
  REQUIRE(GCP::make_planar_disk(1., 4, disk));
  auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), disk);
  CHECK(GCP::conformal_map_to_disk(disk, boost::graph_traits<Surface_mesh>::null_vertex(), uv, negative).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  // A centre that is not a vertex of the mesh; the wrong topology.
  CHECK(GCP::conformal_map_to_disk(disk, Surface_mesh::Vertex_index(num_vertices(disk) + 3), uv).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  auto octa_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), octa);
  CHECK(GCP::conformal_map_to_disk(octa, boost::graph_traits<Surface_mesh>::null_vertex(), octa_uv).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  auto disk_sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), disk);
  CHECK(GCP::conformal_map_to_sphere(disk, disk_sphere).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  // The same options as named parameters are read, and refused the same way.
  CHECK(GCP::conformal_map_to_sphere(octa, sphere, GCP::parameters::max_optimization_steps(-1)).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(GCP::conformal_map_to_sphere(octa, sphere,
                                     GCP::parameters::optimization_tolerance(std::numeric_limits<double>::quiet_NaN()))
          .code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(GCP::conformal_map_to_disk(disk, boost::graph_traits<Surface_mesh>::null_vertex(), uv,
                                   GCP::parameters::max_optimization_steps(-1))
          .code == GCP::Error_code::ERROR_WRONG_PARAMETER);
}

TEST_CASE("Genus-0 options as named parameters: the map of the options structure", "[genus0][parameters]")
{
  const Surface_mesh octa = octahedron();
  GCP::Genus_zero_map_options options;
  options.angle_optimization = GCP::Angle_optimization::ALWAYS;
  options.max_optimization_steps = 3;
  options.optimization_tolerance = 1e-3;
  auto by_struct = get(CGAL::dynamic_vertex_property_t<Point_3>(), octa);
  auto by_name = get(CGAL::dynamic_vertex_property_t<Point_3>(), octa);
  auto by_default = get(CGAL::dynamic_vertex_property_t<Point_3>(), octa);
  const GCP::Genus_zero_map_result r = GCP::conformal_map_to_sphere(octa, by_struct, options);
  const GCP::Genus_zero_map_result n = GCP::conformal_map_to_sphere(
    octa, by_name,
    GCP::parameters::angle_optimization(GCP::Angle_optimization::ALWAYS).max_optimization_steps(3).optimization_tolerance(
      1e-3));
  const GCP::Genus_zero_map_result d = GCP::conformal_map_to_sphere(octa, by_default);
  REQUIRE(r.code == GCP::Error_code::OK);
  REQUIRE(n.code == GCP::Error_code::OK);
  CHECK(n.optimization_steps == r.optimization_steps);
  CHECK(n.optimization_steps > 0);
  CHECK(n.optimization_steps < d.optimization_steps); // the default budget, 100 steps, goes further
  for(auto v : vertices(octa))
    CHECK(get(by_name, v) == get(by_struct, v));
}

TEST_CASE("Sphere maps of the smallest closed meshes", "[genus0]")
{
  for(const auto& named : {std::make_pair("tetrahedron", tetrahedron()), std::make_pair("octahedron", octahedron()),
                           std::make_pair("bipyramid", bipyramid()), std::make_pair("cube", cube()),
                           std::make_pair("icosahedron", icosahedron())})
  {
    SECTION(named.first)
    {
      const GCP::Genus_zero_map_result r = map_and_check_sphere(named.second);
      CHECK(r.collapsed_faces == 0);
      CHECK(std::isfinite(r.distortion.angle_mean_deg));
      CHECK(r.normalization_residual < 1e-9);
    }
  }
}

TEST_CASE("Optimized sphere maps of regular polyhedra have no angle error", "[genus0]")
{
  // Projected radially, a regular polyhedron's chord triangles are its faces.
  GCP::Genus_zero_map_options always;
  always.angle_optimization = GCP::Angle_optimization::ALWAYS;
  CHECK(map_and_check_sphere(tetrahedron(), always).distortion.angle_mean_deg < 1e-3);
  CHECK(map_and_check_sphere(octahedron(), always).distortion.angle_mean_deg < 1e-3);
  CHECK(map_and_check_sphere(icosahedron(), always).distortion.angle_mean_deg < 1e-3);
}

TEST_CASE("A Polyhedron_3 gets a one-to-one sphere map", "[genus0]")
{
  Polyhedron octa;
  const Surface_mesh sm = octahedron();
  CGAL::copy_face_graph(sm, octa);
  auto sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), octa);
  const GCP::Genus_zero_map_result r = GCP::conformal_map_to_sphere(octa, sphere);
  REQUIRE(r.code == GCP::Error_code::OK);
  require_one_to_one_on_sphere(octa, sphere);
}

TEST_CASE("Sphere maps of long and needle-heavy meshes", "[genus0]")
{
  for(double length : {4., 12., 30.})
  {
    INFO("cylinder of length " << length);
    const GCP::Genus_zero_map_result r = map_and_check_sphere(capped_cylinder(length, 24, std::size_t(3 * length)));
    CHECK(r.distortion.area_scale_min > 0.);
  }
  for(unsigned seed : {1u, 2u, 3u})
    for(double stretch : {1., 6.})
    {
      INFO("random hull " << seed << ", stretched " << stretch);
      map_and_check_sphere(random_hull(seed, 600, stretch));
    }
}

TEST_CASE("Disk maps of the smallest disks", "[genus0]")
{
  // Two triangles: no interior vertex, hence no centre; the boundary by arc length.
  const Surface_mesh two = from_soup({Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0)},
                                     {{0, 1, 2}, {0, 2, 3}});
  map_and_check_disk(two);
  // One interior vertex, which goes to 0.
  const GCP::Genus_zero_map_result fan = map_and_check_disk(fan_disk(7));
  CHECK(std::abs(fan.centre_image) < 1e-12);
  // A single triangle.
  map_and_check_disk(from_soup({Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0)}, {{0, 1, 2}}));
}

TEST_CASE("Every genus-0 mesh of the data folders maps one-to-one", "[genus0][data]")
{
  std::vector<std::string> folders{GCP_DATA_DIR};
  for(const char* sub : {"/meshes", "/real"})
    if(std::filesystem::is_directory(std::string(GCP_SHARED_DATA_DIR) + sub))
      folders.push_back(std::string(GCP_SHARED_DATA_DIR) + sub);
  std::size_t spheres = 0, disks = 0;
  for(const std::string& folder : folders)
    for(const auto& entry : std::filesystem::directory_iterator(folder))
    {
      const std::string path = entry.path().string();
      Surface_mesh sm;
      if(entry.path().extension() == ".md" || !CGAL::IO::read_polygon_mesh(path, sm))
        continue;
      GCP::Surface_topology<Surface_mesh> topology(sm);
      if(!topology.is_valid() || topology.genus() != 0 || topology.number_of_boundary_loops() > 1)
        continue;
      INFO(path);
      if(topology.is_closed())
      {
        map_and_check_sphere(sm);
        ++spheres;
      }
      else
      {
        map_and_check_disk(sm);
        ++disks;
      }
    }
  INFO(spheres << " spheres, " << disks << " disks");
  CHECK(spheres >= 3);
  CHECK(disks >= 1);
}

TEST_CASE("Sphere map of an icosphere: angle errors fall under refinement", "[genus0]")
{
  // Vertices on the unit sphere: mapping each to itself has no angle error.
  std::vector<double> linear, optimized;
  GCP::Genus_zero_map_options always;
  always.angle_optimization = GCP::Angle_optimization::ALWAYS;
  for(int level : {0, 1})
  {
    Surface_mesh sm;
    REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/sphere.obj", sm));
    if(level > 0)
      CGAL::Subdivision_method_3::Loop_subdivision(sm, CGAL::parameters::number_of_iterations(level));
    for(auto v : vertices(sm))
    {
      const Kernel::Vector_3 p = sm.point(v) - CGAL::ORIGIN;
      sm.point(v) = CGAL::ORIGIN + p / std::sqrt(p.squared_length());
    }
    const GCP::Genus_zero_map_result r = map_and_check_sphere(sm);
    CHECK(r.method == GCP::Genus_zero_method::LINEAR_CONFORMAL);
    CHECK(!r.angle_optimized);
    linear.push_back(r.distortion.angle_mean_deg);
    const GCP::Genus_zero_map_result best = map_and_check_sphere(sm, always);
    CHECK(best.angle_optimized);
    CHECK(best.conformal_energy <= best.conformal_energy_before);
    optimized.push_back(best.distortion.angle_mean_deg);
  }
  INFO("linear " << linear[0] << ", " << linear[1] << "; optimized " << optimized[0] << ", " << optimized[1]);
  CHECK(linear[0] < 0.6);
  CHECK(linear[1] < linear[0]);
  CHECK(optimized[0] < 0.01);
  CHECK(optimized[1] < 0.01);
}

TEST_CASE("Disk map of a round disk: close to a rotation, better under refinement", "[genus0]")
{
  std::vector<double> deviation;
  for(std::size_t rings : {10, 20, 40})
  {
    Surface_mesh sm;
    REQUIRE(GCP::make_planar_disk(1., rings, sm));
    auto uv = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    const GCP::Genus_zero_map_result r = GCP::conformal_map_to_disk(sm, *vertices(sm).begin(), uv);
    REQUIRE(r.code == GCP::Error_code::OK);
    require_one_to_one_on_disk(sm, uv);
    Complex rotation = 0.;
    for(auto h : halfedges(sm))
      if(!is_border(h, sm))
        rotation += Complex(uv[h].x(), uv[h].y()) *
                    std::conj(Complex(sm.point(target(h, sm)).x(), sm.point(target(h, sm)).y()));
    rotation /= std::abs(rotation);
    double worst = 0.;
    for(auto h : halfedges(sm))
      if(!is_border(h, sm))
      {
        const Point_3& p = sm.point(target(h, sm));
        worst = std::max(worst, std::abs(Complex(uv[h].x(), uv[h].y()) - rotation * Complex(p.x(), p.y())));
      }
    // The centre vertex goes to 0 exactly.
    const auto centre_halfedge = halfedge(*vertices(sm).begin(), sm);
    CHECK(std::abs(Complex(uv[centre_halfedge].x(), uv[centre_halfedge].y())) < 1e-12);
    deviation.push_back(worst);
  }
  INFO("deviation from a rotation: " << deviation[0] << ", " << deviation[1] << ", " << deviation[2]);
  CHECK(deviation[1] < deviation[0]);
  CHECK(deviation[2] < deviation[1]);
  CHECK(deviation[2] < 0.02);
}

TEST_CASE("Genus-0 maps refuse what they cannot map", "[genus0]")
{
  Surface_mesh torus;
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 16, 8, torus));
  auto sphere = get(CGAL::dynamic_vertex_property_t<Point_3>(), torus);
  CHECK(GCP::conformal_map_to_sphere(torus, sphere).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), torus);
  CHECK(GCP::conformal_map_to_disk(torus, boost::graph_traits<Surface_mesh>::null_vertex(), uv).code ==
        GCP::Error_code::ERROR_WRONG_PARAMETER);

  // A boundary vertex cannot be the centre.
  Surface_mesh disk;
  REQUIRE(GCP::make_planar_disk(1., 4, disk));
  auto disk_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), disk);
  auto boundary_vertex = *vertices(disk).begin();
  for(auto v : vertices(disk))
    if(is_border(v, disk))
      boundary_vertex = v;
  CHECK(GCP::conformal_map_to_disk(disk, boundary_vertex, disk_uv).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
}

TEST_CASE("The step bound finds the first time a triangle flattens", "[genus0][optimizer]")
{
  using GCP::internal::first_positive_root;
  // (1 - 2t)(1 - 4t) = 1 - 6t + 8t^2: first root 1/4.
  CHECK_THAT(first_positive_root(1., -6., 8., 0.), Catch::Matchers::WithinAbs(0.25, 1e-12));
  // A dip below 0 between two positive values: (t - 0.5)^2 - 0.01 has roots 0.4 and 0.6.
  CHECK_THAT(first_positive_root(0.24, -1., 1., 0.), Catch::Matchers::WithinAbs(0.4, 1e-12));
  // Positive on [0, 1].
  CHECK(std::isinf(first_positive_root(1., 1., 1., 1.)));
  // A cubic: (1 - t)(1 - 2t)(1 - 3t) = 1 - 6t + 11t^2 - 6t^3, first root 1/3.
  CHECK_THAT(first_positive_root(1., -6., 11., -6.), Catch::Matchers::WithinAbs(1. / 3., 1e-12));
}

TEST_CASE("Minimizing the conformal energy keeps every face oriented", "[genus0][optimizer]")
{
  namespace I = GCP::internal;
  // A disk mapped by a strongly shearing but one-to-one linear map, its
  // boundary held: the minimization lowers the energy and never folds.
  Surface_mesh sm;
  REQUIRE(GCP::make_planar_disk(1., 6, sm));
  GCP::Surface_topology<Surface_mesh> topology(sm);
  REQUIRE(topology.is_valid());
  const I::Indexed_mesh& m = topology.data().mesh;
  std::vector<I::Point_array> x(m.number_of_vertices);
  std::mt19937 generator(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  const std::vector<char> border = I::border_vertices(m);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
  {
    const double px = m.points[v][0], py = m.points[v][1];
    x[v] = I::Point_array{{px + 0.8 * py + (border[v] ? 0. : jitter(generator)), 0.4 * py, 0.}};
  }
  REQUIRE(I::count_image_orientations(m, I::Image_surface::PLANE, x).all_positive());
  const double before = I::mean_conformal_distortion(m, I::Image_surface::PLANE, x);
  GCP::Default_solver_traits solver;
  I::Conformal_energy_settings settings;
  const I::Conformal_energy_descent descent = I::minimize_conformal_energy(m, border, solver, settings, x);
  CHECK(descent.iterations > 0);
  CHECK(I::count_image_orientations(m, I::Image_surface::PLANE, x).all_positive());
  CHECK(I::mean_conformal_distortion(m, I::Image_surface::PLANE, x) < before);
  for(std::size_t v = 0; v < m.number_of_vertices; ++v)
    if(border[v]) // held fixed
      CHECK(x[v][0] == m.points[v][0] + 0.8 * m.points[v][1]);
}
