// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/quality_measures.h>
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <CGAL/Global_conformal_parameterization/internal/image_orientation.h>
#include <CGAL/Global_conformal_parameterization/internal/injective_conformal_optimization.h>
#include <CGAL/Global_conformal_parameterization/internal/uv_map.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

typedef std::complex<double> Complex;

// ---------------------------------------------------------------------------
// Linear maps

// The weight below which the cotangent weight of an edge is raised for the
// maps that must be one-to-one: positive weights make each free vertex a
// strict convex combination of its neighbours, hence (Tutte, Floater) a
// one-to-one map onto a convex polygon. Cotangent weights are dimensionless
// (0.577 on an equilateral mesh); 0.05 changes only the edges between very
// obtuse angles, which is where the cotangent weights go negative.
constexpr double smallest_positive_weight = 0.05;

CGAL_GCP_INLINE_FUNCTION
std::vector<double> positive_weights(std::vector<double> weights);

// The weighted Laplacian restricted to the vertices that are not `fixed`,
// factored once, for Dirichlet problems: harmonic extensions of values given
// at the fixed vertices, and Poisson problems with zero boundary values.
template <class SolverTraits>
class Dirichlet_laplacian
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;

public:
  Dirichlet_laplacian(const Indexed_mesh& m, const std::vector<double>& weights, const std::vector<char>& fixed,
                      SolverTraits& solver)
    : m_(m), weights_(weights), fixed_(fixed), solver_(solver), row_(m.number_of_vertices, no_index)
  {
    for(std::size_t v = 0; v < m.number_of_vertices; ++v)
      if(!fixed[v])
        row_[v] = n_++;
    if(n_ == 0)
    {
      factored_ = true;
      return;
    }
    std::vector<Eigen::Triplet<double> > triplets;
    triplets.reserve(4 * m.number_of_edges);
    for(std::size_t e = 0; e < m.number_of_edges; ++e)
    {
      const int a = row_[std::size_t(m.edge_vertices[e][0])], b = row_[std::size_t(m.edge_vertices[e][1])];
      const double w = weights[e];
      if(a != no_index) triplets.emplace_back(a, a, w);
      if(b != no_index) triplets.emplace_back(b, b, w);
      if(a != no_index && b != no_index)
      {
        triplets.emplace_back(a, b, -w);
        triplets.emplace_back(b, a, -w);
      }
    }
    laplacian_.resize(n_, n_);
    laplacian_.setFromTriplets(triplets.begin(), triplets.end());
    Matrix matrix = matrix_from_eigen<Matrix>(laplacian_);
    factored_ = solver_.factor(matrix, denominator_);
  }

  bool factored() const { return factored_; }

  // Sets z at the free vertices to the harmonic extension of its values at
  // the fixed ones.
  bool harmonic_extension(std::vector<Complex>& z)
  {
    std::vector<double> re(n_, 0.), im(n_, 0.);
    for(std::size_t e = 0; e < m_.number_of_edges; ++e)
    {
      const int a = m_.edge_vertices[e][0], b = m_.edge_vertices[e][1];
      if(fixed_[std::size_t(a)] == fixed_[std::size_t(b)])
        continue;
      const int free = fixed_[std::size_t(a)] ? b : a, given = free == a ? b : a;
      re[std::size_t(row_[std::size_t(free)])] += weights_[e] * z[std::size_t(given)].real();
      im[std::size_t(row_[std::size_t(free)])] += weights_[e] * z[std::size_t(given)].imag();
    }
    if(!solve(re) || !solve(im))
      return false;
    for(std::size_t v = 0; v < m_.number_of_vertices; ++v)
      if(row_[v] != no_index)
        z[v] = Complex(re[std::size_t(row_[v])], im[std::size_t(row_[v])]);
    return true;
  }

  // u with (L u)(v) = source[v] at the free vertices and u = 0 at the fixed ones.
  bool poisson_with_zero_boundary(const std::vector<double>& source, std::vector<double>& u)
  {
    std::vector<double> x(n_);
    for(std::size_t v = 0; v < m_.number_of_vertices; ++v)
      if(row_[v] != no_index)
        x[std::size_t(row_[v])] = source[v];
    if(!solve(x))
      return false;
    u.assign(m_.number_of_vertices, 0.);
    for(std::size_t v = 0; v < m_.number_of_vertices; ++v)
      if(row_[v] != no_index)
        u[v] = x[std::size_t(row_[v])];
    return true;
  }

private:
  // Solves in place, the right-hand side in x, then refines the solution
  // twice with the residual summed in extended precision: a conformal map
  // crowds some vertices within 1e-13 of each other, finer than the error of
  // a solve in double precision (relative to the largest value) resolves,
  // and each refinement step takes the error down by about the
  // factorization's relative accuracy.
  bool solve(std::vector<double>& x)
  {
    if(n_ == 0)
      return true;
    if(!factored_)
      return false;
    const std::vector<double> rhs = x;
    std::vector<double> correction(static_cast<std::size_t>(n_));
    if(!back_solve(rhs, x))
      return false;
    for(int refinement = 0; refinement < 2; ++refinement)
    {
      std::vector<long double> residual(rhs.begin(), rhs.end());
      for(int c = 0; c < laplacian_.outerSize(); ++c)
        for(Eigen::SparseMatrix<double>::InnerIterator it(laplacian_, c); it; ++it)
          residual[std::size_t(it.row())] -= static_cast<long double>(it.value()) * x[std::size_t(c)];
      const std::vector<double> r(residual.begin(), residual.end());
      if(!back_solve(r, correction))
        return false;
      for(int i = 0; i < n_; ++i)
        x[std::size_t(i)] += correction[std::size_t(i)];
    }
    return true;
  }

  bool back_solve(const std::vector<double>& rhs, std::vector<double>& x)
  {
    Vector b(n_), solution(n_);
    for(int i = 0; i < n_; ++i)
      b[i] = rhs[std::size_t(i)];
    if(!solver_.linear_solver(b, solution))
      return false;
    x.resize(std::size_t(n_));
    for(int i = 0; i < n_; ++i)
    {
      x[std::size_t(i)] = double(solution[i] / denominator_);
      if(!std::isfinite(x[std::size_t(i)]))
        return false;
    }
    return true;
  }

  const Indexed_mesh& m_;
  const std::vector<double> weights_; // copies: callers pass temporaries
  const std::vector<char> fixed_;
  SolverTraits& solver_;
  std::vector<int> row_;
  int n_ = 0;
  Eigen::SparseMatrix<double> laplacian_;
  NT denominator_ = 1;
  bool factored_ = false;
};

CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> plane_points(const std::vector<Complex>& z);

// ---------------------------------------------------------------------------
// Maps of closed genus-0 meshes to the sphere

// Conformal maps of a closed genus-0 mesh to the plane, each with a simple
// pole in one of the faces `poles` (Haker et al., IEEE TVCG 2000): u + iv with
// L u = d_x, L v = -d_y, the weak forms of the derivatives of a Dirac mass at a
// point of the pole face along an orthonormal frame (e_x, e_y) of its plane:
// (L u)_w = grad(phi_w) . e_x for the three vertices w of that face, 0
// elsewhere. One factorization, two back-solves per pole; one vertex outside
// the pole faces is pinned. Returns false where no such vertex exists or the
// solver fails.
template <class SolverTraits>
bool dipole_maps(const Indexed_mesh& m, SolverTraits& solver, const std::vector<int>& poles,
                 std::vector<std::vector<Complex> >& maps)
{
  typedef typename SolverTraits::Matrix Matrix;
  typedef typename SolverTraits::Vector Vector;
  typedef typename SolverTraits::NT NT;
  const int nv = int(m.number_of_vertices);
  std::vector<char> in_a_pole(std::size_t(nv), 0);
  for(int pole : poles)
    for(int i = 0; i < 3; ++i)
      in_a_pole[std::size_t(m.face_vertex[3 * std::size_t(pole) + std::size_t(i)])] = 1;
  const int pinned = int(std::find(in_a_pole.begin(), in_a_pole.end(), 0) - in_a_pole.begin());
  if(pinned == nv)
    return false;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };

  Matrix laplacian = make_pinned_laplacian<Matrix>(m, hodge_star_1(m), pinned);
  NT denominator = 1;
  if(!solver.factor(laplacian, denominator))
    return false;

  maps.assign(poles.size(), std::vector<Complex>(std::size_t(nv), 0.));
  Vector rhs_u(nv - 1), rhs_v(nv - 1), u(nv - 1), v(nv - 1);
  for(std::size_t p = 0; p < poles.size(); ++p)
  {
    // Frame of the pole face and gradients of its hat functions.
    const int* corner = &m.face_vertex[3 * std::size_t(poles[p])];
    const std::array<double, 3> ab = difference(m.points[std::size_t(corner[1])], m.points[std::size_t(corner[0])]);
    std::array<double, 3> normal = cross(ab, difference(m.points[std::size_t(corner[2])], m.points[std::size_t(corner[0])]));
    const double twice_area = std::sqrt(dot(normal, normal));
    for(double& c : normal) c /= twice_area;
    std::array<double, 3> ex = ab;
    const double length = std::sqrt(dot(ab, ab));
    for(double& c : ex) c /= length;
    const std::array<double, 3> ey = cross(normal, ex);
    for(int i = 0; i < nv - 1; ++i) rhs_u[i] = rhs_v[i] = 0.;
    for(int i = 0; i < 3; ++i)
    {
      // grad phi_i = normal x (opposite edge, along the face) / (2 area).
      std::array<double, 3> gradient = cross(normal, difference(m.points[std::size_t(corner[(i + 2) % 3])],
                                                                m.points[std::size_t(corner[(i + 1) % 3])]));
      for(double& c : gradient) c /= twice_area;
      rhs_u[reduced(corner[i])] = dot(gradient, ex);
      rhs_v[reduced(corner[i])] = -dot(gradient, ey);
    }
    if(!solver.linear_solver(rhs_u, u) || !solver.linear_solver(rhs_v, v))
      return false;
    for(int w = 0; w < nv; ++w)
      if(w != pinned)
        maps[p][std::size_t(w)] = Complex(double(u[reduced(w)] / denominator), double(v[reduced(w)] / denominator));
  }
  return true;
}

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> inverse_stereographic(const Complex& z);

// Vertex areas (a third of the incident face areas).
CGAL_GCP_INLINE_FUNCTION
std::vector<double> vertex_areas(const Indexed_mesh& m);

// The centre of mass of points with weights.
CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> weighted_centre(const std::vector<std::array<double, 3> >& x,
                                      const std::vector<double>& weight);

// Moves points of the unit sphere by Moebius transformations until the
// weighted centre of mass is the origin: at each step the hyperbolic isometry
// of the ball that sends the current centre c to 0,
// x -> ((1 - |c|^2)(x - c) - |x - c|^2 c) / (1 - 2<x, c> + |c|^2), restricted
// to the sphere. A Moebius transformation maps circles to circles but not
// great circles to great circles, so it can turn a thin chord triangle over:
// a step that `accept` refuses is halved (up to 20 times, then the centring
// stops there). It stops when the centre is within `tolerance` of the
// origin. Returns the final distance of the centre to the origin.
template <class Accept>
double center_by_moebius(std::vector<std::array<double, 3> >& x, const std::vector<double>& weight,
                         int max_iterations, int& iterations, Accept accept, double tolerance = 1e-12)
{
  double residual = 1.;
  std::vector<std::array<double, 3> > moved(x.size());
  for(iterations = 0; iterations < max_iterations; ++iterations)
  {
    const std::array<double, 3> c = weighted_centre(x, weight);
    residual = std::sqrt(dot(c, c));
    if(residual < tolerance)
      break;
    // Damped near the sphere, where one full step can overshoot.
    double step = residual > 0.5 ? 0.5 / residual : 1.;
    bool accepted = false;
    for(int halving = 0; halving <= 20 && !accepted; ++halving, step *= 0.5)
    {
      std::array<double, 3> s = c;
      for(double& sk : s) sk *= step;
      const double s2 = dot(s, s);
      for(std::size_t i = 0; i < x.size(); ++i)
      {
        const std::array<double, 3> d = difference(x[i], s);
        const double denominator = 1. - 2. * dot(x[i], s) + s2;
        std::array<double, 3>& p = moved[i];
        for(int k = 0; k < 3; ++k)
          p[std::size_t(k)] = ((1. - s2) * d[std::size_t(k)] - dot(d, d) * s[std::size_t(k)]) / denominator;
        const double norm = std::sqrt(dot(p, p)); // back onto the sphere against round-off
        for(double& pk : p) pk /= norm;
      }
      accepted = accept(moved);
    }
    if(!accepted)
      break;
    x.swap(moved);
  }
  const std::array<double, 3> c = weighted_centre(x, weight);
  return std::sqrt(dot(c, c));
}

// Angle error and conformal factor of a map of the faces to triangles in
// space (chords of the sphere), against the mesh; `flipped_faces` counts the
// chord triangles that turn the wrong way, exactly.
CGAL_GCP_INLINE_FUNCTION
Map_distortion spherical_distortion(const Indexed_mesh& m, const std::vector<std::array<double, 3> >& image);

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> face_centroid(const Indexed_mesh& m, int f);

// Puts the stereographic images of `z` on the sphere, conjugated if that
// orients more faces the right way (the projection reverses orientation).
CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> project_to_sphere(const Indexed_mesh& m, const std::vector<Complex>& z);

// A sphere map is valid when every chord triangle turns the right way,
// exactly, and they cover the sphere once.
CGAL_GCP_INLINE_FUNCTION
bool is_bijective_sphere_map(const Indexed_mesh& m, const std::vector<Point_array>& points);

// The index of the face of largest area.
CGAL_GCP_INLINE_FUNCTION
int largest_face(const Indexed_mesh& m);

// The Moebius transformation z2 = (a z1 + b) / (c z1 + d) closest, in the
// least-squares sense of |a z1 + b - c z1 z2 - d z2| with |(a, b, c, d)| = 1,
// to the correspondences of the selected vertices; returned as (a, b, c, d).
CGAL_GCP_INLINE_FUNCTION
Eigen::Vector4cd fit_moebius(const std::vector<Complex>& z1, const std::vector<Complex>& z2,
                             const std::vector<char>& selected);

// Linear conformal maps of a closed genus-0 mesh to the sphere (none where
// the mesh is too small for two poles and a pinned vertex, or the solver
// fails), each centred to 1e-3: enough to compare them; the caller centres
// the one it keeps on to round-off, along the same iterations. They are made from two dipole maps, with
// poles in the first face and in the face farthest from it (Euclidean
// distances), one factorization. A dipole map is accurate away from its
// pole only, and which way of mending that works best depends on the mesh:
// - the half of the mesh nearer to the first pole, re-solved as a Dirichlet
//   problem with the first map's values on the rest as boundary values, in
//   the chart w = 1 / (z - z_far) in which the pole face is an ordinary face
//   and the singularity sits at the far face, outside the half (the values
//   agree across the boundary of the half by construction);
// - each vertex from the map whose pole is farther, the second map carried
//   into the first by the Moebius transformation fitted where both are
//   accurate (vertices at comparable distances from both poles);
// - each map alone.
template <class SolverTraits>
std::vector<std::vector<Point_array> > linear_sphere_maps(const Indexed_mesh& m, SolverTraits& solver,
                                                          const std::vector<double>& areas)
{
  const std::size_t nv = m.number_of_vertices;
  const int pole = 0;
  const std::array<double, 3> near = face_centroid(m, pole);
  int far_face = pole;
  double farthest = -1.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::array<double, 3> d = difference(face_centroid(m, int(f)), near);
    if(dot(d, d) > farthest) { farthest = dot(d, d); far_face = int(f); }
  }
  std::vector<std::vector<Complex> > maps;
  std::vector<std::vector<Point_array> > candidates;
  if(far_face == pole || !dipole_maps(m, solver, std::vector<int>{pole, far_face}, maps))
    return candidates;
  const std::vector<Complex>& z = maps[0];

  const std::array<double, 3> far = face_centroid(m, far_face);
  Complex z_far = 0.;
  for(int i = 0; i < 3; ++i)
    z_far += z[std::size_t(m.face_vertex[3 * std::size_t(far_face) + std::size_t(i)])] / 3.;
  std::vector<double> ratio(nv); // distance to the first pole / distance to the second
  std::vector<char> outside(nv, 1), middle(nv, 0);
  std::size_t middle_count = 0;
  std::vector<Complex> w(nv);
  bool finite = true;
  for(std::size_t v = 0; v < nv; ++v)
  {
    const std::array<double, 3> a = difference(m.points[v], near), b = difference(m.points[v], far);
    ratio[v] = std::sqrt(dot(a, a) / std::max(dot(b, b), 1e-300));
    outside[v] = ratio[v] >= 1.;
    middle[v] = ratio[v] > 0.7 && ratio[v] < 1.4;
    middle_count += std::size_t(middle[v]);
    w[v] = 1. / (z[v] - z_far);
    finite = finite && std::isfinite(w[v].real()) && std::isfinite(w[v].imag());
  }
  std::vector<std::vector<Complex> > planar;
  Dirichlet_laplacian<SolverTraits> half(m, hodge_star_1(m), outside, solver);
  if(finite && half.factored() && half.harmonic_extension(w))
    planar.push_back(w);
  if(middle_count >= 4)
  {
    const Eigen::Vector4cd moebius = fit_moebius(maps[0], maps[1], middle);
    planar.push_back(maps[0]);
    for(std::size_t v = 0; v < nv; ++v)
      if(ratio[v] < 1.) // invert z2 = (a z1 + b) / (c z1 + d)
        planar.back()[v] = (moebius[3] * maps[1][v] - moebius[1]) / (moebius[0] - moebius[2] * maps[1][v]);
  }
  planar.push_back(maps[0]);
  planar.push_back(maps[1]);
  for(const std::vector<Complex>& p : planar)
  {
    candidates.push_back(project_to_sphere(m, p));
    int iterations = 0;
    center_by_moebius(candidates.back(), areas, 200, iterations, [](const std::vector<Point_array>&) { return true; },
                      1e-3);
  }
  return candidates;
}

// The mesh without face f (the faces after it numbered one less): a disk
// when `m` is a closed genus-0 mesh.
CGAL_GCP_INLINE_FUNCTION
Indexed_mesh without_face(const Indexed_mesh& m, int f);

// A one-to-one map to the plane (in exact arithmetic) of `disk`, a closed
// genus-0 mesh without its face `pole` (whose corners are `pole_corners`):
// the harmonic extension with positive weights of its three boundary
// vertices, placed as the inversion z = 1 / w of their positions w in the
// pole face's plane about its centroid, as a conformal map with a simple
// pole there would place them. Positive weights and a triangle make the map
// one-to-one (Floater, CAGD 2003). Points have a third coordinate 0.
template <class SolverTraits>
bool positive_weight_plane_map(const Indexed_mesh& disk, const std::array<int, 3>& pole_corners, SolverTraits& solver,
                               std::vector<Point_array>& plane)
{
  const std::array<double, 3>& p0 = disk.points[std::size_t(pole_corners[0])];
  const std::array<double, 3> ab = difference(disk.points[std::size_t(pole_corners[1])], p0);
  std::array<double, 3> normal = cross(ab, difference(disk.points[std::size_t(pole_corners[2])], p0));
  std::array<double, 3> centroid{{0., 0., 0.}};
  for(int corner : pole_corners)
    for(int k = 0; k < 3; ++k)
      centroid[std::size_t(k)] += disk.points[std::size_t(corner)][std::size_t(k)] / 3.;
  const double length = std::sqrt(dot(ab, ab));
  std::array<double, 3> ex = ab;
  for(double& c : ex) c /= length;
  const double twice_area = std::sqrt(dot(normal, normal));
  for(double& c : normal) c /= twice_area;
  const std::array<double, 3> ey = cross(normal, ex);
  std::vector<char> fixed(disk.number_of_vertices, 0);
  std::vector<Complex> z(disk.number_of_vertices, 0.);
  for(int corner : pole_corners)
  {
    const std::array<double, 3> p = difference(disk.points[std::size_t(corner)], centroid);
    fixed[std::size_t(corner)] = 1;
    z[std::size_t(corner)] = 1. / Complex(dot(p, ex), dot(p, ey));
  }
  Dirichlet_laplacian<SolverTraits> laplacian(disk, positive_weights(hodge_star_1(disk)), fixed, solver);
  if(!laplacian.factored() || !laplacian.harmonic_extension(z))
    return false;
  plane = plane_points(z);
  return true;
}

// Puts a planar map of a closed mesh without its face `pole` (whose corners
// form the outer triangle, around the origin) on the unit sphere, by central
// projection from the point C = (0, 0, 1/2) of the points (s x, -s y, -1)
// (mirrored, as the sphere is seen from outside), s chosen so that the
// nearest pole corner lands at height 1/4. Unlike the
// stereographic projection, which starts from a point of the sphere, this
// keeps the orientation of nearly every face: for a face with corners p_i =
// C + t_i (q_i - C) (t_i > 0), orient(C, p0, p1, p2) has the sign of
// orient(C, q0, q1, q2), which is the planar orientation, and the chord orientation orient(O, p0, p1, p2) has the
// same sign unless C lies beyond the face's chord plane, which for a face of
// outward normal n at distance d from O happens only when n_z / 2 > d: never
// for a face whose circumscribed cap is under 60 degrees wide. The pole face,
// whose corners are all below C, keeps C beyond its plane, so its chord
// triangle turns the other way, which makes it the face around the north
// pole. The result is checked exactly by the caller.
CGAL_GCP_INLINE_FUNCTION
std::vector<Point_array> project_from_interior_point(const std::vector<Point_array>& plane,
                                                     const std::array<int, 3>& pole_corners);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/genus_zero_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_GENUS_ZERO_H
