// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The operators of discrete exterior calculus on a triangle mesh, with
// 1-forms as per-edge values in the (smaller -> larger vertex) orientation.

inline std::array<double, 3> difference(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  return {{p[0] - q[0], p[1] - q[1], p[2] - q[2]}};
}
inline double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

// Cotangent of the angle at corner c of face f (the corner at the source of
// halfedge 3f + c), opposite to halfedge 3f + (c + 1) % 3.
inline double corner_cotangent(const Indexed_mesh& m, int f, int c)
{
  const std::array<double, 3>& p = m.points[m.face_vertex[3 * f + c]];
  const std::array<double, 3> a = difference(m.points[m.face_vertex[3 * f + (c + 1) % 3]], p);
  const std::array<double, 3> b = difference(m.points[m.face_vertex[3 * f + (c + 2) % 3]], p);
  const std::array<double, 3> n = cross(a, b);
  return dot(a, b) / std::sqrt(dot(n, n));
}

inline double face_area(const Indexed_mesh& m, int f)
{
  const std::array<double, 3>& p = m.points[m.face_vertex[3 * f]];
  const std::array<double, 3> n = cross(difference(m.points[m.face_vertex[3 * f + 1]], p),
                                        difference(m.points[m.face_vertex[3 * f + 2]], p));
  return 0.5 * std::sqrt(dot(n, n));
}

// Diagonal Hodge star on 1-forms: (cot alpha + cot beta) / 2 per edge, the
// angles facing the edge (one on the border). May be negative on obtuse meshes;
// the Laplacian d0^T *1 d0 is still positive semi-definite.
inline std::vector<double> hodge_star_1(const Indexed_mesh& m)
{
  std::vector<double> star(m.number_of_edges, 0.);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int c = 0; c < 3; ++c)
      star[m.halfedge_edge[3 * f + (c + 1) % 3]] += 0.5 * corner_cotangent(m, int(f), c);
  return star;
}

// The cotangent Laplacian d0^T *1 d0 with vertex `pinned` removed (rows and
// columns renumbered past it), assembled through the solver's matrix type
// (symmetric types keep one triangle).
template <class Matrix>
void assemble_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned, Matrix& laplacian)
{
  auto reduced = [pinned](int v) { return v < pinned ? v : v - 1; };
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    const double w = star[e];
    if(a != pinned) laplacian.add_coef(reduced(a), reduced(a), w);
    if(b != pinned) laplacian.add_coef(reduced(b), reduced(b), w);
    if(a != pinned && b != pinned)
    {
      laplacian.add_coef(reduced(a), reduced(b), -w);
      laplacian.add_coef(reduced(b), reduced(a), -w);
    }
  }
}

// True for the solver matrices that can be built from an assembled Eigen
// matrix (CGAL::Eigen_sparse_matrix), which lets the assembly reserve its
// triplets instead of growing them one add_coef() at a time.
template <class Matrix, class = void>
struct Built_from_eigen_matrix : std::false_type {};
template <class Matrix>
struct Built_from_eigen_matrix<Matrix, typename std::enable_if<
  std::is_constructible<Matrix, const typename Matrix::EigenType&>::value>::type> : std::true_type {};

// The pinned Laplacian in the solver's matrix type.
template <class Matrix>
Matrix make_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned)
{
  const int n = int(m.number_of_vertices) - 1;
  if constexpr(Built_from_eigen_matrix<Matrix>::value)
  {
    typedef typename Matrix::EigenType Eigen_matrix;
    struct Triplets
    {
      std::vector<Eigen::Triplet<double> > entries;
      void add_coef(int i, int j, double value) { entries.emplace_back(i, j, value); }
    } triplets;
    triplets.entries.reserve(4 * m.number_of_edges);
    assemble_pinned_laplacian(m, star, pinned, triplets);
    Eigen_matrix assembled(n, n);
    assembled.setFromTriplets(triplets.entries.begin(), triplets.entries.end());
    return Matrix(assembled);
  }
  else
  {
    Matrix laplacian(n, n);
    assemble_pinned_laplacian(m, star, pinned, laplacian);
    return laplacian;
  }
}

// (d0^T x)(v): sum of x over the edges ending at v minus over those starting at v.
inline Eigen::VectorXd codifferential_sum(const Indexed_mesh& m, const Eigen::VectorXd& x)
{
  Eigen::VectorXd result = Eigen::VectorXd::Zero(Eigen::Index(m.number_of_vertices));
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    result[m.edge_vertices[e][1]] += x[Eigen::Index(e)];
    result[m.edge_vertices[e][0]] -= x[Eigen::Index(e)];
  }
  return result;
}

// Values of a 1-form along the three halfedges of face f.
template <class EdgeValues>
std::array<double, 3> along_face(const Indexed_mesh& m, const EdgeValues& form, int f)
{
  std::array<double, 3> v;
  for(int i = 0; i < 3; ++i)
    v[i] = m.halfedge_sign[3 * f + i] * double(form[m.halfedge_edge[3 * f + i]]);
  return v;
}

// Largest |d omega| over faces, relative to the largest |omega| on an edge of the face.
inline double closedness_residual(const Indexed_mesh& m, const Eigen::VectorXd& form)
{
  double worst = 0.;
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
  {
    const std::array<double, 3> v = along_face(m, form, int(f));
    const double scale = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2]), 1e-300});
    worst = std::max(worst, std::abs(v[0] + v[1] + v[2]) / scale);
  }
  return worst;
}

// Largest |d0^T *1 omega| over vertices, relative to the sum of the absolute
// values of its terms (so 1e-16 means round-off).
inline double coclosedness_residual(const Indexed_mesh& m, const std::vector<double>& star,
                                    const Eigen::VectorXd& form)
{
  Eigen::VectorXd flux(Eigen::Index(m.number_of_edges)), magnitude(Eigen::Index(m.number_of_edges));
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    flux[Eigen::Index(e)] = star[e] * form[Eigen::Index(e)];
    magnitude[Eigen::Index(e)] = std::abs(flux[Eigen::Index(e)]);
  }
  const Eigen::VectorXd divergence = codifferential_sum(m, flux);
  Eigen::VectorXd total = Eigen::VectorXd::Zero(Eigen::Index(m.number_of_vertices));
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
    for(int v : m.edge_vertices[e])
      total[v] += magnitude[Eigen::Index(e)];
  double worst = 0.;
  for(Eigen::Index v = 0; v < divergence.size(); ++v)
    if(total[v] > 0.)
      worst = std::max(worst, std::abs(divergence[v]) / total[v]);
  return worst;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H
