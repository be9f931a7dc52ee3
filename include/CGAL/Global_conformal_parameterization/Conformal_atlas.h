// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H

#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// Parameters of the search for handle separators.
struct Atlas_options
{
  /// Rays shot from each zero to find the straight segments that reach other
  /// zeros (doubled, with `search_length`, in up to two wider searches when
  /// the first finds no separators).
  int rays_per_zero = 720;
  /// Longest segment considered, in units of the square root of the flat area of the map.
  double search_length = 2.;
  /// Candidate segments tried per separator, shortest first.
  std::size_t candidates_per_separator = 400;
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// One chart of a conformal atlas: the faces of one handle and the
/// parallelogram they cover.
struct Atlas_chart
{
  /// The parallelogram spanned by the two periods of the handle (`periodic`).
  Chart_domain domain;
  /// Number of faces of the chart (a connected set).
  std::size_t faces = 0;
  /// Boundary loops of the chart: the handle separators it borders (its slits).
  int boundary_loops = 0;
  /// Sum of the signed areas of the chart's faces in the plane.
  double flat_area = 0.;
  /// `flat_area` over the area of `domain`: 1 when the chart covers its
  /// parallelogram exactly once. The separators follow mesh edges next to the
  /// straight segments, so it deviates from 1 by about one face row per slit.
  double covering = 0.;
  /// Faces mapped with reversed orientation.
  std::size_t flipped_faces = 0;
  /// Exact intersection number of the two cycles whose periods span `domain`
  /// (\f$\pm 1\f$: the chart's homology is one handle).
  long long intersection_number = 0;
  /// Largest period of a null-homologous loop of the chart (round-off only).
  double closure_residual = 0.;
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// A handle separator: a closed path of mesh edges through two zeros of the
/// form, made of the two halves that both map onto the same straight segment.
/// \tparam VertexDescriptor the mesh's vertex descriptor.
template <class VertexDescriptor>
struct Handle_separator
{
  VertexDescriptor first_zero;            ///< Where both halves start.
  VertexDescriptor second_zero;           ///< Where both halves end.
  std::vector<VertexDescriptor> vertices; ///< The closed path, from `first_zero` through `second_zero` and back.
  std::complex<double> segment;           ///< The image of each half: from the first zero to the second.
  /// Largest distance of a path vertex from the straight segment it follows,
  /// over the segment's length (the edge path is within one face of it).
  double deviation = 0.;
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// The conformal atlas of a closed surface (Gu & Yau, section 5): one chart
/// per handle, separated by `Handle_separator`s.
/// \tparam VertexDescriptor the mesh's vertex descriptor.
template <class VertexDescriptor>
struct Conformal_atlas
{
  Error_code code = OK;       ///< `OK`, or why no atlas was built.
  std::string message;        ///< Details of a failure.
  std::vector<Atlas_chart> charts;                               ///< One per handle (g charts).
  std::vector<Handle_separator<VertexDescriptor> > separators;   ///< g - 1 separators.
  /// Largest difference, across a separator edge, between the translations
  /// that take one chart's coordinates of the edge's two ends to the other
  /// chart's (0 up to round-off: the charts meet conformally, by a rigid motion).
  double transition_residual = 0.;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H
