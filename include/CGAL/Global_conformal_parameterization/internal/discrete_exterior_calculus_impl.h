// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in discrete_exterior_calculus.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>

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

CGAL_GCP_INLINE_FUNCTION
std::vector<double> hodge_star_1(const Indexed_mesh& m)
{
  std::vector<double> star = large_vector<double>(m.number_of_edges, 0.);
  for(std::size_t f = 0; f < m.number_of_faces; ++f)
    for(int c = 0; c < 3; ++c)
      star[m.halfedge_edge[3 * f + (c + 1) % 3]] += 0.5 * corner_cotangent(m, int(f), c);
  return star;
}

CGAL_GCP_INLINE_FUNCTION
void build_pinned_laplacian(const Indexed_mesh& m, const std::vector<double>& star, int pinned,
                            Eigen::SparseMatrix<double>& laplacian)
{
  const int n = int(m.number_of_vertices) - 1;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };
  laplacian.resize(n, n);
  int* const start = laplacian.outerIndexPtr();   // n + 1 zeros after resize()
  std::vector<double> diagonal = large_vector<double>(std::size_t(n), 0.);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    if(a != pinned) diagonal[std::size_t(reduced(a))] += star[e];
    if(b != pinned) diagonal[std::size_t(reduced(b))] += star[e];
    if(a != pinned && b != pinned)
    {
      ++start[reduced(a) + 1];
      ++start[reduced(b) + 1];
    }
  }
  for(int c = 0; c < n; ++c)
    start[c + 1] += start[c] + 1; // + 1: the diagonal
  laplacian.resizeNonZeros(start[n]);
  int* const row = laplacian.innerIndexPtr();
  double* const value = laplacian.valuePtr();
  advise_huge_pages(row, std::size_t(start[n]) * sizeof(int));
  advise_huge_pages(value, std::size_t(start[n]) * sizeof(double));
  std::vector<int> fill;
  reserve_large(fill, std::size_t(n));
  fill.assign(start, start + n);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    if(a == pinned || b == pinned)
      continue;
    const int ra = reduced(a), rb = reduced(b);
    row[fill[ra]] = rb;
    value[fill[ra]++] = -star[e];
    row[fill[rb]] = ra;
    value[fill[rb]++] = -star[e];
  }
  // Sort each column (a stable insertion sort), and merge the entries of two
  // edges joining the same vertices (a valid mesh may have such a pair).
  int kept = 0;
  for(int c = 0; c < n; ++c)
  {
    const int first = start[c], last = start[c + 1] - 1;
    row[last] = c;
    value[last] = diagonal[std::size_t(c)];
    for(int i = first + 1; i <= last; ++i)
      for(int j = i; j > first && row[j - 1] > row[j]; --j)
      {
        std::swap(row[j - 1], row[j]);
        std::swap(value[j - 1], value[j]);
      }
    start[c] = kept;
    for(int i = first; i <= last; ++i)
      if(i > first && row[i] == row[kept - 1])
        value[kept - 1] += value[i];
      else
      {
        row[kept] = row[i];
        value[kept++] = value[i];
      }
  }
  start[n] = kept;
  laplacian.resizeNonZeros(kept);
}

CGAL_GCP_INLINE_FUNCTION
Lower_pattern pinned_laplacian_lower_pattern(const Indexed_mesh& m, int pinned)
{
  const int n = int(m.number_of_vertices) - 1;
  auto reduced = [pinned](int v) { return pinned_row(v, pinned); };
  Lower_pattern pattern;
  std::vector<int>& start = pattern.column_starts;
  std::vector<int> bucket_start = large_vector<int>(std::size_t(n) + 1, 0);
  assign_large(start, std::size_t(n) + 1, 0);
  std::size_t kept_edges = 0;
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    if(a == pinned || b == pinned)
      continue;
    ++start[std::size_t(reduced(a)) + 1];
    ++bucket_start[std::size_t(reduced(b)) + 1];
    ++kept_edges;
  }
  for(int c = 0; c < n; ++c)
  {
    start[std::size_t(c) + 1] += start[std::size_t(c)] + 1; // + 1: the diagonal
    bucket_start[std::size_t(c) + 1] += bucket_start[std::size_t(c)];
  }
  // The smaller end of each edge, bucketed by the larger end.
  std::vector<int> smaller_ends = large_vector<int>(kept_edges);
  std::vector<int> fill(bucket_start.begin(), bucket_start.end() - 1);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    if(a != pinned && b != pinned)
      smaller_ends[std::size_t(fill[std::size_t(reduced(b))]++)] = reduced(a);
  }
  std::vector<int>& rows = pattern.rows;
  assign_large(rows, std::size_t(start[std::size_t(n)]));
  fill.assign(start.begin(), start.end() - 1);
  for(int c = 0; c < n; ++c)
    rows[std::size_t(fill[std::size_t(c)]++)] = c;
  bool doubled = false;
  for(int larger = 0; larger < n; ++larger)
    for(int i = bucket_start[std::size_t(larger)]; i < bucket_start[std::size_t(larger) + 1]; ++i)
    {
      int& next = fill[std::size_t(smaller_ends[std::size_t(i)])];
      if(rows[std::size_t(next) - 1] == larger)
        doubled = true; // the second edge joining these vertices
      else
        rows[std::size_t(next++)] = larger;
    }
  if(doubled) // close the gaps left by doubled edges
  {
    int kept = 0;
    for(int c = 0; c < n; ++c)
    {
      const int first = start[std::size_t(c)];
      start[std::size_t(c)] = kept;
      for(int i = first; i < fill[std::size_t(c)]; ++i)
        rows[std::size_t(kept++)] = rows[std::size_t(i)];
    }
    start[std::size_t(n)] = kept;
    rows.resize(std::size_t(kept));
  }
  return pattern;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DISCRETE_EXTERIOR_CALCULUS_IMPL_H
