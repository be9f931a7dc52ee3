// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of validate_polygon_soup() and validate_triangle_mesh(): every check
// gives its exact error code, in the documented order, with a message naming
// the offending element, and the input is never modified.

#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#ifndef GCP_DATA_DIR
#error "GCP_DATA_DIR must be defined (the path of the data folder)"
#endif

namespace {

namespace GCP = CGAL::Global_conformal_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3                                          Point;
typedef std::vector<Point>                                  Points;
typedef std::vector<std::vector<std::size_t> >              Polygons;
typedef CGAL::Surface_mesh<Point>                           Surface_mesh;
typedef CGAL::Polyhedron_3<K>                               Polyhedron;

using Catch::Matchers::Contains;

const double nan_value = std::numeric_limits<double>::quiet_NaN();
const double inf_value = std::numeric_limits<double>::infinity();

std::string data_file(const std::string& name)
{
  return std::string(GCP_DATA_DIR) + "/" + name;
}

void read_soup(const std::string& name, Points& points, Polygons& polygons)
{
  INFO("reading " << data_file(name));
  REQUIRE(CGAL::IO::read_polygon_soup(data_file(name), points, polygons));
  REQUIRE(!polygons.empty());
}

// A closed octahedron, outward oriented.
void octahedron(Points& points, Polygons& polygons)
{
  points = { Point(1, 0, 0), Point(-1, 0, 0), Point(0, 1, 0),
             Point(0, -1, 0), Point(0, 0, 1), Point(0, 0, -1) };
  polygons = { {0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
               {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5} };
}

// A closed tetrahedron, outward oriented, translated by (dx, 0, 0).
void add_tetrahedron(Points& points, Polygons& polygons, double dx)
{
  const std::size_t o = points.size();
  points.push_back(Point(dx + 0, 0, 0));
  points.push_back(Point(dx + 1, 0, 0));
  points.push_back(Point(dx + 0, 1, 0));
  points.push_back(Point(dx + 0, 0, 1));
  polygons.push_back({o + 0, o + 2, o + 1});
  polygons.push_back({o + 0, o + 1, o + 3});
  polygons.push_back({o + 0, o + 3, o + 2});
  polygons.push_back({o + 1, o + 2, o + 3});
}

// A triangulated Moebius strip: n segments, 2n triangles, half a twist.
void moebius_strip(std::size_t n, Points& points, Polygons& polygons)
{
  const double pi = std::acos(-1.0);
  const double R = 3, w = 1;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double theta = 2 * pi * double(i) / double(n), phi = theta / 2;
    const double cx = R * std::cos(theta), cy = R * std::sin(theta);
    // offset = w * (cos(phi) * radial + sin(phi) * z)
    const double ox = w * std::cos(phi) * std::cos(theta);
    const double oy = w * std::cos(phi) * std::sin(theta);
    const double oz = w * std::sin(phi);
    points.push_back(Point(cx + ox, cy + oy, oz)); // top i:    2i
    points.push_back(Point(cx - ox, cy - oy, -oz)); // bottom i: 2i + 1
  }
  for(std::size_t i = 0; i < n; ++i)
  {
    std::size_t t0 = 2 * i, b0 = 2 * i + 1, t1, b1;
    if(i + 1 < n) { t1 = 2 * (i + 1); b1 = t1 + 1; }
    else          { t1 = 1; b1 = 0; } // the half twist swaps top and bottom
    polygons.push_back({t0, b0, b1});
    polygons.push_back({t0, b1, t1});
  }
}

void flip(std::vector<std::size_t>& polygon) { std::swap(polygon[1], polygon[2]); }

} // namespace

// ---------------------------------------------------------------------------
// Polygon soups read from the data folder.
// ---------------------------------------------------------------------------

TEST_CASE("validate_polygon_soup: valid data files", "[validation][soup][data]")
{
  const char* names[] = { "sphere.obj", "torus.obj", "eight.off", "double-torus.obj", "kitten.off",
                          "half-torus.obj", "chipped-torus.obj", "eight-hole.off", "face.obj",
                          "boot.obj", "spot.obj" };
  for(const char* name : names)
  {
    Points points;
    Polygons polygons;
    read_soup(name, points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(name << ": " << report.message);
    CHECK(report.code == GCP::Error_code::OK);
    CHECK(report.is_valid());
    CHECK(report.message.empty());
    CHECK(report.number_of_components == 1);
  }
}

TEST_CASE("validate_polygon_soup: defective data files", "[validation][soup][data]")
{
  Points points;
  Polygons polygons;

  SECTION("hourglass_ico.obj: two icospheres sharing a vertex")
  {
    read_soup("hourglass_ico.obj", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
    CHECK_FALSE(report.is_valid());
    // The shared vertex is the one with 10 faces (5 in each icosphere).
    std::vector<std::size_t> faces_at(points.size(), 0);
    for(const auto& p : polygons) for(std::size_t v : p) ++faces_at[v];
    const std::size_t shared = std::size_t(std::max_element(faces_at.begin(), faces_at.end()) - faces_at.begin());
    REQUIRE(faces_at[shared] == 10);
    CHECK_THAT(report.message, Contains("vertex " + std::to_string(shared) + " is non-manifold") &&
                               Contains("its 10 faces form 2 separate fans"));

    // Orientation is checked before manifoldness of vertices.
    flip(polygons[0]);
    const GCP::Validation_report flipped = GCP::validate_polygon_soup(points, polygons);
    INFO(flipped.message);
    CHECK(flipped.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);

    // Non-manifold vertices are checked before connectedness.
    flip(polygons[0]);
    points.push_back(Point(10, 10, 10));
    CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  }
  SECTION("fan3.obj: three triangles on one edge")
  {
    read_soup("fan3.obj", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_EDGE);
    CHECK_THAT(report.message, Contains("shared by 3 faces") && Contains("faces 0, 1, 2"));
  }
  SECTION("moebius.obj: quads")
  {
    read_soup("moebius.obj", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
    CHECK_THAT(report.message, Contains("face 0 has 4 vertices"));
  }
  SECTION("degtri_four.off: a collinear triangle")
  {
    read_soup("degtri_four.off", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    // Find the collinear face independently, and check that the message names it.
    std::size_t degenerate = polygons.size();
    for(std::size_t f = 0; f < polygons.size() && degenerate == polygons.size(); ++f)
      if(CGAL::collinear(points[polygons[f][0]], points[polygons[f][1]], points[polygons[f][2]]))
        degenerate = f;
    REQUIRE(degenerate < polygons.size());
    CHECK_THAT(report.message, Contains("face " + std::to_string(degenerate) + " (vertices"));
  }
  SECTION("teapot.obj: five components")
  {
    read_soup("teapot.obj", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 5);
    CHECK_THAT(report.message, Contains("5 connected components"));
  }
  SECTION("inverted_triangles.obj: orientable, inconsistently oriented")
  {
    read_soup("inverted_triangles.obj", points, polygons);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);
    CHECK_THAT(report.message, Contains("flipping") && Contains("orientable"));
    CHECK(report.number_of_components == 1);
  }
}

// ---------------------------------------------------------------------------
// Generated polygon soups.
// ---------------------------------------------------------------------------

TEST_CASE("validate_polygon_soup: valid generated soups", "[validation][soup]")
{
  Points points;
  Polygons polygons;
  octahedron(points, polygons);

  GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::OK);
  CHECK(report.number_of_components == 1);

  // Explicit traits, and fixed-size polygons.
  report = GCP::validate_polygon_soup(points, polygons, CGAL::parameters::geom_traits(K()));
  CHECK(report.code == GCP::Error_code::OK);
  std::vector<std::array<std::size_t, 3> > triangles;
  for(const auto& p : polygons) triangles.push_back({{p[0], p[1], p[2]}});
  CHECK(GCP::validate_polygon_soup(points, triangles).code == GCP::Error_code::OK);

  // Nearly, but not exactly, collinear: predicates are exact, no tolerance.
  const Points thin = { Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 1e-100, 0) };
  const Polygons one = { {0, 1, 2} };
  report = GCP::validate_polygon_soup(thin, one);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::OK);
  // Thinner still, its area (5e-301) is below 2^-401, where the squared
  // lengths and cotangents of double precision underflow: refused, and said so.
  const Points thinner = { Point(0, 0, 0), Point(1, 0, 0), Point(0.5, 1e-300, 0) };
  report = GCP::validate_polygon_soup(thinner, one);
  CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
  CHECK(report.message.find("too small for double precision") != std::string::npos);
}

TEST_CASE("validate_polygon_soup: empty", "[validation][soup]")
{
  const Polygons no_polygon;
  GCP::Validation_report report = GCP::validate_polygon_soup(Points(), no_polygon);
  CHECK(report.code == GCP::Error_code::ERROR_EMPTY_MESH);
  CHECK_FALSE(report.message.empty());

  // Empty comes first, even with a non-finite point.
  const Points points = { Point(0, 0, 0), Point(nan_value, 0, 0) };
  report = GCP::validate_polygon_soup(points, no_polygon);
  CHECK(report.code == GCP::Error_code::ERROR_EMPTY_MESH);
  CHECK_THAT(report.message, Contains("2 points"));
}

TEST_CASE("validate_polygon_soup: index out of range", "[validation][soup]")
{
  const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1) };

  Polygons polygons = { {0, 1, 2}, {0, 1, 4} };
  GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
  CHECK_THAT(report.message, Contains("face 1 refers to point 4") && Contains("0 to 3"));

  // Checked before non-triangle faces (face 0 is a quad) and before non-finite points.
  polygons = { {0, 1, 2, 3}, {0, 1, 7} };
  Points bad_points = points;
  bad_points[0] = Point(nan_value, 0, 0);
  report = GCP::validate_polygon_soup(bad_points, polygons);
  CHECK(report.code == GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
  CHECK_THAT(report.message, Contains("face 1 refers to point 7"));

  // A negative index, with a signed index type.
  const std::vector<std::vector<int> > signed_polygons = { {0, 1, 2}, {0, 2, 3}, {-1, 1, 2} };
  report = GCP::validate_polygon_soup(points, signed_polygons);
  CHECK(report.code == GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
  CHECK_THAT(report.message, Contains("face 2 refers to point -1"));

  // No point at all.
  report = GCP::validate_polygon_soup(Points(), Polygons{ {0, 1, 2} });
  CHECK(report.code == GCP::Error_code::ERROR_INVALID_VERTEX_INDEX);
  CHECK_THAT(report.message, Contains("face 0 refers to point 0"));
}

TEST_CASE("validate_polygon_soup: non-finite coordinates", "[validation][soup]")
{
  Points points;
  Polygons polygons;
  octahedron(points, polygons);

  SECTION("NaN")
  {
    points[3] = Point(0, nan_value, 0);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
    CHECK_THAT(report.message, Contains("point 3 has a non-finite coordinate"));
  }
  SECTION("infinity, in an unused point")
  {
    points.push_back(Point(0, 0, -inf_value));
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
    CHECK_THAT(report.message, Contains("point 6 has a non-finite coordinate") && Contains("inf"));
  }
  SECTION("checked before non-triangle faces")
  {
    points[1] = Point(inf_value, 0, 0);
    polygons.push_back({0, 1, 2, 3});
    CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
  }
}


TEST_CASE("validate_polygon_soup: non-triangle faces", "[validation][soup]")
{
  Points points;
  Polygons polygons;
  octahedron(points, polygons);

  SECTION("a quad")
  {
    polygons[2] = {1, 3, 4, 0};
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
    CHECK_THAT(report.message, Contains("face 2 has 4 vertices (vertices 1, 3, 4, 0)"));
  }
  SECTION("a segment")
  {
    polygons.push_back({0, 1});
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
    CHECK_THAT(report.message, Contains("face 8 has 2 vertices"));
  }
  SECTION("checked before degenerate faces")
  {
    polygons[0] = {0, 0, 4};
    polygons[5] = {1, 2, 5, 3};
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
    CHECK_THAT(report.message, Contains("face 5"));
  }
}

TEST_CASE("validate_polygon_soup: degenerate faces", "[validation][soup]")
{
  Points points;
  Polygons polygons;
  octahedron(points, polygons);

  SECTION("a repeated index")
  {
    polygons[4] = {2, 5, 2};
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    CHECK_THAT(report.message, Contains("face 4 (vertices 2, 5, 2) is degenerate") &&
                               Contains("vertex 2 twice"));
  }
  SECTION("three collinear points")
  {
    points.push_back(Point(0.5, 0.5, 0)); // on the segment between points 0 and 2
    polygons.push_back({0, 6, 2});
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    CHECK_THAT(report.message, Contains("face 8 (vertices 0, 6, 2) is degenerate: its three vertices are collinear"));
  }
  SECTION("two points at the same position")
  {
    points.push_back(points[4]);
    polygons.push_back({0, 4, 6});
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    CHECK_THAT(report.message, Contains("face 8 (vertices 0, 4, 6)") &&
                               Contains("vertices 4 and 6 are at the same position"));
  }
  SECTION("checked before non-manifold edges")
  {
    polygons.push_back({0, 2, 5});           // a third face on edge (0, 2)
    polygons.push_back({0, 1, 0});           // and a degenerate one
    CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::ERROR_DEGENERATE_FACE);
  }
}

TEST_CASE("validate_polygon_soup: non-manifold edge", "[validation][soup]")
{
  // Three triangles on edge (0, 1), consistently oriented around it.
  const Points points = { Point(0, 0, 0), Point(0, 0, 1), Point(1, 0, 0),
                          Point(-1, 1, 0), Point(-1, -1, 0) };
  const Polygons polygons = { {0, 1, 2}, {0, 1, 3}, {1, 0, 4} };
  const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_EDGE);
  CHECK_THAT(report.message, Contains("edge (0, 1)") && Contains("shared by 3 faces (faces 0, 1, 2)"));
}

TEST_CASE("validate_polygon_soup: orientation", "[validation][soup]")
{
  SECTION("a triangulated Moebius strip is not orientable")
  {
    Points points;
    Polygons polygons;
    moebius_strip(12, points, polygons);
    REQUIRE(polygons.size() == 24);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_ORIENTABLE);
    CHECK_THAT(report.message, Contains("not orientable") && Contains("24 faces"));
    CHECK(report.number_of_components == 1);
  }
  SECTION("non-orientable wins over a merely inconsistent component")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    flip(polygons[3]);
    const std::size_t o = points.size();
    Points strip_points;
    Polygons strip;
    moebius_strip(9, strip_points, strip);
    for(const Point& p : strip_points) points.push_back(p + K::Vector_3(20, 0, 0));
    for(const auto& t : strip) polygons.push_back({o + t[0], o + t[1], o + t[2]});
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_ORIENTABLE);
    CHECK_THAT(report.message, Contains("18 faces"));
    CHECK(report.number_of_components == 2);
  }
  SECTION("a closed octahedron with one face flipped")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    flip(polygons[5]);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);
    CHECK_THAT(report.message, Contains("flipping 1 of the 8 faces"));
    CHECK_THAT(report.message, Contains("faces 5 and") || Contains(" and 5 traverse"));
    CHECK_THAT(report.message, Contains("3 edges are traversed twice"));
  }
  SECTION("a closed octahedron with six faces flipped needs two flips")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    for(std::size_t f = 0; f < 6; ++f) flip(polygons[f]);
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);
    CHECK_THAT(report.message, Contains("flipping 2 of the 8 faces"));
  }
  SECTION("all faces flipped is still consistent")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    for(auto& p : polygons) flip(p);
    CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::OK);
  }
  SECTION("checked before connectedness")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    flip(polygons[0]);
    points.push_back(Point(5, 5, 5));
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);
    CHECK(report.number_of_components == 2);
    // The traversal starts at the flipped face 0: still one face to flip, not 7.
    CHECK_THAT(report.message, Contains("flipping 1 of the 8 faces"));
  }
}

TEST_CASE("validate_polygon_soup: non-manifold vertex", "[validation][soup]")
{
  // Two triangles sharing only vertex 0 (a bow tie).
  const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0),
                          Point(-1, 0, 0), Point(-1, -1, 0) };
  const Polygons polygons = { {0, 1, 2}, {0, 3, 4} };
  const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  CHECK_THAT(report.message, Contains("vertex 0 is non-manifold") &&
                             Contains("its 2 faces form 2 separate fans"));
}

TEST_CASE("validate_polygon_soup: non-manifold vertex between a closed and an open fan", "[validation][soup]")
{
  // A closed octahedron, and a triangle that touches it at vertex 4 only.
  Points points;
  Polygons polygons;
  octahedron(points, polygons);
  points.push_back(Point(0, 1, 2));
  points.push_back(Point(1, 0, 2));
  polygons.push_back({4, 6, 7});
  GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  CHECK_THAT(report.message, Contains("vertex 4 is non-manifold: its 5 faces form 2 separate fans") &&
                             Contains("faces 0 and 8"));

  // A third fan at vertex 4; a second pinched vertex, 2, is reported first.
  points.push_back(Point(0, -1, 2));
  points.push_back(Point(-1, 0, 2));
  polygons.push_back({4, 8, 9});
  points.push_back(Point(0, 2, 0.5));
  points.push_back(Point(0, 2, -0.5));
  polygons.push_back({2, 10, 11});
  report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
  CHECK_THAT(report.message, Contains("vertex 2 is non-manifold: its 5 faces form 2 separate fans"));
  polygons.pop_back();
  report = GCP::validate_polygon_soup(points, polygons);
  CHECK_THAT(report.message, Contains("vertex 4 is non-manifold: its 6 faces form 3 separate fans"));
}

TEST_CASE("validate_polygon_soup: 64-bit storage gives the same answers", "[validation][soup]")
{
  // validate_polygon_soup() stores indices on 32 bits when they fit; the
  // 64-bit instantiation is only used on huge soups, so it is exercised here.
  std::vector<std::pair<Points, Polygons> > soups;
  Points points;
  Polygons polygons;
  octahedron(points, polygons);
  soups.emplace_back(points, polygons);                    // OK
  Polygons flipped = polygons; flip(flipped[2]);
  soups.emplace_back(points, flipped);                     // inconsistent
  Points strip_points; Polygons strip;
  moebius_strip(8, strip_points, strip);
  soups.emplace_back(strip_points, strip);                 // non-orientable
  Polygons fan = polygons; fan.push_back({0, 2, 5});
  soups.emplace_back(points, fan);                         // non-manifold edge
  Points pinched_points = points; Polygons pinched = polygons;
  pinched_points.push_back(Point(0, 1, 2)); pinched_points.push_back(Point(1, 0, 2));
  pinched.push_back({4, 6, 7});
  soups.emplace_back(pinched_points, pinched);             // non-manifold vertex
  Points two = points; two.push_back(Point(9, 9, 9));
  soups.emplace_back(two, polygons);                       // disconnected
  Polygons degenerate = polygons; degenerate[1] = {1, 1, 4};
  soups.emplace_back(points, degenerate);                  // degenerate

  const GCP::Error_code expected[] = { GCP::Error_code::OK, GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION, GCP::Error_code::ERROR_NON_ORIENTABLE,
                                       GCP::Error_code::ERROR_NON_MANIFOLD_EDGE, GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX,
                                       GCP::Error_code::ERROR_DISCONNECTED, GCP::Error_code::ERROR_DEGENERATE_FACE };
  for(std::size_t i = 0; i < soups.size(); ++i)
  {
    const GCP::Validation_report r32 = GCP::validate_polygon_soup(soups[i].first, soups[i].second);
    GCP::Validation_report r64;
    GCP::internal::validation::check_triangle_soup<std::size_t>(
      soups[i].first.begin(), soups[i].first.size(), soups[i].second, soups[i].second.size(), K(), r64);
    INFO("soup " << i << ": " << r32.message);
    CHECK(r32.code == expected[i]);
    CHECK(r64.code == r32.code);
    CHECK(r64.message == r32.message);
    CHECK(r64.number_of_components == r32.number_of_components);
  }
}

TEST_CASE("validate_polygon_soup: disconnected", "[validation][soup]")
{
  SECTION("two disjoint triangles")
  {
    const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0),
                            Point(5, 0, 0), Point(6, 0, 0), Point(5, 1, 0) };
    const Polygons polygons = { {0, 1, 2}, {3, 4, 5} };
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 2);
    CHECK_THAT(report.message, Contains("2 connected components") && Contains("largest first: 1, 1"));
  }
  SECTION("a triangle and an unused point")
  {
    const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(2, 2, 2), Point(0, 1, 0) };
    const Polygons polygons = { {0, 1, 3} };
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 2);
    CHECK_THAT(report.message, Contains("1 point used by no face (the first is point 2)"));
  }
  SECTION("sizes, largest first")
  {
    Points points;
    Polygons polygons;
    add_tetrahedron(points, polygons, 0);
    Points octa_points;
    Polygons octa_polygons;
    octahedron(octa_points, octa_polygons);
    const std::size_t o = points.size();
    for(const Point& p : octa_points) points.push_back(p + K::Vector_3(10, 0, 0));
    for(const auto& p : octa_polygons) polygons.push_back({o + p[0], o + p[1], o + p[2]});
    const GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 2);
    CHECK_THAT(report.message, Contains("largest first: 8, 4)"));
  }
}

TEST_CASE("validate_polygon_soup: a large grid", "[validation][soup]")
{
  const std::size_t n = 200;
  Points points;
  Polygons polygons;
  for(std::size_t j = 0; j <= n; ++j)
    for(std::size_t i = 0; i <= n; ++i)
      points.push_back(Point(double(i), double(j), 0.001 * double((i * j) % 7)));
  for(std::size_t j = 0; j < n; ++j)
    for(std::size_t i = 0; i < n; ++i)
    {
      const std::size_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      polygons.push_back({a, b, d});
      polygons.push_back({a, d, c});
    }
  GCP::Validation_report report = GCP::validate_polygon_soup(points, polygons);
  INFO(report.message);
  CHECK(report.code == GCP::Error_code::OK);
  CHECK(report.number_of_components == 1);

  // Flip one face in the middle: the message names it.
  flip(polygons[40123]);
  report = GCP::validate_polygon_soup(points, polygons);
  CHECK(report.code == GCP::Error_code::ERROR_INCONSISTENT_ORIENTATION);
  CHECK_THAT(report.message, Contains("40123") && Contains("flipping 1 of the 80000 faces"));
}

// ---------------------------------------------------------------------------
// Halfedge meshes: Surface_mesh and Polyhedron_3.
// ---------------------------------------------------------------------------

namespace {

template <class Mesh>
Mesh mesh_from_soup(const Points& points, const Polygons& polygons)
{
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  REQUIRE(faces(mesh).size() == polygons.size());
  return mesh;
}

// Validates, and checks that the mesh is the same afterwards.
template <class Mesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
GCP::Validation_report validate_unchanged(const Mesh& mesh,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  std::vector<Point> before;
  for(auto v : vertices(mesh)) before.push_back(get(CGAL::vertex_point, mesh, v));
  const std::size_t nv = vertices(mesh).size(), nh = halfedges(mesh).size(), nf = faces(mesh).size();

  const GCP::Validation_report report = GCP::validate_triangle_mesh(mesh, np);

  CHECK(vertices(mesh).size() == nv);
  CHECK(halfedges(mesh).size() == nh);
  CHECK(faces(mesh).size() == nf);
  std::vector<Point> after;
  for(auto v : vertices(mesh)) after.push_back(get(CGAL::vertex_point, mesh, v));
  REQUIRE(after.size() == before.size());
  for(std::size_t i = 0; i < after.size(); ++i)
  {
    // NaN != NaN: compare the bits of what is not a number.
    for(int c = 0; c < 3; ++c)
      CHECK((after[i][c] == before[i][c] || (std::isnan(after[i][c]) && std::isnan(before[i][c]))));
  }
  return report;
}

template <class Mesh>
typename boost::graph_traits<Mesh>::vertex_descriptor nth_vertex(const Mesh& mesh, std::size_t n)
{
  auto it = vertices(mesh).begin();
  std::advance(it, n);
  return *it;
}

// Projects the points of a mesh on the x axis: every face becomes collinear.
template <class Mesh>
struct Projected_point_map
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor key_type;
  typedef Point                                                 value_type;
  typedef Point                                                 reference;
  typedef boost::readable_property_map_tag                      category;
  const Mesh* mesh;
  friend Point get(const Projected_point_map& m, key_type v)
  {
    const Point& p = get(CGAL::vertex_point, *m.mesh, v);
    return Point(p.x(), 0, 0);
  }
};

} // namespace

TEMPLATE_TEST_CASE("validate_triangle_mesh", "[validation][mesh]", Surface_mesh, Polyhedron)
{
  typedef TestType Mesh;

  SECTION("valid closed octahedron")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    const Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::OK);
    CHECK(report.is_valid());
    CHECK(report.message.empty());
    CHECK(report.number_of_components == 1);

    report = validate_unchanged(mesh, CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, mesh))
                                                      .geom_traits(K()));
    CHECK(report.code == GCP::Error_code::OK);
  }
  SECTION("valid data file with boundary")
  {
    Points points;
    Polygons polygons;
    read_soup("chipped-torus.obj", points, polygons);
    const Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    const GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::OK);
    CHECK(report.number_of_components == 1);
  }
  SECTION("empty")
  {
    Mesh mesh;
    GCP::Validation_report report = validate_unchanged(mesh);
    CHECK(report.code == GCP::Error_code::ERROR_EMPTY_MESH);
    CHECK_FALSE(report.message.empty());

    // Vertices but no face.
    auto v = add_vertex(mesh);
    put(get(CGAL::vertex_point, mesh), v, Point(1, 2, 3));
    report = validate_unchanged(mesh);
    CHECK(report.code == GCP::Error_code::ERROR_EMPTY_MESH);
    CHECK_THAT(report.message, Contains("1 vertices"));
  }
  SECTION("a quad face")
  {
    // A closed pyramid with a quad base, the quad being face 4.
    const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(1, 1, 0), Point(0, 1, 0),
                            Point(0.5, 0.5, 1) };
    const Polygons polygons = { {0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}, {0, 3, 2, 1} };
    Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
    CHECK_THAT(report.message, Contains("face 4 has 4 vertices"));

    // Checked before non-finite coordinates.
    put(get(CGAL::vertex_point, mesh), nth_vertex(mesh, 1), Point(nan_value, 0, 0));
    report = validate_unchanged(mesh);
    CHECK(report.code == GCP::Error_code::ERROR_NON_TRIANGLE_FACE);
  }
  SECTION("a NaN coordinate")
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    put(get(CGAL::vertex_point, mesh), nth_vertex(mesh, 2), Point(0, 0, nan_value));
    GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
    CHECK_THAT(report.message, Contains("vertex 2 has a non-finite coordinate"));

    put(get(CGAL::vertex_point, mesh), nth_vertex(mesh, 2), Point(0, inf_value, 0));
    report = validate_unchanged(mesh);
    CHECK(report.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
    CHECK_THAT(report.message, Contains("vertex 2"));
  }
  SECTION("a collinear face")
  {
    // Face 1 = (0, 4, 1) with point 4 in the middle of segment [0, 1].
    const Points points = { Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(1, 1, 1),
                            Point(0.5, 0, 0) };
    const Polygons polygons = { {0, 1, 2}, {0, 4, 1}, {1, 3, 2} };
    Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    CHECK_THAT(report.message, Contains("face 1 (vertices") && Contains("collinear"));

    // Non-finite coordinates are checked before degenerate faces.
    put(get(CGAL::vertex_point, mesh), nth_vertex(mesh, 3), Point(nan_value, 1, 1));
    report = validate_unchanged(mesh);
    CHECK(report.code == GCP::Error_code::ERROR_NON_FINITE_COORDINATE);
    CHECK_THAT(report.message, Contains("vertex 3"));
  }
  SECTION("the vertex_point_map named parameter is used")
  {
    Points points;
    Polygons polygons;
    add_tetrahedron(points, polygons, 0);
    const Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    CHECK(validate_unchanged(mesh).code == GCP::Error_code::OK);
    const Projected_point_map<Mesh> projected{ &mesh };
    const GCP::Validation_report report =
      validate_unchanged(mesh, CGAL::parameters::vertex_point_map(projected));
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DEGENERATE_FACE);
    CHECK_THAT(report.message, Contains("face 0"));
  }
  SECTION("two disjoint tetrahedra")
  {
    Points points;
    Polygons polygons;
    add_tetrahedron(points, polygons, 0);
    add_tetrahedron(points, polygons, 5);
    const Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    const GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 2);
    CHECK_THAT(report.message, Contains("2 connected components") && Contains("largest first: 4, 4"));
  }
  SECTION("an isolated vertex")
  {
    Points points;
    Polygons polygons;
    add_tetrahedron(points, polygons, 0);
    Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    auto v = add_vertex(mesh);
    put(get(CGAL::vertex_point, mesh), v, Point(3, 3, 3));
    REQUIRE(halfedge(v, mesh) == boost::graph_traits<Mesh>::null_halfedge());
    const GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_DISCONNECTED);
    CHECK(report.number_of_components == 2);
    CHECK_THAT(report.message, Contains("1 vertex used by no face (the first is vertex 4)"));
  }
  SECTION("a non-manifold vertex: two tetrahedra sharing one vertex")
  {
    // Both structures hold it: build two disjoint tetrahedra, then make every
    // halfedge pointing to vertex 4 point to vertex 0 instead and remove
    // vertex 4. Vertex 0 then has two umbrellas, and halfedge(vertex 0) is in
    // the first one only.
    Points points;
    Polygons polygons;
    add_tetrahedron(points, polygons, 0);
    add_tetrahedron(points, polygons, -1); // its vertex 1 is at the origin, like vertex 0
    // Let the shared vertex be the point 5 (at the origin) of the second tetrahedron.
    Mesh mesh = mesh_from_soup<Mesh>(points, polygons);
    const auto v0 = nth_vertex(mesh, 0), v5 = nth_vertex(mesh, 5);
    REQUIRE(get(CGAL::vertex_point, mesh, v0) == get(CGAL::vertex_point, mesh, v5));
    std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> to_v5;
    for(auto h : halfedges(mesh))
      if(target(h, mesh) == v5) to_v5.push_back(h);
    REQUIRE(to_v5.size() == 3);
    for(auto h : to_v5) set_target(h, v0, mesh);
    remove_vertex(v5, mesh);
    REQUIRE(vertices(mesh).size() == 7);

    const GCP::Validation_report report = validate_unchanged(mesh);
    INFO(report.message);
    CHECK(report.code == GCP::Error_code::ERROR_NON_MANIFOLD_VERTEX);
    CHECK_THAT(report.message, Contains("vertex 0 is non-manifold") && Contains("reaches 3 of the 6"));
    CHECK(report.number_of_components == 0); // stopped before the components
  }
}

TEST_CASE("validate_polygon_soup and validate_triangle_mesh: sizes double precision cannot handle",
          "[validation][soup][mesh]")
{
  // A torus scaled by 1e-150 gave NaN periods with "Success", one scaled by
  // 1e160 a crash: squared lengths and areas underflow or overflow.
  for(double scale : {1e-150, 1e-62, 1e61, 1e160})
  {
    INFO("scale " << scale);
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    for(Point& p : points)
      p = Point(p.x() * scale, p.y() * scale, p.z() * scale);
    const GCP::Validation_report soup = GCP::validate_polygon_soup(points, polygons);
    INFO(soup.message);
    CHECK(soup.code == GCP::Error_code::ERROR_COORDINATE_OUT_OF_RANGE);
    CHECK_THAT(soup.message, Contains("scale the mesh"));
    const Surface_mesh mesh = mesh_from_soup<Surface_mesh>(points, polygons);
    CHECK(GCP::validate_triangle_mesh(mesh).code == GCP::Error_code::ERROR_COORDINATE_OUT_OF_RANGE);
  }
  for(double scale : {1e-55, 1e55})
  {
    Points points;
    Polygons polygons;
    octahedron(points, polygons);
    for(Point& p : points)
      p = Point(p.x() * scale, p.y() * scale, p.z() * scale);
    CHECK(GCP::validate_polygon_soup(points, polygons).code == GCP::Error_code::OK);
  }
}
