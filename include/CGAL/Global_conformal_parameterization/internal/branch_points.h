// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H

#include <CGAL/Global_conformal_parameterization/internal/library_mode.h>
#include <CGAL/Global_conformal_parameterization/internal/refined_map.h>


#include <string>
#include <vector>

// Zeros of a holomorphic form as branch points of its map.
//
// A map that is linear on triangles can branch only at vertices. Near a
// simple zero the map of a form behaves like z -> z^2, which turns the
// neighbourhood twice around the zero's image; where the zero falls inside a
// face (or on an edge) the linear map cannot, and it folds: that face, and
// sometimes a few around it, are mapped with reversed orientation. Each fold
// is cut out with a disk of faces R around it, and R is mapped again with the
// zero as a new vertex, so that every triangle is positive:
// - the image of the border of R (kept: the map outside R does not change)
//   is a closed polygon P; a point z from which every edge of P is seen
//   counterclockwise (in the kernel of P, an intersection of half-planes) is
//   the image of the branch point, and P winds w times around it (w = 2 at
//   a simple zero, 1 where the fold holds no zero);
// - R is mapped one-to-one onto a convex polygon C, its border vertices on
//   the unit circle at angles that advance by 1/w of the angle under which z
//   sees each edge of P: a Tutte embedding with mean value weights of the
//   surface's geometry, one-to-one by Floater's theorem;
// - the point 0 of C is the zero; R is split there, and along the segments
//   from 0 to the border vertices of C (where the segments cross edges,
//   edges and their faces are split, so every new triangle lies inside one
//   input face; a vertex close to a segment is moved onto it instead);
// - each sector (0, c_i, c_i+1) of C is mapped affinely onto the triangle
//   (z, P_i, P_i+1): positive triangles onto positive triangles, and the
//   sectors' images turn w times around z.
// When P has no kernel (two zeros in R, or a ragged border), R is cut along
// a straight chord of C between two of its border vertices whose two sides
// both have a kernel, the chord is mapped onto the segment between their
// images, and each side is mapped as above. If that fails too, R grows by a
// ring of faces.
//
// Every decision (a face's orientation, a point's side of a line) is an
// exact predicate on the doubles at hand.

namespace CGAL {
namespace Global_conformal_parameterization {
namespace internal {

struct Fold_repair_result
{
  std::size_t folded_faces = 0;     // non-positive faces of the input map
  std::size_t regions = 0;          // disks mapped again
  std::vector<int> region_windings; // w of each disk (or of each side of a chord)
  std::string failure;              // empty on success
};

// Maps every fold of `map` again, as above (the map is refined in place).
// A failure names the input face near the fold: the face of the map's mesh,
// or where that mesh is a refinement of the input, `input_face` of it.
CGAL_GCP_INLINE_FUNCTION
Fold_repair_result repair_folds(Refined_map& map, const std::vector<int>* input_face = nullptr);

} // namespace internal
} // namespace Global_conformal_parameterization
} // namespace CGAL

#if !defined(CGAL_GCP_COMPILED_LIBRARY)
#include <CGAL/Global_conformal_parameterization/internal/branch_points_impl.h>
#endif

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_INTERNAL_BRANCH_POINTS_H
