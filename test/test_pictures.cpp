// Pictures: the textured rendering of a parameterized torus (fit, checker,
// projection, markers), its UV layout, bad input, the PNG writer and the
// textured OBJ writer.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/draw_parameterization.h>
#include <CGAL/Global_conformal_parameterization/IO/write_png.h>
#include <CGAL/Global_conformal_parameterization/IO/write_textured_obj.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/property_map/function_property_map.hpp>
#include <catch2/catch.hpp>
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Surface_mesh;
typedef Surface_mesh::Property_map<Surface_mesh::Halfedge_index, Point_2> Uv_map;
typedef boost::graph_traits<Surface_mesh>::vertex_descriptor vertex_descriptor;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// A torus (R = 2, r = 1, 64 x 32 cells) with the UVs of its normalized holomorphic form.
struct Parameterized_torus
{
  Surface_mesh mesh;
  Uv_map uv;
  Parameterized_torus()
  {
    REQUIRE(GCP::make_torus_of_revolution(2., 1., 64, 32, mesh));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(mesh);
    REQUIRE(forms.is_valid());
    uv = mesh.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    REQUIRE(forms.integrate(Eigen::VectorXcd::Ones(1), uv) == GCP::Error_code::OK);
  }
};

const Parameterized_torus& torus()
{
  static const Parameterized_torus t;
  return t;
}

vertex_descriptor nearest_vertex(const Surface_mesh& sm, const Point_3& p)
{
  vertex_descriptor best = *vertices(sm).begin();
  for(vertex_descriptor v : vertices(sm))
    if(CGAL::squared_distance(sm.point(v), p) < CGAL::squared_distance(sm.point(best), p))
      best = v;
  return best;
}

bool is_background(const GCP::Rgb_image& image, int column, int row, const GCP::Render_options& options)
{
  return image.pixel(column, row) == options.background_color;
}

// Whether p is t * c for some t in (0, 1], to the rounding of 8-bit channels.
bool is_shade_of(const GCP::Rgb_color& p, const GCP::Rgb_color& c)
{
  const double t = double(p[2]) / double(c[2]);
  for(int k = 0; k < 3; ++k)
    if(std::abs(t * double(c[k]) - double(p[k])) > 1.5)
      return false;
  return t > 0. && t <= 1.;
}

bool is_red(const GCP::Rgb_color& p) { return p[0] > 150 && p[1] < 80 && p[2] < 80; }

// The red pixels of an image: their number and centroid (pixel centres).
struct Red_pixels
{
  std::size_t count = 0;
  double column = 0., row = 0.;
};

Red_pixels red_pixels(const GCP::Rgb_image& image)
{
  Red_pixels red;
  for(int row = 0; row < image.height; ++row)
    for(int column = 0; column < image.width; ++column)
      if(is_red(image.pixel(column, row)))
      {
        ++red.count;
        red.column += double(column) + 0.5;
        red.row += double(row) + 0.5;
      }
  if(red.count > 0)
  {
    red.column /= double(red.count);
    red.row /= double(red.count);
  }
  return red;
}

// The pixels that are not background: how many, and their bounding box.
struct Object_pixels
{
  std::size_t count = 0;
  int lo[2] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  int hi[2] = {-1, -1};
};

Object_pixels object_pixels(const GCP::Rgb_image& image, const GCP::Render_options& options)
{
  Object_pixels object;
  for(int row = 0; row < image.height; ++row)
    for(int column = 0; column < image.width; ++column)
      if(!is_background(image, column, row, options))
      {
        ++object.count;
        object.lo[0] = std::min(object.lo[0], column);
        object.hi[0] = std::max(object.hi[0], column);
        object.lo[1] = std::min(object.lo[1], row);
        object.hi[1] = std::max(object.hi[1], row);
      }
  return object;
}

// The object's box fills the frame minus the margins in one direction and
// stays within it in the other, to `slack` pixels, and is centred.
void check_fitted(const Object_pixels& object, const GCP::Render_options& options, double slack)
{
  const double width = object.hi[0] - object.lo[0] + 1, height = object.hi[1] - object.lo[1] + 1;
  const double room_x = (1. - 2. * options.margin) * options.width, room_y = (1. - 2. * options.margin) * options.height;
  INFO("object box " << width << " x " << height << " in a frame of " << room_x << " x " << room_y);
  CHECK(width <= room_x + slack);
  CHECK(height <= room_y + slack);
  CHECK(std::max(width - room_x, height - room_y) >= -slack);
  CHECK(std::abs(object.lo[0] + object.hi[0] + 1 - options.width) <= slack);
  CHECK(std::abs(object.lo[1] + object.hi[1] + 1 - options.height) <= slack);
}

// The numbers of pixels that are shades of the first, of the second, of neither checker color.
std::array<std::size_t, 3> checker_pixels(const GCP::Rgb_image& image, const GCP::Render_options& options)
{
  std::array<std::size_t, 3> counts = {{0, 0, 0}};
  for(int row = 0; row < image.height; ++row)
    for(int column = 0; column < image.width; ++column)
    {
      const GCP::Rgb_color p = image.pixel(column, row);
      if(p == options.background_color)
        continue;
      const bool a = is_shade_of(p, options.first_checker_color), b = is_shade_of(p, options.second_checker_color);
      ++counts[a ? 0 : b ? 1 : 2];
    }
  return counts;
}

} // namespace

TEST_CASE("Textured torus: fitted with its margins, both checker colors, deterministic", "[pictures]")
{
  const Parameterized_torus& t = torus();
  GCP::Render_options options;
  options.width = 400;
  options.height = 300;
  GCP::Rgb_image image;
  const GCP::Render_result result =
    GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>(), options, image);
  REQUIRE(result.code == GCP::Error_code::OK);
  REQUIRE(image.width == 400);
  REQUIRE(image.height == 300);
  REQUIRE(image.pixels.size() == 3 * 400 * 300);
  CHECK(result.faces_without_uv == 0);
  for(int column : {0, 399})
    for(int row : {0, 299})
      CHECK(is_background(image, column, row, options));

  // The object fills the frame minus the margins; every one of its pixels is
  // a shade of one of the two checker colors, in comparable amounts.
  const Object_pixels object = object_pixels(image, options);
  check_fitted(object, options, 1.);
  // An annulus seen at an angle fills well under its box, but more than a third of it.
  const double box = double(object.hi[0] - object.lo[0] + 1) * double(object.hi[1] - object.lo[1] + 1);
  CHECK(double(object.count) > 0.35 * box);
  CHECK(double(object.count) < 0.9 * box);
  const std::array<std::size_t, 3> checker = checker_pixels(image, options);
  INFO("checker colors: " << checker[0] << " and " << checker[1] << ", other " << checker[2]);
  CHECK(checker[2] == 0);
  CHECK(double(checker[0]) > 0.2 * double(object.count));
  CHECK(double(checker[1]) > 0.2 * double(object.count));

  GCP::Rgb_image again;
  REQUIRE(GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>(), options, again).code == GCP::Error_code::OK);
  CHECK(again.pixels == image.pixels);
}

TEST_CASE("Textured torus seen from above: projection, visible and hidden markers", "[pictures]")
{
  const Parameterized_torus& t = torus();
  GCP::Render_options options;
  options.width = options.height = 300;
  options.view_direction = {{0., 0., -1.}};
  options.up = {{0., 1., 0.}};
  GCP::Rgb_image plain;
  const GCP::Render_result result =
    GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>(), options, plain);
  REQUIRE(result.code == GCP::Error_code::OK);
  CHECK(result.camera.right == std::array<double, 3>{{1., 0., 0.}});
  CHECK(result.camera.towards_eye == std::array<double, 3>{{0., 0., 1.}});
  CHECK(red_pixels(plain).count == 0);

  // The torus spans [-3, 3]^2 in x and y: 240 pixels (80%) centred, x to the
  // right, y up, so the point (x, y) lands at column 150 + 40 x, row 150 - 40 y.
  CHECK_THAT(result.camera.scale, WithinRel(40., 1e-12));
  const std::array<double, 3> p = result.camera.project({{3., 0., 0.}});
  CHECK_THAT(p[0], WithinAbs(270., 1e-9));
  CHECK_THAT(p[1], WithinAbs(150., 1e-9));
  CHECK(!is_background(plain, 267, 150, options));
  CHECK(is_background(plain, 272, 150, options));
  CHECK(is_background(plain, 150, 150, options)); // the hole

  // (2, 0, 1) is on top of the tube and (2, 0, -1) right below it, hidden;
  // both land at (230, 150).
  const vertex_descriptor top = nearest_vertex(t.mesh, Point_3(2., 0., 1.));
  const vertex_descriptor bottom = nearest_vertex(t.mesh, Point_3(2., 0., -1.));
  REQUIRE(CGAL::squared_distance(t.mesh.point(top), Point_3(2., 0., 1.)) < 1e-20);
  REQUIRE(CGAL::squared_distance(t.mesh.point(bottom), Point_3(2., 0., -1.)) < 1e-20);

  GCP::Rgb_image marked;
  const GCP::Render_result visible = GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>{top},
                                                               options, marked);
  REQUIRE(visible.code == GCP::Error_code::OK);
  CHECK(visible.drawn_markers == 1);
  const Red_pixels red = red_pixels(marked);
  const double disk = 3.14159265358979 * options.marker_radius * options.marker_radius;
  INFO(red.count << " red pixels around (" << red.column << ", " << red.row << ")");
  CHECK(double(red.count) > 0.8 * disk);
  CHECK(double(red.count) < 1.2 * disk);
  CHECK_THAT(red.column, WithinAbs(230., 0.5));
  CHECK_THAT(red.row, WithinAbs(150., 0.5));

  GCP::Rgb_image hidden;
  const GCP::Render_result behind = GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>{bottom},
                                                              options, hidden);
  REQUIRE(behind.code == GCP::Error_code::OK);
  CHECK(behind.drawn_markers == 0);
  CHECK(hidden.pixels == plain.pixels);
}

TEST_CASE("Genus 2 and bordered data meshes: both pictures, zeros marked", "[pictures]")
{
  for(const char* name : {"eight.off", "chipped-torus.obj"})
  {
    INFO(name);
    Surface_mesh sm;
    REQUIRE(CGAL::IO::read_polygon_mesh(std::string(GCP_DATA_DIR) + "/" + name, sm));
    GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
    REQUIRE(forms.is_valid());
    Eigen::VectorXcd coefficients = Eigen::VectorXcd::Zero(Eigen::Index(forms.number_of_forms()));
    coefficients[0] = 1.;
    Uv_map uv = sm.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
    REQUIRE(forms.integrate(coefficients, uv) == GCP::Error_code::OK);
    std::vector<GCP::Holomorphic_one_forms<Surface_mesh>::Zero_point> zero_points;
    REQUIRE(forms.zeros(coefficients, zero_points) == GCP::Error_code::OK);
    std::vector<vertex_descriptor> zeros;
    for(const auto& zero : zero_points)
      zeros.push_back(zero.vertex);

    GCP::Render_options options;
    options.width = 320;
    options.height = 240;
    GCP::Rgb_image image;
    const GCP::Render_result plain = GCP::render_textured_mesh(sm, uv, std::vector<vertex_descriptor>(), options, image);
    REQUIRE(plain.code == GCP::Error_code::OK);
    CHECK(plain.faces_without_uv == 0);
    const Object_pixels object = object_pixels(image, options);
    check_fitted(object, options, 1.);
    const std::array<std::size_t, 3> checker = checker_pixels(image, options);
    INFO("checker colors: " << checker[0] << " and " << checker[1] << ", other " << checker[2]);
    CHECK(checker[2] == 0);
    CHECK(double(checker[0]) > 0.05 * double(object.count));
    CHECK(double(checker[1]) > 0.05 * double(object.count));

    const GCP::Render_result marked = GCP::render_textured_mesh(sm, uv, zeros, options, image);
    REQUIRE(marked.code == GCP::Error_code::OK);
    CHECK(marked.drawn_markers <= zeros.size());
    CHECK((red_pixels(image).count > 0) == (marked.drawn_markers > 0));

    // The outline reaches 1.25 pixels beyond the fitted box.
    const GCP::Render_result layout = GCP::render_uv_layout(sm, uv, options, image);
    REQUIRE(layout.code == GCP::Error_code::OK);
    check_fitted(object_pixels(image, options), options, 4.);
  }
}

TEST_CASE("Pictures reject bad input with an error code", "[pictures]")
{
  const Parameterized_torus& t = torus();
  const std::vector<vertex_descriptor> none;
  GCP::Render_options options;
  options.width = options.height = 64;
  GCP::Rgb_image image;

  Surface_mesh empty;
  auto empty_uv = empty.add_property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  CHECK(GCP::render_textured_mesh(empty, empty_uv, none, options, image).code == GCP::Error_code::ERROR_EMPTY_MESH);
  CHECK(GCP::render_uv_layout(empty, empty_uv, options, image).code == GCP::Error_code::ERROR_EMPTY_MESH);
  CHECK(image.pixels.empty());

  for(int size : {0, -5, 100000})
  {
    GCP::Render_options bad = options;
    bad.width = size;
    const GCP::Render_result r = GCP::render_textured_mesh(t.mesh, t.uv, none, bad, image);
    CHECK(r.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
    CHECK(!r.message.empty());
    CHECK(GCP::render_uv_layout(t.mesh, t.uv, bad, image).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  }
  GCP::Render_options zero = options;
  zero.width = zero.height = 0;
  CHECK(GCP::render_textured_mesh(t.mesh, t.uv, none, zero, image).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(image.width == 0);
  CHECK(image.pixels.empty());

  GCP::Render_options parallel = options;
  parallel.view_direction = {{0., 0., 1.}};
  parallel.up = {{0., 0., -2.}};
  CHECK(GCP::render_textured_mesh(t.mesh, t.uv, none, parallel, image).code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  GCP::Render_options nan_view = options;
  nan_view.view_direction[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(GCP::render_textured_mesh(t.mesh, t.uv, none, nan_view, image).code == GCP::Error_code::ERROR_WRONG_PARAMETER);

  // A NaN point is an error; a NaN UV leaves its face untextured (textured
  // picture) or out (layout).
  Surface_mesh copy = t.mesh;
  Uv_map copy_uv = copy.property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  copy_uv[halfedge(*faces(copy).begin(), copy)] = Point_2(nan, 0.);
  const GCP::Render_result untextured = GCP::render_textured_mesh(copy, copy_uv, none, options, image);
  CHECK(untextured.code == GCP::Error_code::OK);
  CHECK(untextured.faces_without_uv == 1);
  CHECK(GCP::render_uv_layout(copy, copy_uv, options, image).faces_without_uv == 1);
  for(auto h : halfedges(copy))
    copy_uv[h] = Point_2(nan, nan);
  CHECK(GCP::render_uv_layout(copy, copy_uv, options, image).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
  copy.point(*vertices(copy).begin()) = Point_3(0., nan, 0.);
  const GCP::Render_result non_finite = GCP::render_textured_mesh(copy, copy_uv, none, options, image);
  CHECK(non_finite.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
  CHECK(!non_finite.message.empty());

  // Finite coordinates so large that the fit overflows are refused too.
  Surface_mesh huge = t.mesh;
  Uv_map huge_uv = huge.property_map<Surface_mesh::Halfedge_index, Point_2>("h:uv").first;
  huge.point(*vertices(huge).begin()) = Point_3(1e308, 1e308, 1e308);
  huge.point(*std::next(vertices(huge).begin())) = Point_3(-1e308, -1e308, -1e308);
  CHECK(GCP::render_textured_mesh(huge, huge_uv, none, options, image).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
  huge_uv[halfedge(*faces(huge).begin(), huge)] = Point_2(1e308, 0.);
  huge_uv[opposite(halfedge(*faces(huge).begin(), huge), huge)] = Point_2(-1e308, 0.);
  CHECK(GCP::render_uv_layout(huge, huge_uv, options, image).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);

  GCP::Uv_layout_overlay overlay;
  overlay.markers.push_back(std::complex<double>(nan, 0.));
  CHECK(GCP::render_uv_layout(t.mesh, t.uv, CGAL::Constant_property_map<Surface_mesh::Face_index, int>(0), overlay,
                              options, image).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
}

TEST_CASE("UV layout of the torus: fitted, covers the area of its triangles, overlay on top", "[pictures]")
{
  const Parameterized_torus& t = torus();
  GCP::Render_options options;
  options.width = 600;
  options.height = 500;
  GCP::Rgb_image image;
  const GCP::Render_result result = GCP::render_uv_layout(t.mesh, t.uv, options, image);
  REQUIRE(result.code == GCP::Error_code::OK);

  // The box of the UVs and the area of the UV triangles.
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  double area = 0.;
  for(auto f : faces(t.mesh))
  {
    const auto h = halfedge(f, t.mesh);
    const Point_2 a = t.uv[h], b = t.uv[next(h, t.mesh)], c = t.uv[prev(h, t.mesh)];
    area += std::abs(CGAL::area(a, b, c));
    for(const Point_2& q : {a, b, c})
    {
      lo[0] = std::min(lo[0], q.x());
      hi[0] = std::max(hi[0], q.x());
      lo[1] = std::min(lo[1], q.y());
      hi[1] = std::max(hi[1], q.y());
    }
  }
  const double scale = std::min(0.8 * options.width / (hi[0] - lo[0]), 0.8 * options.height / (hi[1] - lo[1]));
  CHECK_THAT(result.camera.scale, WithinRel(scale, 1e-12));

  // The covered fraction of the fitted box is that of the triangles: without
  // edges, pixel centres sample the layout to within a small fraction of its
  // perimeter (in pixels); the outline then adds a band of about one pixel
  // outside it (half its width plus the antialiasing).
  // The perimeter of the layout: the sides of the faces across which the UVs
  // jump (elsewhere they agree to round-off).
  double perimeter = 0.;
  for(auto h : halfedges(t.mesh))
  {
    const auto o = opposite(h, t.mesh);
    if(CGAL::squared_distance(t.uv[h], t.uv[prev(o, t.mesh)]) > 1e-18 ||
       CGAL::squared_distance(t.uv[prev(h, t.mesh)], t.uv[o]) > 1e-18)
      perimeter += std::sqrt(CGAL::squared_distance(t.uv[h], t.uv[prev(h, t.mesh)]));
  }
  const double box_pixels = (hi[0] - lo[0]) * (hi[1] - lo[1]) * scale * scale;
  const double expected = area / ((hi[0] - lo[0]) * (hi[1] - lo[1]));
  const auto covered_fraction = [&](const GCP::Rgb_image& picture) {
    std::size_t covered = 0;
    for(int row = 0; row < options.height; ++row)
      for(int column = 0; column < options.width; ++column)
        covered += is_background(picture, column, row, options) ? 0 : 1;
    return double(covered) / box_pixels;
  };
  const double outlined = covered_fraction(image);
  GCP::Render_options bare = options;
  bare.draw_edges = false;
  bare.outline_width = 0.;
  GCP::Rgb_image fill;
  REQUIRE(GCP::render_uv_layout(t.mesh, t.uv, bare, fill).code == GCP::Error_code::OK);
  const double filled = covered_fraction(fill);
  const double band = perimeter * scale / box_pixels; // one pixel along the perimeter, as a fraction of the box
  INFO("box of " << box_pixels << " pixels, perimeter " << perimeter * scale << " pixels, expected fraction "
       << expected << ", filled " << filled << ", outlined " << outlined);
  CHECK_THAT(filled, WithinAbs(expected, 0.05 * band));
  CHECK(outlined - filled > 0.5 * band);
  CHECK(outlined - filled < 1.5 * band);

  // Two charts, a domain around the layout and a marker at its centre: the
  // fit takes in the domain, whose sides and the marker are drawn on top.
  const int half = int(num_faces(t.mesh)) / 2;
  const auto chart = boost::make_function_property_map<Surface_mesh::Face_index>(
    [half](Surface_mesh::Face_index f) { return int(f) < half ? 0 : 1; });
  GCP::Uv_layout_overlay overlay;
  GCP::Chart_domain domain;
  const double w = hi[0] - lo[0], h = hi[1] - lo[1];
  domain.origin = std::complex<double>(lo[0] - 0.25 * w, lo[1] - 0.25 * h);
  domain.first_side = std::complex<double>(1.5 * w, 0.);
  domain.second_side = std::complex<double>(0., 1.5 * h);
  overlay.domains.push_back(domain);
  const std::complex<double> centre = domain.point(0.5, 0.5);
  overlay.markers.push_back(centre);
  GCP::Rgb_image decorated;
  GCP::Render_options plain = options;
  plain.draw_edges = false;
  const GCP::Render_result with_overlay = GCP::render_uv_layout(t.mesh, t.uv, chart, overlay, plain, decorated);
  REQUIRE(with_overlay.code == GCP::Error_code::OK);
  CHECK_THAT(with_overlay.camera.scale, WithinRel(scale / 1.5, 1e-12));
  std::size_t in_chart[2] = {0, 0};
  for(int row = 0; row < options.height; ++row)
    for(int column = 0; column < options.width; ++column)
      for(int c : {0, 1})
        in_chart[c] += decorated.pixel(column, row) == GCP::chart_color(c) ? 1 : 0;
  CHECK(GCP::chart_color(0) != GCP::chart_color(1));
  CHECK(in_chart[0] > 1000);
  CHECK(in_chart[1] > 1000);
  const std::array<double, 3> mid_side =
    with_overlay.camera.project({{domain.point(0.5, 0.).real(), domain.point(0.5, 0.).imag(), 0.}});
  CHECK(!is_background(decorated, int(mid_side[0]), int(mid_side[1]), options));
  CHECK(is_background(decorated, int(mid_side[0]), int(mid_side[1]) + 4, options));
  const Red_pixels red = red_pixels(decorated);
  const std::array<double, 3> m = with_overlay.camera.project({{centre.real(), centre.imag(), 0.}});
  CHECK(red.count > 0);
  CHECK_THAT(red.column, WithinAbs(m[0], 0.5));
  CHECK_THAT(red.row, WithinAbs(m[1], 0.5));
}

TEST_CASE("write_png fails cleanly on an unwritable path and round-trips pixels", "[pictures]")
{
  const Parameterized_torus& t = torus();
  GCP::Render_options options;
  options.width = 160;
  options.height = 120;
  GCP::Rgb_image image;
  REQUIRE(GCP::render_textured_mesh(t.mesh, t.uv, std::vector<vertex_descriptor>(), options, image).code == GCP::Error_code::OK);

  std::string error;
  CHECK(!GCP::write_png("/nonexistent-directory/picture.png", image, error));
  CHECK(!error.empty());
  error.clear();
  CHECK(!GCP::write_png((std::filesystem::temp_directory_path() / "gcp_empty.png").string(), GCP::Rgb_image(), error));
  CHECK(!error.empty());

  const std::string path = (std::filesystem::temp_directory_path() / "gcp_picture_round_trip.png").string();
  error.clear();
  REQUIRE(GCP::write_png(path, image, error));
  CHECK(error.empty());
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  REQUIRE(png_image_begin_read_from_file(&png, path.c_str()) != 0);
  CHECK(png.width == 160);
  CHECK(png.height == 120);
  png.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> pixels(PNG_IMAGE_SIZE(png));
  REQUIRE(png_image_finish_read(&png, nullptr, pixels.data(), 0, nullptr) != 0);
  CHECK(pixels == image.pixels);
  std::remove(path.c_str());
}

TEST_CASE("write_textured_obj writes one vt per corner that reads back exactly", "[pictures][obj]")
{
  const Parameterized_torus& t = torus();
  std::ostringstream out;
  auto group = [](Surface_mesh::Face_index f) { return int(std::size_t(f) / 1000); };
  REQUIRE(GCP::write_textured_obj(out, t.mesh, t.uv,
                                  CGAL::parameters::face_patch_map(
                                    boost::make_function_property_map<Surface_mesh::Face_index>(group))));

  // Read it back: points, corners and faces.
  std::istringstream in(out.str());
  std::vector<Point_3> points;
  std::vector<Point_2> corners;
  std::vector<std::array<std::pair<std::size_t, std::size_t>, 3> > triangles;
  std::vector<std::string> groups;
  std::string keyword;
  while(in >> keyword)
  {
    if(keyword == "v")
    {
      double x, y, z;
      in >> x >> y >> z;
      points.emplace_back(x, y, z);
    }
    else if(keyword == "vt")
    {
      double u, v;
      in >> u >> v;
      corners.emplace_back(u, v);
    }
    else if(keyword == "g")
    {
      std::string name;
      in >> name;
      groups.push_back(name);
    }
    else
    {
      REQUIRE(keyword == "f");
      std::array<std::pair<std::size_t, std::size_t>, 3> corner;
      for(auto& c : corner)
      {
        char slash;
        in >> c.first >> slash >> c.second;
        REQUIRE(slash == '/');
      }
      triangles.push_back(corner);
    }
  }
  REQUIRE(points.size() == num_vertices(t.mesh));
  REQUIRE(corners.size() == 3 * num_faces(t.mesh));
  REQUIRE(triangles.size() == num_faces(t.mesh));
  CHECK(groups.size() == (num_faces(t.mesh) + 999) / 1000);
  CHECK(groups.front() == "chart0");
  std::size_t f = 0, mismatches = 0;
  for(auto fd : faces(t.mesh))
  {
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(fd, t.mesh), t.mesh))
    {
      const auto& c = triangles[f][k++];
      mismatches += points[c.first - 1] != t.mesh.point(target(h, t.mesh)) ? 1 : 0;
      mismatches += corners[c.second - 1] != get(t.uv, h) ? 1 : 0; // 17 digits: exact
    }
    ++f;
  }
  CHECK(mismatches == 0);

  // A UV that is not finite: nothing is written.
  auto broken = get(CGAL::dynamic_halfedge_property_t<Point_2>(), t.mesh);
  for(auto h : halfedges(t.mesh))
    put(broken, h, get(t.uv, h));
  put(broken, halfedge(*faces(t.mesh).begin(), t.mesh), Point_2(std::numeric_limits<double>::quiet_NaN(), 0.));
  std::ostringstream refused;
  CHECK(!GCP::write_textured_obj(refused, t.mesh, broken));
  CHECK(refused.str().empty());
  CHECK(!GCP::write_textured_obj(std::string("/nonexistent-folder/out.obj"), t.mesh, t.uv));
}

TEST_CASE("Misuse: a marker that is not a vertex of the mesh", "[pictures][misuse]")
{
  const Parameterized_torus& t = torus();
  GCP::Rgb_image image;
  const std::vector<vertex_descriptor> markers{vertex_descriptor(num_vertices(t.mesh) + 1)};
  const GCP::Render_result r = GCP::render_textured_mesh(t.mesh, t.uv, markers, GCP::Render_options(), image);
  CHECK(r.code == GCP::Error_code::ERROR_WRONG_PARAMETER);
  CHECK(image.pixels.empty());
}
