// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Indexed_mesh.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/tree_cotree.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

// The double cover of a bordered mesh M (Gu & Yau, SGP 2003, section 4): M,
// and a mirror copy with reversed orientation, glued along the boundary.
//
// Layout: vertices 0..V-1 are those of M; each interior vertex v also has a
// mirror V + k; boundary vertices are their own mirror. Faces 0..F-1 are M's
// faces (same corners); face F + f mirrors face f with corners
// (v0', v2', v1'), so halfedge 3f + i of M has mirror 3(F + f) + 2 - i, which
// runs between the mirrors of its ends, the other way. Twins are set from M's
// structure, never looked up by vertex pairs, so an interior edge between two
// boundary vertices, a face with three boundary vertices or a boundary loop of
// three edges need no special case. Edges 0..E-1 are M's edges, with the same
// orientation: a form on the cover restricts to M by taking its first E values.
struct Double_cover
{
  Indexed_mesh mesh;
  std::vector<int> mirror_vertex;        // the involution on vertices
  std::vector<int> mirror_edge;          // the involution on edges
  std::vector<signed char> mirror_sign;  // +1 if the mirror of edge e keeps the (smaller, larger) orientation
};

inline int mirror_halfedge(std::size_t number_of_faces, int h)
{
  const int f = Indexed_mesh::face_of(h), i = h % 3;
  const int F = int(number_of_faces);
  const int mirror_face = f < F ? f + F : f - F;
  return 3 * mirror_face + 2 - i;
}

CGAL_GCP_INLINE_FUNCTION
Double_cover build_double_cover(const Indexed_mesh& m);

// (iota^* w)(e) = w(iota(e)), for each column of `forms` (per-edge values on the cover).
CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd pull_back_by_mirror(const Double_cover& cover, const Eigen::MatrixXd& forms);

// Integrals of per-edge forms (columns) along loops of directed edges: one row per loop.
CGAL_GCP_INLINE_FUNCTION
Eigen::MatrixXd loop_periods(const std::vector<std::vector<int> >& loops, const Eigen::MatrixXd& forms);

// The holomorphic forms of a bordered mesh M from those of its double cover:
// the harmonic forms of the cover whose real part is mirror-symmetric, with
// their conjugates (then mirror-antisymmetric), normalized so that the real
// parts have periods delta_jk on the generators of M, and restricted to M.
// Each boundary loop of M then maps to a horizontal line.
struct Symmetric_forms
{
  Eigen::MatrixXcd forms;            // E(M) x (2g + b - 1)
  double mirror_integrality = 0.;    // distance of the action of the mirror on cohomology to an integer matrix
  double symmetry = 0.;              // max |iota^* w - w| / max |w| over real parts, and the same for conjugates (+)
};

CGAL_GCP_INLINE_FUNCTION
Symmetric_forms symmetric_forms(const Double_cover& cover, const Topology_data& cover_topology,
                                const Eigen::MatrixXd& harmonic, const Eigen::MatrixXd& conjugate,
                                const std::vector<std::vector<int> >& base_generators,
                                std::size_t base_edges);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/double_cover_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_DOUBLE_COVER_H
