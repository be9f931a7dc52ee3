// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

// The definitions of the functions declared in double_cover.h (see
// internal/library_mode.h for the two ways they are compiled).

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_IMPL_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_IMPL_H

#include <CGAL/Global_conformal_parameterization/internal/double_cover.h>

#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/tree_cotree.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

CGAL_GCP_INLINE_FUNCTION
Double_cover build_double_cover(const Indexed_mesh& m)
{
  Double_cover cover;
  Indexed_mesh& d = cover.mesh;
  const std::size_t nv = m.number_of_vertices, nf = m.number_of_faces, nh = 3 * nf;

  const std::vector<char> on_border = border_vertices(m);
  cover.mirror_vertex.resize(nv);
  d.points = m.points;
  for(std::size_t v = 0; v < nv; ++v)
  {
    if(on_border[v])
    {
      cover.mirror_vertex[v] = int(v);
      continue;
    }
    cover.mirror_vertex[v] = int(d.points.size());
    d.points.push_back(m.points[v]);
  }
  d.number_of_vertices = d.points.size();
  cover.mirror_vertex.resize(d.number_of_vertices);
  for(std::size_t v = 0; v < nv; ++v)
    if(!on_border[v])
      cover.mirror_vertex[cover.mirror_vertex[v]] = int(v);

  d.number_of_faces = 2 * nf;
  d.face_vertex.resize(2 * nh);
  d.twin.resize(2 * nh);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const int* corners = &m.face_vertex[3 * f];
    int* copy = &d.face_vertex[3 * f];
    int* mirror = &d.face_vertex[3 * (nf + f)];
    for(int i = 0; i < 3; ++i)
      copy[i] = corners[i];
    mirror[0] = cover.mirror_vertex[corners[0]];
    mirror[1] = cover.mirror_vertex[corners[2]];
    mirror[2] = cover.mirror_vertex[corners[1]];
  }
  for(std::size_t h = 0; h < nh; ++h)
  {
    const int mh = mirror_halfedge(nf, int(h));
    const int t = m.twin[h];
    if(t == no_index)
    {
      // A border halfedge a -> b meets its mirror b -> a.
      d.twin[h] = mh;
      d.twin[mh] = int(h);
    }
    else
    {
      d.twin[h] = t;
      d.twin[mh] = mirror_halfedge(nf, t);
    }
  }
  index_edges(d);

  cover.mirror_edge.resize(d.number_of_edges);
  cover.mirror_sign.resize(d.number_of_edges);
  for(std::size_t e = 0; e < d.number_of_edges; ++e)
  {
    const int image = d.halfedge_edge[mirror_halfedge(nf, d.edge_halfedge[e])];
    cover.mirror_edge[e] = image;
    const int mirrored_start = cover.mirror_vertex[d.edge_vertices[e][0]];
    cover.mirror_sign[e] = static_cast<signed char>(d.edge_vertices[image][0] == mirrored_start ? 1 : -1);
  }
  return cover;
}

CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd pull_back_by_mirror(const Double_cover& cover, const Eigen::MatrixXd& forms)
{
  Eigen::MatrixXd result(forms.rows(), forms.cols());
  for(Eigen::Index e = 0; e < forms.rows(); ++e)
    result.row(e) = double(cover.mirror_sign[e]) * forms.row(cover.mirror_edge[e]);
  return result;
}

CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd loop_periods(const std::vector<std::vector<int> >& loops, const Eigen::MatrixXd& forms)
{
  Eigen::MatrixXd periods = Eigen::MatrixXd::Zero(Eigen::Index(loops.size()), forms.cols());
  for(std::size_t j = 0; j < loops.size(); ++j)
    for(int de : loops[j])
      periods.row(Eigen::Index(j)) += double(direction_sign(de)) * forms.row(edge_of(de));
  return periods;
}

CGAL_GCP_INLINE_FUNCTION
Symmetric_forms symmetric_forms(const Double_cover& cover, const Topology_data& cover_topology,
                                const Eigen::MatrixXd& harmonic, const Eigen::MatrixXd& conjugate,
                                const std::vector<std::vector<int> >& base_generators,
                                std::size_t base_edges)
{
  Symmetric_forms result;
  const Eigen::Index rank = harmonic.cols();
  // The mirror acts on the harmonic basis by an integer matrix R: iota^* w_k = sum_j R_jk w_j.
  const Eigen::MatrixXd pulled = pull_back_by_mirror(cover, harmonic);
  const Eigen::MatrixXd R_float = loop_periods(cover_topology.generators, pulled);
  const Eigen::MatrixXd R = R_float.array().round().matrix();
  result.mirror_integrality = (R_float - R).cwiseAbs().maxCoeff();
  const Eigen::MatrixXd symmetrize = 0.5 * (Eigen::MatrixXd::Identity(rank, rank) + R);

  // Periods of the symmetric parts on the generators of M, and the combination
  // with periods delta on them (minimal norm: the symmetric parts span a space
  // of dimension 2g + b - 1 in which periods on those generators are coordinates).
  const Eigen::MatrixXd Q = loop_periods(base_generators, harmonic) * symmetrize;
  const Eigen::MatrixXd C = Q.transpose() * (Q * Q.transpose()).inverse();
  const Eigen::MatrixXd B = symmetrize * C;
  const Eigen::MatrixXd real_part = harmonic * B;
  const Eigen::MatrixXd imaginary_part = harmonic * (conjugate * B);

  const Eigen::MatrixXd real_mirror = pull_back_by_mirror(cover, real_part);
  const Eigen::MatrixXd imaginary_mirror = pull_back_by_mirror(cover, imaginary_part);
  result.symmetry = std::max((real_mirror - real_part).cwiseAbs().maxCoeff() / real_part.cwiseAbs().maxCoeff(),
                             (imaginary_mirror + imaginary_part).cwiseAbs().maxCoeff() /
                               imaginary_part.cwiseAbs().maxCoeff());
  const Eigen::Index ne = Eigen::Index(base_edges);
  result.forms = real_part.topRows(ne).cast<std::complex<double> >() +
                 std::complex<double>(0., 1.) * imaginary_part.topRows(ne).cast<std::complex<double> >();
  return result;
}

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_IMPL_H
