// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GEOMETRY_IMAGE_SAMPLING_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GEOMETRY_IMAGE_SAMPLING_H

#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

typedef std::array<double, 3> Vector_3d;
typedef std::array<double, 2> Vector_2d;
typedef std::array<std::size_t, 3> Index_triangle;

constexpr std::size_t no_pixel_face = (std::numeric_limits<std::size_t>::max)();

// A pixel centre at this distance (in (s, t) units, where the domain is the
// unit square) outside a face still counts as covered: it closes the
// round-off gaps between faces glued across a cut edge or a lattice side.
constexpr double coverage_tolerance = 1e-9;

inline bool is_finite(const Vector_3d& p)
{
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

inline double norm(const Vector_3d& v) { return std::sqrt(dot(v, v)); }

// Sum over the triangles around each point of their normal scaled by twice
// their area (not normalised; zero for a point of no triangle).
inline std::vector<Vector_3d> area_weighted_normals(const std::vector<Vector_3d>& points,
                                                   const std::vector<Index_triangle>& triangles)
{
  std::vector<Vector_3d> normals(points.size(), Vector_3d{{0., 0., 0.}});
  for(const Index_triangle& t : triangles)
  {
    const Vector_3d n = cross(difference(points[t[1]], points[t[0]]), difference(points[t[2]], points[t[0]]));
    for(std::size_t v : t)
      for(int k = 0; k < 3; ++k)
        normals[v][k] += n[k];
  }
  return normals;
}

// The triangles of a mesh, as indices into its points, with the faces of one
// chart marked and unit area-weighted vertex normals (over all faces).
template <class TriangleMesh>
struct Chart_triangles
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  Error_code code = Error_code::OK;
  std::string message;
  std::vector<Vector_3d> points;             // one per vertex, in vertices(tm) order
  std::vector<Vector_3d> normals;            // unit, one per vertex
  std::vector<Index_triangle> triangles;     // the chart's faces, corners at target(h), target(next(h)), ...
  std::vector<face_descriptor> chart_faces;  // parallel to `triangles`
  std::vector<std::size_t> face_index;       // parallel to `triangles`: position in faces(tm)
};

template <class TriangleMesh, class VertexPointMap, class FaceChartMap>
Chart_triangles<TriangleMesh> extract_chart_triangles(const TriangleMesh& tm, VertexPointMap vpm,
                                                      FaceChartMap chart_map, int chart)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  Chart_triangles<TriangleMesh> result;
  auto vertex_index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(typename GT::vertex_descriptor v : vertices(tm))
  {
    put(vertex_index, v, result.points.size());
    const auto& p = get(vpm, v);
    result.points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    if(!is_finite(result.points.back()))
    {
      result.code = Error_code::ERROR_NON_FINITE_COORDINATE;
      result.message = "vertex " + std::to_string(result.points.size() - 1) + " has a non-finite coordinate";
      return result;
    }
  }
  std::vector<Index_triangle> all_triangles;
  std::size_t fi = 0;
  for(typename GT::face_descriptor f : faces(tm))
  {
    const typename GT::halfedge_descriptor h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h)
    {
      result.code = Error_code::ERROR_NON_TRIANGLE_FACE;
      result.message = "face " + std::to_string(fi) + " is not a triangle";
      return result;
    }
    all_triangles.push_back({{get(vertex_index, target(h, tm)), get(vertex_index, target(next(h, tm), tm)),
                              get(vertex_index, source(h, tm))}});
    if(get(chart_map, f) == chart)
    {
      result.triangles.push_back(all_triangles.back());
      result.chart_faces.push_back(f);
      result.face_index.push_back(fi);
    }
    ++fi;
  }
  if(result.triangles.empty())
  {
    result.code = Error_code::ERROR_WRONG_PARAMETER;
    result.message = "chart " + std::to_string(chart) + " has no face";
    return result;
  }
  result.normals = area_weighted_normals(result.points, all_triangles);
  for(Vector_3d& n : result.normals)
  {
    const double length = norm(n);
    if(length > 0.)
      for(double& c : n)
        c /= length;
  }
  return result;
}

// What covers one pixel: the face (a position in the rasterised list) whose
// interior is deepest at the pixel centre, and the interpolation weights.
struct Pixel_hit
{
  std::size_t face = no_pixel_face;
  Vector_3d weights{{0., 0., 0.}};
  double depth = -std::numeric_limits<double>::infinity(); // distance inside the face, pixel units
};

// Rasterises triangles given by their corners in (s, t) coordinates onto the
// n x n pixel centres ((i + 1/2) / n, (j + 1/2) / n), pixel (i, j) at j n + i.
// Periodic: pixel indices wrap, which is the same as also testing every
// lattice translate of each face. Otherwise faces are clipped to the grid.
inline std::vector<Pixel_hit> rasterize(const std::vector<std::array<Vector_2d, 3> >& st_faces,
                                        std::size_t n, bool periodic)
{
  std::vector<Pixel_hit> hits(n * n);
  const double scale = double(n);
  const double tolerance = coverage_tolerance * scale;
  const long long ln = (long long)n;
  for(std::size_t f = 0; f < st_faces.size(); ++f)
  {
    // In pixel units, pixel (i, j) centred at (i, j).
    std::array<Vector_2d, 3> q;
    for(int k = 0; k < 3; ++k)
      q[k] = {{st_faces[f][k][0] * scale - 0.5, st_faces[f][k][1] * scale - 0.5}};
    const double twice_area = (q[1][0] - q[0][0]) * (q[2][1] - q[0][1]) - (q[1][1] - q[0][1]) * (q[2][0] - q[0][0]);
    if(!(std::abs(twice_area) > 0.))
      continue;
    std::array<double, 3> edge_length;
    for(int k = 0; k < 3; ++k)
    {
      const Vector_2d& a = q[(k + 1) % 3];
      const Vector_2d& b = q[(k + 2) % 3];
      edge_length[k] = std::hypot(b[0] - a[0], b[1] - a[1]);
    }
    const double x_min = (std::min)({q[0][0], q[1][0], q[2][0]}) - tolerance;
    const double x_max = (std::max)({q[0][0], q[1][0], q[2][0]}) + tolerance;
    const double y_min = (std::min)({q[0][1], q[1][1], q[2][1]}) - tolerance;
    const double y_max = (std::max)({q[0][1], q[1][1], q[2][1]}) + tolerance;
    long long i0 = (long long)std::ceil(x_min), i1 = (long long)std::floor(x_max);
    long long j0 = (long long)std::ceil(y_min), j1 = (long long)std::floor(y_max);
    if(!periodic)
    {
      i0 = (std::max)(i0, 0LL);
      j0 = (std::max)(j0, 0LL);
      i1 = (std::min)(i1, ln - 1);
      j1 = (std::min)(j1, ln - 1);
    }
    for(long long j = j0; j <= j1; ++j)
      for(long long i = i0; i <= i1; ++i)
      {
        Vector_3d b;
        double depth = std::numeric_limits<double>::infinity();
        for(int k = 0; k < 3; ++k)
        {
          const Vector_2d& a = q[(k + 1) % 3];
          const Vector_2d& c = q[(k + 2) % 3];
          b[k] = ((c[0] - a[0]) * (double(j) - a[1]) - (c[1] - a[1]) * (double(i) - a[0])) / twice_area;
          depth = (std::min)(depth, b[k] * std::abs(twice_area) / edge_length[k]);
        }
        if(depth < -tolerance)
          continue;
        const std::size_t pixel = std::size_t(((j % ln) + ln) % ln) * n + std::size_t(((i % ln) + ln) % ln);
        Pixel_hit& hit = hits[pixel];
        if(depth <= hit.depth)
          continue;
        // Clamped: a pixel in the tolerance band is not extrapolated.
        double sum = 0.;
        for(double& w : b)
          sum += (w = (std::max)(w, 0.));
        for(double& w : b)
          w /= sum;
        hit.face = f;
        hit.weights = b;
        hit.depth = depth;
      }
  }
  return hits;
}

// The regular mesh of a geometry image: every grid quad whose four pixels are
// valid (with wrap-around quads when periodic), split along its shorter
// diagonal in space. Counterclockwise in (i, j) unless `reversed`.
inline std::vector<Index_triangle> grid_triangles(std::size_t n, bool periodic, bool reversed,
                                                  const std::vector<unsigned char>& valid,
                                                  const std::vector<Vector_3d>& positions)
{
  std::vector<Index_triangle> triangles;
  const std::size_t cells = periodic ? n : n - 1;
  for(std::size_t j = 0; j < cells; ++j)
    for(std::size_t i = 0; i < cells; ++i)
    {
      const std::size_t i1 = (i + 1) % n, j1 = (j + 1) % n;
      const std::size_t p00 = j * n + i, p10 = j * n + i1, p11 = j1 * n + i1, p01 = j1 * n + i;
      if(!valid[p00] || !valid[p10] || !valid[p11] || !valid[p01])
        continue;
      const bool main_diagonal = norm(difference(positions[p11], positions[p00])) <=
                                 norm(difference(positions[p01], positions[p10]));
      const std::array<Index_triangle, 2> quad =
        main_diagonal ? std::array<Index_triangle, 2>{{{{p00, p10, p11}}, {{p00, p11, p01}}}}
                      : std::array<Index_triangle, 2>{{{{p00, p10, p01}}, {{p10, p11, p01}}}};
      for(Index_triangle t : quad)
      {
        if(reversed)
          std::swap(t[1], t[2]);
        triangles.push_back(t);
      }
    }
  return triangles;
}

// Largest distance from the corners and centroids of the triangles of A to
// the triangles of B (AABB tree on B; degenerate triangles of B are left out,
// they add no point that their neighbours do not have). Negative if B has no
// non-degenerate triangle.
inline double one_sided_distance(const std::vector<Vector_3d>& points_a, const std::vector<Index_triangle>& triangles_a,
                                 const std::vector<Vector_3d>& points_b, const std::vector<Index_triangle>& triangles_b)
{
  typedef CGAL::Simple_cartesian<double> K;
  typedef std::vector<K::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<K, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive> > Tree;
  const auto point = [](const Vector_3d& p) { return K::Point_3(p[0], p[1], p[2]); };
  std::vector<K::Triangle_3> soup;
  soup.reserve(triangles_b.size());
  for(const Index_triangle& t : triangles_b)
    if(norm(cross(difference(points_b[t[1]], points_b[t[0]]), difference(points_b[t[2]], points_b[t[0]]))) > 0.)
      soup.push_back(K::Triangle_3(point(points_b[t[0]]), point(points_b[t[1]]), point(points_b[t[2]])));
  if(soup.empty())
    return -1.;
  Tree tree(soup.begin(), soup.end());
  tree.accelerate_distance_queries();
  double squared = 0.;
  std::vector<char> seen(points_a.size(), 0);
  for(const Index_triangle& t : triangles_a)
  {
    Vector_3d centroid{{0., 0., 0.}};
    for(std::size_t v : t)
    {
      for(int k = 0; k < 3; ++k)
        centroid[k] += points_a[v][k] / 3.;
      if(!seen[v])
      {
        seen[v] = 1;
        squared = (std::max)(squared, tree.squared_distance(point(points_a[v])));
      }
    }
    squared = (std::max)(squared, tree.squared_distance(point(centroid)));
  }
  return std::sqrt(squared);
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GEOMETRY_IMAGE_SAMPLING_H
