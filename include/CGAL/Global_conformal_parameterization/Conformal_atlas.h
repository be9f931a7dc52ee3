// Copyright (c) 2026 The Global_conformal_parameterization authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H
#define CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H

#include <CGAL/Global_conformal_parameterization/Branched_map.h>
#include <CGAL/Global_conformal_parameterization/Chart_domain.h>
#include <CGAL/Global_conformal_parameterization/Error_code.h>
#include <CGAL/Global_conformal_parameterization/parameters.h>

#include <Eigen/Core>

#include <complex>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Global_conformal_parameterization {

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// Which handle separators the atlas search considers (see
/// `Handle_separator`).
enum class Separator_shapes
{
  /// Pairs of saddle connections to the search length and twice as far;
  /// where they give no atlas, bent pairs beside those; then straight pairs
  /// four and eight times as far (up to `Atlas_options::search_doublings`),
  /// and last the bent pairs beside all of them. The bent pairs are short,
  /// so they come before the long straight ones.
  STRAIGHT_THEN_BENT,
  /// Pairs of saddle connections only (the search of earlier versions).
  STRAIGHT_ONLY,
  /// Bent pairs only (at the longest search length): for comparison, and
  /// for tests of the bent separators on meshes whose straight ones suffice.
  BENT_ONLY
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// Parameters of the search for handle separators, and its budget. The
/// search is deterministic: the same mesh and form give the same atlas.
struct Atlas_options
{
  /// Longest saddle connection considered first, in units of the square root
  /// of the flat area of the map.
  double search_length = 1.;
  /// How many times the search starts again twice as far when it finds no
  /// atlas (0 to 10): with the default, up to 8 times `search_length`.
  int search_doublings = 3;
  /// Pairs of saddle connections tried per separator (g - 1 of them) in the
  /// depth-first search of each search length.
  std::size_t candidates_per_separator = 400;
  /// Forms tried, the given one first: when a form has no atlas within the
  /// budget above (or a zero of higher order), the search goes on with forms
  /// near it (see the manual), up to this many in all; only the given form
  /// is searched beyond twice `search_length`.
  std::size_t forms_to_try = 20;
  /// Straight separators, bent ones, or both.
  Separator_shapes separator_shapes = Separator_shapes::STRAIGHT_THEN_BENT;
};

/// \cond SKIP_IN_MANUAL
namespace internal {
// The options of `Holomorphic_one_forms::conformal_atlas()` given as named parameters, over the defaults.
template <class NamedParameters>
Atlas_options atlas_options(const NamedParameters& np)
{
  Atlas_options options;
  read_parameter(np, parameter_tags::search_length_t(), options.search_length);
  read_parameter(np, parameter_tags::search_doublings_t(), options.search_doublings);
  read_parameter(np, parameter_tags::candidates_per_separator_t(), options.candidates_per_separator);
  read_parameter(np, parameter_tags::forms_to_try_t(), options.forms_to_try);
  read_parameter(np, parameter_tags::separator_shapes_t(), options.separator_shapes);
  return options;
}
} // namespace internal
/// \endcond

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
  /// parallelogram exactly once (the separators are cut exactly, along the
  /// straight pieces of the separators, so it is 1 up to round-off).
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
/// A handle separator: a closed curve through two zeros of the form, made of
/// two arcs from the first zero to the second with the same image point by
/// point, which leave the first zero on its two sheets. The image is a
/// straight segment (the arcs are saddle connections of the flat metric) or,
/// where no straight pair will do, a polygonal line whose bends keep both
/// arcs away from every zero. It is cut exactly: its vertices are vertices
/// of the atlas's map.
struct Handle_separator
{
  std::size_t first_zero = 0;          ///< Where both halves start (a vertex of `Conformal_atlas::map`).
  std::size_t second_zero = 0;         ///< Where both halves end.
  std::vector<std::size_t> vertices;   ///< The closed path, from `first_zero` through `second_zero` and back.
  std::complex<double> segment;        ///< The image of each half: from the first zero to the second.
  /// The image of each half as a polygonal line, bend to bend (their sum is
  /// `segment`); one leg when the separator is straight.
  std::vector<std::complex<double> > legs;
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// What the search for an atlas went through (for the form of the atlas, or
/// for the last form tried if none has one).
struct Atlas_search
{
  std::size_t forms_tried = 0;        ///< Forms tried, the given one included.
  /// Triangles of the flat metric triangulated again with the zeros as its
  /// only vertices, where the saddle connections are listed: 8g - 8, and two
  /// more for each of the `flat_vertices_left`.
  std::size_t flat_triangles = 0;
  /// Vertices of cone angle \f$2\pi\f$ that could not be taken out of that
  /// triangulation (harmless: the listing passes them by).
  std::size_t flat_vertices_left = 0;
  std::size_t saddle_connections = 0; ///< Saddle connections listed between the zeros (each once).
  std::size_t separator_pairs = 0;    ///< Null-homologous pairs: the candidate separators.
  /// Of `separator_pairs`, the bent ones (searched once the straight ones,
  /// to the longest search length, give no atlas).
  std::size_t bent_pairs = 0;
  std::size_t pairs_tried = 0;        ///< Pairs tried in the depth-first search.
  double search_length = 0.;          ///< The reach of the last search, in units of the square root of the flat area.
};

/// \ingroup PkgGlobalConformalParameterizationAtlas
/// The conformal atlas of a closed surface (Gu & Yau, section 5): one chart
/// per handle, separated by `Handle_separator`s, on the map of a form
/// branched at its zeros and cut along the separators.
/// \tparam TriangleMesh the input mesh type.
template <class TriangleMesh>
struct Conformal_atlas
{
  Error_code code = Error_code::OK;       ///< `Error_code::OK`, or why no atlas was built.
  std::string message;        ///< Details of a failure: what was tried.
  std::vector<Atlas_chart> charts;                ///< One per handle (g charts).
  std::vector<Handle_separator> separators;       ///< g - 1 separators.
  /// Largest difference, across a separator edge, between the translations
  /// that take one chart's coordinates of the edge's two ends to the other
  /// chart's (0 up to round-off: the charts meet conformally, by a rigid motion).
  double transition_residual = 0.;
  /// The triangles of the atlas: the input mesh refined at the zeros and
  /// along the separators; `map.triangle_charts` holds the chart of each
  /// triangle and `map.corner_uv` its coordinates in the chart.
  Branched_map<TriangleMesh> map;
  /// The coefficients of the form of the atlas (the given ones, or those of
  /// a form tried after them).
  Eigen::VectorXcd coefficients;
  /// What the search went through.
  Atlas_search search;
};

} // namespace Global_conformal_parameterization
} // namespace CGAL

#endif // CGAL_GLOBAL_CONFORMAL_PARAMETERIZATION_CONFORMAL_ATLAS_H
