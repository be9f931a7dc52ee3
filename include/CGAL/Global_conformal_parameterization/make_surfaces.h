// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MAKE_SURFACES_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MAKE_SURFACES_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// How the grid generators split their rectangular parameter grid into
/// triangles.
///
/// The grid has `n_u` by `n_v` cells. Each cell is split into two triangles
/// along one of its diagonals. With `jitter > 0`, every vertex that is not on
/// a boundary curve is moved in parameter space by an offset `(du, dv)`, drawn
/// uniformly with `|du| / cell_u + |dv| / cell_v <= jitter`. The offset is
/// measured in cell sizes, in the L1 norm. Because `jitter < 0.5`, every
/// triangle keeps its orientation in parameter space, whatever the diagonals.
/// Vertices on a boundary curve never move.
///
/// The map from parameter space to space is not affine. So in space, a
/// triangle made very thin by the jitter could still be degenerate, or fold
/// over. That happens on coarse or elongated cells with a jitter close to
/// 0.5. The generators check every triangle with exact predicates. If a
/// triangle is collinear, or if its normal points against the normal of the
/// same triangle without jitter, its vertices get their offsets halved. This
/// is repeated until no such triangle is left. The result is a mesh without
/// degenerate or folded triangles, for any `jitter` in [0, 0.5). On planar
/// meshes, all the triangles are counterclockwise.
///
/// The random numbers come from the raw output of a `std::mt19937` (no
/// `std::` distribution is used), so a given `seed` gives the same mesh on
/// every platform.
struct Grid_triangulation
{
  /// Largest offset of an interior vertex, in cell sizes (L1 norm, see
  /// above). The generators return `false` unless `0 <= jitter < 0.5`.
  double jitter = 0.;
  /// If `true`, the diagonal of each cell is picked at random. Otherwise every
  /// cell is split along its diagonal from `(i, j)` to `(i+1, j+1)`.
  bool random_diagonals = false;
  /// Seed of the `std::mt19937` used for the jitter and for the diagonals.
  unsigned int seed = 1;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

constexpr double two_pi = 6.283185307179586476925286766559;

template <class TriangleMesh>
using Mesh_point =
  typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;

// A point of the mesh's kernel, made from three doubles.
template <class TriangleMesh>
Mesh_point<TriangleMesh> to_point(const std::array<double, 3>& xyz)
{
  typedef typename CGAL::Kernel_traits<Mesh_point<TriangleMesh> >::Kernel Kernel;
  return Kernel().construct_point_3_object()(xyz[0], xyz[1], xyz[2]);
}

// Adds one vertex at (x, y, z). The point is built with the kernel of the
// mesh's point type.
template <class TriangleMesh>
typename boost::graph_traits<TriangleMesh>::vertex_descriptor
add_point(const std::array<double, 3>& xyz, TriangleMesh& tm)
{
  typename boost::graph_traits<TriangleMesh>::vertex_descriptor v = add_vertex(tm);
  put(get(CGAL::vertex_point, tm), v, to_point<TriangleMesh>(xyz));
  return v;
}

// Adds the triangles, given as indices into `vertices`. If one of them cannot
// be added, the mesh is cleared and the function returns false.
template <class TriangleMesh>
bool add_triangles(
  const std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& vertices,
  const std::vector<std::array<std::size_t, 3> >& triangles,
  TriangleMesh& tm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  for(const std::array<std::size_t, 3>& t : triangles)
  {
    const std::array<typename GT::vertex_descriptor, 3> face = {
      { vertices[t[0]], vertices[t[1]], vertices[t[2]] } };
    if(CGAL::Euler::add_face(face, tm) == GT::null_face())
    {
      CGAL::clear(tm);
      return false;
    }
  }
  return true;
}

// A number in [-1, 1) from the raw output of the engine. The engine's output
// is fixed by the standard, which the distributions' output is not.
inline double symmetric_unit(std::mt19937& rng)
{
  return 2. * (static_cast<double>(rng()) / 4294967296.) - 1.;
}

// The core of every grid generator. Triangulates the grid of n_u x n_v cells
// of [0,1]^2 and places vertex (u, v) at point(u, v), which must return an
// std::array<double, 3>. A periodic direction identifies its parameters 0
// and 1. The point function must then be 1-periodic in it.
//
// Vertex (i, j) has parameters (i / n_u, j / n_v) before the jitter, and
// index i + j * (number of vertices in direction u): the vertices are added
// row after row. Triangles are counterclockwise in the (u, v) plane. They
// are added cell by cell, in the same row order.
//
// The jitter offsets lie in the open L1 ball of radius 1/2 (in cell units).
// That keeps every triangle valid in parameter space: each vertex moves
// across each edge direction of the grid (the two axes and the two
// diagonals) by less than half of the corresponding height of the triangle.
// In space, the image of a very thin triangle can still fold over, because
// the point function is not affine. The last loop below catches those
// triangles (degenerate, or with a normal against that of the same triangle
// without jitter) and halves the offsets of their vertices until none is
// left. An offset halved `max_level` times is dropped. A triangle whose three
// offsets are dropped is the triangle without jitter, which passes the test.
// So every round that finds a folded triangle raises a level, and the loop
// ends.
//
// Returns false (and leaves tm empty) if the grid is too small for a
// manifold, if the jitter is out of [0, 0.5), or if a triangle of the grid
// without jitter is degenerate (only for nearly singular dimensions).
template <class TriangleMesh, class PointFunction>
bool make_grid_surface(std::size_t n_u, bool periodic_u,
                       std::size_t n_v, bool periodic_v,
                       const Grid_triangulation& grid,
                       const PointFunction& point,
                       TriangleMesh& tm)
{
  typedef typename CGAL::Kernel_traits<Mesh_point<TriangleMesh> >::Kernel Kernel;
  typedef std::array<double, 3> Xyz;

  CGAL::clear(tm);
  // A periodic direction needs 3 cells, so that no edge is repeated.
  if(n_u < (periodic_u ? 3u : 1u) || n_v < (periodic_v ? 3u : 1u) ||
     !(grid.jitter >= 0. && grid.jitter < 0.5))
    return false;

  const std::size_t rows_u = periodic_u ? n_u : n_u + 1; // vertices along u
  const std::size_t rows_v = periodic_v ? n_v : n_v + 1; // vertices along v
  const std::size_t n_vertices = rows_u * rows_v;
  std::mt19937 rng(grid.seed);

  // Jitter offsets, in cell units.
  std::vector<std::array<double, 2> > offset(n_vertices, { { 0., 0. } });
  if(grid.jitter > 0.)
    for(std::size_t v = 0; v < n_vertices; ++v)
    {
      const std::size_t i = v % rows_u, j = v / rows_u;
      if((periodic_u || (i > 0 && i < n_u)) && (periodic_v || (j > 0 && j < n_v)))
      {
        // (a, b) uniform in a square. Rotating it by 45 degrees and halving
        // it gives a uniform point of the unit L1 ball.
        const double a = symmetric_unit(rng), b = symmetric_unit(rng);
        offset[v] = { { grid.jitter * 0.5 * (a + b), grid.jitter * 0.5 * (a - b) } };
      }
    }

  const auto index = [&](std::size_t i, std::size_t j) {
    return (i % rows_u) + (j % rows_v) * rows_u;
  };
  std::vector<std::array<std::size_t, 3> > triangles;
  triangles.reserve(2 * n_u * n_v);
  for(std::size_t j = 0; j < n_v; ++j)
    for(std::size_t i = 0; i < n_u; ++i)
    {
      // Corners of the cell, counterclockwise.
      const std::size_t c00 = index(i, j), c10 = index(i + 1, j),
                        c11 = index(i + 1, j + 1), c01 = index(i, j + 1);
      const bool other_diagonal = grid.random_diagonals && (rng() >> 31) != 0;
      if(other_diagonal)
      {
        triangles.push_back({ { c00, c10, c01 } });
        triangles.push_back({ { c10, c11, c01 } });
      }
      else
      {
        triangles.push_back({ { c00, c10, c11 } });
        triangles.push_back({ { c00, c11, c01 } });
      }
    }

  // Position of vertex v with its offset halved `level` times.
  const int max_level = 8;
  const auto position = [&](std::size_t v, int level) {
    const double scale = level >= max_level ? 0. : std::ldexp(1., -level);
    return point((double(v % rows_u) + scale * offset[v][0]) / double(n_u),
                 (double(v / rows_u) + scale * offset[v][1]) / double(n_v));
  };

  // For each triangle without jitter: a point on the side its normal points to.
  const Kernel kernel;
  std::vector<Xyz> reference(n_vertices);
  for(std::size_t v = 0; v < n_vertices; ++v)
    reference[v] = position(v, max_level);
  std::vector<Mesh_point<TriangleMesh> > above;
  above.reserve(triangles.size());
  for(const std::array<std::size_t, 3>& t : triangles)
  {
    const Xyz &p = reference[t[0]], &q = reference[t[1]], &r = reference[t[2]];
    const Xyz e = { { q[0] - p[0], q[1] - p[1], q[2] - p[2] } },
              f = { { r[0] - p[0], r[1] - p[1], r[2] - p[2] } };
    const Xyz n = { { e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2],
                      e[0] * f[1] - e[1] * f[0] } };
    const double n_length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double e_length = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    if(!(n_length > 0.))
      return false;
    const double s = e_length / n_length;
    above.push_back(to_point<TriangleMesh>({ { p[0] + s * n[0], p[1] + s * n[1],
                                               p[2] + s * n[2] } }));
    // The triangle without jitter must pass the test of the loop below.
    const Mesh_point<TriangleMesh> pp = to_point<TriangleMesh>(p),
                                   qq = to_point<TriangleMesh>(q),
                                   rr = to_point<TriangleMesh>(r);
    if(kernel.collinear_3_object()(pp, qq, rr) ||
       kernel.orientation_3_object()(pp, qq, rr, above.back()) != CGAL::POSITIVE)
      return false;
  }

  // Pull back the vertices of the triangles that fold over in space.
  std::vector<int> level(n_vertices, grid.jitter > 0. ? 0 : max_level);
  std::vector<Mesh_point<TriangleMesh> > points(n_vertices);
  for(bool folded = true; folded; )
  {
    for(std::size_t v = 0; v < n_vertices; ++v)
      points[v] = to_point<TriangleMesh>(position(v, level[v]));
    folded = false;
    for(std::size_t k = 0; k < triangles.size(); ++k)
    {
      const Mesh_point<TriangleMesh> &p = points[triangles[k][0]],
                                     &q = points[triangles[k][1]],
                                     &r = points[triangles[k][2]];
      if(kernel.orientation_3_object()(p, q, r, above[k]) != CGAL::POSITIVE ||
         kernel.collinear_3_object()(p, q, r))
      {
        folded = true;
        for(std::size_t c : triangles[k])
          level[c] = (std::min)(level[c] + 1, max_level);
      }
    }
  }

  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertices;
  vertices.reserve(n_vertices);
  for(const Mesh_point<TriangleMesh>& p : points)
  {
    vertices.push_back(add_vertex(tm));
    put(get(CGAL::vertex_point, tm), vertices.back(), p);
  }
  return add_triangles(vertices, triangles, tm);
}

inline bool is_positive(double x) { return std::isfinite(x) && x > 0.; }

} // namespace internal
/// \endcond

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with a torus of revolution around the z axis, with
/// outward-facing triangles.
///
/// The centre circle of the tube has radius `R` and lies in the plane z = 0.
/// The vertex of grid coordinates (i, j) sits at angle
/// 2&pi;&nbsp;i&nbsp;/&nbsp;`n_major` around the z axis and at angle
/// 2&pi;&nbsp;j&nbsp;/&nbsp;`n_minor` around the tube, jitter aside. The
/// angle around the tube is measured from the outer equator, towards +z.
/// The mesh has `n_major * n_minor` vertices and `2 * n_major * n_minor`
/// triangles. It is closed, of genus 1. Vertex (i, j) is the
/// (i + j `n_major`)-th vertex created. The two triangles of each cell are
/// created in the same order.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param R radius of the centre circle of the tube.
/// \param r radius of the tube, with `0 < r < R`.
/// \param n_major number of grid cells around the z axis, at least 3.
/// \param n_minor number of grid cells around the tube, at least 3.
/// \param tm the output mesh. It is cleared first.
/// \param grid how the grid is triangulated (jitter and diagonals).
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_torus_of_revolution(double R, double r,
                              std::size_t n_major, std::size_t n_minor,
                              TriangleMesh& tm,
                              const Grid_triangulation& grid = Grid_triangulation())
{
  CGAL::clear(tm);
  if(!internal::is_positive(r) || !internal::is_positive(R - r))
    return false;
  const auto point = [R, r](double u, double v) {
    const double theta = internal::two_pi * u, phi = internal::two_pi * v;
    const double rho = R + r * std::cos(phi);
    return std::array<double, 3>{ { rho * std::cos(theta), rho * std::sin(theta),
                                    r * std::sin(phi) } };
  };
  return internal::make_grid_surface(n_major, true, n_minor, true, grid, point, tm);
}

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with a twisted torus whose tube has an elliptic
/// cross-section, with outward-facing triangles.
///
/// The cross-section in the half-plane of angle &theta; around the z axis is
/// an ellipse. It is centred on the circle of radius `R` of the plane z = 0,
/// and its semi-axes are `a` (radial) and `b` (along z), turned by
/// &alpha; = `half_twists`&nbsp;&theta;&nbsp;/&nbsp;2 in its own plane. After
/// one full turn around the z axis, the ellipse has turned by
/// `half_twists`&nbsp;&pi;. An ellipse is symmetric under a half turn, so the
/// surface closes up for any integer `half_twists`. If `a == b`, the surface
/// is the torus of revolution.
///
/// The conformal structure depends on the twist. With `half_twists == 0` the
/// surface is symmetric under z&nbsp;&rarr;&nbsp;-z, so its conformal modulus
/// is purely imaginary (a rectangular torus). With `a != b` and an odd
/// `half_twists`, the twist breaks that mirror symmetry, and the modulus has
/// a non-zero real part. That makes the surface a test case for a torus that
/// is not rectangular.
///
/// Grid vertex (i, j), jitter aside, sits at angle &theta; =
/// 2&pi;&nbsp;i&nbsp;/&nbsp;`n_major` and at the point of ellipse parameter
/// &phi;&nbsp;-&nbsp;&alpha;, with &phi; = 2&pi;&nbsp;j&nbsp;/&nbsp;`n_minor`.
/// Because of that shift, the grid lines close up after one turn, and when
/// `a == b` they are the usual meridians. The mesh has `n_major * n_minor`
/// vertices and `2 * n_major * n_minor` triangles. It is closed, of genus 1.
/// The vertices and triangles are created in the same order as in
/// `make_torus_of_revolution()`.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param R radius of the circle of ellipse centres.
/// \param a semi-axis of the cross-section that is radial when untwisted,
///        with `0 < a < R`.
/// \param b semi-axis of the cross-section that is along z when untwisted,
///        with `0 < b < R`.
/// \param half_twists number of half turns of the cross-section over one
///        turn around the z axis. Any integer, and its sign gives the
///        direction.
/// \param n_major number of grid cells around the z axis, at least 3.
/// \param n_minor number of grid cells around the tube, at least 3.
/// \param tm the output mesh. It is cleared first.
/// \param grid how the grid is triangulated (jitter and diagonals).
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_twisted_elliptic_torus(double R, double a, double b, int half_twists,
                                 std::size_t n_major, std::size_t n_minor,
                                 TriangleMesh& tm,
                                 const Grid_triangulation& grid = Grid_triangulation())
{
  CGAL::clear(tm);
  if(!internal::is_positive(a) || !internal::is_positive(b) ||
     !internal::is_positive(R - (std::max)(a, b)))
    return false;
  const auto point = [R, a, b, half_twists](double u, double v) {
    const double theta = internal::two_pi * u;
    const double alpha = 0.5 * double(half_twists) * theta;
    const double psi = internal::two_pi * v - alpha; // ellipse parameter
    const double ex = a * std::cos(psi), ez = b * std::sin(psi);
    const double rho = R + ex * std::cos(alpha) - ez * std::sin(alpha);
    return std::array<double, 3>{ { rho * std::cos(theta), rho * std::sin(theta),
                                    ex * std::sin(alpha) + ez * std::cos(alpha) } };
  };
  return internal::make_grid_surface(n_major, true, n_minor, true, grid, point, tm);
}

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with a planar annulus of the plane z = 0, centred at the
/// origin, whose triangles are counterclockwise (normal +z).
///
/// Grid vertex (i, j) sits at radius r1 + (r2 - r1)&nbsp;i&nbsp;/&nbsp;`n_radial`
/// and angle 2&pi;&nbsp;j&nbsp;/&nbsp;`n_angular`, jitter aside. The jitter
/// never moves the vertices of the two boundary circles. The mesh has
/// `(n_radial + 1) * n_angular` vertices and `2 * n_radial * n_angular`
/// triangles. It has two boundary loops. Vertex (i, j) is the
/// (i + j (`n_radial` + 1))-th vertex created. The two triangles of each cell
/// are created in the same order.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param r1 inner radius, with `0 < r1`.
/// \param r2 outer radius, with `r1 < r2`.
/// \param n_radial number of rings of cells between the two circles, at
///        least 1.
/// \param n_angular number of cells around the origin, at least 3.
/// \param tm the output mesh. It is cleared first.
/// \param grid how the grid is triangulated (jitter and diagonals).
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_planar_annulus(double r1, double r2,
                         std::size_t n_radial, std::size_t n_angular,
                         TriangleMesh& tm,
                         const Grid_triangulation& grid = Grid_triangulation())
{
  CGAL::clear(tm);
  if(!internal::is_positive(r1) || !internal::is_positive(r2 - r1))
    return false;
  // u is radial and v angular, so that (u, v) -> (x, y) keeps the orientation.
  const auto point = [r1, r2](double u, double v) {
    const double rho = r1 + (r2 - r1) * u, angle = internal::two_pi * v;
    return std::array<double, 3>{ { rho * std::cos(angle), rho * std::sin(angle), 0. } };
  };
  return internal::make_grid_surface(n_radial, false, n_angular, true, grid, point, tm);
}

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with an open cylinder around the z axis, with
/// outward-facing triangles.
///
/// Grid vertex (i, j) sits at angle 2&pi;&nbsp;i&nbsp;/&nbsp;`n_around` and
/// height `height`&nbsp;j&nbsp;/&nbsp;`n_along`, jitter aside. The jitter never
/// moves the vertices of the two boundary circles (z = 0 and z = `height`).
/// The mesh has `n_around * (n_along + 1)` vertices and
/// `2 * n_around * n_along` triangles. It has two boundary loops. Vertex
/// (i, j) is the (i + j `n_around`)-th vertex created. The two triangles of
/// each cell are created in the same order.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param radius radius of the cylinder, positive.
/// \param height length of the cylinder along z, positive.
/// \param n_around number of cells around the z axis, at least 3.
/// \param n_along number of cells along the z axis, at least 1.
/// \param tm the output mesh. It is cleared first.
/// \param grid how the grid is triangulated (jitter and diagonals).
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_open_cylinder(double radius, double height,
                        std::size_t n_around, std::size_t n_along,
                        TriangleMesh& tm,
                        const Grid_triangulation& grid = Grid_triangulation())
{
  CGAL::clear(tm);
  if(!internal::is_positive(radius) || !internal::is_positive(height))
    return false;
  // u goes around and v along z: d/du x d/dv points outwards.
  const auto point = [radius, height](double u, double v) {
    const double angle = internal::two_pi * u;
    return std::array<double, 3>{ { radius * std::cos(angle), radius * std::sin(angle),
                                    height * v } };
  };
  return internal::make_grid_surface(n_around, true, n_along, false, grid, point, tm);
}

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with a triangulated disk of the plane z = 0, centred at
/// the origin, whose triangles are counterclockwise (normal +z).
///
/// The vertices are the centre, then `n_rings` concentric rings. Ring k
/// (1 &le; k &le; `n_rings`) has 6k vertices, evenly spaced on the circle of
/// radius `radius`&nbsp;k&nbsp;/&nbsp;`n_rings`. The first one is on the +x
/// axis. Between two consecutive rings, each of the six 60-degree sectors
/// holds a strip of 2k - 1 triangles. For large `n_rings` the triangles are
/// nearly equilateral. The mesh has `1 + 3 n_rings (n_rings + 1)` vertices
/// and `6 n_rings^2` triangles. The last ring is the single boundary loop.
/// The vertices are created in that order: the centre first, then ring after
/// ring, each one counterclockwise.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param radius radius of the disk, positive.
/// \param n_rings number of rings around the centre, at least 1.
/// \param tm the output mesh. It is cleared first.
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_planar_disk(double radius, std::size_t n_rings, TriangleMesh& tm)
{
  CGAL::clear(tm);
  if(!internal::is_positive(radius) || n_rings < 1)
    return false;

  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertices;
  vertices.push_back(internal::add_point({ { 0., 0., 0. } }, tm));
  for(std::size_t k = 1; k <= n_rings; ++k)
  {
    const double rho = radius * double(k) / double(n_rings);
    for(std::size_t m = 0; m < 6 * k; ++m)
    {
      const double angle = internal::two_pi * double(m) / double(6 * k);
      vertices.push_back(internal::add_point(
        { { rho * std::cos(angle), rho * std::sin(angle), 0. } }, tm));
    }
  }

  // Index of vertex m (taken modulo the ring size) of ring k; ring 0 is the centre.
  const auto ring_vertex = [](std::size_t k, std::size_t m) -> std::size_t {
    return k == 0 ? 0 : 1 + 3 * k * (k - 1) + m % (6 * k);
  };
  std::vector<std::array<std::size_t, 3> > triangles;
  triangles.reserve(6 * n_rings * n_rings);
  for(std::size_t k = 1; k <= n_rings; ++k)
    for(std::size_t s = 0; s < 6; ++s)
    {
      // Sector s: outer vertices s*k + q (q = 0..k), inner ones s*(k-1) + p
      // (p = 0..k-1). Inner vertex q lies, by angle, between outer q and q+1.
      for(std::size_t q = 0; q < k; ++q)
        triangles.push_back({ { ring_vertex(k, s * k + q), ring_vertex(k, s * k + q + 1),
                                ring_vertex(k - 1, s * (k - 1) + q) } });
      for(std::size_t p = 0; p + 1 < k; ++p)
        triangles.push_back({ { ring_vertex(k - 1, s * (k - 1) + p),
                                ring_vertex(k, s * k + p + 1),
                                ring_vertex(k - 1, s * (k - 1) + p + 1) } });
    }
  return internal::add_triangles(vertices, triangles, tm);
}

/// \ingroup PkgGlobalConformalParameterizationGenerators
///
/// \brief fills `tm` with a closed surface of genus `genus`, a "pretzel",
/// with outward-facing triangles.
///
/// The surface is the double of a planar region R: R is the rectangle
/// [0, `genus`] &times; [0, 1] of the plane z = 0, made of `genus` unit
/// squares [i, i+1] &times; [0, 1], minus a disk of radius `hole_radius`
/// at the centre of each square. The top sheet is the graph of
/// z = h(x, y) over R and the bottom sheet that of z = -h(x, y). They are
/// glued along the boundary of R (the outer rectangle and the `genus`
/// circles), where h = 0. With
/// \f[ \varphi = s(2x)\, s(2(g - x))\, 4y(1 - y) \prod_{i=0}^{g-1}
///     \Big(1 - \frac{\rho^2}{|p - c_i|^2}\Big), \qquad
///     s(t) = \begin{cases} t(2 - t) & t < 1 \\ 1 & t \ge 1, \end{cases} \f]
/// where \f$c_i = (i + 1/2, 1/2)\f$ and \f$\rho\f$ = `hole_radius`,
/// h = `thickness`&nbsp;\f$\sqrt{\varphi}\f$. Every factor lies in [0, 1]
/// on R, so |z| &lt; `thickness`. \f$\varphi\f$ is continuously
/// differentiable (s is), and it vanishes to first order on the boundary of
/// R, except at the four corners of the rectangle. So h vanishes there like
/// a square root: the surface crosses the plane z = 0 vertically, and its
/// cross-sections near the rim look like ellipses. The four corners stay
/// cone points.
///
/// Each square is meshed by `4 n_side` rays. Each side of the square is cut
/// into `n_side` segments of equal length, and a ray joins each cut point
/// (the corners included) to its radial projection on the circle. The
/// squares share the cut points of their common sides. Each ray is divided
/// into `n_rings` pieces of nearly equal length on the top sheet (so in the
/// plane, the pieces are short near the rim, where the surface is steep;
/// the spacing is averaged a little between neighbouring rays).
/// Consecutive rays and rings bound quadrilaterals, each split into two
/// triangles along its shorter diagonal.
///
/// The mesh has `8 genus n_side n_rings - 2 genus + 2` vertices,
/// `6 genus n_side + 2 n_side` of them with z = 0, and
/// `16 genus n_side n_rings` triangles (6144 for `make_pretzel(3, 16, 8, tm)`).
/// Its Euler characteristic is 2 - 2 `genus`. Every triangle of the top
/// sheet is counterclockwise seen from +z, and every triangle of the bottom
/// sheet is clockwise. The vertices of the top sheet are created first, then
/// the copies of those off the rim for the bottom sheet, in the same order.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph` with an internal
///         vertex point property map. Its point type is a 3D point of a
///         CGAL kernel.
/// \param genus the genus g, at least 1.
/// \param n_side number of segments on each side of a square, at least 2.
/// \param n_rings number of pieces of each ray, at least 2. A value near
///        `n_side / 2` gives triangles of similar sizes around the holes.
/// \param tm the output mesh. It is cleared first.
/// \param hole_radius radius of the holes, with `0 < hole_radius < 0.5`.
/// \param thickness the scale of h, positive.
/// \return `true` on success. If an argument is out of range, the function
///         returns `false` and leaves `tm` empty.
template <class TriangleMesh>
bool make_pretzel(int genus, std::size_t n_side, std::size_t n_rings, TriangleMesh& tm,
                  double hole_radius = 0.25, double thickness = 0.25)
{
  typedef std::array<double, 2> Xy;
  CGAL::clear(tm);
  // With fewer segments or rings, an edge would join two points of the rim
  // without being a rim edge, and both sheets would hold it.
  if(genus < 1 || n_side < 2 || n_rings < 2 || !internal::is_positive(hole_radius) ||
     !internal::is_positive(0.5 - hole_radius) || !internal::is_positive(thickness))
    return false;

  const std::size_t g = std::size_t(genus), n = n_side, m = n_rings, n_rays = 4 * n;
  const double rho2 = hole_radius * hole_radius;
  const auto height = [&](const Xy& p) {
    const auto s = [](double t) { return t < 1. ? t * (2. - t) : 1.; };
    double phi = s(2. * p[0]) * s(2. * (double(g) - p[0])) * 4. * p[1] * (1. - p[1]);
    for(std::size_t i = 0; i < g; ++i)
    {
      const double dx = p[0] - (double(i) + 0.5), dy = p[1] - 0.5;
      phi *= 1. - rho2 / (dx * dx + dy * dy);
    }
    // Rounding may make phi slightly negative on the rim.
    return thickness * std::sqrt((std::max)(phi, 0.));
  };

  // Planar points: first the cut points of the square sides, then for each
  // square, ring k < m (k = 0 on the circle) of each ray j. Cut point j of
  // square i runs counterclockwise from the corner (i, 0). The left side of
  // square i > 0 is the right side of square i - 1: its points j = 0 and
  // 3n..4n-1 are points 5n - j (mod 4n) of square i - 1, and its other
  // 3n - 1 points are new.
  const std::size_t n_cut = 4 * n + (g - 1) * (3 * n - 1);
  const auto cut_index = [&](std::size_t i, std::size_t j) -> std::size_t {
    if(i > 0 && (j == 0 || j >= 3 * n))
    {
      --i;
      j = 5 * n - (j == 0 ? 4 * n : j);
    }
    return i == 0 ? j : 4 * n + (i - 1) * (3 * n - 1) + j - 1;
  };
  const auto ring_index = [&](std::size_t i, std::size_t k, std::size_t j) {
    return k == m ? cut_index(i, j % n_rays) : n_cut + (i * m + k) * n_rays + j % n_rays;
  };
  std::vector<Xy> planar(n_cut + g * m * n_rays);
  std::vector<bool> on_rim(planar.size(), false);
  for(std::size_t i = 0; i < g; ++i)
    for(std::size_t j = 0; j < n_rays; ++j)
    {
      const double t = double(j % n) / double(n), x0 = double(i);
      const std::array<Xy, 4> side = { { { { x0 + t, 0. } }, { { x0 + 1., t } },
                                         { { x0 + 1. - t, 1. } }, { { x0, 1. - t } } } };
      const std::size_t c = cut_index(i, j);
      planar[c] = side[j / n];
      // Corners, bottom and top sides, the left end and the right end.
      on_rim[c] = on_rim[c] || j % n == 0 || (j / n) % 2 == 0 || (i == 0 && j / n == 3) ||
                  (i + 1 == g && j / n == 1);
    }

  // Ray j of square i, from the circle (t = 0) to cut point j (t = 1).
  const auto on_ray = [&](std::size_t i, std::size_t j, double t) {
    const Xy& b = planar[cut_index(i, j)];
    const double dx = b[0] - (double(i) + 0.5), dy = b[1] - 0.5;
    const double a = hole_radius / std::hypot(dx, dy);
    return Xy{ { b[0] - (1. - a) * (1. - t) * dx, b[1] - (1. - a) * (1. - t) * dy } };
  };

  // The rings cut the curve of the top sheet above each ray into pieces of
  // equal length (measured on `steps` chords), so that the rim, where the
  // surface is steep, is not coarse. Next to the corners of the shared
  // sides, that spacing changes quickly from a ray to the next, and the
  // triangles there would be sheared; two passes of averaging with the
  // neighbouring rays smooth it out. Any increasing spacing keeps every
  // triangle counterclockwise in the plane: two of its corners are on one
  // ray and the third is on the next ray.
  const std::size_t steps = 16 * m;
  // fraction[slot(i, j, k)]: the parameter t of ring k on ray j of square i.
  std::vector<double> length(steps + 1), fraction(g * n_rays * m, 0.);
  const auto slot = [&](std::size_t i, std::size_t j, std::size_t k) {
    return (i * n_rays + j % n_rays) * m + k;
  };
  for(std::size_t i = 0; i < g; ++i)
    for(std::size_t j = 0; j < n_rays; ++j)
    {
      const Xy a = on_ray(i, j, 0.), b = on_ray(i, j, 1.);
      const double chord = std::hypot(b[0] - a[0], b[1] - a[1]) / double(steps);
      length[0] = 0.;
      double previous_height = height(a);
      for(std::size_t s = 1; s <= steps; ++s)
      {
        const double h = height(on_ray(i, j, double(s) / double(steps)));
        length[s] = length[s - 1] + std::hypot(chord, h - previous_height);
        previous_height = h;
      }
      for(std::size_t k = 1, s = 0; k < m; ++k)
      {
        const double target = length[steps] * double(k) / double(m);
        while(length[s + 1] < target)
          ++s;
        fraction[slot(i, j, k)] =
          (double(s) + (target - length[s]) / (length[s + 1] - length[s])) / double(steps);
      }
    }
  for(int pass = 0; pass < 2; ++pass)
  {
    const std::vector<double> previous = fraction;
    for(std::size_t i = 0; i < g; ++i)
      for(std::size_t j = 0; j < n_rays; ++j)
        for(std::size_t k = 1; k < m; ++k)
          fraction[slot(i, j, k)] = 0.5 * previous[slot(i, j, k)] +
                                    0.25 * (previous[slot(i, j + 1, k)] +
                                            previous[slot(i, j + n_rays - 1, k)]);
  }
  for(std::size_t i = 0; i < g; ++i)
    for(std::size_t j = 0; j < n_rays; ++j)
    {
      on_rim[ring_index(i, 0, j)] = true;
      for(std::size_t k = 0; k < m; ++k)
        planar[ring_index(i, k, j)] = on_ray(i, j, fraction[slot(i, j, k)]);
    }

  // The top sheet holds every planar point, the bottom sheet a copy of
  // those off the rim, in the same order. The rim gets z = 0 exactly.
  std::vector<double> lift(planar.size(), 0.);
  std::vector<std::size_t> bottom(planar.size());
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertices;
  vertices.reserve(2 * planar.size());
  for(std::size_t p = 0; p < planar.size(); ++p)
  {
    if(!on_rim[p])
      lift[p] = height(planar[p]);
    vertices.push_back(internal::add_point({ { planar[p][0], planar[p][1], lift[p] } }, tm));
  }
  for(std::size_t p = 0; p < planar.size(); ++p)
  {
    bottom[p] = p;
    if(!on_rim[p])
    {
      bottom[p] = vertices.size();
      vertices.push_back(internal::add_point({ { planar[p][0], planar[p][1], -lift[p] } }, tm));
    }
  }

  const auto squared_distance = [&](std::size_t u, std::size_t v) {
    const double dx = planar[u][0] - planar[v][0], dy = planar[u][1] - planar[v][1],
                 dz = lift[u] - lift[v];
    return dx * dx + dy * dy + dz * dz;
  };
  std::vector<std::array<std::size_t, 3> > triangles;
  triangles.reserve(16 * g * n * m);
  for(int sheet = 0; sheet < 2; ++sheet)
    for(std::size_t i = 0; i < g; ++i)
      for(std::size_t k = 0; k < m; ++k)
        for(std::size_t j = 0; j < n_rays; ++j)
        {
          // The rings go outwards and the rays turn counterclockwise, so this
          // quadrilateral is counterclockwise in the plane. It is split along
          // its shorter diagonal in space, the same on both sheets.
          std::array<std::size_t, 4> c = {
            { ring_index(i, k, j), ring_index(i, k + 1, j), ring_index(i, k + 1, j + 1),
              ring_index(i, k, j + 1) } };
          const bool split_13 = squared_distance(c[1], c[3]) < squared_distance(c[0], c[2]);
          if(sheet == 1)
          {
            // Reversed, with the same diagonals 0-2 and 1-3.
            std::swap(c[1], c[3]);
            for(std::size_t& v : c)
              v = bottom[v];
          }
          if(split_13)
          {
            triangles.push_back({ { c[0], c[1], c[3] } });
            triangles.push_back({ { c[1], c[2], c[3] } });
          }
          else
          {
            triangles.push_back({ { c[0], c[1], c[2] } });
            triangles.push_back({ { c[0], c[2], c[3] } });
          }
        }
  return internal::add_triangles(vertices, triangles, tm);
}

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_MAKE_SURFACES_H
