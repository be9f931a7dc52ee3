// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/large_arrays.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>
#include <utility>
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
CGAL_GCP_INLINE_FUNCTION
std::vector<double> hodge_star_1(const Indexed_mesh& m);

// The row of vertex v != pinned in the pinned Laplacian and its right-hand
// sides and solutions: the rows are the vertices, renumbered past `pinned`.
inline int pinned_row(int v, int pinned) { return v < pinned ? v : v - 1; }

// The cotangent Laplacian d0^T *1 d0 with vertex `pinned` removed (rows and
// columns renumbered past it), assembled through the solver's matrix type
// (symmetric types keep one triangle).
template <class Matrix>
void assemble_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned, Matrix& laplacian)
{
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };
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

// The pinned Laplacian written straight into compressed columns: the
// off-diagonal entries are scattered from the edges, each column gets its
// diagonal and is sorted by row (a handful of entries). No triplet list and
// no copy: their fresh pages would cost more than the assembly itself.
CGAL_GCP_INLINE_FUNCTION
void build_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned,
                            Eigen::SparseMatrix<double>& laplacian);

// The pattern of the lower triangle of the pinned Laplacian, in compressed
// columns: column c holds its diagonal, then the rows of its larger
// neighbours in increasing order, two edges joining the same vertices giving
// one entry; the same pattern as the lower triangle of
// build_pinned_laplacian(), without the Hodge star. The symbolic analysis
// needs nothing more, so it can start while the star is computed elsewhere.
// Edges run from their smaller to their larger vertex, and pinned_row() keeps
// that order, so edge (a, b) is row b in column a. The edges are bucketed by
// their larger end, then the buckets taken in increasing order append each
// larger end to its smaller end's column: the rows come sorted, and the two
// copies of a doubled edge come one after the other.
struct Lower_pattern
{
  std::vector<int> column_starts; // n + 1
  std::vector<int> rows;
};

CGAL_GCP_INLINE_FUNCTION
Lower_pattern pinned_laplacian_lower_pattern(const Indexed_mesh& m, int pinned);

// True for the solver matrices that wrap an Eigen::SparseMatrix<double> we can
// write into (CGAL::Eigen_sparse_matrix), which get build_pinned_laplacian()
// instead of one add_coef() per entry.
template <class Matrix, class = void>
struct Wraps_eigen_matrix : std::false_type {};
template <class Matrix>
struct Wraps_eigen_matrix<Matrix, typename std::enable_if<
  std::is_same<typename Matrix::EigenType, Eigen::SparseMatrix<double> >::value &&
  std::is_constructible<Matrix, const typename Matrix::EigenType&>::value &&
  std::is_same<decltype(std::declval<Matrix&>().eigen_object()), typename Matrix::EigenType&>::value>::type>
  : std::true_type {};

// An empty n x n matrix of the solver's type, ready for the assembly below.
template <class Matrix>
Matrix empty_laplacian(int n)
{
  if constexpr(Wraps_eigen_matrix<Matrix>::value)
    return Matrix(typename Matrix::EigenType()); // already "built": eigen_object() assembles nothing
  else
    return Matrix(n, n);
}

// The pinned Laplacian written into `laplacian`, an empty_laplacian() of the solver's type.
template <class Matrix>
void fill_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned, Matrix& laplacian)
{
  if constexpr(Wraps_eigen_matrix<Matrix>::value)
    build_pinned_laplacian(m, star, pinned, laplacian.eigen_object());
  else
    assemble_pinned_laplacian(m, star, pinned, laplacian);
}

// The pinned Laplacian in the solver's matrix type. One named result, so that
// it is returned without a copy: CGAL's Eigen_sparse_matrix declares a
// destructor, hence has no move constructor.
template <class Matrix>
Matrix make_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned)
{
  Matrix laplacian = empty_laplacian<Matrix>(int(m.number_of_vertices) - 1);
  fill_pinned_laplacian(m, star, pinned, laplacian);
  return laplacian;
}

// The per-face wedge of Gu & Yau (SGP 2003, eq. 10): for 1-cochains a, b
// with values a_i, b_i along the three halfedges of a face,
// 6 ∫_f a ∧ b = det [a; b; 1 1 1] = sum_i c_i b_i with c_i = a_{i+2} - a_{i+1}.
// Returns the c_i.
template <class T>
std::array<T, 3> wedge_coefficients(const std::array<T, 3>& a)
{
  return {{a[2] - a[1], a[0] - a[2], a[1] - a[0]}};
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_H
