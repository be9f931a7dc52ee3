// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in zeros.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/zeros.h>

#include <CGAL/Global_conformal_parameterization/internal/discrete_exterior_calculus.h>
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
std::array<double, 3> face_gradient(const Indexed_mesh& m, int f, double along_0, double along_1,
                                    std::array<double, 3>& unit_normal)
{
  const int* v = &m.face_vertex[3 * f];
  const std::array<double, 3>& p0 = m.points[v[0]];
  const std::array<double, 3>& p1 = m.points[v[1]];
  const std::array<double, 3>& p2 = m.points[v[2]];
  std::array<double, 3> n = cross(difference(p1, p0), difference(p2, p0));
  const double twice_area = std::sqrt(dot(n, n));
  for(double& c : n) c /= twice_area;
  unit_normal = n;
  // u(p0) = 0, u(p1) = along_0, u(p2) = along_0 + along_1; grad u = sum u_i grad phi_i.
  const double u1 = along_0, u2 = along_0 + along_1;
  const std::array<double, 3> g1 = cross(n, difference(p0, p2)), g2 = cross(n, difference(p1, p0));
  std::array<double, 3> g;
  for(int k = 0; k < 3; ++k) g[k] = (u1 * g1[k] + u2 * g2[k]) / twice_area;
  return g;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<int> vertex_indices(const Indexed_mesh& m, const Eigen::VectorXcd& form)
{
  const double pi = 3.14159265358979323846;
  const std::size_t nf = m.number_of_faces, nv = m.number_of_vertices;
  std::vector<std::array<double, 3> > gradient(nf), normal(nf);
  for(std::size_t f = 0; f < nf; ++f)
    gradient[f] = face_gradient(m, int(f), along_halfedge(m, form, int(3 * f)).real(),
                                along_halfedge(m, form, int(3 * f + 1)).real(), normal[f]);

  std::vector<int> out(nv, no_index);
  for(std::size_t h = 0; h < 3 * nf; ++h)
    out[m.source(int(h))] = int(h);
  const std::vector<char> border = border_vertices(m);
  std::vector<int> index(nv, 0);
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(border[v] || out[v] == no_index)
      continue;
    // Around v counterclockwise: h (v -> a) in face f, then across edge (v, b)
    // with b the source of prev(h), into the face of twin(prev(h)).
    double turn = 0., angles = 0.;
    const int start = out[v];
    int h = start;
    do
    {
      const int f = Indexed_mesh::face_of(h);
      const int back = Indexed_mesh::prev(h);
      const std::array<double, 3> p = m.points[v];
      const std::array<double, 3> a = difference(m.points[m.target(h)], p);
      const std::array<double, 3> b = difference(m.points[m.source(back)], p);
      angles += std::atan2(std::sqrt(dot(cross(a, b), cross(a, b))), dot(a, b));
      const int next_h = m.twin[back];
      const int g = Indexed_mesh::face_of(next_h);
      double step = angle_from(b, normal[g], gradient[g]) - angle_from(b, normal[f], gradient[f]);
      while(step > pi) step -= 2. * pi;
      while(step <= -pi) step += 2. * pi;
      turn += step;
      h = next_h;
    } while(h != start);
    index[v] = int(std::lround((turn + 2. * pi - angles) / (2. * pi)));
  }
  return index;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<double> stretching_factor(const Indexed_mesh& m, const Eigen::VectorXcd& form)
{
  std::vector<double> s(m.number_of_vertices, 0.);
  std::vector<int> valence(m.number_of_vertices, 0);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const double value = std::norm(form[Eigen::Index(e)]) / m.squared_length(int(e));
    for(int v : m.edge_vertices[e])
    {
      s[v] += value;
      ++valence[v];
    }
  }
  for(std::size_t v = 0; v < s.size(); ++v)
    if(valence[v] > 0)
      s[v] /= double(valence[v]);
  return s;
}

CGAL_GCP_INLINE_FUNCTION
std::vector<int> strict_local_minima(const Indexed_mesh& m, const std::vector<double>& value)
{
  std::vector<char> is_minimum(m.number_of_vertices, 1);
  for(std::size_t e = 0; e < m.number_of_edges; ++e)
  {
    const int a = m.edge_vertices[e][0], b = m.edge_vertices[e][1];
    if(value[a] >= value[b]) is_minimum[a] = 0;
    if(value[b] >= value[a]) is_minimum[b] = 0;
  }
  std::vector<int> minima;
  for(std::size_t v = 0; v < is_minimum.size(); ++v)
    if(is_minimum[v])
      minima.push_back(int(v));
  return minima;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_ZEROS_IMPL_H
