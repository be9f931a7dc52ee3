// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tests of the surface generators of make_surfaces.h, on Surface_mesh and
// on Polyhedron_3.

#include <CGAL/Global_conformal_parameterization/Holomorphic_one_forms.h>
#include <CGAL/Global_conformal_parameterization/Surface_topology.h>
#include <CGAL/Global_conformal_parameterization/make_surfaces.h>
#include <CGAL/Global_conformal_parameterization/validate.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
namespace GCP = CGAL::Global_conformal_parameterization;
using Catch::Matchers::WithinAbs;

const double pi = 3.14159265358979323846;

template <class Mesh>
std::vector<Point> vertex_points(const Mesh& m)
{
  std::vector<Point> result;
  for(auto v : vertices(m))
    result.push_back(get(CGAL::vertex_point, m, v));
  return result;
}

template <class Mesh>
std::array<Point, 3> face_points(typename boost::graph_traits<Mesh>::face_descriptor f,
                                 const Mesh& m)
{
  const auto h = halfedge(f, m);
  return { { get(CGAL::vertex_point, m, source(h, m)),
             get(CGAL::vertex_point, m, target(h, m)),
             get(CGAL::vertex_point, m, target(next(h, m), m)) } };
}

// The faces as triples of vertex ranks (in the order of vertices(m)), each
// one rotated so that it starts with its smallest rank.
template <class Mesh>
std::vector<std::array<std::size_t, 3> > face_triples(const Mesh& m)
{
  const auto index = CGAL::get_initialized_vertex_index_map(m);
  std::vector<std::array<std::size_t, 3> > result;
  for(auto f : faces(m))
  {
    const auto h = halfedge(f, m);
    std::array<std::size_t, 3> t = { { get(index, source(h, m)), get(index, target(h, m)),
                                       get(index, target(next(h, m), m)) } };
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    result.push_back(t);
  }
  return result;
}

template <class Mesh>
std::size_t number_of_border_cycles(const Mesh& m)
{
  std::set<typename boost::graph_traits<Mesh>::halfedge_descriptor> seen;
  std::size_t cycles = 0;
  for(auto h : halfedges(m))
  {
    if(!is_border(h, m) || seen.count(h) != 0)
      continue;
    ++cycles;
    for(auto g = h; seen.insert(g).second; g = next(g, m)) {}
  }
  return cycles;
}

template <class Mesh>
long euler_characteristic(const Mesh& m)
{
  return long(num_vertices(m)) - long(num_edges(m)) + long(num_faces(m));
}

// Sum over the faces of det(p0, p1, p2) / 6.
template <class Mesh>
double signed_volume(const Mesh& m)
{
  double volume = 0.;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    volume += CGAL::determinant(p[0] - CGAL::ORIGIN, p[1] - CGAL::ORIGIN,
                                p[2] - CGAL::ORIGIN) / 6.;
  }
  return volume;
}

// Sum of the signed areas of the faces, projected on the xy plane.
template <class Mesh>
double signed_xy_area(const Mesh& m)
{
  double area = 0.;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    area += 0.5 * ((p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                   (p[2].x() - p[0].x()) * (p[1].y() - p[0].y()));
  }
  return area;
}

template <class Mesh>
std::size_t number_of_collinear_faces(const Mesh& m)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    if(CGAL::collinear(p[0], p[1], p[2]))
      ++n;
  }
  return n;
}

// Faces that are not in the plane z = 0, or not counterclockwise seen from +z
// (exact predicate).
template <class Mesh>
std::size_t number_of_faces_not_ccw_in_xy(const Mesh& m)
{
  std::size_t n = 0;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    const bool flat = p[0].z() == 0. && p[1].z() == 0. && p[2].z() == 0.;
    if(!flat || CGAL::orientation(K::Point_2(p[0].x(), p[0].y()),
                                  K::Point_2(p[1].x(), p[1].y()),
                                  K::Point_2(p[2].x(), p[2].y())) != CGAL::LEFT_TURN)
      ++n;
  }
  return n;
}

template <class Mesh>
double max_edge_length(const Mesh& m)
{
  double result = 0.;
  for(auto e : edges(m))
  {
    const auto h = halfedge(e, m);
    result = (std::max)(result, std::sqrt(CGAL::squared_distance(
                                  get(CGAL::vertex_point, m, source(h, m)),
                                  get(CGAL::vertex_point, m, target(h, m)))));
  }
  return result;
}

// The properties shared by every generated mesh.
template <class Mesh>
void check_mesh(const Mesh& m, std::size_t n_vertices, std::size_t n_faces,
                std::size_t border_cycles, long chi)
{
  REQUIRE(num_vertices(m) == n_vertices);
  REQUIRE(num_faces(m) == n_faces);
  CHECK(CGAL::is_valid_polygon_mesh(m));
  CHECK(CGAL::is_triangle_mesh(m));
  CHECK(CGAL::is_closed(m) == (border_cycles == 0));
  CHECK(number_of_border_cycles(m) == border_cycles);
  CHECK(euler_characteristic(m) == chi);
  CHECK(number_of_collinear_faces(m) == 0);
}

// Parameters (theta around z, phi around the tube) of a point near a torus
// of revolution.
std::array<double, 2> torus_angles(const Point& p, double R)
{
  return { { std::atan2(p.y(), p.x()),
             std::atan2(p.z(), std::hypot(p.x(), p.y()) - R) } };
}

// An angle difference brought into (-pi, pi].
double angle_difference(double a, double b)
{
  double d = std::fmod(a - b, 2. * pi);
  if(d > pi) d -= 2. * pi;
  if(d <= -pi) d += 2. * pi;
  return d;
}

// How far p is from the twisted elliptic torus: the ellipse equation
// (x/a)^2 + (z/b)^2 - 1 in the untwisted frame of the cross-section.
double twisted_torus_residual(const Point& p, double R, double a, double b, int half_twists)
{
  const double theta = std::atan2(p.y(), p.x());
  const double alpha = 0.5 * half_twists * theta;
  const double rho = std::hypot(p.x(), p.y()) - R, z = p.z();
  const double x1 = rho * std::cos(alpha) + z * std::sin(alpha);
  const double z1 = -rho * std::sin(alpha) + z * std::cos(alpha);
  return (x1 / a) * (x1 / a) + (z1 / b) * (z1 / b) - 1.;
}

// Signed areas, projected on the xy plane, of the faces above and below
// z = 0. A face with corners on both sides, or none off the plane, counts
// in `mixed`. A face whose projection is not counterclockwise (above) or
// clockwise (below), by the exact predicate, counts in `misoriented`.
struct Sheet_areas
{
  double top = 0., bottom = 0.;
  std::size_t mixed = 0, misoriented = 0;
};

template <class Mesh>
Sheet_areas sheet_areas(const Mesh& m)
{
  Sheet_areas result;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    const bool above = p[0].z() >= 0. && p[1].z() >= 0. && p[2].z() >= 0.;
    const bool below = p[0].z() <= 0. && p[1].z() <= 0. && p[2].z() <= 0.;
    if(above == below)
    {
      ++result.mixed;
      continue;
    }
    const CGAL::Orientation o = CGAL::orientation(K::Point_2(p[0].x(), p[0].y()),
                                                  K::Point_2(p[1].x(), p[1].y()),
                                                  K::Point_2(p[2].x(), p[2].y()));
    if(o != (above ? CGAL::LEFT_TURN : CGAL::RIGHT_TURN))
      ++result.misoriented;
    const double area = 0.5 * ((p[1].x() - p[0].x()) * (p[2].y() - p[0].y()) -
                               (p[2].x() - p[0].x()) * (p[1].y() - p[0].y()));
    (above ? result.top : result.bottom) += area;
  }
  return result;
}

template <class Mesh>
double smallest_angle(const Mesh& m)
{
  double result = pi;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    for(int k = 0; k < 3; ++k)
    {
      const K::Vector_3 e = p[(k + 1) % 3] - p[k], g = p[(k + 2) % 3] - p[k];
      result = (std::min)(result, std::acos(e * g / std::sqrt(e.squared_length() *
                                                              g.squared_length())));
    }
  }
  return result;
}

GCP::Grid_triangulation irregular_grid(double jitter, unsigned int seed)
{
  GCP::Grid_triangulation grid;
  grid.jitter = jitter;
  grid.random_diagonals = true;
  grid.seed = seed;
  return grid;
}

} // namespace

TEMPLATE_TEST_CASE("make_torus_of_revolution", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  const double R = 2., r = 0.75;
  REQUIRE(GCP::make_torus_of_revolution(R, r, 128, 64, m));
  check_mesh(m, 128 * 64, 16384, 0, 0);

  const double exact_volume = 2. * pi * pi * R * r * r;
  const double volume = signed_volume(m);
  CHECK(volume > 0.);
  CHECK_THAT(volume, WithinAbs(exact_volume, 0.005 * exact_volume));

  for(const Point& p : vertex_points(m))
  {
    const double rho = std::hypot(p.x(), p.y()) - R;
    CHECK_THAT(rho * rho + p.z() * p.z(), WithinAbs(r * r, 1e-12));
  }

  // Documented order: vertex (i, j) is the (i + j n_major)-th.
  const std::vector<Point> points = vertex_points(m);
  const std::array<double, 2> angles = torus_angles(points[3 + 5 * 128], R);
  CHECK_THAT(angles[0], WithinAbs(2. * pi * 3. / 128., 1e-12));
  CHECK_THAT(angles[1], WithinAbs(2. * pi * 5. / 64., 1e-12));

  // The smallest grid is still a closed manifold.
  REQUIRE(GCP::make_torus_of_revolution(R, r, 3, 3, m));
  check_mesh(m, 9, 18, 0, 0);
  CHECK(signed_volume(m) > 0.);
}

TEMPLATE_TEST_CASE("make_twisted_elliptic_torus", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  const double R = 3., a = 1.2, b = 0.5;
  const double exact_volume = 2. * pi * R * pi * a * b; // Pappus

  for(int half_twists : { -1, 0, 1, 2, 3 })
  {
    CAPTURE(half_twists);
    REQUIRE(GCP::make_twisted_elliptic_torus(R, a, b, half_twists, 96, 48, m));
    check_mesh(m, 96 * 48, 2 * 96 * 48, 0, 0);
    const double volume = signed_volume(m);
    CHECK(volume > 0.);
    CHECK_THAT(volume, WithinAbs(exact_volume, 0.01 * exact_volume));
    // Every vertex is on the twisted surface, and the seam closes up
    // geometrically: no edge is longer than a few grid steps.
    double worst = 0.;
    for(const Point& p : vertex_points(m))
      worst = (std::max)(worst, std::abs(twisted_torus_residual(p, R, a, b, half_twists)));
    CHECK(worst < 1e-12);
    CHECK(max_edge_length(m) < 2. * (2. * pi * (R + a) / 96. + 2. * pi * a / 48.));
  }

  // Mirror z -> -z: the surface is symmetric without twist, and only then.
  const auto mirror_residual = [&](int half_twists) {
    REQUIRE(GCP::make_twisted_elliptic_torus(R, a, b, half_twists, 48, 24, m));
    double worst = 0.;
    for(const Point& p : vertex_points(m))
      worst = (std::max)(worst, std::abs(twisted_torus_residual(
                                  Point(p.x(), p.y(), -p.z()), R, a, b, half_twists)));
    return worst;
  };
  CHECK(mirror_residual(0) < 1e-12);
  CHECK(mirror_residual(1) > 0.5);

  // A circular cross-section gives the torus of revolution, vertex for vertex.
  TestType torus;
  REQUIRE(GCP::make_twisted_elliptic_torus(R, 0.8, 0.8, 3, 24, 12, m));
  REQUIRE(GCP::make_torus_of_revolution(R, 0.8, 24, 12, torus));
  const std::vector<Point> p = vertex_points(m), q = vertex_points(torus);
  REQUIRE(p.size() == q.size());
  double gap = 0.;
  for(std::size_t k = 0; k < p.size(); ++k)
    gap = (std::max)(gap, std::sqrt(CGAL::squared_distance(p[k], q[k])));
  CHECK(gap < 1e-12);
}

TEMPLATE_TEST_CASE("make_planar_annulus", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  const double r1 = 0.5, r2 = 1.;
  REQUIRE(GCP::make_planar_annulus(r1, r2, 8, 64, m));
  check_mesh(m, 9 * 64, 2 * 8 * 64, 2, 0);
  CHECK(number_of_faces_not_ccw_in_xy(m) == 0);

  // Area of the region between the two inscribed 64-gons.
  const double polygon_area = 0.5 * 64. * std::sin(2. * pi / 64.) * (r2 * r2 - r1 * r1);
  CHECK_THAT(signed_xy_area(m), WithinAbs(polygon_area, 1e-12));

  std::size_t inner = 0, outer = 0;
  for(const Point& p : vertex_points(m))
  {
    const double rho = std::hypot(p.x(), p.y());
    CHECK(rho > r1 - 1e-12);
    CHECK(rho < r2 + 1e-12);
    if(std::abs(rho - r1) < 1e-12) ++inner;
    if(std::abs(rho - r2) < 1e-12) ++outer;
  }
  CHECK(inner == 64);
  CHECK(outer == 64);

  REQUIRE(GCP::make_planar_annulus(r1, r2, 1, 3, m));
  check_mesh(m, 6, 6, 2, 0);
  CHECK(number_of_faces_not_ccw_in_xy(m) == 0);
}

TEMPLATE_TEST_CASE("make_open_cylinder", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  const double radius = 1.5, height = 2.;
  REQUIRE(GCP::make_open_cylinder(radius, height, 32, 8, m));
  check_mesh(m, 32 * 9, 2 * 32 * 8, 2, 0);

  std::size_t bottom = 0, top = 0;
  for(const Point& p : vertex_points(m))
  {
    CHECK_THAT(std::hypot(p.x(), p.y()), WithinAbs(radius, 1e-12));
    CHECK(p.z() >= 0.);
    CHECK(p.z() <= height);
    if(p.z() == 0.) ++bottom;
    if(p.z() == height) ++top;
  }
  CHECK(bottom == 32);
  CHECK(top == 32);

  // Outward: each normal points away from the axis.
  std::size_t inward = 0;
  for(auto f : faces(m))
  {
    const std::array<Point, 3> p = face_points(f, m);
    const K::Vector_3 n = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
    const K::Vector_3 radial(p[0].x() + p[1].x() + p[2].x(),
                             p[0].y() + p[1].y() + p[2].y(), 0.);
    if(!(n * radial > 0.))
      ++inward;
  }
  CHECK(inward == 0);
}

TEMPLATE_TEST_CASE("make_planar_disk", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  const double radius = 2.;
  const std::size_t n = 10;
  REQUIRE(GCP::make_planar_disk(radius, n, m));
  check_mesh(m, 1 + 3 * n * (n + 1), 6 * n * n, 1, 1);
  CHECK(number_of_faces_not_ccw_in_xy(m) == 0);

  // The triangles tile the regular 60-gon inscribed in the circle.
  const double polygon_area = 0.5 * 60. * std::sin(2. * pi / 60.) * radius * radius;
  CHECK_THAT(signed_xy_area(m), WithinAbs(polygon_area, 1e-12));

  // The border vertices are exactly those on the circle.
  std::size_t on_border = 0;
  for(auto v : vertices(m))
  {
    const Point& p = get(CGAL::vertex_point, m, v);
    const double rho = std::hypot(p.x(), p.y());
    CHECK(rho < radius + 1e-12);
    if(CGAL::is_border(v, m))
    {
      ++on_border;
      CHECK_THAT(rho, WithinAbs(radius, 1e-12));
    }
    else
      CHECK(rho < radius * (1. - 0.5 / double(n)));
  }
  CHECK(on_border == 6 * n);

  // Nicely shaped: no angle below 30 degrees.
  CHECK(smallest_angle(m) > pi / 6.);

  REQUIRE(GCP::make_planar_disk(radius, 1, m));
  check_mesh(m, 7, 6, 1, 1);
  CHECK(number_of_faces_not_ccw_in_xy(m) == 0);
}

TEMPLATE_TEST_CASE("make_pretzel", "[generators]", Surface_mesh, Polyhedron)
{
  TestType m;
  struct Case { int genus; std::size_t n_side, n_rings; double hole_radius, thickness; };
  for(const Case& c : { Case{ 1, 2, 2, 0.25, 0.25 }, Case{ 2, 2, 2, 0.25, 0.25 },
                        Case{ 1, 8, 4, 0.25, 0.25 }, Case{ 2, 8, 4, 0.25, 0.25 },
                        Case{ 3, 8, 4, 0.25, 0.25 }, Case{ 4, 8, 4, 0.25, 0.25 },
                        Case{ 3, 12, 6, 0.25, 0.25 }, Case{ 2, 6, 5, 0.4, 1. },
                        Case{ 3, 10, 3, 0.1, 0.05 } })
  {
    CAPTURE(c.genus, c.n_side, c.n_rings, c.hole_radius, c.thickness);
    REQUIRE(GCP::make_pretzel(c.genus, c.n_side, c.n_rings, m, c.hole_radius, c.thickness));
    const std::size_t g = std::size_t(c.genus), n = c.n_side, k = c.n_rings;
    check_mesh(m, 8 * g * n * k - 2 * g + 2, 16 * g * n * k, 0, 2 - 2 * long(g));
    const GCP::Validation_report report = GCP::validate_triangle_mesh(m);
    INFO(report.message);
    CHECK(report.is_valid());
    const GCP::Surface_topology<TestType> topology(m);
    REQUIRE(topology.is_valid());
    CHECK(topology.genus() == c.genus);
    CHECK(topology.number_of_boundary_loops() == 0);
    CHECK(signed_volume(m) > 0.);
    // Nicely shaped with the default hole radius and n_rings = n_side / 2
    // (other parameters may give elongated triangles around small holes).
    if(c.hole_radius == 0.25 && 2 * k == n)
      CHECK(smallest_angle(m) > pi / 18.);

    // The two sheets are graphs over R, counterclockwise on top and clockwise
    // below. R is the rectangle minus g polygons inscribed in the circles,
    // whose sides subtend angles of at most 2 / n_side.
    const Sheet_areas areas = sheet_areas(m);
    CHECK(areas.mixed == 0);
    CHECK(areas.misoriented == 0);
    const double disks = double(g) * pi * c.hole_radius * c.hole_radius;
    CHECK(areas.top > double(g) - disks);
    CHECK(areas.top < double(g) - disks + disks * 4. / double(n * n) / 6.);
    CHECK_THAT(areas.bottom, WithinAbs(-areas.top, 1e-12));

    // The rim (z = 0) is the outer rectangle and the circles. Everything
    // else is strictly inside R, below the thickness.
    std::size_t on_rim = 0;
    for(const Point& p : vertex_points(m))
    {
      CHECK(std::abs(p.z()) < c.thickness);
      CHECK((p.x() >= 0. && p.x() <= double(g) && p.y() >= 0. && p.y() <= 1.));
      double to_hole = std::numeric_limits<double>::infinity();
      for(std::size_t i = 0; i < g; ++i)
        to_hole = (std::min)(to_hole, std::hypot(p.x() - (double(i) + 0.5), p.y() - 0.5) -
                                        c.hole_radius);
      const bool on_outer = p.x() == 0. || p.x() == double(g) || p.y() == 0. || p.y() == 1.;
      if(p.z() == 0.)
      {
        ++on_rim;
        CHECK((on_outer || std::abs(to_hole) < 1e-12));
      }
      else
        CHECK((!on_outer && to_hole > 0.));
    }
    CHECK(on_rim == 6 * g * n + 2 * n);

    // The bottom sheet is the mirror image of the top sheet.
    std::vector<Point> points = vertex_points(m), mirrored;
    for(const Point& p : points)
      mirrored.push_back(Point(p.x(), p.y(), -p.z()));
    std::sort(points.begin(), points.end());
    std::sort(mirrored.begin(), mirrored.end());
    CHECK(points == mirrored);
  }
}

TEST_CASE("Holomorphic one-forms of a genus-3 pretzel", "[generators]")
{
  Surface_mesh sm;
  REQUIRE(GCP::make_pretzel(3, 12, 6, sm));
  REQUIRE(num_faces(sm) == 3456);
  GCP::Holomorphic_one_forms<Surface_mesh> forms(sm);
  REQUIRE(forms.is_valid());
  CHECK(forms.genus() == 3);
  CHECK(forms.number_of_forms() == 3);
  const GCP::Form_residuals& r = forms.residuals();
  CHECK(r.im_period_min_eigenvalue > 0.);
  CHECK(r.period_symmetry < 0.02);
  CHECK(r.conjugate < 0.3);
}

TEMPLATE_TEST_CASE("Jittered grids with random diagonals are valid", "[generators]",
                   Surface_mesh, Polyhedron)
{
  TestType m, regular;
  for(double jitter : { 0.25, 0.49 })
    for(unsigned int seed : { 1u, 2u, 7u })
    {
      CAPTURE(jitter, seed);
      const GCP::Grid_triangulation grid = irregular_grid(jitter, seed);

      REQUIRE(GCP::make_torus_of_revolution(2., 0.75, 48, 24, m, grid));
      check_mesh(m, 48 * 24, 2 * 48 * 24, 0, 0);
      CHECK(signed_volume(m) > 0.);
      // Every vertex stays on the torus, within the jitter of its grid point
      // (L1 norm, in cell units), and most of them do move.
      REQUIRE(GCP::make_torus_of_revolution(2., 0.75, 48, 24, regular));
      const std::vector<Point> p = vertex_points(m), q = vertex_points(regular);
      std::size_t moved = 0;
      for(std::size_t k = 0; k < p.size(); ++k)
      {
        const double rho = std::hypot(p[k].x(), p[k].y()) - 2.;
        CHECK_THAT(rho * rho + p[k].z() * p[k].z(), WithinAbs(0.75 * 0.75, 1e-12));
        const std::array<double, 2> s = torus_angles(p[k], 2.), t = torus_angles(q[k], 2.);
        const double offset = std::abs(angle_difference(s[0], t[0])) / (2. * pi / 48.) +
                              std::abs(angle_difference(s[1], t[1])) / (2. * pi / 24.);
        CHECK(offset < jitter + 1e-9);
        if(offset > 1e-3)
          ++moved;
      }
      CHECK(moved > p.size() / 2);
      // The random diagonals differ from the regular ones somewhere.
      CHECK(face_triples(m) != face_triples(regular));

      REQUIRE(GCP::make_twisted_elliptic_torus(3., 1.2, 0.5, 1, 48, 24, m, grid));
      check_mesh(m, 48 * 24, 2 * 48 * 24, 0, 0);
      CHECK(signed_volume(m) > 0.);

      // Planar annuli, including coarse and elongated cells, where the
      // polar map is far from affine.
      for(const std::array<std::size_t, 2>& size :
          { std::array<std::size_t, 2>{ { 6, 32 } }, std::array<std::size_t, 2>{ { 1, 3 } },
            std::array<std::size_t, 2>{ { 20, 6 } }, std::array<std::size_t, 2>{ { 2, 64 } } })
      {
        CAPTURE(size[0], size[1]);
        REQUIRE(GCP::make_planar_annulus(0.25, 1., size[0], size[1], m, grid));
        check_mesh(m, (size[0] + 1) * size[1], 2 * size[0] * size[1], 2, 0);
        CHECK(number_of_faces_not_ccw_in_xy(m) == 0);
        // The boundary circles do not move, so the area is that of the
        // unjittered annulus.
        REQUIRE(GCP::make_planar_annulus(0.25, 1., size[0], size[1], regular));
        CHECK_THAT(signed_xy_area(m), WithinAbs(signed_xy_area(regular), 1e-12));
        const std::vector<Point> a = vertex_points(m), b = vertex_points(regular);
        for(std::size_t k = 0; k < a.size(); ++k)
        {
          const std::size_t i = k % (size[0] + 1);
          if(i == 0 || i == size[0])
            CHECK(a[k] == b[k]);
        }
      }

      REQUIRE(GCP::make_open_cylinder(1., 2., 24, 10, m, grid));
      check_mesh(m, 24 * 11, 2 * 24 * 10, 2, 0);
      REQUIRE(GCP::make_open_cylinder(1., 2., 24, 10, regular));
      const std::vector<Point> c = vertex_points(m), d = vertex_points(regular);
      std::size_t moved_on_cylinder = 0;
      for(std::size_t k = 0; k < c.size(); ++k)
      {
        CHECK_THAT(std::hypot(c[k].x(), c[k].y()), WithinAbs(1., 1e-12));
        const std::size_t j = k / 24;
        if(j == 0 || j == 10)
          CHECK(c[k] == d[k]);
        else if(c[k] != d[k])
          ++moved_on_cylinder;
      }
      CHECK(moved_on_cylinder > 24 * 9 / 2);
    }
}

TEMPLATE_TEST_CASE("The seed decides the irregular grid", "[generators]", Surface_mesh,
                   Polyhedron)
{
  TestType a, b, c;
  REQUIRE(GCP::make_planar_annulus(0.5, 1., 4, 16, a, irregular_grid(0.3, 5)));
  REQUIRE(GCP::make_planar_annulus(0.5, 1., 4, 16, b, irregular_grid(0.3, 5)));
  REQUIRE(GCP::make_planar_annulus(0.5, 1., 4, 16, c, irregular_grid(0.3, 6)));
  CHECK(vertex_points(a) == vertex_points(b));
  CHECK(face_triples(a) == face_triples(b));
  CHECK(vertex_points(a) != vertex_points(c));
  CHECK(face_triples(a) != face_triples(c));
}

TEST_CASE("Surface_mesh and Polyhedron_3 get the same vertices and faces", "[generators]")
{
  const GCP::Grid_triangulation grid = irregular_grid(0.4, 3);
  Surface_mesh sm;
  Polyhedron poly;
  const auto check_same = [&]() {
    REQUIRE(num_vertices(sm) > 0);
    CHECK(vertex_points(sm) == vertex_points(poly));
    CHECK(face_triples(sm) == face_triples(poly));
  };
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 20, 10, sm, grid));
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 20, 10, poly, grid));
  check_same();
  REQUIRE(GCP::make_twisted_elliptic_torus(2., 1., 0.5, 1, 20, 10, sm, grid));
  REQUIRE(GCP::make_twisted_elliptic_torus(2., 1., 0.5, 1, 20, 10, poly, grid));
  check_same();
  REQUIRE(GCP::make_planar_annulus(1., 2., 5, 20, sm, grid));
  REQUIRE(GCP::make_planar_annulus(1., 2., 5, 20, poly, grid));
  check_same();
  REQUIRE(GCP::make_open_cylinder(1., 3., 20, 5, sm, grid));
  REQUIRE(GCP::make_open_cylinder(1., 3., 20, 5, poly, grid));
  check_same();
  REQUIRE(GCP::make_planar_disk(1., 5, sm));
  REQUIRE(GCP::make_planar_disk(1., 5, poly));
  check_same();
  REQUIRE(GCP::make_pretzel(3, 5, 3, sm, 0.3, 0.4));
  REQUIRE(GCP::make_pretzel(3, 5, 3, poly, 0.3, 0.4));
  check_same();
}

TEMPLATE_TEST_CASE("Bad arguments give false and an empty mesh", "[generators]",
                   Surface_mesh, Polyhedron)
{
  TestType m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  GCP::Grid_triangulation big_jitter, negative_jitter, nan_jitter;
  big_jitter.jitter = 0.5;
  negative_jitter.jitter = -0.1;
  nan_jitter.jitter = nan;

  // Each call starts from a non-empty mesh, to see that it is cleared.
  const auto fails = [&m](const auto& make) {
    REQUIRE(GCP::make_planar_disk(1., 2, m));
    REQUIRE(num_faces(m) > 0);
    const bool ok = make();
    return !ok && num_vertices(m) == 0 && num_faces(m) == 0 && num_halfedges(m) == 0;
  };

  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 1., 2, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 1., 8, 2, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(1., 1., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(1., 2., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 0., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., -1., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(nan, 1., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(inf, 1., 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 1., 8, 8, m, big_jitter); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 1., 8, 8, m, negative_jitter); }));
  CHECK(fails([&] { return GCP::make_torus_of_revolution(2., 1., 8, 8, m, nan_jitter); }));

  CHECK(fails([&] { return GCP::make_twisted_elliptic_torus(2., 2., 1., 1, 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_twisted_elliptic_torus(2., 1., 2.5, 1, 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_twisted_elliptic_torus(2., 0., 1., 1, 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_twisted_elliptic_torus(2., 1., nan, 1, 8, 8, m); }));
  CHECK(fails([&] { return GCP::make_twisted_elliptic_torus(2., 1., 0.5, 1, 8, 1, m); }));
  CHECK(fails([&] {
    return GCP::make_twisted_elliptic_torus(2., 1., 0.5, 1, 8, 8, m, big_jitter);
  }));

  CHECK(fails([&] { return GCP::make_planar_annulus(2., 1., 4, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(1., 1., 4, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(0., 1., 4, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(-0.5, 1., 4, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(nan, 1., 4, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(0.5, 1., 0, 16, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(0.5, 1., 4, 2, m); }));
  CHECK(fails([&] { return GCP::make_planar_annulus(0.5, 1., 4, 16, m, negative_jitter); }));

  CHECK(fails([&] { return GCP::make_open_cylinder(0., 1., 16, 4, m); }));
  CHECK(fails([&] { return GCP::make_open_cylinder(1., -1., 16, 4, m); }));
  CHECK(fails([&] { return GCP::make_open_cylinder(1., inf, 16, 4, m); }));
  CHECK(fails([&] { return GCP::make_open_cylinder(1., 1., 2, 4, m); }));
  CHECK(fails([&] { return GCP::make_open_cylinder(1., 1., 16, 0, m); }));
  CHECK(fails([&] { return GCP::make_open_cylinder(1., 1., 16, 4, m, big_jitter); }));

  CHECK(fails([&] { return GCP::make_planar_disk(0., 4, m); }));
  CHECK(fails([&] { return GCP::make_planar_disk(-1., 4, m); }));
  CHECK(fails([&] { return GCP::make_planar_disk(nan, 4, m); }));
  CHECK(fails([&] { return GCP::make_planar_disk(1., 0, m); }));

  CHECK(fails([&] { return GCP::make_pretzel(0, 8, 4, m); }));
  CHECK(fails([&] { return GCP::make_pretzel(-2, 8, 4, m); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 1, 4, m); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 1, m); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, -0.1); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.5); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, nan); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.25, 0.); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.25, -1.); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.25, nan); }));
  CHECK(fails([&] { return GCP::make_pretzel(2, 8, 4, m, 0.25, inf); }));

  // And a good call after a failed one works again.
  REQUIRE(GCP::make_torus_of_revolution(2., 1., 8, 4, m));
  check_mesh(m, 32, 64, 0, 0);
}
