// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/Topology_data.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>

#include <array>
#include <limits>
#include <vector>

// A closed mesh with every face split into four at the midpoints of its
// edges: the same surface (every new triangle lies flat in its input face),
// with finer triangles where the map of a form varies too fast for the
// input's. Its homology is carried over exactly, so a combination of forms
// solved on it has the same coefficients as on the input: each cocycle keeps
// its value on the half of an edge at the edge's smaller vertex (0 on the
// other half, the same from both faces), and the three inner edges of a face
// take the differences of the cocycle's potential on that face. The cut
// graph is carried the same way (both halves of a cut edge). This is the
// last resort of the branched map, where a fold cannot be mapped again
// within a disk of the input faces (branch_points.h).

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

struct Midpoint_refinement
{
  Topology_data topology;                          // mesh, cocycles and supports, cut, K, symplectic basis
  std::vector<int> input_face;                     // per face: the input face it lies in
  std::vector<std::array<std::array<double, 3>, 3> > corners; // per face: its corners' barycentric coordinates there
};

// Splits every face of `coarse` (itself the input, level 0, or a refinement
// of it) into four. Face f = (a, b, c), with midpoints m0 of ab, m1 of bc and
// m2 of ca (vertex V + edge), becomes 4f (a, m0, m2), 4f+1 (m0, b, m1),
// 4f+2 (m2, m1, c) and 4f+3 (m0, m1, m2). False if a carried cocycle value
// does not fit its type.
CGAL_GCP_INLINE_FUNCTION
bool refine_at_midpoints(const Topology_data& coarse, const std::vector<int>& coarse_input_face,
                         const std::vector<std::array<std::array<double, 3>, 3> >& coarse_corners,
                         Midpoint_refinement& out);

// The map `fine` of a refinement written as a refined map of the input mesh
// `input`: the same triangles, vertices and corner images, each triangle a
// piece of the input face it lies in.
CGAL_GCP_INLINE_FUNCTION
Refined_map map_on_input(const Indexed_mesh& input, const Midpoint_refinement& refinement, const Refined_map& fine);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/midpoint_refinement_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_MIDPOINT_REFINEMENT_H
