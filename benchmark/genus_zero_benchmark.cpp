// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// genus_zero_benchmark: measures conformal_map_to_sphere() and
// conformal_map_to_disk() (issue 20).
//
// Part A, on every mesh file of the command line (read and prepared as gcparam
// does: read_polygon_soup_file(), prepare_polygon_soup() with its defaults,
// polygons triangulated): a closed genus-0 mesh is mapped to the sphere, a
// topological disk to the unit disk (centre: null_vertex(), the library's
// choice); other meshes are listed as skipped. Disks are also mapped by
// CGAL's Surface_mesh_parameterization: Discrete_conformal_map_parameterizer_3
// and ARAP_parameterizer_3 with Circular_border_arc_length_parameterizer_3
// (the border on a circle, spaced by arc length; CGAL's ARAP is a free-border
// method that uses the circle for its initial map only), and
// LSCM_parameterizer_3 (free border, two vertices pinned by
// Two_vertices_parameterizer_3). Every
// map is measured by the same function, on the coordinates written into the
// caller's property map: faces turned the wrong way or flat counted with
// CGAL's exact predicates (sphere: orientation(O, a, b, c) of the chord
// triangle; disk: orientation of the 2D triangle), the boundary's distance to
// the circle and the points outside the disk (exact), then the library's own
// measures of angle error and area scale (internal::spherical_distortion(),
// internal::measure_distortion()) and of collapsed faces. CGAL's circle has
// centre (1/2, 1/2) and radius 1/2: its maps are measured against that circle
// and their distortion after scaling to the unit disk. Times: best of
// --repeat runs (1 run from 300k faces on).
//
// Part B, the speed target: conformal_map_to_sphere() of icospheres
// (class I geodesic spheres: each face of an icosahedron cut into k^2
// triangles, points projected on the sphere; 20 k^2 faces) of about
// 100k, 300k and 1M faces, against a baseline measured in the same run on
// the same mesh: one CHOLMOD factorization (Cholmod_solver_traits::factor(),
// symbolic and numeric) of the pinned cotangent Laplacian that the sphere
// map's dipole maps factor first (make_pinned_laplacian(), the vertex pinned
// as there: the first one outside pole face 0 and the face farthest from it),
// runs alternating with the maps (--repeat of each below 300k faces, else 2;
// the best of each).
// The ratio map / factorization is the figure of merit (target: at most 3):
// it does not depend on the machine as much as the times do.
//
// Usage: gcp_genus_zero_benchmark [--repeat N] [--sizes N,N,...] [--no-speed] [--no-cgal]
//                                 [--cpu MODEL] [--output FILE.md] MESH...

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <CGAL/global_conformal_parameterization.h>

#include <sys/utsname.h>

#include <algorithm>
#include <array>
#include <complex>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace GCP = CGAL::Global_conformal_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace I = CGAL::Global_conformal_parameterization::internal;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_2 Point_2;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
typedef GCP::Surface_topology<Mesh> Topology;
typedef std::chrono::steady_clock Clock;

namespace {

double ms_since(const Clock::time_point& start)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The best time of `runs` calls of `run` (which returns false on failure: the
// runs stop there).
double best_time_ms(int runs, const std::function<bool()>& run)
{
  double best = std::numeric_limits<double>::infinity();
  for(int r = 0; r < runs; ++r)
  {
    const auto start = Clock::now();
    const bool ok = run();
    best = std::min(best, ms_since(start));
    if(!ok)
      break;
  }
  return best;
}

int runs_for(std::size_t faces, int repeat) { return faces >= 300000 ? 1 : repeat; }

// ---------------------------------------------------------------------------
// Input, as gcparam reads it.

bool read_mesh(const std::string& file, Mesh& mesh, std::string& error)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  const GCP::File_read_report read = GCP::read_polygon_soup_file(file, points, polygons);
  if(!read.is_valid())
  {
    error = read.message;
    return false;
  }
  std::vector<GCP::Prepared_soup<Point_3> > soups;
  const GCP::Soup_preparation_report prepared = GCP::prepare_polygon_soup(points, polygons, soups);
  if(!prepared.is_valid())
  {
    error = std::string(GCP::get_error_message(prepared.code)) + ": " + prepared.message;
    return false;
  }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(soups.front().points, soups.front().triangles, mesh);
  return true;
}

// A class I geodesic sphere: each face of the icosahedron cut into k^2
// triangles, the points projected on the unit sphere. A point is computed
// from its barycentric weights on the icosahedron's vertices, sorted by
// vertex, so that the faces sharing it compute the same one.
void make_icosphere(int k, Mesh& mesh)
{
  const double phi = (1. + std::sqrt(5.)) / 2.;
  const std::array<std::array<double, 3>, 12> corners{{{-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0},
                                                       {0, -1, phi}, {0, 1, phi}, {0, -1, -phi}, {0, 1, -phi},
                                                       {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}}};
  std::vector<std::array<int, 3> > faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11},
                                         {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                         {3, 9, 4},  {3, 4, 2},  {3, 2, 6},  {3, 6, 8},  {3, 8, 9},
                                         {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},  {9, 8, 1}};
  typedef std::array<int, 6> Key; // (vertex, weight) pairs sorted by vertex, unused pairs (-1, 0)
  std::map<Key, std::size_t> index;
  std::vector<Point_3> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  auto point = [&](const std::array<int, 3>& f, int i, int j) {
    std::array<std::pair<int, int>, 3> w{{{f[0], k - i - j}, {f[1], i}, {f[2], j}}};
    std::sort(w.begin(), w.end());
    Key key{{-1, 0, -1, 0, -1, 0}};
    int used = 0;
    for(const auto& p : w)
      if(p.second > 0)
      {
        key[std::size_t(2 * used)] = p.first;
        key[std::size_t(2 * used + 1)] = p.second;
        ++used;
      }
    auto inserted = index.emplace(key, points.size());
    if(inserted.second)
    {
      std::array<double, 3> x{{0., 0., 0.}};
      for(int u = 0; u < used; ++u)
        for(int c = 0; c < 3; ++c)
          x[std::size_t(c)] += double(key[std::size_t(2 * u + 1)]) * corners[std::size_t(key[std::size_t(2 * u)])][std::size_t(c)];
      const double norm = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
      points.emplace_back(x[0] / norm, x[1] / norm, x[2] / norm);
    }
    return inserted.first->second;
  };
  for(const std::array<int, 3>& f : faces)
    for(int i = 0; i < k; ++i)
      for(int j = 0; i + j < k; ++j)
      {
        triangles.push_back({{point(f, i, j), point(f, i + 1, j), point(f, i, j + 1)}});
        if(i + j + 2 <= k)
          triangles.push_back({{point(f, i + 1, j), point(f, i + 1, j + 1), point(f, i, j + 1)}});
      }
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

// ---------------------------------------------------------------------------
// The measures, shared by every map.

struct Map_measures
{
  std::size_t negative = 0, flat = 0;  // exact orientations of the face images
  long covering_degree = 0;            // sphere: times the chord triangles cover it
  double radius_error = 0.;            // sphere: max ||p| - 1| of all points; disk: of the boundary points
  std::size_t boundary_outside = 0;    // disk: boundary points strictly outside the circle (exact)
  std::size_t interior_not_inside = 0; // disk: other points on or outside it (exact)
  std::size_t collapsed = 0;           // faces whose image's longest edge is below 2^-40 (of the radius)
  GCP::Map_distortion distortion;      // angle error and area scale (of the chord triangles on the sphere)
};

// The image of each vertex, by its index in `vertices(mesh)` (Surface_mesh: idx()).
typedef std::vector<std::array<double, 3> > Vertex_images;

// `image` is what the map wrote, as written; a disk map is measured against
// the circle of `centre` and `radius`, its distortion after scaling to the
// unit disk. `disk` false: a map to the unit sphere.
Map_measures measure_map(const Mesh& mesh, const Topology& topology, const Vertex_images& image, bool disk,
                         const Point_2& centre = Point_2(0., 0.), double radius = 1.)
{
  Map_measures measures;
  const Point_3 origin(0., 0., 0.);
  for(face_descriptor f : faces(mesh))
  {
    const halfedge_descriptor h = halfedge(f, mesh);
    const std::array<double, 3>& a = image[target(h, mesh).idx()];
    const std::array<double, 3>& b = image[target(next(h, mesh), mesh).idx()];
    const std::array<double, 3>& c = image[source(h, mesh).idx()];
    const CGAL::Orientation o =
      disk ? CGAL::orientation(Point_2(a[0], a[1]), Point_2(b[0], b[1]), Point_2(c[0], c[1]))
           : CGAL::orientation(origin, Point_3(a[0], a[1], a[2]), Point_3(b[0], b[1], b[2]), Point_3(c[0], c[1], c[2]));
    measures.negative += o == CGAL::NEGATIVE;
    measures.flat += o == CGAL::COLLINEAR;
  }
  for(vertex_descriptor v : vertices(mesh))
  {
    const std::array<double, 3>& p = image[v.idx()];
    if(disk)
    {
      const Point_2 z(p[0], p[1]);
      const CGAL::Comparison_result side = CGAL::compare_squared_distance(z, centre, radius * radius);
      if(is_border(v, mesh))
      {
        measures.boundary_outside += side == CGAL::LARGER;
        measures.radius_error =
          std::max(measures.radius_error, std::abs(std::sqrt(CGAL::squared_distance(z, centre)) / radius - 1.));
      }
      else
        measures.interior_not_inside += side != CGAL::SMALLER;
    }
    else
      measures.radius_error = std::max(measures.radius_error, std::abs(std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - 1.));
  }
  // The library's measures, in the order of its indexed mesh.
  const I::Indexed_mesh& m = topology.data().mesh;
  const auto& d = topology.descriptors();
  std::vector<I::Point_array> x(m.number_of_vertices);
  for(std::size_t v = 0; v < x.size(); ++v)
  {
    const std::array<double, 3>& p = image[d.vertices[v].idx()];
    x[v] = disk ? I::Point_array{{(p[0] - centre.x()) / radius, (p[1] - centre.y()) / radius, 0.}} : p;
  }
  measures.collapsed = I::count_collapsed_faces(m, x);
  if(disk)
  {
    std::vector<std::complex<double> > corners(3 * m.number_of_faces);
    for(std::size_t h = 0; h < corners.size(); ++h)
    {
      const I::Point_array& p = x[std::size_t(m.face_vertex[h])];
      corners[h] = std::complex<double>(p[0], p[1]);
    }
    measures.distortion = I::measure_distortion(m, corners);
  }
  else
  {
    measures.distortion = I::spherical_distortion(m, x);
    measures.covering_degree = I::sphere_covering_degree(m, x);
  }
  return measures;
}

// ---------------------------------------------------------------------------
// Rows of the tables.

std::string fixed(double x, int digits)
{
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << x;
  return out.str();
}

std::string general(double x)
{
  std::ostringstream out;
  out << std::setprecision(3) << x;
  return out.str();
}

std::string base_name(const std::string& file)
{
  const std::size_t slash = file.find_last_of('/');
  return slash == std::string::npos ? file : file.substr(slash + 1);
}

// The flip column: faces turned the wrong way, and flat ones if any.
std::string flip_column(const Map_measures& q)
{
  std::ostringstream out;
  out << q.negative << (q.flat ? " (+" + std::to_string(q.flat) + " flat)" : std::string()) << " | ";
  return out.str();
}

// Disk: boundary points outside the circle / other points not inside it.
std::string outside_column(const Map_measures& q)
{
  return std::to_string(q.boundary_outside) + " / " + std::to_string(q.interior_not_inside);
}

// The columns after the domain's: angles, area scale, collapsed faces, time.
std::string distortion_columns(const Map_measures& q, double ms, int runs)
{
  std::ostringstream out;
  out << fixed(q.distortion.angle_mean_deg, 3) << " | " << fixed(q.distortion.angle_max_deg, 2) << " | "
      << general(q.distortion.area_scale_min) << " | " << general(q.distortion.area_scale_max) << " | " << q.collapsed
      << " | " << fixed(ms, 1) << " (" << runs << ") |";
  return out.str();
}

// What the library says besides the map: code, and a mismatch of its own flip count with ours.
std::string library_note(const GCP::Genus_zero_map_result& r, const Map_measures& q)
{
  std::string note = r.code == GCP::Error_code::OK ? std::string(GCP::genus_zero_method_name(r.method))
                                       : std::string(GCP::get_error_message(r.code)) + ": " + r.message;
  if(r.angle_optimized)
    note += ", " + std::to_string(r.optimization_steps) + " Newton steps";
  if(r.distortion.flipped_faces != q.negative)
    note += " (reports " + std::to_string(r.distortion.flipped_faces) + " flipped)";
  return note;
}

struct Tables
{
  std::vector<std::string> sphere, disk, skipped, speed;
};

// The best time of `runs` sphere maps of `mesh`, into one map created before
// them; `result` and `q` are those of the last run, measured.
double time_sphere_map(Mesh& mesh, const Topology& topology, int runs, GCP::Genus_zero_map_result& result,
                       Map_measures& q)
{
  auto sphere_map = mesh.add_property_map<vertex_descriptor, Point_3>("v:sphere", Point_3(0., 0., 0.)).first;
  const double ms = best_time_ms(runs, [&]() {
    result = GCP::conformal_map_to_sphere(mesh, sphere_map);
    return result.code == GCP::Error_code::OK;
  });
  Vertex_images image(num_vertices(mesh));
  for(vertex_descriptor v : vertices(mesh))
    image[v.idx()] = {{sphere_map[v].x(), sphere_map[v].y(), sphere_map[v].z()}};
  q = measure_map(mesh, topology, image, false);
  mesh.remove_property_map(sphere_map);
  return ms;
}

void benchmark_sphere(const std::string& name, Mesh& mesh, const Topology& topology, int repeat, Tables& tables)
{
  GCP::Genus_zero_map_result result;
  Map_measures q;
  const int runs = runs_for(num_faces(mesh), repeat);
  const double ms = time_sphere_map(mesh, topology, runs, result, q);
  std::ostringstream row;
  row << "| " << name << " | " << num_faces(mesh) << " | " << library_note(result, q) << " | " << flip_column(q)
      << q.covering_degree << " | " << general(q.radius_error) << " | " << distortion_columns(q, ms, runs);
  tables.sphere.push_back(row.str());
  std::cout << row.str() << std::endl;
}

template <class Parameterizer>
void benchmark_cgal_disk(const std::string& name, const std::string& method, Mesh& mesh,
                         const Topology& topology, Parameterizer parameterizer, bool on_circle, int repeat,
                         Tables& tables)
{
  auto uv = mesh.add_property_map<vertex_descriptor, Point_2>("v:cgal_uv", Point_2(0., 0.)).first;
  const halfedge_descriptor border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  SMP::Error_code code = SMP::OK;
  const int runs = runs_for(num_faces(mesh), repeat);
  const double ms = best_time_ms(runs, [&]() {
    code = SMP::parameterize(mesh, parameterizer, border, uv);
    return code == SMP::OK;
  });
  std::ostringstream row;
  row << "| " << name << " | " << num_faces(mesh) << " | " << method;
  if(code != SMP::OK)
    row << ": " << SMP::get_error_message(code);
  Vertex_images image(num_vertices(mesh));
  for(vertex_descriptor v : vertices(mesh))
    image[v.idx()] = {{uv[v].x(), uv[v].y(), 0.}};
  // CGAL's circle: centre (1/2, 1/2), radius 1/2. Free-border maps (LSCM,
  // ARAP) have no circle: their distortion is measured as it is (their area
  // scale is their own).
  const Map_measures q = on_circle ? measure_map(mesh, topology, image, true, Point_2(0.5, 0.5), 0.5)
                                   : measure_map(mesh, topology, image, true);
  row << " | " << flip_column(q) << (on_circle ? general(q.radius_error) : std::string("-")) << " | "
      << (on_circle ? outside_column(q) : std::string("-")) << " | " << distortion_columns(q, ms, runs);
  tables.disk.push_back(row.str());
  std::cout << row.str() << std::endl;
  mesh.remove_property_map(uv);
}

void benchmark_disk(const std::string& name, Mesh& mesh, const Topology& topology, int repeat, bool cgal,
                    Tables& tables)
{
  auto uv = mesh.add_property_map<halfedge_descriptor, Point_2>("h:disk", Point_2(0., 0.)).first;
  GCP::Genus_zero_map_result result;
  const int runs = runs_for(num_faces(mesh), repeat);
  const double ms = best_time_ms(runs, [&]() {
    result = GCP::conformal_map_to_disk(mesh, Mesh::null_vertex(), uv);
    return result.code == GCP::Error_code::OK;
  });
  // Every corner of a vertex has the same point: the vertex's image.
  Vertex_images image(num_vertices(mesh));
  for(halfedge_descriptor h : halfedges(mesh))
    if(!is_border(h, mesh))
      image[target(h, mesh).idx()] = {{uv[h].x(), uv[h].y(), 0.}};
  const Map_measures q = measure_map(mesh, topology, image, true);
  std::ostringstream row;
  row << "| " << name << " | " << num_faces(mesh) << " | ours: " << library_note(result, q) << " | "
      << flip_column(q) << general(q.radius_error) << " | " << outside_column(q) << " | " << distortion_columns(q, ms, runs);
  tables.disk.push_back(row.str());
  std::cout << row.str() << std::endl;
  mesh.remove_property_map(uv);
  if(!cgal)
    return;
  typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Circle;
  benchmark_cgal_disk(name, "CGAL DCM, circle (arc length)", mesh, topology,
                      SMP::Discrete_conformal_map_parameterizer_3<Mesh, Circle>(), true, repeat, tables);
  // CGAL's ARAP is a free-border method: the circle only places the border
  // of its initial map (mean value coordinates); the border then moves.
  benchmark_cgal_disk(name, "CGAL ARAP, free border (MVC start on the circle)", mesh, topology,
                      SMP::ARAP_parameterizer_3<Mesh, Circle>(), false, repeat, tables);
  benchmark_cgal_disk(name, "CGAL LSCM, free border (2 pinned)", mesh, topology, SMP::LSCM_parameterizer_3<Mesh>(),
                      false, repeat, tables);
}

void benchmark_file(const std::string& file, int repeat, bool cgal, Tables& tables)
{
  const std::string name = base_name(file);
  Mesh mesh;
  std::string error;
  if(!read_mesh(file, mesh, error))
  {
    tables.skipped.push_back("| " + name + " | input rejected: " + error + " |");
    return;
  }
  const Topology topology(mesh);
  if(!topology.is_valid() || topology.genus() != 0 || topology.number_of_boundary_loops() > 1)
  {
    std::ostringstream why;
    if(!topology.is_valid())
      why << topology.error_message();
    else
      why << "genus " << topology.genus() << ", " << topology.number_of_boundary_loops() << " boundary loops";
    tables.skipped.push_back("| " + name + " | " + why.str() + " |");
    return;
  }
  if(topology.is_closed())
    benchmark_sphere(name, mesh, topology, repeat, tables);
  else
    benchmark_disk(name, mesh, topology, repeat, cgal, tables);
}

// ---------------------------------------------------------------------------
// Part B.

// The pinned cotangent Laplacian of the sphere map's dipole maps.
GCP::Default_solver_traits::Matrix dipole_laplacian(const Topology& topology)
{
  const I::Indexed_mesh& m = topology.data().mesh;
  const int pole = 0;
  const std::array<double, 3> near = I::face_centroid(m, pole);
  int far_face = pole;
  double farthest = -1.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::array<double, 3> d = I::difference(I::face_centroid(m, int(f)), near);
    if(I::dot(d, d) > farthest)
    {
      farthest = I::dot(d, d);
      far_face = int(f);
    }
  }
  std::vector<char> in_a_pole(m.number_of_vertices, 0);
  for(int f : {pole, far_face})
    for(int i = 0; i < 3; ++i)
      in_a_pole[std::size_t(m.face_vertex[3 * std::size_t(f) + std::size_t(i)])] = 1;
  const int pinned = int(std::find(in_a_pole.begin(), in_a_pole.end(), 0) - in_a_pole.begin());
  return I::make_pinned_laplacian<GCP::Default_solver_traits::Matrix>(m, I::hodge_star_1(m), pinned);
}

// One factorization of it by Cholmod_solver_traits (symbolic and numeric), the
// baseline: its time, or infinity on failure.
double time_factorization(const GCP::Default_solver_traits::Matrix& laplacian)
{
  GCP::Default_solver_traits solver;
  GCP::Default_solver_traits::NT denominator = 1;
  const auto start = Clock::now();
  const bool ok = solver.factor(laplacian, denominator);
  const double ms = ms_since(start);
  return ok ? ms : std::numeric_limits<double>::infinity();
}

void benchmark_speed(std::size_t target_faces, int repeat, Tables& tables)
{
  const int k = std::max(1, int(std::lround(std::sqrt(double(target_faces) / 20.))));
  Mesh mesh;
  make_icosphere(k, mesh);
  const Topology topology(mesh);
  // Alternating, factorization then map, so that both run as often with the
  // heap as warm; the best of each.
  const int runs = target_faces >= 300000 ? 2 : repeat;
  GCP::Default_solver_traits::Matrix laplacian = dipole_laplacian(topology);
  double factor_ms = std::numeric_limits<double>::infinity(), map_ms = factor_ms;
  GCP::Genus_zero_map_result result;
  Map_measures q;
  for(int r = 0; r < runs; ++r)
  {
    factor_ms = std::min(factor_ms, time_factorization(laplacian));
    map_ms = std::min(map_ms, time_sphere_map(mesh, topology, 1, result, q));
  }
  const bool factored = std::isfinite(factor_ms);
  std::ostringstream row;
  row << "| icosphere k=" << k << " | " << num_faces(mesh) << " | " << library_note(result, q) << " | " << q.negative
      << " | " << fixed(q.distortion.angle_mean_deg, 3) << " | " << fixed(map_ms, 0) << " | "
      << (factored ? fixed(factor_ms, 0) : std::string("failed")) << " | " << runs << " | "
      << (factored ? fixed(map_ms / factor_ms, 2) : std::string("-")) << " |";
  tables.speed.push_back(row.str());
  std::cout << row.str() << std::endl;
}

// `cpu`: the CPU model, as --cpu gave it (scripts/genus_zero_benchmark.sh reads /proc/cpuinfo).
std::string machine(const std::string& cpu)
{
  utsname u;
  std::ostringstream out;
  if(!cpu.empty())
    out << cpu << ", ";
  out << std::thread::hardware_concurrency() << " hardware threads";
  if(uname(&u) == 0)
    out << ", " << u.sysname << " " << u.release;
  out << ", solver " << GCP::default_solver_name();
  return out.str();
}

void print_tables(const Tables& t, const std::string& cpu, std::ostream& out)
{
  out << "Machine: " << machine(cpu) << "\n\n";
  if(!t.sphere.empty())
  {
    out << "Closed genus-0 meshes, conformal_map_to_sphere() (flips: exact orientation(O, a, b, c) of the chord "
           "triangles; degree: times they cover the sphere; area scale: chord triangle area / face area)\n\n"
        << "| mesh | faces | construction | flipped | degree | max \\|\\|p\\|-1\\| | angle mean (deg) | angle max "
           "(deg) | area scale min | area scale max | collapsed | time ms (runs) |\n"
        << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for(const std::string& row : t.sphere) out << row << "\n";
    out << "\n";
  }
  if(!t.disk.empty())
  {
    out << "Topological disks, conformal_map_to_disk() (centre: null_vertex()) and CGAL's parameterizers (flips: "
           "exact 2D orientation; boundary: max \\|\\|z\\|-1\\| of the boundary points, radius 1/2 around (1/2, 1/2) "
           "for CGAL; outside: boundary points strictly outside that circle / other points on or outside it, exact; distortion "
           "after scaling to the unit disk, that of the free-border maps LSCM and ARAP as it is)\n\n"
        << "| mesh | faces | method | flipped | boundary | outside | angle mean (deg) | angle max (deg) | area scale "
           "min | area scale max | collapsed | time ms (runs) |\n"
        << "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for(const std::string& row : t.disk) out << row << "\n";
    out << "\n";
  }
  if(!t.skipped.empty())
  {
    out << "Not genus-0 spheres or disks (skipped)\n\n| mesh | why |\n|---|---|\n";
    for(const std::string& row : t.skipped) out << row << "\n";
    out << "\n";
  }
  if(!t.speed.empty())
  {
    out << "Speed: conformal_map_to_sphere() of icospheres against one CHOLMOD factorization (symbolic + numeric) of "
           "the pinned cotangent Laplacian, same run (best of the runs each)\n\n"
        << "| mesh | faces | construction | flipped | angle mean (deg) | map ms | factorization ms | runs | ratio |\n"
        << "|---|---:|---|---:|---:|---:|---:|---:|---:|\n";
    for(const std::string& row : t.speed) out << row << "\n";
    out << "\n";
  }
}

int usage()
{
  std::cerr << "usage: gcp_genus_zero_benchmark [--repeat N] [--sizes N,N,...] [--no-speed] [--no-cgal] "
               "[--cpu MODEL] [--output FILE.md] MESH...\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
#if defined(CGAL_GCP_HAS_CHOLMOD)
  // The benchmark owns its process: CHOLMOD as gcparam runs it (huge pages,
  // OpenBLAS on one thread for small factorizations).
  GCP::set_default_process_wide_settings(GCP::Process_wide_settings::all());
#endif
  int repeat = 3;
  bool speed = true, cgal = true;
  std::vector<std::size_t> sizes{100000, 300000, 1000000};
  std::string output, cpu;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if(a == "--repeat" && has_value)
      repeat = std::max(1, std::atoi(argv[++i]));
    else if(a == "--sizes" && has_value)
    {
      sizes.clear();
      std::istringstream list(argv[++i]);
      std::string item;
      while(std::getline(list, item, ','))
        sizes.push_back(std::size_t(std::atol(item.c_str())));
    }
    else if(a == "--no-speed")
      speed = false;
    else if(a == "--no-cgal")
      cgal = false;
    else if(a == "--output" && has_value)
      output = argv[++i];
    else if(a == "--cpu" && has_value)
      cpu = argv[++i];
    else if(!a.empty() && a[0] == '-')
      return usage();
    else
      files.push_back(a);
  }
  Tables tables;
  for(const std::string& file : files)
    benchmark_file(file, repeat, cgal, tables);
  if(speed)
    for(std::size_t faces : sizes)
      benchmark_speed(faces, repeat, tables);
  std::cout << "\n";
  print_tables(tables, cpu, std::cout);
  if(!output.empty())
  {
    std::ofstream out(output);
    print_tables(tables, cpu, out);
    if(!out)
    {
      std::cerr << "cannot write " << output << "\n";
      return 3;
    }
  }
  return 0;
}
